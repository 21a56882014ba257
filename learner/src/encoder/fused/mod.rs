//! A CB-VAE fit written for this one network on the CPU: the same model, loss, data order,
//! noise and Adam as [`super::BurnFit`], with hand-written backward passes, the `gemm` crate's
//! kernels on both cores, bias and ELU folded around the products, the loss and its gradient
//! in one vectorised pass, and Adam fused into the weight-gradient products (the 9.3M-value
//! gradient never goes to memory). The burn fit stays the reference it is tested against.

mod dense;
mod math;

use aup_nets::cbvae::{CbVae, DenseParams, LAYER_NAMES};
use aup_nets::NetsError;
use burn::module::Module;
use burn::tensor::Device;
use safelife::rng::Pcg64;

use super::{normal, CbVaeFit, FitSpec, FitState, FitStateError};
use aup_proto::EncoderFitKind;
use dense::{AdamStep, Dense};

const ENC1: usize = 0;
const ENC2: usize = 1;
const ENC3: usize = 2;
const MEAN1: usize = 3;
const MEAN2: usize = 4;
const STD1: usize = 5;
const STD2: usize = 6;
const DEC1: usize = 7;
const DEC2: usize = 8;
const DEC3: usize = 9;
const DEC4: usize = 10;
const DEC5: usize = 11;

/// burn's Adam defaults, which the burn fit uses.
const BETA_1: f32 = 0.9;
const BETA_2: f32 = 0.999;
const EPSILON: f32 = 1e-5;

/// What the backward pass does with each layer's gradient.
enum Sink<'a> {
    /// An Adam step, fused with the weight-gradient product.
    Adam(AdamStep),
    /// Collects the gradients (for tests against burn's autodiff).
    Collect(&'a mut Vec<DenseParams>),
}

/// Activations and gradients of one minibatch, kept between minibatches.
#[derive(Default)]
struct Buffers {
    x: Vec<f32>,
    h1: Vec<f32>,
    h2: Vec<f32>,
    h3: Vec<f32>,
    hm: Vec<f32>,
    hs: Vec<f32>,
    mean: Vec<f32>,
    s: Vec<f32>,
    std: Vec<f32>,
    zl: Vec<f32>,
    d1: Vec<f32>,
    d2: Vec<f32>,
    d3: Vec<f32>,
    d4: Vec<f32>,
    logits: Vec<f32>,
    g_logits: Vec<f32>,
    losses: Vec<f32>,
    g_a: Vec<f32>,
    g_b: Vec<f32>,
    g_c: Vec<f32>,
}

/// A CB-VAE being fitted by the fused CPU kernels.
pub struct FusedFit {
    layers: Vec<Dense>,
    template: CbVae,
    device: Device,
    rng: Pcg64,
    batch: usize,
    learning_rate: f64,
    time: i32,
    buffers: Buffers,
}

fn sized(v: &mut Vec<f32>, n: usize) -> &mut Vec<f32> {
    v.resize(n, 0.0);
    v
}

impl FusedFit {
    /// A fresh CB-VAE of `spec`'s shape, initialised on `device` exactly as the burn fit
    /// initialises it (the device's seed decides the weights).
    pub fn new(spec: &FitSpec, rng: Pcg64, device: Device) -> Result<Self, NetsError> {
        let vae = CbVae::new(spec.pixels, spec.z, &device).valid();
        Self::from_vae(vae, spec.batch, spec.learning_rate, rng)
    }

    /// A fit that starts from `vae`'s weights (an inference module).
    pub fn from_vae(
        vae: CbVae,
        batch: usize,
        learning_rate: f64,
        rng: Pcg64,
    ) -> Result<Self, NetsError> {
        let layers = vae.dense_layers()?.iter().map(Dense::new).collect();
        Ok(FusedFit {
            layers,
            device: vae.device(),
            template: vae,
            rng,
            batch,
            learning_rate,
            time: 0,
            buffers: Buffers::default(),
        })
    }

    fn pixels(&self) -> usize {
        self.layers[ENC1].inputs
    }

    fn latent(&self) -> usize {
        self.layers[MEAN2].outputs
    }

