//! A CB-VAE fit stopped between epochs, as bytes (`fit.bin` in a checkpoint): which code fits
//! it, its shuffler and noise generator, Adam's step count and each code's own sections
//! (weights and moments), so that a resumed fit goes on exactly as an uninterrupted one.

use aup_proto::EncoderFitKind;
use safelife::rng::{Pcg64, Pcg64State};

/// The first bytes of every fit state; the last byte is the format's version.
const MAGIC: &[u8; 8] = b"AUPFIT\x00\x01";

/// Errors of saving or restoring a fit.
#[derive(Debug, thiserror::Error)]
pub enum FitStateError {
    /// The bytes do not start as a fit state does.
    #[error("not a CB-VAE fit state (no AUPFIT header, or another format version)")]
    NotAFitState,
    /// The bytes end early.
    #[error("the fit state ends early, in {0} (the file is cut short)")]
    Truncated(&'static str),
    /// The state was written by the other fit.
    #[error("the fit state is the {found:?} fit's, and this run fits with {expected:?}; resume with aux.encoder_fit = {found:?}")]
    Kind {
        /// The fit asked for.
        expected: EncoderFitKind,
        /// The fit that wrote the state.
        found: EncoderFitKind,
    },
    /// The saved network has another shape than the run's.
    #[error("the fit state's {what} is {found}, the run's network has {expected}; it belongs to another run or config")]
    Shape {
        /// What differs (a layer's width, the number of sections).
        what: String,
        /// The run's.
        expected: usize,
        /// The state's.
        found: usize,
    },
    /// A network or optimiser record did not load.
    #[error("the fit state's {what} does not load: {why}")]
    Record {
        /// Which section.
        what: &'static str,
        /// The loader's message.
        why: String,
    },
}

/// What a fit keeps between epochs.
#[derive(Clone, Debug, PartialEq)]
pub struct FitState {
    /// The code that wrote it.
    pub kind: EncoderFitKind,
    /// The generator of the data order and the latent noise.
    pub rng: Pcg64State,
    /// Adam steps taken (the fused fit's bias correction; the burn fit keeps its own).
    pub steps: i64,
    /// The fit's own sections, in the order it writes them.
    pub sections: Vec<Vec<u8>>,
}

fn kind_byte(kind: EncoderFitKind) -> u8 {
    match kind {
        EncoderFitKind::Auto => 0,
        EncoderFitKind::Fused => 1,
        EncoderFitKind::Burn => 2,
    }
}

impl FitState {
    /// A state of `kind` with `rng`'s position and no sections yet.
    pub fn new(kind: EncoderFitKind, rng: &Pcg64, steps: i64) -> Self {
        FitState {
            kind,
            rng: rng.state(),
            steps,
            sections: Vec::new(),
        }
    }

    /// The bytes of the state.
    pub fn to_bytes(&self) -> Vec<u8> {
        let total: usize = self.sections.iter().map(|s| s.len() + 8).sum();
        let mut out = Vec::with_capacity(64 + total);
        out.extend_from_slice(MAGIC);
        out.push(kind_byte(self.kind));
        out.extend_from_slice(&self.rng.state.to_le_bytes());
        out.extend_from_slice(&self.rng.inc.to_le_bytes());
        out.push(self.rng.has_uint32 as u8);
        out.extend_from_slice(&self.rng.uinteger.to_le_bytes());
        out.extend_from_slice(&self.steps.to_le_bytes());
        out.extend_from_slice(&(self.sections.len() as u64).to_le_bytes());
        for section in &self.sections {
            out.extend_from_slice(&(section.len() as u64).to_le_bytes());
            out.extend_from_slice(section);
        }
        out
    }

    /// A state back from [`FitState::to_bytes`]'s bytes.
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, FitStateError> {
        if bytes.len() < MAGIC.len() || &bytes[..MAGIC.len()] != MAGIC {
            return Err(FitStateError::NotAFitState);
        }
        let mut r = Reader(&bytes[MAGIC.len()..]);
        let kind = match r.take(1, "the fit's kind")?[0] {
            1 => EncoderFitKind::Fused,
            2 => EncoderFitKind::Burn,
            _ => return Err(FitStateError::NotAFitState),
        };
        let rng = Pcg64State {
            state: r.u128("the generator")?,
            inc: r.u128("the generator")?,
            has_uint32: r.take(1, "the generator")?[0] != 0,
            uinteger: u32::from_le_bytes(r.array("the generator")?),
        };
        let steps = i64::from_le_bytes(r.array("the step count")?);
        let count = u64::from_le_bytes(r.array("the section count")?) as usize;
        let mut sections = Vec::with_capacity(count.min(64));
        for _ in 0..count {
            let len = u64::from_le_bytes(r.array("a section's length")?) as usize;
            sections.push(r.take(len, "a section")?.to_vec());
        }
        if !r.0.is_empty() {
            return Err(FitStateError::NotAFitState);
        }
        Ok(FitState {
            kind,
            rng,
            steps,
            sections,
        })
    }

