//! A network to and from burnpack bytes: what the learner sends to actors and checkpoints.

use burn::module::{Module, ModuleVisitor, Param};
use burn::store::ModuleRecord;
use burn::tensor::{Bytes, Tensor};

use crate::NetsError;

/// The module's parameters as burnpack bytes.
pub fn to_bytes<M: Module + Clone>(module: &M) -> Result<Vec<u8>, NetsError> {
    let bytes = module
        .clone()
        .into_record()
        .into_bytes()
        .map_err(|e| NetsError::Weights(format!("{e:?}")))?;
    Ok(bytes.to_vec())
}

/// Loads burnpack bytes into `module`; shapes and names must match exactly.
pub fn from_bytes<M: Module>(module: M, bytes: &[u8]) -> Result<M, NetsError> {
    let record = ModuleRecord::from_bytes(Bytes::from_bytes_vec(bytes.to_vec()))
        .map_err(|e| NetsError::Weights(format!("{e:?}")))?;
    module
        .try_load_record(record)
        .map_err(|e| NetsError::Weights(format!("{e:?}")))
}

/// Whether every parameter of `module` is finite (a diverged update, or NaN bytes in a
/// checkpoint, leave some that are not).
pub fn all_finite<M: Module>(module: &M) -> bool {
    struct Finite(bool);
    impl ModuleVisitor for Finite {
        fn visit_float<const D: usize>(&mut self, param: &Param<Tensor<D>>) {
            if self.0 {
                let sum: f32 = param.val().detach().abs().sum().into_scalar();
                self.0 = sum.is_finite();
            }
        }
    }
    let mut visitor = Finite(true);
    module.visit(&mut visitor);
    visitor.0
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::PolicyNet;
    use burn::tensor::Device;

    #[test]
    fn weights_round_trip_exactly_and_bad_bytes_are_errors() {
        let device = Device::flex();
        let net = PolicyNet::new(15, 25, 25, &device);
        let bytes = to_bytes(&net).unwrap();
        let other = from_bytes(PolicyNet::new(15, 25, 25, &device), &bytes).unwrap();
        assert!(all_finite(&other));
        // The tensors' data ends the file: NaN bytes there load, and are caught.
        let mut nan = bytes.clone();
        let n = nan.len();
        nan[n - 64..].fill(0xff);
        let broken = from_bytes(PolicyNet::new(15, 25, 25, &device), &nan).unwrap();
        assert!(!all_finite(&broken));
        let obs: Vec<f32> = (0..2 * 15 * 625)
            .map(|i| (i % 7 == 0) as u8 as f32)
            .collect();
        let a = net.infer(&obs, 2, [15, 25, 25], &device).unwrap();
        let b = other.infer(&obs, 2, [15, 25, 25], &device).unwrap();
        assert_eq!(a, b);
        assert!(from_bytes(PolicyNet::new(15, 25, 25, &device), &bytes[..100]).is_err());
        assert!(from_bytes(PolicyNet::new(10, 25, 25, &device), &bytes).is_err());
    }
}