    /// The summed loss of the minibatch in the input buffer (`rows` frames in [0, 1]) under
    /// `noise` (`[rows, z]`) and, by `sink`, its Adam step or its gradients.
    fn minibatch(&mut self, rows: usize, noise: &[f32], mut sink: Sink<'_>) -> f64 {
        let (p, z) = (self.pixels(), self.latent());
        let l = &mut self.layers;
        let b = &mut self.buffers;
        let forward_elu = |layer: &Dense, x: &[f32], y: &mut Vec<f32>| {
            let y = sized(y, rows * layer.outputs);
            layer.forward(x, rows, y);
            math::elu_in_place(y);
        };
        forward_elu(&l[ENC1], &b.x, &mut b.h1);
        forward_elu(&l[ENC2], &b.h1, &mut b.h2);
        forward_elu(&l[ENC3], &b.h2, &mut b.h3);
        forward_elu(&l[MEAN1], &b.h3, &mut b.hm);
        l[MEAN2].forward(&b.hm, rows, sized(&mut b.mean, rows * z));
        forward_elu(&l[STD1], &b.h3, &mut b.hs);
        l[STD2].forward(&b.hs, rows, sized(&mut b.s, rows * z));
        sized(&mut b.std, rows * z);
        sized(&mut b.zl, rows * z);
        let mut kl = 0f64;
        let latent = b.s.iter().zip(&b.mean).zip(noise);
        for (((&s, &mean), &eps), (std_out, z_out)) in
            latent.zip(b.std.iter_mut().zip(b.zl.iter_mut()))
        {
            let std = s.max(0.0) + (-s.abs()).exp().ln_1p();
            *std_out = std;
            *z_out = mean + std * eps;
            let var = std * std;
            kl += (1.0 + var.max(1e-30).ln() - mean * mean - var) as f64;
        }
        let kl = -0.5 * kl;
        forward_elu(&l[DEC1], &b.zl, &mut b.d1);
        forward_elu(&l[DEC2], &b.d1, &mut b.d2);
        forward_elu(&l[DEC3], &b.d2, &mut b.d3);
        forward_elu(&l[DEC4], &b.d3, &mut b.d4);
        l[DEC5].forward(&b.d4, rows, sized(&mut b.logits, rows * p));

        sized(&mut b.g_logits, rows * p);
        sized(&mut b.losses, rows * p);
        let half = rows / 2 * p;
        let (zs, xs) = (&b.logits[..rows * p], &b.x[..rows * p]);
        let (g0, g1) = b.g_logits.split_at_mut(half);
        let (l0, l1) = b.losses.split_at_mut(half);
        let (pixel_a, pixel_b) = rayon::join(
            || math::cb_loss(&zs[..half], &xs[..half], g0, l0),
            || math::cb_loss(&zs[half..], &xs[half..], g1, l1),
        );
        let loss = pixel_a + pixel_b + kl;

        // Backward, each layer's input gradient taken before its own update.
        let mut update = |layer: &mut Dense, input: &[f32], grad: &[f32]| match &mut sink {
            Sink::Adam(step) => layer.adam_update(input, grad, rows, step),
            Sink::Collect(out) => out.push(layer.gradients(input, grad, rows)),
        };
        let back_elu = |layer: &Dense, grad: &[f32], out: &mut Vec<f32>, h: &[f32]| {
            let out = sized(out, rows * layer.inputs);
            layer.input_grad(grad, rows, out);
            math::elu_backward(out, h);
        };
        back_elu(&l[DEC5], &b.g_logits, &mut b.g_a, &b.d4);
        update(&mut l[DEC5], &b.d4, &b.g_logits);
        back_elu(&l[DEC4], &b.g_a, &mut b.g_b, &b.d3);
        update(&mut l[DEC4], &b.d3, &b.g_a);
        back_elu(&l[DEC3], &b.g_b, &mut b.g_a, &b.d2);
        update(&mut l[DEC3], &b.d2, &b.g_b);
        back_elu(&l[DEC2], &b.g_a, &mut b.g_b, &b.d1);
        update(&mut l[DEC2], &b.d1, &b.g_a);
        // To the latent: z = mean + std * noise, plus the KL's own gradients.
        let g_z = sized(&mut b.g_a, rows * z);
        l[DEC1].input_grad(&b.g_b, rows, g_z);
        update(&mut l[DEC1], &b.zl, &b.g_b);
        let mut g_mean = vec![0f32; rows * z];
        let mut g_s = vec![0f32; rows * z];
        let inputs = b.mean.iter().zip(&b.std).zip(&b.s).zip(&b.g_a).zip(noise);
        let outputs = g_mean.iter_mut().zip(g_s.iter_mut());
        for (((((&mean, &std), &s), &gz), &eps), (gm, gs)) in inputs.zip(outputs) {
            *gm = gz + mean;
            // d KL / d std = std - 1/std, the log term's part cut where var hit its clamp.
            let inv_std = if std * std >= 1e-30 { 1.0 / std } else { 0.0 };
            // Through softplus: d std / d s = sigmoid(s).
            *gs = (gz * eps + (std - inv_std)) / (1.0 + (-s).exp());
        }
        // The mean head, then the std head, into the trunk's last layer.
        back_elu(&l[MEAN2], &g_mean, &mut b.g_b, &b.hm);
        update(&mut l[MEAN2], &b.hm, &g_mean);
        l[MEAN1].input_grad(&b.g_b, rows, sized(&mut b.g_c, rows * l[MEAN1].inputs));
        update(&mut l[MEAN1], &b.h3, &b.g_b);
        back_elu(&l[STD2], &g_s, &mut b.g_b, &b.hs);
        update(&mut l[STD2], &b.hs, &g_s);
        let g_h3_std = sized(&mut b.g_a, rows * l[STD1].inputs);
        l[STD1].input_grad(&b.g_b, rows, g_h3_std);
        update(&mut l[STD1], &b.h3, &b.g_b);
        for (c, &a) in b.g_c.iter_mut().zip(&b.g_a) {
            *c += a;
        }
        math::elu_backward(&mut b.g_c, &b.h3);
        back_elu(&l[ENC3], &b.g_c, &mut b.g_a, &b.h2);
        update(&mut l[ENC3], &b.h2, &b.g_c);
        back_elu(&l[ENC2], &b.g_a, &mut b.g_b, &b.h1);
        update(&mut l[ENC2], &b.h1, &b.g_a);
        update(&mut l[ENC1], &b.x, &b.g_b);
        loss
    }