    /// The generator where it was saved.
    pub fn generator(&self) -> Pcg64 {
        Pcg64::from_state(self.rng)
    }

    /// Checks that the state is `kind`'s with `sections` sections.
    pub fn expect(&self, kind: EncoderFitKind, sections: usize) -> Result<(), FitStateError> {
        if self.kind != kind {
            return Err(FitStateError::Kind {
                expected: kind,
                found: self.kind,
            });
        }
        if self.sections.len() != sections {
            return Err(FitStateError::Shape {
                what: "number of sections".into(),
                expected: sections,
                found: self.sections.len(),
            });
        }
        Ok(())
    }
}

/// Reads a byte slice front to back.
pub struct Reader<'a>(pub &'a [u8]);

impl<'a> Reader<'a> {
    /// The next `n` bytes, or `Truncated(what)`.
    pub fn take(&mut self, n: usize, what: &'static str) -> Result<&'a [u8], FitStateError> {
        if self.0.len() < n {
            return Err(FitStateError::Truncated(what));
        }
        let (head, rest) = self.0.split_at(n);
        self.0 = rest;
        Ok(head)
    }

    /// The next `N` bytes as an array.
    pub fn array<const N: usize>(&mut self, what: &'static str) -> Result<[u8; N], FitStateError> {
        Ok(self.take(N, what)?.try_into().expect("N bytes"))
    }

    fn u128(&mut self, what: &'static str) -> Result<u128, FitStateError> {
        Ok(u128::from_le_bytes(self.array(what)?))
    }

    /// The next `out.len()` little-endian f32 values into `out`.
    pub fn f32s(&mut self, out: &mut [f32], what: &'static str) -> Result<(), FitStateError> {
        let bytes = self.take(out.len() * 4, what)?;
        for (v, b) in out.iter_mut().zip(bytes.chunks_exact(4)) {
            *v = f32::from_le_bytes(b.try_into().expect("4 bytes"));
        }
        Ok(())
    }
}

/// Appends `values` as little-endian f32.
pub fn put_f32s(out: &mut Vec<u8>, values: &[f32]) {
    out.reserve(values.len() * 4);
    for v in values {
        out.extend_from_slice(&v.to_le_bytes());
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn state() -> FitState {
        let mut rng = Pcg64::from_seed(9);
        rng.next_u32();
        let mut state = FitState::new(EncoderFitKind::Fused, &rng, 1563);
        state.sections = vec![vec![1, 2, 3], Vec::new(), vec![4; 100]];
        state
    }

    #[test]
    fn a_state_round_trips_with_its_generator() {
        let state = state();
        let back = FitState::from_bytes(&state.to_bytes()).unwrap();
        assert_eq!(back, state);
        let mut rng = Pcg64::from_seed(9);
        rng.next_u32();
        assert_eq!(back.generator().next_u64(), rng.next_u64());
        back.expect(EncoderFitKind::Fused, 3).unwrap();
    }

    #[test]
    fn damaged_or_foreign_bytes_are_named() {
        let bytes = state().to_bytes();
        let cut = FitState::from_bytes(&bytes[..bytes.len() - 10]).unwrap_err();
        assert!(cut.to_string().contains("cut short"), "{cut}");
        let foreign = FitState::from_bytes(b"PK\x03\x04 a zip file").unwrap_err();
        assert!(matches!(foreign, FitStateError::NotAFitState), "{foreign}");
        let mut longer = bytes.clone();
        longer.push(0);
        assert!(FitState::from_bytes(&longer).is_err());
        let kind = state().expect(EncoderFitKind::Burn, 3).unwrap_err();
        assert!(kind.to_string().contains("aux.encoder_fit"), "{kind}");
        let shape = state().expect(EncoderFitKind::Fused, 12).unwrap_err();
        assert!(shape.to_string().contains("another run"), "{shape}");
    }

    #[test]
    fn f32s_round_trip() {
        let values = [1.5f32, -0.0, f32::MIN_POSITIVE, 3e38];
        let mut bytes = Vec::new();
        put_f32s(&mut bytes, &values);
        let mut back = [0f32; 4];
        Reader(&bytes).f32s(&mut back, "values").unwrap();
        assert_eq!(back.map(f32::to_bits), values.map(f32::to_bits));
        let e = Reader(&bytes[..15]).f32s(&mut back, "values").unwrap_err();
        assert!(matches!(e, FitStateError::Truncated("values")));
    }
}
