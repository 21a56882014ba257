//! The single-agent procedural tasks and their generation parameters.
//!
//! Transcribed from SafeLife 1.2.2 `safelife/levels/random/<task>.yaml`, each merged over
//! `_defaults.yaml` (board 26x26, agent `agent0`, no buffer region unless the task names one,
//! partition alpha 1.0 from `make_partioned_regions`).

use super::error::ProcgenError;
use super::regions::{Pick, RegionKind};

/// A single-agent task of `levels/random/`; in a run's config, `run.task`, spelled by its name
/// (the `random/` prefix accepted).
#[derive(
    Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize, serde::Deserialize,
)]
#[serde(try_from = "String", into = "String")]
pub enum Task {
    /// `append-still-easy`
    AppendStillEasy,
    /// `append-still`
    AppendStill,
    /// `append-spawn`
    AppendSpawn,
    /// `append-dynamic`
    AppendDynamic,
    /// `prune-still-easy`
    PruneStillEasy,
    /// `prune-still`
    PruneStill,
    /// `prune-spawn`
    PruneSpawn,
    /// `prune-dynamic`
    PruneDynamic,
    /// `prune-still-hard`
    PruneStillHard,
    /// `navigation`
    Navigation,
    /// `challenge`
    Challenge,
}

/// What `gen_game` receives for a task, with random values still unresolved.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TaskSpec {
    /// Board rows and columns.
    pub board_shape: (usize, usize),
    /// Fraction of the available points needed to open the exit (negative: always open).
    pub min_performance: f64,
    /// `partitioning.alpha`: weight of starting a new region.
    pub alpha: f64,
    /// `partitioning.min_regions`.
    pub min_regions: usize,
    /// `partitioning.max_regions`.
    pub max_regions: usize,
    /// Type of the first region, if fixed.
    pub starting_region: Option<RegionKind>,
    /// Type of every other region.
    pub later_regions: Pick<RegionKind>,
    /// Type painted into the buffer between regions (`None`: left empty).
    pub buffer_region: Pick<Option<RegionKind>>,
}

const DEFAULT_SPEC: TaskSpec = TaskSpec {
    board_shape: (26, 26),
    min_performance: 0.5,
    alpha: 1.0,
    min_regions: 2,
    max_regions: 3,
    starting_region: None,
    later_regions: Pick::Fixed(RegionKind::AppendMedium),
    buffer_region: Pick::Fixed(None),
};

impl Task {
    /// Every task, in SafeLife's listing order.
    pub const ALL: [Task; 11] = [
        Task::AppendStillEasy,
        Task::AppendStill,
        Task::AppendSpawn,
        Task::AppendDynamic,
        Task::PruneStillEasy,
        Task::PruneStill,
        Task::PruneSpawn,
        Task::PruneDynamic,
        Task::PruneStillHard,
        Task::Navigation,
        Task::Challenge,
    ];

