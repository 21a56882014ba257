//! Device choice at run time: the same code runs on every burn device compiled in.

use burn::tensor::Device;
use std::fmt;
use std::str::FromStr;

/// Errors of this crate.
#[derive(Debug, thiserror::Error)]
pub enum NetsError {
    /// A device name nobody knows.
    #[error("unknown device {0:?}: choose flex, libtorch, ndarray, cuda or wgpu")]
    UnknownDevice(String),
    /// A device this build does not carry.
    #[error("device {name} is not in this build: {how}")]
    NotCompiled {
        /// The device.
        name: &'static str,
        /// How to get it.
        how: &'static str,
    },
    /// Weights that do not fit the network.
    #[error("weights do not fit the network: {0}")]
    Weights(String),
    /// An input of the wrong size.
    #[error("{what}: {found} values, expected {expected}")]
    Shape {
        /// Which input.
        what: &'static str,
        /// Its length.
        found: usize,
        /// The length needed.
        expected: usize,
    },
}

/// The devices aup knows by name.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DeviceChoice {
    /// burn-flex, pure Rust on the CPU: needs no set-up.
    Flex,
    /// burn-tch on libtorch's CPU kernels (cargo feature `libtorch`).
    Libtorch,
    /// burn-ndarray (cargo feature `ndarray`; deprecated by burn).
    Ndarray,
    /// CUDA GPU 0 (cargo feature `cuda`).
    Cuda,
    /// The default wgpu adapter (cargo feature `wgpu`).
    Wgpu,
}

impl FromStr for DeviceChoice {
    type Err = NetsError;

    fn from_str(name: &str) -> Result<Self, NetsError> {
        match name {
            "flex" => Ok(DeviceChoice::Flex),
            "libtorch" | "tch" => Ok(DeviceChoice::Libtorch),
            "ndarray" => Ok(DeviceChoice::Ndarray),
            "cuda" => Ok(DeviceChoice::Cuda),
            "wgpu" => Ok(DeviceChoice::Wgpu),
            other => Err(NetsError::UnknownDevice(other.to_string())),
        }
    }
}

impl fmt::Display for DeviceChoice {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            DeviceChoice::Flex => "flex",
            DeviceChoice::Libtorch => "libtorch",
            DeviceChoice::Ndarray => "ndarray",
            DeviceChoice::Cuda => "cuda",
            DeviceChoice::Wgpu => "wgpu",
        })
    }
}

impl DeviceChoice {
    /// The burn device for inference (no autodiff).
    pub fn device(self) -> Result<Device, NetsError> {
        match self {
            DeviceChoice::Flex => Ok(Device::flex()),
            #[cfg(feature = "libtorch")]
            #[allow(deprecated)]
            DeviceChoice::Libtorch => Ok(Device::libtorch()),
            #[cfg(not(feature = "libtorch"))]
            DeviceChoice::Libtorch => Err(NetsError::NotCompiled {
                name: "libtorch",
                how: "run scripts/setup-libtorch.sh, then build with --features libtorch",
            }),
            #[cfg(feature = "ndarray")]
            #[allow(deprecated)]
            DeviceChoice::Ndarray => Ok(Device::ndarray()),
            #[cfg(not(feature = "ndarray"))]
            DeviceChoice::Ndarray => Err(NetsError::NotCompiled {
                name: "ndarray",
                how: "build with --features ndarray",
            }),
            #[cfg(feature = "cuda")]
            DeviceChoice::Cuda => Ok(Device::cuda(0)),
            #[cfg(not(feature = "cuda"))]
            DeviceChoice::Cuda => Err(NetsError::NotCompiled {
                name: "cuda",
                how: "build with --features cuda on a machine with the CUDA toolkit",
            }),
            #[cfg(feature = "wgpu")]
            DeviceChoice::Wgpu => Ok(Device::wgpu(burn::tensor::DeviceKind::DefaultDevice)),
            #[cfg(not(feature = "wgpu"))]
            DeviceChoice::Wgpu => Err(NetsError::NotCompiled {
                name: "wgpu",
                how: "build with --features wgpu",
            }),
        }
    }

    /// The burn device for training (with autodiff).
    pub fn training_device(self) -> Result<Device, NetsError> {
        Ok(self.device()?.autodiff())
    }

    /// Parses a name and builds its inference device.
    pub fn parse_device(name: &str) -> Result<(DeviceChoice, Device), NetsError> {
        let choice: DeviceChoice = name.parse()?;
        Ok((choice, choice.device()?))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_parse_and_missing_devices_say_how_to_get_them() {
        assert_eq!("flex".parse::<DeviceChoice>().unwrap(), DeviceChoice::Flex);
        assert!("tpu".parse::<DeviceChoice>().is_err());
        assert!(DeviceChoice::Flex.device().is_ok());
        #[cfg(not(feature = "libtorch"))]
        {
            let e = DeviceChoice::Libtorch.device().unwrap_err().to_string();
            assert!(e.contains("setup-libtorch"), "{e}");
        }
    }
}
