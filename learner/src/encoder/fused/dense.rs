//! One dense layer of the fused fit with its Adam moments: the forward product with the bias
//! folded in, the input gradient, and the weight gradient computed tile by tile with the Adam
//! step applied while each tile is in cache (the full gradient is never written out).

use aup_nets::cbvae::DenseParams;

use super::super::fit_state::{put_f32s, FitStateError, Reader};
pub use crate::adam::AdamStep;
use aup_nets::gemm::{affine, matmul, matmul_split, SendPtr, View};

/// A dense layer `y = x W + b`, `W` row-major `[inputs, outputs]`, with Adam's moments.
pub struct Dense {
    /// Input width.
    pub inputs: usize,
    /// Output width.
    pub outputs: usize,
    /// Weights.
    pub w: Vec<f32>,
    /// Biases.
    pub b: Vec<f32>,
    mw: Vec<f32>,
    vw: Vec<f32>,
    mb: Vec<f32>,
    vb: Vec<f32>,
    db: Vec<f32>,
    /// One weight-gradient tile per thread, kept between steps (a fresh 256 KB buffer per
    /// layer and step would be mapped and faulted in anew each time).
    scratch: [Vec<f32>; 2],
}

/// Elements of one weight-gradient tile (256 KB: it stays in L2 between the product and Adam).
const TILE: usize = 64 * 1024;

impl Dense {
    /// A layer holding `params`, with zero moments.
    pub fn new(params: &DenseParams) -> Self {
        let (n_w, n_b) = (params.weight.len(), params.bias.len());
        Dense {
            inputs: params.inputs,
            outputs: params.outputs,
            w: params.weight.clone(),
            b: params.bias.clone(),
            mw: vec![0.0; n_w],
            vw: vec![0.0; n_w],
            mb: vec![0.0; n_b],
            vb: vec![0.0; n_b],
            db: vec![0.0; n_b],
            scratch: Default::default(),
        }
    }

    /// The parameters, for the burn network.
    pub fn params(&self) -> DenseParams {
        DenseParams {
            inputs: self.inputs,
            outputs: self.outputs,
            weight: self.w.clone(),
            bias: self.b.clone(),
        }
    }

    /// The layer's widths, weights, biases and Adam moments as bytes (a fit state's section).
    pub fn state(&self) -> Vec<u8> {
        let mut out = Vec::with_capacity(16 + 12 * (self.w.len() + self.b.len()));
        out.extend_from_slice(&(self.inputs as u64).to_le_bytes());
        out.extend_from_slice(&(self.outputs as u64).to_le_bytes());
        for values in [&self.w, &self.b, &self.mw, &self.vw, &self.mb, &self.vb] {
            put_f32s(&mut out, values);
        }
        out
    }

    /// Takes weights, biases and moments back from [`Dense::state`]'s bytes; the widths must
    /// be this layer's (`name` is the layer's, for the error).
    pub fn load_state(&mut self, bytes: &[u8], name: &str) -> Result<(), FitStateError> {
        let mut r = Reader(bytes);
        for (what, expected) in [("inputs", self.inputs), ("outputs", self.outputs)] {
            let found = u64::from_le_bytes(r.array("a layer's widths")?) as usize;
            if found != expected {
                return Err(FitStateError::Shape {
                    what: format!("layer {name}'s {what}"),
                    expected,
                    found,
                });
            }
        }
        for values in [
            &mut self.w,
            &mut self.b,
            &mut self.mw,
            &mut self.vw,
            &mut self.mb,
            &mut self.vb,
        ] {
            r.f32s(values, "a layer's weights and moments")?;
        }
        if !r.0.is_empty() {
            return Err(FitStateError::Shape {
                what: format!("layer {name}'s section length"),
                expected: bytes.len() - r.0.len(),
                found: bytes.len(),
            });
        }
        Ok(())
    }

    /// `y = x W + b` for `batch` rows of `x`.
    pub fn forward(&self, x: &[f32], batch: usize, y: &mut [f32]) {
        affine(x, batch, &self.w, &self.b, [self.inputs, self.outputs], y);
    }