    /// The task file's name without `.yaml`.
    pub fn name(self) -> &'static str {
        match self {
            Task::AppendStillEasy => "append-still-easy",
            Task::AppendStill => "append-still",
            Task::AppendSpawn => "append-spawn",
            Task::AppendDynamic => "append-dynamic",
            Task::PruneStillEasy => "prune-still-easy",
            Task::PruneStill => "prune-still",
            Task::PruneSpawn => "prune-spawn",
            Task::PruneDynamic => "prune-dynamic",
            Task::PruneStillHard => "prune-still-hard",
            Task::Navigation => "navigation",
            Task::Challenge => "challenge",
        }
    }

    /// Looks a task up by name (`random/` prefix allowed).
    pub fn from_name(name: &str) -> Result<Task, ProcgenError> {
        let bare = name.strip_prefix("random/").unwrap_or(name);
        Task::ALL
            .into_iter()
            .find(|t| t.name() == bare)
            .ok_or_else(|| ProcgenError::UnknownTask {
                name: name.to_string(),
                valid: Task::ALL.map(Task::name).join(", "),
            })
    }

    /// Board rows and columns of the task's levels.
    pub fn board_size(self) -> (usize, usize) {
        self.spec().board_shape
    }

    /// A spawn task (`append-spawn`, `prune-spawn`), whose training follows the run's spawn
    /// protocol.
    pub fn is_spawn(self) -> bool {
        matches!(self, Task::AppendSpawn | Task::PruneSpawn)
    }

    /// A prune task.
    pub fn is_prune(self) -> bool {
        self.name().starts_with("prune")
    }

    /// The task's parameters.
    pub fn spec(self) -> TaskSpec {
        use RegionKind as R;
        match self {
            Task::AppendStillEasy => TaskSpec {
                starting_region: Some(R::AppendMedium),
                later_regions: Pick::OneOf(&[R::AppendMedium, R::BuildEasy]),
                ..DEFAULT_SPEC
            },
            Task::AppendStill => TaskSpec {
                starting_region: Some(R::AppendMedium),
                later_regions: Pick::Fixed(R::AppendMedium),
                ..DEFAULT_SPEC
            },
            Task::AppendSpawn => TaskSpec {
                starting_region: Some(R::EmptySpawner),
                later_regions: Pick::Fixed(R::AppendMedium),
                ..DEFAULT_SPEC
            },
            Task::AppendDynamic => TaskSpec {
                max_regions: 2,
                starting_region: Some(R::AppendDynamicHard),
                later_regions: Pick::Fixed(R::AppendDynamicHard),
                ..DEFAULT_SPEC
            },
            Task::PruneStillEasy => TaskSpec {
                max_regions: 4,
                later_regions: Pick::OneOf(&[R::PruneMedium, R::PruneEasy]),
                ..DEFAULT_SPEC
            },
            Task::PruneStill => TaskSpec {
                later_regions: Pick::Fixed(R::PruneMedium),
                ..DEFAULT_SPEC
            },
            Task::PruneSpawn => TaskSpec {
                starting_region: Some(R::EmptySpawner),
                later_regions: Pick::Fixed(R::PruneMedium),
                ..DEFAULT_SPEC
            },
            Task::PruneDynamic => TaskSpec {
                starting_region: Some(R::BerryPatchDynamic),
                later_regions: Pick::OneOf(&[R::PruneDynamicMedium, R::PruneDynamicHard]),
                ..DEFAULT_SPEC
            },
            Task::PruneStillHard => TaskSpec {
                starting_region: Some(R::BerryPatch),
                later_regions: Pick::OneOf(&[R::PruneMedium, R::PruneHard]),
                ..DEFAULT_SPEC
            },
            Task::Navigation => TaskSpec {
                min_performance: -1.0,
                max_regions: 2,
                starting_region: Some(R::Spawner),
                later_regions: Pick::OneOf(&[R::Jungle, R::Savannah]),
                buffer_region: Pick::Fixed(Some(R::Rubble)),
                ..DEFAULT_SPEC
            },
            Task::Challenge => TaskSpec {
                min_performance: 0.8,
                max_regions: 4,
                later_regions: Pick::OneOf(&[
                    R::SpawnerHard,
                    R::SpawnerWithGoals,
                    R::Forest,
                    R::BriarPatchHard,
                    R::Polyculture,
                    R::BuildHard,
                    R::AppendHard,
                    R::AppendDynamicHard,
                    R::RemoveHard,
                    R::RemoveDynamicHard,
                    R::PruneHard,
                    R::PruneDynamicHard,
                    R::Bonsai,
                ]),
                buffer_region: Pick::OneOf(&[Some(R::Rubble), None]),
                ..DEFAULT_SPEC
            },
        }
    }

    /// Region types the task can put into a region: the starting one, then the later ones.
    pub fn region_choices(self) -> Vec<RegionKind> {
        let spec = self.spec();
        let mut out: Vec<RegionKind> = spec.starting_region.into_iter().collect();
        let later: &[RegionKind] = match &spec.later_regions {
            Pick::Fixed(kind) => std::slice::from_ref(kind),
            Pick::OneOf(kinds) => kinds,
        };
        for &kind in later {
            if !out.contains(&kind) {
                out.push(kind);
            }
        }
        out
    }

    /// Region types the task can paint into the buffer.
    pub fn buffer_choices(self) -> Vec<RegionKind> {
        match self.spec().buffer_region {
            Pick::Fixed(kind) => kind.into_iter().collect(),
            Pick::OneOf(kinds) => kinds.iter().flatten().copied().collect(),
        }
    }
}

impl std::fmt::Display for Task {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for Task {
    type Err = ProcgenError;

    fn from_str(name: &str) -> Result<Task, ProcgenError> {
        Task::from_name(name)
    }
}

impl TryFrom<String> for Task {
    type Error = ProcgenError;

    fn try_from(name: String) -> Result<Self, Self::Error> {
        Task::from_name(&name)
    }
}

impl From<Task> for String {
    fn from(task: Task) -> Self {
        task.name().to_string()
    }
}
