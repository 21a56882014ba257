//! Whole fused updates against `Ppo::update` (burn's autodiff and Adam) from the same weights,
//! shuffler and batches, for the options the presets reach; checkpoints across the two paths;
//! and the fused update's determinism.

use aup_nets::{relative_error, DeviceChoice, PolicyNet, NUM_ACTIONS};
use aup_proto::config::{GaeKind, PpoConfig, ValueTarget};
use safelife::observation::ObservationSpec;
use safelife::rng::Pcg64;

use super::*;
use crate::algorithm::Algorithm;
use crate::ppo::{Batch, Ppo, UpdateStats};

/// `envs` x `steps` samples of sparse observations, with episode ends, rewards and behaviour
/// figures near a fresh network's (log pi about -ln 9, values about 0).
fn batch(envs: usize, steps: usize, seed: u128) -> Batch {
    let mut rng = Pcg64::from_seed(seed);
    let n = envs * steps;
    let obs_len = 15 * 25 * 25;
    Batch {
        num_steps: steps,
        num_envs: envs,
        obs_shape: [15, 25, 25],
        observations: (0..n * obs_len)
            .map(|_| (rng.next_f64() < 0.07) as u8 as f32)
            .collect(),
        actions: (0..n).map(|_| (rng.next_u32() % 9) as u8).collect(),
        log_probs: (0..n)
            .map(|_| -(9f32.ln()) + (rng.next_f64() as f32 - 0.5) * 0.2)
            .collect(),
        values: (0..n)
            .map(|_| (rng.next_f64() as f32 - 0.5) * 0.2)
            .collect(),
        rewards: (0..n)
            .map(|_| if rng.next_f64() < 0.1 { 1.0 } else { -0.01 })
            .collect(),
        dones: (0..n).map(|_| rng.next_f64() < 0.05).collect(),
        bootstrap_values: (0..envs).map(|_| rng.next_f64() as f32).collect(),
        lags: vec![0; envs],
    }
}

fn close(a: f64, b: f64, tolerance: f64) -> bool {
    (a - b).abs() <= tolerance * b.abs().max(1e-3)
}

fn assert_stats(got: &UpdateStats, want: &UpdateStats, tolerance: f64) {
    for (name, a, b) in [
        ("policy loss", got.policy_loss, want.policy_loss),
        ("value loss", got.value_loss, want.value_loss),
        ("entropy", got.entropy, want.entropy),
        ("approx kl", got.approx_kl, want.approx_kl),
        ("clip fraction", got.clip_fraction, want.clip_fraction),
        ("grad norm", got.grad_norm, want.grad_norm),
        (
            "explained variance",
            got.explained_variance,
            want.explained_variance,
        ),
    ] {
        assert!(close(a, b, tolerance), "{name}: fused {a}, burn {b}");
    }
}

struct Pair {
    burn: Ppo,
    fused: FusedPpo,
    start: Vec<f32>,
}

fn pair(outputs: usize, head: ValueHead, config: PpoConfig, seed: u64) -> Pair {
    let device = DeviceChoice::Flex.training_device().unwrap();
    device.seed(seed);
    let net = PolicyNet::with_value_outputs(15, 25, 25, outputs, &device);
    let start = net.params().unwrap().flat();
    let burn = Ppo::new(
        net.clone(),
        device,
        config.clone(),
        Pcg64::from_seed(11),
        safelife::observation::ObservationSpec::training(),
        head == ValueHead::PerAction,
    );
    let fused = FusedPpo::new(
        &net,
        DeviceChoice::Flex.device().unwrap(),
        config,
        Pcg64::from_seed(11),
        head,
        ObservationSpec::training(),
    )
    .unwrap();
    Pair { burn, fused, start }
}

/// How far the fused update's parameter change is from burn's, relative to burn's.
fn step_error(p: &Pair) -> f64 {
    let delta =
        |now: Vec<f32>| -> Vec<f32> { now.iter().zip(&p.start).map(|(a, b)| a - b).collect() };
    let got = delta(p.fused.burn_params().flat());
    let want = delta(p.burn.net.params().unwrap().flat());
    relative_error(&got, &want)
}

/// Two updates (3 epochs of minibatches each) on both paths give the same figures and the
/// same parameter change.
fn check(outputs: usize, head: ValueHead, config: PpoConfig, seed: u64) {
    let _seeded = crate::seeded_device();
    let mut p = pair(outputs, head, config, seed);
    for round in 0..2u128 {
        let b = batch(4, 20, seed as u128 * 10 + round);
        let want = p.burn.update(&b, 3e-4);
        let got = p.fused.update(&b, 3e-4).unwrap();
        assert_stats(&got, &want, 1e-4);
    }
    let e = step_error(&p);
    assert!(
        e < 1e-3,
        "the parameter change differs from burn's by {e:e}"
    );
}

#[test]
fn the_release_presets_update_matches_burn() {
    check(1, ValueHead::Mean, PpoConfig::default(), 21);
}

#[test]
fn the_paper_text_maths_with_clipped_gradients_matches_burn() {
    let config = PpoConfig {
        gae: GaeKind::Standard,
        value_target: ValueTarget::LambdaReturn,
        max_grad_norm: Some(0.05),
        normalize_advantages: true,
        ..PpoConfig::default()
    };
    check(1, ValueHead::Mean, config, 22);
}