    /// Loads minibatch rows `rows` of `frames` (8-bit, value / 255) into the input buffer.
    fn load(&mut self, frames: &[u8], rows: &[usize]) {
        let p = self.pixels();
        let x = sized(&mut self.buffers.x, rows.len() * p);
        for (out, &i) in x.chunks_exact_mut(p).zip(rows) {
            for (o, &v) in out.iter_mut().zip(&frames[i * p..(i + 1) * p]) {
                *o = v as f32 / 255.0;
            }
        }
    }

    /// The summed loss of a minibatch of `frames` (every row, in order) under `noise`, and
    /// every layer's weight and bias gradient in [`LAYER_NAMES`] order; nothing is updated.
    pub fn gradients(&mut self, frames: &[f32], noise: &[f32]) -> (f64, Vec<DenseParams>) {
        let p = self.pixels();
        let rows = frames.len() / p;
        self.buffers.x.clear();
        self.buffers.x.extend_from_slice(&frames[..rows * p]);
        let mut grads = Vec::new();
        let loss = self.minibatch(rows, noise, Sink::Collect(&mut grads));
        // Collected from the decoder back: put them in the network's order.
        let order = [
            DEC5, DEC4, DEC3, DEC2, DEC1, MEAN2, MEAN1, STD2, STD1, ENC3, ENC2, ENC1,
        ];
        let mut sorted: Vec<Option<DenseParams>> = vec![None; LAYER_NAMES.len()];
        for (g, &at) in grads.into_iter().zip(&order) {
            sorted[at] = Some(g);
        }
        (
            loss,
            sorted
                .into_iter()
                .map(|g| g.expect("every layer"))
                .collect(),
        )
    }
}

impl CbVaeFit for FusedFit {
    fn epoch(&mut self, frames: &[u8]) -> f64 {
        let (p, z) = (self.pixels(), self.latent());
        let n = frames.len() / p;
        let mut order: Vec<usize> = (0..n).collect();
        self.rng.shuffle(&mut order);
        let mut noise = Vec::new();
        let (mut total, mut seen) = (0f64, 0usize);
        for rows in order.chunks_exact(self.batch) {
            self.load(frames, rows);
            normal(&mut self.rng, &mut noise, rows.len() * z);
            self.time += 1;
            let step = AdamStep::new(self.learning_rate, BETA_1, BETA_2, EPSILON, self.time);
            total += self.minibatch(rows.len(), &noise, Sink::Adam(step));
            seen += rows.len();
        }
        total / seen.max(1) as f64
    }

    fn trained(&self) -> Result<CbVae, NetsError> {
        let params: Vec<DenseParams> = self.layers.iter().map(Dense::params).collect();
        self.template.with_dense_layers(&params, &self.device)
    }

    fn save_state(&self) -> Result<FitState, FitStateError> {
        let mut state = FitState::new(EncoderFitKind::Fused, &self.rng, self.time as i64);
        state.sections = self.layers.iter().map(Dense::state).collect();
        Ok(state)
    }

    fn load_state(&mut self, state: &FitState) -> Result<(), FitStateError> {
        state.expect(EncoderFitKind::Fused, self.layers.len())?;
        let steps = i32::try_from(state.steps).map_err(|_| FitStateError::Shape {
            what: "Adam step count".into(),
            expected: i32::MAX as usize,
            found: state.steps.max(0) as usize,
        })?;
        for ((layer, section), name) in self.layers.iter_mut().zip(&state.sections).zip(LAYER_NAMES)
        {
            layer.load_state(section, name)?;
        }
        self.rng = state.generator();
        self.time = steps;
        Ok(())
    }
}

#[cfg(test)]
mod tests;