    /// `dx = dy W^T` (with the weights before this step's update).
    pub fn input_grad(&self, dy: &[f32], batch: usize, dx: &mut [f32]) {
        let shape = [batch, self.inputs, self.outputs];
        let (a, wt) = (
            View::rows(dy, self.outputs),
            View::transposed(&self.w, self.outputs),
        );
        let dx = &mut dx[..batch * self.inputs];
        if self.inputs * self.outputs >= 1 << 18 {
            matmul_split(dx, self.inputs, false, shape, a, wt);
        } else {
            matmul(dx, self.inputs, false, shape, a, wt);
        }
    }

    /// `dW = x^T dy` and `db = sum_rows dy`, whole (the tests' path; training fuses them
    /// into [`Dense::adam_update`]).
    pub fn gradients(&self, x: &[f32], dy: &[f32], batch: usize) -> DenseParams {
        let (inputs, outputs) = (self.inputs, self.outputs);
        let mut weight = vec![0f32; inputs * outputs];
        matmul(
            &mut weight,
            outputs,
            false,
            [inputs, outputs, batch],
            View::transposed(x, inputs),
            View::rows(dy, outputs),
        );
        let mut bias = vec![0f32; outputs];
        for row in dy[..batch * outputs].chunks_exact(outputs) {
            for (d, &g) in bias.iter_mut().zip(row) {
                *d += g;
            }
        }
        DenseParams {
            inputs,
            outputs,
            weight,
            bias,
        }
    }

    /// The Adam step on `dW = x^T dy` and `db = sum_rows dy`, the weight gradient made and
    /// used one tile at a time; tiles are shared between two threads in a fixed split.
    pub fn adam_update(&mut self, x: &[f32], dy: &[f32], batch: usize, step: &AdamStep) {
        let (inputs, outputs) = (self.inputs, self.outputs);
        // Bias: column sums in row order, then Adam.
        self.db.fill(0.0);
        for row in dy[..batch * outputs].chunks_exact(outputs) {
            for (d, &g) in self.db.iter_mut().zip(row) {
                *d += g;
            }
        }
        step.apply(&mut self.b, &mut self.mb, &mut self.vb, &self.db);

        let cols = outputs.min(512);
        let rows = (TILE / cols).clamp(1, inputs);
        let col_tiles = outputs.div_ceil(cols);
        let tiles = inputs.div_ceil(rows) * col_tiles;
        let ptrs = [
            SendPtr(self.w.as_mut_ptr()),
            SendPtr(self.mw.as_mut_ptr()),
            SendPtr(self.vw.as_mut_ptr()),
        ];
        let run = |range: std::ops::Range<usize>, scratch: &mut Vec<f32>| {
            scratch.resize(rows * cols, 0.0);
            for t in range {
                let (r0, c0) = ((t / col_tiles) * rows, (t % col_tiles) * cols);
                let (tr, tc) = (rows.min(inputs - r0), cols.min(outputs - c0));
                // Rows r0.. of x^T: element (i, k) is x[k * inputs + r0 + i].
                let xt = View::transposed(&x[r0..], inputs);
                let g = View::rows(dy, outputs).cols_from(c0);
                matmul(scratch, cols, false, [tr, tc, batch], xt, g);
                for i in 0..tr {
                    let at = (r0 + i) * outputs + c0;
                    // SAFETY: tile t owns rows r0..r0+tr, columns c0..c0+tc of the weights
                    // and moments; tiles are disjoint and each is handled by one thread, and
                    // the arrays stay borrowed mutably by this call until both threads end.
                    let (w, m, v) = unsafe {
                        (
                            std::slice::from_raw_parts_mut(ptrs[0].get().add(at), tc),
                            std::slice::from_raw_parts_mut(ptrs[1].get().add(at), tc),
                            std::slice::from_raw_parts_mut(ptrs[2].get().add(at), tc),
                        )
                    };
                    step.apply(w, m, v, &scratch[i * cols..i * cols + tc]);
                }
            }
        };
        assert!(x.len() >= batch * inputs && dy.len() >= batch * outputs);
        assert_eq!(self.w.len(), inputs * outputs);
        let [first, second] = &mut self.scratch;
        if tiles >= 2 {
            let half = tiles / 2;
            rayon::join(|| run(0..half, first), || run(half..tiles, second));
        } else {
            run(0..tiles, first);
        }
    }
}
