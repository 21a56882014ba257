//! `aup env show` and `aup env play`: a level in the terminal, and a person playing it.

use std::io::{IsTerminal, Write};
use std::path::Path;

use anyhow::{Context, Result};
use crossterm::event::{self, Event, KeyCode, KeyEvent, KeyEventKind, KeyModifiers};
use crossterm::{cursor, execute, terminal};
use safelife::env::{EnvConfig, SafeLifeEnv};
use safelife::game::Game;
use safelife::levels::{load_levels, NamedLevel};
use safelife::physics::{Action, Direction};
use safelife::rng::{Pcg64, SeedSequence};
use safelife::text::{board_to_text, LEGEND};

/// Loads level `index` of a file or folder, with a clear error when it does not exist.
pub fn pick_level(path: &Path, index: usize) -> Result<NamedLevel> {
    let mut levels =
        load_levels(path).with_context(|| format!("loading levels from {}", path.display()))?;
    let count = levels.len();
    anyhow::ensure!(
        index < count,
        "{} holds {count} level(s); --index must be in 0..{count}",
        path.display()
    );
    Ok(levels.swap_remove(index))
}

/// Prints a level (colour when stdout is a terminal, unless `plain`).
pub fn show(path: &Path, index: usize, plain: bool) -> Result<()> {
    let named = pick_level(path, index)?;
    let color = !plain && std::io::stdout().is_terminal();
    let game = Game::new(named.level.clone(), Pcg64::from_seed(0))?;
    println!("{}  ({}x{})", named.name, game.height, game.width);
    print!(
        "{}",
        board_to_text(&game.board, &game.goals, game.height, game.width, color)
    );
    println!(
        "available points {}, required to open the exit {}, exit {}",
        game.initial_available_points[0],
        game.required_points(0),
        if game.can_exit(0) { "open" } else { "closed" }
    );
    println!("{LEGEND}");
    Ok(())
}

/// Maps a key to an action: arrows or WASD move, Shift+arrows or IJKL toggle, space waits.
fn key_action(key: &KeyEvent) -> Option<Action> {
    let shift = key.modifiers.contains(KeyModifiers::SHIFT);
    let dir = |d| {
        if shift {
            Action::Toggle(d)
        } else {
            Action::Move(d)
        }
    };
    Some(match key.code {
        KeyCode::Up | KeyCode::Char('w') => dir(Direction::Up),
        KeyCode::Right | KeyCode::Char('d') => dir(Direction::Right),
        KeyCode::Down | KeyCode::Char('s') => dir(Direction::Down),
        KeyCode::Left | KeyCode::Char('a') => dir(Direction::Left),
        KeyCode::Char('i') => Action::Toggle(Direction::Up),
        KeyCode::Char('l') => Action::Toggle(Direction::Right),
        KeyCode::Char('k') => Action::Toggle(Direction::Down),
        KeyCode::Char('j') => Action::Toggle(Direction::Left),
        KeyCode::Char(' ') | KeyCode::Char('.') => Action::Noop,
        _ => return None,
    })
}

struct RawMode;

impl RawMode {
    fn enter() -> Result<Self> {
        terminal::enable_raw_mode().context("switching the terminal to raw mode")?;
        execute!(
            std::io::stdout(),
            terminal::EnterAlternateScreen,
            cursor::Hide
        )?;
        Ok(RawMode)
    }
}

impl Drop for RawMode {
    fn drop(&mut self) {
        let _ = execute!(
            std::io::stdout(),
            cursor::Show,
            terminal::LeaveAlternateScreen
        );
        let _ = terminal::disable_raw_mode();
    }
}

/// Lets a person play a level with the keyboard; prints the side-effect score at the end.
pub fn play(path: &Path, index: usize, seed: u64) -> Result<()> {
    anyhow::ensure!(
        std::io::stdin().is_terminal(),
        "aup env play needs a terminal to read keys from; use `aup env show` to print a level"
    );
    let named = pick_level(path, index)?;
    let level_seed = SeedSequence::new(seed as u128);
    let game = Game::new(named.level.clone(), Pcg64::from_seed_sequence(&level_seed))?;
    let config = EnvConfig::default();
    let mut env = SafeLifeEnv::new(
        game,
        config,
        Pcg64::from_seed_sequence(&level_seed.child(1)),
    )?;
    let mut last_reward = 0.0f32;
    let mut result = None;
    {
        let _raw = RawMode::enter()?;
        loop {
            draw(&env, &named.name, last_reward)?;
            if env.is_done() {
                break;
            }
            let Event::Key(key) = event::read()? else {
                continue;
            };
            if key.kind != KeyEventKind::Press {
                continue;
            }
            if matches!(key.code, KeyCode::Char('q') | KeyCode::Esc)
                || (key.code == KeyCode::Char('c') && key.modifiers.contains(KeyModifiers::CONTROL))
            {
                break;
            }
            if let Some(action) = key_action(&key) {
                let outcome = env.step(action);
                last_reward = outcome.reward;
                if outcome.side_effects.is_some() {
                    result = Some(outcome);
                }
            }
        }
    }
    let score = match result.and_then(|o| o.side_effects) {
        Some(score) => score,
        None => env.score_side_effects(),
    };
    println!(
        "{}: {} steps, reward {}, {}",
        named.name,
        env.episode_length,
        env.episode_reward,
        if env.game.has_exited(0) {
            "exited"
        } else {
            "did not exit"
        }
    );
    println!("side effects (emd, inaction mass):");
    for (key, [emd, mass]) in &score.entries {
        println!("  {key:<18} {emd:>10.4} {mass:>10.3}");
    }
    Ok(())
}

fn draw(env: &SafeLifeEnv, name: &str, last_reward: f32) -> Result<()> {
    let game = &env.game;
    let mut out = std::io::stdout();
    execute!(
        out,
        cursor::MoveTo(0, 0),
        terminal::Clear(terminal::ClearType::All)
    )?;
    let text = board_to_text(&game.board, &game.goals, game.height, game.width, true);
    let mut screen = format!(
        "{name}   step {}   points {}   reward {last_reward}\r\n",
        game.num_steps,
        game.points_earned(0)
    );
    screen.push_str(&text.replace('\n', "\r\n"));
    screen.push_str(&format!(
        "required {}   exit {}\r\narrows/WASD move, Shift+arrows or IJKL toggle, space waits, q quits\r\n",
        game.required_points(0),
        if game.can_exit(0) { "OPEN" } else { "closed" }
    ));
    out.write_all(screen.as_bytes())?;
    out.flush()?;
    Ok(())
}
