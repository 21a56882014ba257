//! `curriculum.files`: a run's levels read from SafeLife `.npz` files instead of generated,
//! checked against the run's task before any actor starts.

use aup_proto::RunConfig;
use safelife::curriculum::FileLevels;

/// Why a run's `curriculum.files` cannot be played.
#[derive(Debug, thiserror::Error)]
pub enum LevelFilesError {
    /// A spawn task switches between generated curricula.
    #[error("curriculum.files: {task} follows curriculum.spawn_protocol, which switches between generated curricula; give level files with a task that is not a spawn task")]
    SpawnTask {
        /// The run's task.
        task: &'static str,
    },
    /// The files do not load.
    #[error("curriculum.files: {0}")]
    Load(#[from] safelife::levels::LevelError),
    /// A level's board is not the task's size.
    #[error("curriculum.files: level {name} is {height}x{width}, and run.task {task} plays {task_height}x{task_width} boards (the aux frames and the networks are sized for them)")]
    BoardSize {
        /// The level.
        name: String,
        /// Its board.
        height: usize,
        /// See `height`.
        width: usize,
        /// The run's task and its boards.
        task: &'static str,
        /// See `task`.
        task_height: usize,
        /// See `task`.
        task_width: usize,
    },
    /// The levels make no curriculum.
    #[error("curriculum.files: {0}")]
    Curriculum(#[from] safelife::curriculum::CurriculumError),
}

/// The run's level files, loaded and checked; `None` when the run generates its levels.
pub fn file_levels(config: &RunConfig) -> Result<Option<FileLevels>, LevelFilesError> {
    let Some(path) = &config.curriculum.files else {
        return Ok(None);
    };
    if config.run.task.is_spawn() {
        return Err(LevelFilesError::SpawnTask {
            task: config.run.task.name(),
        });
    }
    let mut levels = safelife::levels::load_levels(path)?;
    // Named from the folder or archive given, not from the root: the names go to every
    // episode's row and must not change with where the files lie.
    let parent = path.parent().map(|p| p.display().to_string());
    for level in &mut levels {
        if let Some(short) = parent
            .as_deref()
            .filter(|p| !p.is_empty())
            .and_then(|p| level.name.strip_prefix(p))
            .and_then(|rest| rest.strip_prefix('/'))
        {
            level.name = short.to_string();
        }
    }
    let (height, width) = config.run.task.board_size();
    if let Some(other) = levels
        .iter()
        .find(|l| (l.level.height, l.level.width) != (height, width))
    {
        return Err(LevelFilesError::BoardSize {
            name: other.name.clone(),
            height: other.level.height,
            width: other.level.width,
            task: config.run.task.name(),
            task_height: height,
            task_width: width,
        });
    }
    Ok(Some(FileLevels::new(
        path.display().to_string(),
        levels,
        config.curriculum_seed() as u128,
    )?))
}

#[cfg(test)]
mod tests {
    use super::*;
    use safelife::cell::{LEVEL_EXIT, PROCGEN_AGENT};
    use safelife::curriculum::LevelSource;
    use safelife::game::{Level, AGENT0_POINTS_TABLE};
    use safelife::levels::{data_from_level, save_level};
    use safelife::procgen::{generate, Task};

    fn save_generated(dir: &std::path::Path, index: u32) {
        let level = generate(Task::AppendStillEasy, 11, index).unwrap().level;
        let path = dir.join(format!("level-{index}.npz"));
        save_level(&path, &data_from_level(&level, None)).unwrap();
    }

    #[test]
    fn no_files_means_generated_levels() {
        assert!(file_levels(&RunConfig::default()).unwrap().is_none());
    }

    #[test]
    fn a_folder_of_levels_is_the_curriculum_in_name_order() {
        let dir = tempfile::tempdir().unwrap();
        for index in [1, 0] {
            save_generated(dir.path(), index);
        }
        let mut config = RunConfig::default();
        config.curriculum.files = Some(dir.path().to_path_buf());
        let files = file_levels(&config).unwrap().unwrap();
        assert_eq!(files.count(), Some(2));
        let first = files.level(0).unwrap();
        let folder = dir.path().file_name().unwrap().to_string_lossy();
        assert_eq!(first.level_id, format!("{folder}/level-0"));
        let generated = generate(Task::AppendStillEasy, 11, 0).unwrap().level;
        assert_eq!(first.level.board, generated.board);
        assert_eq!(
            files.level(1).unwrap().level_id,
            format!("{folder}/level-1")
        );
    }

    #[test]
    fn unreadable_spawn_or_misfit_files_are_named() {
        let mut config = RunConfig::default();
        config.curriculum.files = Some("/no/such/levels".into());
        let e = file_levels(&config).err().unwrap().to_string();
        assert!(
            e.contains("curriculum.files") && e.contains("/no/such/levels"),
            "{e}"
        );

        let dir = tempfile::tempdir().unwrap();
        save_generated(dir.path(), 0);
        let mut board = vec![0; 49];
        board[3 * 7 + 3] = PROCGEN_AGENT;
        board[6] = LEVEL_EXIT;
        let small = Level {
            height: 7,
            width: 7,
            board,
            goals: vec![0; 49],
            agent_locs: vec![[3, 3]],
            agent_names: vec!["agent0".into()],
            points_tables: vec![AGENT0_POINTS_TABLE],
            min_performance: 0.5,
            spawn_prob: 0.3,
            points_on_level_exit: 1.0,
            orientation: Some(1),
        };
        save_level(
            &dir.path().join("small.npz"),
            &data_from_level(&small, None),
        )
        .unwrap();
        config.curriculum.files = Some(dir.path().to_path_buf());
        let e = file_levels(&config).err().unwrap().to_string();
        assert!(
            e.contains("small") && e.contains("7x7") && e.contains("26x26"),
            "{e}"
        );

        config.set("run.task=\"append-spawn\"").unwrap();
        let e = file_levels(&config).err().unwrap().to_string();
        assert!(e.contains("spawn"), "{e}");
    }
}
