//! Adam's moments to and from burn's optimiser record (a burnpack keyed by parameter id, as
//! `ModuleOptimizer::into_bytes` writes it), so a checkpoint of the fused update resumes on
//! burn's and the other way round.

use burn_pack::{Bytes, DType, Reader, Scalar, Tensor, Writer};

use crate::LearnerError;

/// Adam's state for a list of parameters, in burn's layouts, one entry per parameter.
#[derive(Clone, Debug, PartialEq)]
pub struct AdamRecord {
    /// Steps taken (burn keeps one count per parameter; they are all equal here).
    pub time: usize,
    /// First moments.
    pub moment_1: Vec<Vec<f32>>,
    /// Second moments.
    pub moment_2: Vec<Vec<f32>>,
}

const RANK: &str = "__rank";
const TIME: &str = "momentum.time";
const MOMENT_1: &str = "momentum.moment_1";
const MOMENT_2: &str = "momentum.moment_2";

/// burn's record of `state` for parameters `ids` of shapes `shapes`; `None` is an optimiser
/// that has taken no step (burn's record of it holds nothing).
pub fn to_bytes(
    ids: &[u64],
    shapes: &[Vec<usize>],
    state: Option<&AdamRecord>,
) -> Result<Vec<u8>, LearnerError> {
    let mut tensors = Vec::new();
    let mut scalars = Vec::new();
    if let Some(state) = state {
        for (i, (&id, shape)) in ids.iter().zip(shapes).enumerate() {
            for (leaf, values) in [
                (MOMENT_1, &state.moment_1[i]),
                (MOMENT_2, &state.moment_2[i]),
            ] {
                if values.len() != shape.iter().product::<usize>() {
                    return Err(LearnerError::OptimizerState(format!(
                        "parameter {i} has {} moments for shape {shape:?}",
                        values.len()
                    )));
                }
                let bytes = Bytes::from_elems(values.clone());
                tensors.push(Tensor::new(
                    format!("{id}.{leaf}"),
                    DType::F32,
                    shape.clone(),
                    Some(id),
                    bytes,
                ));
            }
            scalars.push((format!("{id}.{RANK}"), Scalar::from(shape.len())));
            scalars.push((format!("{id}.{TIME}"), Scalar::from(state.time)));
        }
    }
    let mut writer = Writer::new(tensors);
    for (key, value) in &scalars {
        writer = writer.with_scalar(key, *value);
    }
    let bytes = writer.into_bytes().map_err(record_error)?;
    Ok(bytes.to_vec())
}

/// The state in burn's record `bytes` for parameters `ids` of shapes `shapes`: `None` when the
/// record holds no step; an error when it holds some parameters but not these.
pub fn from_bytes(
    bytes: &[u8],
    ids: &[u64],
    shapes: &[Vec<usize>],
) -> Result<Option<AdamRecord>, LearnerError> {
    let reader = Reader::from_bytes(Bytes::from_bytes_vec(bytes.to_vec())).map_err(record_error)?;
    let scalars = reader.scalars().clone();
    let mut by_name = std::collections::HashMap::new();
    for tensor in reader.into_tensors().map_err(record_error)? {
        let (name, dtype, shape, _, bytes) = tensor.into_parts().map_err(record_error)?;
        by_name.insert(name, (dtype, shape, bytes));
    }
    if by_name.is_empty() {
        return Ok(None);
    }
    let mut state = AdamRecord {
        time: 0,
        moment_1: Vec::new(),
        moment_2: Vec::new(),
    };
    for (i, (&id, shape)) in ids.iter().zip(shapes).enumerate() {
        let time = scalars
            .get(&format!("{id}.{TIME}"))
            .and_then(|s| usize::try_from(*s).ok())
            .ok_or_else(|| missing(i, "its step count"))?;
        if i > 0 && time != state.time {
            return Err(LearnerError::OptimizerState(format!(
                "parameter {i} has taken {time} steps, parameter 0 {}",
                state.time
            )));
        }
        state.time = time;
        for (leaf, out) in [
            (MOMENT_1, &mut state.moment_1),
            (MOMENT_2, &mut state.moment_2),
        ] {
            let (dtype, found, bytes) = by_name
                .remove(&format!("{id}.{leaf}"))
                .ok_or_else(|| missing(i, leaf))?;
            if dtype != DType::F32 || found.as_slice() != shape.as_slice() {
                return Err(LearnerError::OptimizerState(format!(
                    "parameter {i}'s {leaf} is {dtype:?} {:?}, the network's is \
                     F32 {shape:?}",
                    found.as_slice()
                )));
            }
            out.push(
                bytes
                    .chunks_exact(4)
                    .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
                    .collect(),
            );
        }
    }
    Ok(Some(state))
}

fn missing(parameter: usize, what: &str) -> LearnerError {
    LearnerError::OptimizerState(format!(
        "parameter {parameter} has no {what} (the checkpoint's optimizer was \
         saved for another network)"
    ))
}

fn record_error(e: impl std::fmt::Debug) -> LearnerError {
    LearnerError::OptimizerState(format!("{e:?}"))
}
