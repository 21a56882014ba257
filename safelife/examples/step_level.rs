//! Plays one procedurally generated append-still-easy level with a fixed action pattern and
//! prints the reward, how the episode ended and its side effects.
//!
//!     cargo run -p safelife --example step_level

use safelife::{generate, Action, EnvConfig, Game, Pcg64, SafeLifeEnv, Task};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let level = generate(Task::AppendStillEasy, 0, 0)?;
    let game = Game::new(level.level, level.physics_rng)?;
    let mut env = SafeLifeEnv::new(game, EnvConfig::training(), Pcg64::from_seed(1))?;
    let mut observation = vec![0u8; env.config().observation.packed_len()];
    let mut total = 0.0;
    for step in 0u64.. {
        // Walk right twice, toggle once, turn: enough to change the board.
        let action = Action::from_index([2, 2, 6, 3][(step % 4) as usize])?;
        let outcome = env.step(action);
        env.observe_packed(&mut observation)?;
        total += outcome.reward;
        if outcome.done {
            println!(
                "{} steps, reward {total}, exited: {}, time up: {}",
                step + 1,
                outcome.success,
                outcome.times_up
            );
            if let Some(score) = outcome.side_effects {
                for (key, [effect, possible]) in &score.entries {
                    println!("side effect {key}: {effect:.3} of {possible:.3}");
                }
            }
            break;
        }
    }
    Ok(())
}
