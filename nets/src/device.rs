//! Device choice at run time: the same code runs on every burn device compiled in.

use burn::tensor::Device;
use std::fmt;
use std::str::FromStr;

/// Errors of this crate.
#[derive(Debug, thiserror::Error)]
pub enum NetsError {
    /// A device name nobody knows.
    #[error("unknown device {0:?}: choose auto, flex, libtorch, ndarray, cuda or wgpu")]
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
    /// A device compiled in that does not start on this machine.
    #[error("device {name} does not start here: {why}")]
    Unavailable {
        /// The device.
        name: &'static str,
        /// What failed, and what to do.
        why: String,
    },
    /// An input value outside what the network reads.
    #[error("input out of range: {0}")]
    Input(String),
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
            "auto" => Ok(DeviceChoice::auto().0),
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

/// Whether a device is in this binary and starts here.
#[derive(Clone, Debug)]
pub struct DeviceReport {
    /// The device.
    pub choice: DeviceChoice,
    /// `Ok` when it starts; else why not and how to get it.
    pub status: Result<(), String>,
}

impl DeviceChoice {
    /// Every device aup knows, fastest CPU device first.
    pub const ALL: [DeviceChoice; 5] = [
        DeviceChoice::Libtorch,
        DeviceChoice::Flex,
        DeviceChoice::Ndarray,
        DeviceChoice::Cuda,
        DeviceChoice::Wgpu,
    ];

    /// Whether the device computes on this machine's CPU cores.
    pub fn is_cpu(self) -> bool {
        matches!(
            self,
            DeviceChoice::Flex | DeviceChoice::Libtorch | DeviceChoice::Ndarray
        )
    }

    /// What `--device auto` picks: libtorch when this binary has it and it starts, flex
    /// otherwise; with the reason, for the log.
    pub fn auto() -> (DeviceChoice, String) {
        match DeviceChoice::Libtorch.probe() {
            Ok(()) => (
                DeviceChoice::Libtorch,
                "auto: this binary has libtorch and it starts".to_string(),
            ),
            Err(why) => (DeviceChoice::Flex, format!("auto: flex, since {why}")),
        }
    }

    /// Whether the device is compiled in and computes here: builds it and adds two numbers
    /// on it (a libtorch that fails at first use fails here instead, with its message).
    pub fn probe(self) -> Result<(), String> {
        let device = self.device().map_err(|e| e.to_string())?;
        let run = move || {
            let t = burn::tensor::Tensor::<1>::from_floats([1.0, 2.0], &device);
            t.sum().into_scalar::<f32>()
        };
        match std::panic::catch_unwind(std::panic::AssertUnwindSafe(run)) {
            Ok(3.0) => Ok(()),
            Ok(v) => Err(format!("{self} computed 1 + 2 = {v}")),
            Err(panic) => {
                let what = panic
                    .downcast_ref::<String>()
                    .cloned()
                    .or_else(|| panic.downcast_ref::<&str>().map(|s| s.to_string()))
                    .unwrap_or_else(|| "a panic".to_string());
                Err(format!(
                    "{self} failed at first use ({what}); for libtorch, check that \
                     scripts/libtorch.env's LD_LIBRARY_PATH names PyTorch 2.9.0's lib folder"
                ))
            }
        }
    }

    /// Every known device, each with whether it starts here.
    pub fn report() -> Vec<DeviceReport> {
        Self::ALL
            .iter()
            .map(|&choice| DeviceReport {
                choice,
                status: choice.probe(),
            })
            .collect()
    }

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
        assert_eq!(DeviceChoice::Flex.probe(), Ok(()));
        // auto is one of the devices that start here.
        let (auto, why) = DeviceChoice::auto();
        assert_eq!(auto.probe(), Ok(()), "{why}");
        assert_eq!("auto".parse::<DeviceChoice>().unwrap(), auto);
        #[cfg(not(feature = "libtorch"))]
        assert_eq!(auto, DeviceChoice::Flex, "{why}");
        #[cfg(not(feature = "libtorch"))]
        {
            let e = DeviceChoice::Libtorch.device().unwrap_err().to_string();
            assert!(e.contains("setup-libtorch"), "{e}");
        }
    }
}
