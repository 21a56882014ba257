//! The fused network against burn's: the same outputs, and the same gradient of every
//! parameter for a loss on both heads, on SafeLife's shapes with sparse binary planes.

use burn::tensor::{Tensor, TensorData};

use super::*;
use crate::relative_error;
use crate::{DeviceChoice, PolicyNet, NUM_ACTIONS};

/// SplitMix64: enough randomness for test inputs, with no dependency.
struct Rng(u64);

impl Rng {
    fn next_f64(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// `batch` observations of `shape` with about `density` of the cells set.
fn planes(batch: usize, shape: [usize; 3], density: f64, rng: &mut Rng) -> Vec<f32> {
    (0..batch * shape.iter().product::<usize>())
        .map(|_| (rng.next_f64() < density) as u8 as f32)
        .collect()
}

fn uniform(n: usize, rng: &mut Rng) -> Vec<f32> {
    (0..n).map(|_| rng.next_f64() as f32 * 2.0 - 1.0).collect()
}

fn check(values: usize, batch: usize, shape: [usize; 3], seed: u64) {
    let device = DeviceChoice::Flex.training_device().unwrap();
    let net = PolicyNet::with_value_outputs(shape[0], shape[1], shape[2], values, &device);
    let params = net.params().unwrap();
    let fused = FusedPolicy::new(&params, shape).unwrap();
    let mut rng = Rng(seed);
    let obs = planes(batch, shape, 0.08, &mut rng);
    let r_logits = uniform(batch * NUM_ACTIONS, &mut rng);
    let r_head = uniform(batch * values, &mut rng);

    let input = Tensor::<4>::from_data(
        TensorData::new(obs.clone(), [batch, shape[0], shape[1], shape[2]]),
        &device,
    );
    let (logits, head) = net.forward_head(input);
    let want_logits = crate::to_cpu(logits.clone()).unwrap();
    let want_head = crate::to_cpu(head.clone()).unwrap();
    let weight = |v: Vec<f32>, cols: usize| {
        Tensor::<2>::from_data(TensorData::new(v, [batch, cols]), &device)
    };
    let loss = (logits * weight(r_logits.clone(), NUM_ACTIONS)).sum()
        + (head * weight(r_head.clone(), values)).sum();
    let grads = loss.backward();
    let want = net.gradient_params(&grads).unwrap();

    let cache = fused.forward(&obs, batch).unwrap();
    let e = relative_error(&cache.logits, &want_logits);
    assert!(e < 1e-5, "logits differ by {e:e}");
    let e = relative_error(&cache.head, &want_head);
    assert!(e < 1e-5, "value head differs by {e:e}");
    let got = fused.to_burn_layout(&fused.backward(&cache, &r_logits, &r_head), &params);
    let layers = [
        ("conv1", &got.convs[0].weight, &want.convs[0].weight),
        ("conv1 bias", &got.convs[0].bias, &want.convs[0].bias),
        ("conv2", &got.convs[1].weight, &want.convs[1].weight),
        ("conv2 bias", &got.convs[1].bias, &want.convs[1].bias),
        ("conv3", &got.convs[2].weight, &want.convs[2].weight),
        ("conv3 bias", &got.convs[2].bias, &want.convs[2].bias),
        ("dense", &got.dense.weight, &want.dense.weight),
        ("dense bias", &got.dense.bias, &want.dense.bias),
        ("policy", &got.policy.weight, &want.policy.weight),
        ("policy bias", &got.policy.bias, &want.policy.bias),
        ("value", &got.value.weight, &want.value.weight),
        ("value bias", &got.value.bias, &want.value.bias),
    ];
    for (name, got, want) in layers {
        assert!(
            want.iter().any(|&w| w != 0.0),
            "{name}: burn's gradient is all zero"
        );
        let e = relative_error(got, want);
        assert!(e < 1e-5, "{name}: gradients differ by {e:e}");
    }
}

#[test]
fn gradients_match_burn_autodiff_for_the_policy_network() {
    check(1, 6, [15, 25, 25], 3);
}

#[test]
fn gradients_match_burn_autodiff_for_the_aux_network_and_another_view() {
    // The aux agents' per-action head, and the release's 10 planes.
    check(NUM_ACTIONS, 4, [10, 25, 25], 4);
}

#[test]
fn parameters_go_back_to_burn_unchanged() {
    let device = crate::Device::flex();
    let net = PolicyNet::with_value_outputs(15, 25, 25, 9, &device);
    let params = net.params().unwrap();
    let fused = FusedPolicy::new(&params, [15, 25, 25]).unwrap();
    assert_eq!(fused.to_burn(&params), params);
    assert!(FusedPolicy::new(&params, [14, 25, 25]).is_err());
    assert!(fused.forward(&[0.0; 10], 1).is_err());
}

#[test]
fn the_split_passes_equal_the_whole_batch_ones() {
    let device = crate::Device::flex();
    let shape = [15, 25, 25];
    let net = PolicyNet::with_value_outputs(shape[0], shape[1], shape[2], 1, &device);
    let fused = FusedPolicy::new(&net.params().unwrap(), shape).unwrap();
    let mut rng = Rng(9);
    // An odd batch, so the halves differ in size.
    let batch = 11;
    let obs = planes(batch, shape, 0.05, &mut rng);
    let d_logits = uniform(batch * NUM_ACTIONS, &mut rng);
    let d_head = uniform(batch, &mut rng);
    let whole = fused.forward(&obs, batch).unwrap();
    let split = fused.forward_split(&obs, batch).unwrap();
    assert!(relative_error(&split.logits, &whole.logits) < 1e-5);
    assert!(relative_error(&split.head, &whole.head) < 1e-5);
    let want = fused.backward(&whole, &d_logits, &d_head);
    let got = fused.backward_split(&split, &d_logits, &d_head);
    for (l, (g, w)) in got.slices().iter().zip(want.slices()).enumerate() {
        let e = relative_error(g, w);
        assert!(e < 1e-5, "tensor {l}: split gradients differ by {e:e}");
    }
    assert!(fused.forward_split(&obs[1..], batch).is_err());
    // Small batches run whole, and give the whole pass's numbers exactly.
    let three = &obs[..3 * 15 * 625];
    let small = fused.forward_split(three, 3).unwrap();
    assert_eq!(small.logits, fused.forward(three, 3).unwrap().logits);
}

#[test]
fn acting_outputs_match_burns_inference() {
    let device = crate::Device::flex();
    let shape = [15, 25, 25];
    for values in [1, NUM_ACTIONS] {
        let net = PolicyNet::with_value_outputs(shape[0], shape[1], shape[2], values, &device);
        let fused = FusedPolicy::new(&net.params().unwrap(), shape).unwrap();
        let mut rng = Rng(11 + values as u64);
        for batch in [1, 16] {
            let obs = planes(batch, shape, 0.05, &mut rng);
            let want = net.infer(&obs, batch, shape, &device).unwrap();
            let got = fused.infer(&obs, batch).unwrap();
            assert!(relative_error(&got.log_probs, &want.log_probs) < 1e-5);
            assert!(relative_error(&got.head, &want.head) < 1e-5);
            assert!(relative_error(&got.values, &want.values) < 1e-5);
            assert!(fused.infer(&obs[1..], batch).is_err());
        }
    }
}
