//! The fused loss and gradients against `Ppo::loss_gradients` (burn's autodiff) on the same
//! network and minibatch, for the value heads and the loss options the presets reach.

use aup_nets::policy_cpu::FusedPolicy;
use aup_nets::{DeviceChoice, PolicyNet, NUM_ACTIONS};
use aup_proto::config::PpoConfig;
use burn::tensor::{Tensor, TensorData};
use safelife::rng::Pcg64;

use super::*;
use crate::ppo::{MinibatchInput, Ppo};
use aup_nets::relative_error;

/// A minibatch of `m` sparse observations whose behaviour log-probabilities and values sit
/// near the network's, so that some ratios and values are clipped and some are not.
fn check(outputs: usize, value_head: ValueHead, config: PpoConfig, seed: u64) {
    let _seeded = crate::seeded_device();
    let device = DeviceChoice::Flex.training_device().unwrap();
    device.seed(seed);
    let net = PolicyNet::with_value_outputs(15, 25, 25, outputs, &device);
    let ppo = Ppo::new(
        net,
        device.clone(),
        config.clone(),
        Pcg64::from_seed(1),
        safelife::observation::ObservationSpec::training(),
        value_head == ValueHead::PerAction,
    );
    let m = 24;
    let mut rng = Pcg64::from_seed(seed as u128);
    let obs: Vec<f32> = (0..m * 15 * 25 * 25)
        .map(|_| (rng.next_f64() < 0.07) as u8 as f32)
        .collect();
    let params = ppo.net.params().unwrap();
    let fused = FusedPolicy::new(&params, [15, 25, 25]).unwrap();
    let cache = fused.forward(&obs, m).unwrap();
    let actions: Vec<usize> = (0..m).map(|_| (rng.next_u32() % 9) as usize).collect();
    let spread = |rng: &mut Pcg64, x: f32| x + (rng.next_f64() as f32 - 0.5) * 0.8;
    let old_log_probs: Vec<f32> = (0..m)
        .map(|i| {
            let row = &cache.logits[i * 9..(i + 1) * 9];
            let lse = row.iter().map(|l| l.exp()).sum::<f32>().ln();
            spread(&mut rng, row[actions[i]] - lse)
        })
        .collect();
    let old_values: Vec<f32> = (0..m)
        .map(|i| {
            spread(
                &mut rng,
                cache.head[i * outputs..(i + 1) * outputs]
                    .iter()
                    .sum::<f32>()
                    / outputs as f32,
            )
        })
        .collect();
    let advantages: Vec<f32> = (0..m).map(|_| rng.next_f64() as f32 * 2.0 - 1.0).collect();
    let targets: Vec<f32> = (0..m).map(|_| rng.next_f64() as f32 * 2.0 - 1.0).collect();

    let input = LossInput {
        actions: &actions,
        old_log_probs: &old_log_probs,
        old_values: &old_values,
        advantages: &advantages,
        targets: &targets,
    };
    let out = ppo_loss(
        &cache.logits,
        &cache.head,
        [NUM_ACTIONS, outputs],
        value_head,
        &input,
        &config,
    );
    let got = fused.to_burn_layout(&fused.backward(&cache, &out.d_logits, &out.d_head), &params);

    let observations = Tensor::<4>::from_data(TensorData::new(obs, [m, 15, 25, 25]), &device);
    let (want_loss, want_stats, want) = ppo
        .loss_gradients(MinibatchInput {
            observations,
            actions: actions.iter().map(|&a| a as i64).collect(),
            old_log_probs,
            old_values,
            advantages,
            targets,
        })
        .unwrap();
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-5 * b.abs().max(1e-3);
    assert!(
        close(out.loss, want_loss),
        "loss {} against {want_loss}",
        out.loss
    );
    for (name, a, b) in [
        ("policy", out.stats.policy_loss, want_stats.policy_loss),
        ("value", out.stats.value_loss, want_stats.value_loss),
        ("entropy", out.stats.entropy, want_stats.entropy),
        ("kl", out.stats.approx_kl, want_stats.approx_kl),
        (
            "clip fraction",
            out.stats.clip_fraction,
            want_stats.clip_fraction,
        ),
    ] {
        assert!(close(a, b), "{name}: {a} against {b}");
    }
    assert!(
        want.convs[0].weight.iter().any(|&w| w != 0.0),
        "burn's conv1 gradient is all zero"
    );
    let e = relative_error(&got.flat(), &want.flat());
    assert!(e < 1e-5, "gradients differ by {e:e}");
    for (l, (g, w)) in got.convs.iter().zip(&want.convs).enumerate() {
        let e = relative_error(&g.weight, &w.weight);
        assert!(e < 1e-5, "conv{}: {e:e}", l + 1);
    }
}

#[test]
fn the_policy_loss_and_gradients_match_burn() {
    check(1, ValueHead::Mean, PpoConfig::default(), 5);
}

#[test]
fn the_aux_agents_mean_head_with_a_clipped_entropy_matches_burn() {
    // The aux phase's entropy coefficient; a low clip puts the bonus at its cap.
    let config = PpoConfig {
        entropy_coef: 0.1,
        entropy_clip: 0.5,
        ..PpoConfig::default()
    };
    check(NUM_ACTIONS, ValueHead::Mean, config, 6);
}

#[test]
fn a_per_action_q_head_matches_burn() {
    check(NUM_ACTIONS, ValueHead::PerAction, PpoConfig::default(), 7);
}
