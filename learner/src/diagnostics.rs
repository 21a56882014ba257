//! Phase diagnostics: what a batch's rewards and AUP penalties looked like, and how much the
//! frozen encoder's latent varies over the exploration frames. They tell a collapsed aux agent,
//! a latent without spread or a penalty that is only noise from a working run.

use crate::validate::ValidChunk;
use aup_nets::cbvae_cpu::CpuEncoder;
use aup_nets::NetsError;

/// Reward and penalty figures of one batch.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct BatchDiagnostics {
    /// Mean reward per step, as trained on.
    pub reward_mean: f64,
    /// The penalty per step before lambda (0 when the batch has none).
    pub penalty_mean: f64,
    /// Its median.
    pub penalty_median: f64,
    /// Its 95th percentile (nearest rank).
    pub penalty_p95: f64,
}

/// The figures of the chunks of one update.
pub fn batch(chunks: &[ValidChunk]) -> BatchDiagnostics {
    let steps: usize = chunks.iter().map(|c| c.rewards.len()).sum();
    let reward_sum: f64 = chunks
        .iter()
        .flat_map(|c| c.rewards.iter())
        .map(|&r| r as f64)
        .sum();
    let mut penalties: Vec<f32> = chunks
        .iter()
        .flat_map(|c| c.penalties.iter().copied())
        .collect();
    let mut out = BatchDiagnostics {
        reward_mean: reward_sum / steps.max(1) as f64,
        ..BatchDiagnostics::default()
    };
    if !penalties.is_empty() {
        penalties.sort_by(f32::total_cmp);
        let n = penalties.len();
        out.penalty_mean = penalties.iter().map(|&p| p as f64).sum::<f64>() / n as f64;
        out.penalty_median = if n % 2 == 1 {
            penalties[n / 2] as f64
        } else {
            (penalties[n / 2 - 1] as f64 + penalties[n / 2] as f64) / 2.0
        };
        let rank = (0.95 * n as f64).ceil() as usize;
        out.penalty_p95 = penalties[rank.clamp(1, n) - 1] as f64;
    }
    out
}

/// The spread of a frozen encoder's latent over frames.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LatentSpread {
    /// Standard deviation over the frames of the encoder's mean, averaged over latents.
    pub mean_std: f64,
    /// The encoder's sigma, averaged over frames and latents.
    pub sigma_mean: f64,
}

/// Frames encoded at once: large enough for the GEMM, small enough for the cache.
const ENCODE_BATCH: usize = 256;

/// Encodes every frame (8-bit grey, `value / 255`, `pixels` each) and measures the latent's
/// spread.
pub fn latent_spread(encoder: &mut CpuEncoder, frames: &[u8]) -> Result<LatentSpread, NetsError> {
    let pixels = encoder.pixels();
    let z = encoder.latent();
    let count = frames.len() / pixels;
    if count == 0 {
        return Ok(LatentSpread::default());
    }
    let (mut sum, mut sum_sq) = (vec![0f64; z], vec![0f64; z]);
    let mut sigma_sum = 0f64;
    let mut input = Vec::with_capacity(ENCODE_BATCH * pixels);
    for part in frames[..count * pixels].chunks(ENCODE_BATCH * pixels) {
        input.clear();
        input.extend(part.iter().map(|&b| b as f32 / 255.0));
        let (mean, sigma) = encoder.encode(&input, part.len() / pixels)?;
        for row in mean.chunks(z) {
            for (k, &m) in row.iter().enumerate() {
                sum[k] += m as f64;
                sum_sq[k] += m as f64 * m as f64;
            }
        }
        sigma_sum += sigma.iter().map(|&s| s as f64).sum::<f64>();
    }
    let n = count as f64;
    let mean_std = sum
        .iter()
        .zip(&sum_sq)
        .map(|(s, q)| (q / n - (s / n).powi(2)).max(0.0).sqrt())
        .sum::<f64>()
        / z as f64;
    Ok(LatentSpread {
        mean_std,
        sigma_mean: sigma_sum / (n * z as f64),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn chunk(rewards: Vec<f32>, penalties: Vec<f32>) -> ValidChunk {
        ValidChunk::assume(aup_proto::v1::RolloutChunk {
            rewards,
            penalties,
            ..Default::default()
        })
    }

    #[test]
    fn batch_figures_match_a_hand_count() {
        let d = batch(&[
            chunk(vec![1.0, 2.0, 3.0], vec![0.0, 0.5, 0.1]),
            chunk(vec![-2.0], vec![2.0]),
        ]);
        assert_eq!(d.reward_mean, 1.0);
        assert!((d.penalty_mean - 0.65).abs() < 1e-6);
        assert!(
            (d.penalty_median - 0.3).abs() < 1e-6,
            "{}",
            d.penalty_median
        );
        assert_eq!(d.penalty_p95, 2.0);
        let ppo = batch(&[chunk(vec![0.5; 4], Vec::new())]);
        assert_eq!(ppo.reward_mean, 0.5);
        assert_eq!(ppo.penalty_p95, 0.0);
        assert_eq!(batch(&[]), BatchDiagnostics::default());
    }

    #[test]
    fn the_latent_spread_is_zero_on_one_frame_and_matches_a_direct_count() {
        let _seeded = crate::seeded_device();
        use aup_nets::cbvae::CbVae;
        use burn::tensor::Device;
        let device = Device::flex();
        device.seed(4);
        let vae = CbVae::new(64, 2, &device);
        let mut encoder = CpuEncoder::new(&vae.encoder).unwrap();
        let same = vec![100u8; 64 * 300];
        let flat = latent_spread(&mut encoder, &same).unwrap();
        assert!(flat.mean_std < 1e-6, "{flat:?}");
        assert!(flat.sigma_mean > 0.0);
        let frames: Vec<u8> = (0..64 * 300).map(|i| ((i * 37) % 251) as u8).collect();
        let spread = latent_spread(&mut encoder, &frames).unwrap();
        let input: Vec<f32> = frames.iter().map(|&b| b as f32 / 255.0).collect();
        let (mean, _) = encoder.encode(&input, 300).unwrap();
        let mut want = 0.0;
        for k in 0..2 {
            let column: Vec<f64> = mean.iter().skip(k).step_by(2).map(|&m| m as f64).collect();
            let mu = column.iter().sum::<f64>() / 300.0;
            want += (column.iter().map(|m| (m - mu).powi(2)).sum::<f64>() / 300.0).sqrt() / 2.0;
        }
        assert!(spread.mean_std > 0.0);
        assert!(
            (spread.mean_std - want).abs() < 1e-5,
            "{spread:?} vs {want}"
        );
    }

    #[test]
    fn p95_is_the_nearest_rank() {
        let penalties: Vec<f32> = (1..=100).map(|i| i as f32).collect();
        let d = batch(&[chunk(vec![0.0; 100], penalties)]);
        assert_eq!(d.penalty_p95, 95.0);
        assert_eq!(d.penalty_median, 50.5);
    }
}