#[test]
fn the_aux_agents_update_matches_burn() {
    let config = PpoConfig {
        entropy_coef: 0.1,
        entropy_clip: 1.0,
        ..PpoConfig::default()
    };
    check(NUM_ACTIONS, ValueHead::Mean, config.clone(), 23);
    check(NUM_ACTIONS, ValueHead::PerAction, config, 24);
}

#[test]
fn safelife_compat_minibatches_match_burn() {
    let config = PpoConfig {
        safelife_compat: true,
        ..PpoConfig::default()
    };
    check(1, ValueHead::Mean, config, 25);
}

#[test]
fn the_fused_update_is_the_same_run_to_run() {
    let _seeded = crate::seeded_device();
    let run = || {
        let mut p = pair(1, ValueHead::Mean, PpoConfig::default(), 26);
        let stats = p.fused.update(&batch(4, 20, 7), 3e-4).unwrap();
        (stats.policy_loss.to_bits(), p.fused.burn_params().flat())
    };
    let (a, b) = (run(), run());
    assert_eq!(a.0, b.0);
    assert!(
        a.1 == b.1,
        "the parameters differ between two identical runs"
    );
}

fn saved_checkpoint(algorithm: &dyn Algorithm) -> crate::checkpoint::Checkpoint {
    let saved = algorithm.save().unwrap();
    let mut checkpoint = crate::checkpoint::tests::checkpoint(1);
    checkpoint.policy = saved.policy;
    checkpoint.optimizer = saved.optimizer;
    checkpoint.state.rng = saved.rng;
    checkpoint
}

/// A checkpoint of either path resumes on the other: the next update is the same as the one
/// the saving path makes.
#[test]
fn checkpoints_move_between_the_burn_and_the_fused_update() {
    let _seeded = crate::seeded_device();
    let config = PpoConfig::default();
    // burn -> fused.
    let mut p = pair(1, ValueHead::Mean, config.clone(), 27);
    p.burn.update(&batch(4, 20, 1), 3e-4);
    let mut checkpoint = saved_checkpoint(&p.burn);
    assert!(!checkpoint.optimizer.is_empty());
    p.fused.restore(&mut checkpoint).unwrap();
    p.start = p.burn.net.params().unwrap().flat();
    let next = batch(4, 20, 2);
    let want = p.burn.update(&next, 3e-4);
    let got = p.fused.update(&next, 3e-4).unwrap();
    assert_stats(&got, &want, 1e-4);
    let e = step_error(&p);
    assert!(e < 1e-3, "burn -> fused: the step differs by {e:e}");

    // fused -> burn, into a burn learner that never saw the updated weights.
    let mut p = pair(1, ValueHead::Mean, config, 28);
    p.fused.update(&batch(4, 20, 3), 3e-4).unwrap();
    let mut checkpoint = saved_checkpoint(&p.fused);
    p.burn.restore(&mut checkpoint).unwrap();
    p.start = p.fused.burn_params().flat();
    assert!(
        p.burn.net.params().unwrap().flat() == p.start,
        "burn did not load the fused weights"
    );
    let next = batch(4, 20, 4);
    let want = p.burn.update(&next, 3e-4);
    let got = p.fused.update(&next, 3e-4).unwrap();
    assert_stats(&got, &want, 1e-4);
    let e = step_error(&p);
    assert!(e < 1e-3, "fused -> burn: the step differs by {e:e}");
}

/// Without Adam's saved moments a resumed step is far from the saving path's: the check above
/// would catch a record that does not load.
#[test]
fn a_resume_without_the_moments_takes_another_step() {
    let _seeded = crate::seeded_device();
    let mut p = pair(1, ValueHead::Mean, PpoConfig::default(), 29);
    p.burn.update(&batch(4, 20, 1), 3e-4);
    let mut checkpoint = saved_checkpoint(&p.burn);
    checkpoint.optimizer = super::optimizer_record::to_bytes(&[], &[], None).unwrap();
    p.fused.restore(&mut checkpoint).unwrap();
    p.start = p.burn.net.params().unwrap().flat();
    let next = batch(4, 20, 2);
    p.burn.update(&next, 3e-4);
    p.fused.update(&next, 3e-4).unwrap();
    let e = step_error(&p);
    assert!(e > 1e-2, "fresh moments gave the same step ({e:e})");
}

#[test]
fn a_record_for_another_network_is_refused_by_name() {
    let _seeded = crate::seeded_device();
    let mut p = pair(1, ValueHead::Mean, PpoConfig::default(), 30);
    p.burn.update(&batch(4, 20, 1), 3e-4);
    let saved = p.burn.save().unwrap();
    // A fresh network has other parameter ids.
    let ids = PolicyNet::new(15, 25, 25, &DeviceChoice::Flex.device().unwrap()).param_ids();
    let shapes: Vec<Vec<usize>> = vec![vec![1]; 12];
    let err = super::optimizer_record::from_bytes(&saved.optimizer, &ids, &shapes).unwrap_err();
    assert!(err.to_string().contains("another network"), "{err}");
}
