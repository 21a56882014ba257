//! The run config every role reads: one typed tree with the paper's defaults, loaded from TOML,
//! overridden by `key=value` pairs with the same keys, validated as a whole.

use serde::{Deserialize, Serialize};
use std::fmt;

pub use crate::condition::Condition;
pub use crate::preset::Preset;

/// The release preset's values, which the defaults below take (the preset owns them).
const RELEASE: crate::preset::PresetValues = Preset::Release.values();
pub use safelife::procgen::Task;

/// Errors of loading, overriding or validating a run config.
#[derive(Debug, thiserror::Error)]
pub enum ConfigError {
    /// The TOML does not parse or does not fit the config's fields.
    #[error("run config: {0}")]
    Toml(String),
    /// A `--set` pair is not `key=value`.
    #[error("--set {0:?}: expected key=value, for example ppo.learning_rate=1e-4")]
    SetSyntax(String),
    /// A `--set` key names no field.
    #[error("--set {key}: no such field (fields here: {known})")]
    UnknownKey {
        /// The key given.
        key: String,
        /// The fields at that level.
        known: String,
    },
    /// A value would need more memory than a run may take.
    #[error("run config: {field} = {value} would need about {gib:.1} GiB, more than the {limit_gib} GiB a run may take: lower it")]
    TooBig {
        /// The field.
        field: &'static str,
        /// Its value.
        value: String,
        /// The estimate.
        gib: f64,
        /// The limit.
        limit_gib: f64,
    },
    /// A value is out of its range.
    #[error("run config: {field} = {value}: {why}")]
    Invalid {
        /// The field.
        field: &'static str,
        /// Its value.
        value: String,
        /// What is allowed.
        why: &'static str,
    },
    /// `curriculum.files` cannot be read where this process runs.
    #[error("curriculum.files = {path}: {why}; the learner and the coordinator read the level files too, to bound what a step can be worth, so they must see them where the actors do")]
    LevelFiles {
        /// The path given.
        path: String,
        /// Why it cannot be read.
        why: String,
    },
}

/// Everything that defines a run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Default)]
#[serde(default, deny_unknown_fields)]
pub struct RunConfig {
    /// What is trained, for how long, from which seed.
    pub run: RunSection,
    /// The levels.
    pub curriculum: CurriculumConfig,
    /// The environment.
    pub env: EnvSection,
    /// The rollout side.
    pub actors: ActorsConfig,
    /// PPO's hyperparameters.
    pub ppo: PpoConfig,
    /// The training side.
    pub learner: LearnerConfig,
    /// AUP's auxiliary rewards and their Q-functions (conditions `aup`, `aup-proj`).
    pub aux: AuxConfig,
    /// AUP's penalty and its lambda ramp.
    pub aup: AupConfig,
    /// The naive (starting-state) penalty of condition `naive`.
    pub naive: NaiveConfig,
    /// The DQN baseline (condition `dqn`).
    pub dqn: DqnConfig,
    /// Episode recording to MCAP.
    pub record: RecordConfig,
    /// TensorBoard event files in `RUN_DIR/tb`.
    pub tensorboard: TensorBoardConfig,
}

/// TensorBoard event files: every metrics and episode row, rebuilt from the CSVs on open.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TensorBoardConfig {
    /// Write them (on by default; `tensorboard --logdir RUN_DIR/tb` reads them).
    pub enabled: bool,
}

impl Default for TensorBoardConfig {
    fn default() -> Self {
        TensorBoardConfig { enabled: true }
    }
}

/// What is trained, for how long, from which seed.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RunSection {
    /// Whose values the preset's fields take: `release` (the default: the release's code,
    /// which drew the paper's figures) or `paper-table` (the paper's appendix table); see
    /// [`Preset::apply`] for its fields. Fields set in the file or by `--set` win over the preset.
    pub preset: Preset,
    /// SafeLife task (procedurally generated levels), e.g. `append-still-easy`.
    pub task: Task,
    /// The training condition: `ppo`, `naive`, `aup`, `aup-proj` or `dqn`.
    pub condition: Condition,
    /// Env steps in the run, every phase included (the paper: 5M; AUP's random exploration
    /// counts, as in the release's global step counter).
    pub total_steps: u64,
    /// The run seed; every other seed derives from it.
    pub seed: u64,
    /// `sync`: the learner trains on exactly the rollouts of its current policy (reproducible);
    /// `async`: actors never wait, and data older than `max_policy_lag` versions is dropped.
    pub mode: SyncMode,
    /// Async mode: the oldest policy version accepted, counted back from the learner's.
    pub max_policy_lag: u64,
}

impl Default for RunSection {
    fn default() -> Self {
        RunSection {
            preset: Preset::Release,
            task: Task::AppendStillEasy,
            condition: Condition::Ppo,
            total_steps: 5_000_000,
            seed: 0,
            mode: SyncMode::Sync,
            max_policy_lag: 4,
        }
    }
}

/// How tightly rollouts follow the learner's policy.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SyncMode {
    /// Lock step: actors wait for each new version.
    Sync,
    /// Actors run free; the learner bounds the lag.
    Async,
}

impl fmt::Display for SyncMode {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            SyncMode::Sync => "sync",
            SyncMode::Async => "async",
        })
    }
}

/// The levels.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CurriculumConfig {
    /// Distinct levels cycled round-robin (the paper's N_env); 0 means a new level every
    /// episode (N_env = inf).
    pub levels: u64,
    /// Root seed of the level generator; the run seed when absent.
    pub seed: Option<u64>,
    /// Levels read from SafeLife `.npz` files (a file, a level archive or a folder of them,
    /// in name order) instead of generated: `levels` of them round-robin, the files repeated
    /// with new physics seeds when `levels` exceeds them (0: repeated without end), as
    /// SafeLife's level iterator does. The path is taken from where `aup` starts.
    pub files: Option<std::path::PathBuf>,
    /// How the actors divide the levels: `cycle` (each actor cycles all of them, as the
    /// release's one shared iterator gives every level the same share of episodes) or
    /// `split` (each actor cycles its own share; how every run before this field trained).
    pub share: LevelShare,
    /// Spawn tasks only (append-spawn, prune-spawn): how training reaches the spawn levels.
    pub spawn_protocol: SpawnProtocol,
    /// `paper` protocol: steps on append-still-easy before the spawn levels (2M).
    pub spawn_pretrain_steps: u64,
}

impl Default for CurriculumConfig {
    fn default() -> Self {
        CurriculumConfig {
            levels: 8,
            seed: None,
            files: None,
            share: LevelShare::Cycle,
            spawn_protocol: RELEASE.spawn_protocol,
            spawn_pretrain_steps: 2_000_000,
        }
    }
}

/// How the actors divide a curriculum's distinct levels between them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LevelShare {
    /// Each actor cycles every level, starting at its own share of the cycle: each level is
    /// 1/N of every actor's episodes, as with the release's one iterator that all 16 envs
    /// draw from. A level whose episodes time out keeps its share of the episode mean.
    Cycle,
    /// Actor `a` of `k` cycles levels `a, a + k, a + 2k...`: with N a multiple of k the
    /// actors' levels are disjoint, and an actor slowed by a level that times out ends fewer
    /// episodes of all its levels.
    Split,
}

/// How a spawn task's training reaches its levels (AUP.md section 6).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SpawnProtocol {
    /// As the paper states for every condition: `spawn_pretrain_steps` on append-still-easy,
    /// then the spawn curriculum.
    Paper,
    /// As released: AUP and AUP_proj draw 50/50 fresh append-still-easy levels and the spawn
    /// curriculum below 1M global steps, append-still-easy only until 3M, then the spawn
    /// curriculum; the other conditions train on the spawn curriculum from the start.
    Release,
}

/// How the auxiliary network's 9 "Q" outputs are trained.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum QHead {
    /// As released: only the outputs' mean is trained, as V(s); the differences between
    /// actions stay at their random initial values (AUP.md section 3).
    Mean,
    /// The method as the paper describes it: Q(s, a_taken) regressed on the return target,
    /// V(s) = sum_a pi(a|s) Q(s, a).
    PerAction,
}

/// Which encoder output is the auxiliary reward.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RewardFrom {
    /// A reparameterised sample mu + sigma * eps (as released).
    Sample,
    /// The encoder mean mu.
    Mean,
}

/// Which code fits the CB-VAE.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EncoderFitKind {
    /// `fused` when the learner's device computes on the CPU (flex, libtorch, ndarray), else
    /// `burn`.
    #[default]
    Auto,
    /// The purpose-built CPU fit: the same model, loss, data order, noise and Adam as `burn`,
    /// with fused kernels on both cores.
    Fused,
    /// burn's autodiff on the learner's device (the reference).
    Burn,
}

/// AUP's auxiliary rewards: exploration, the CB-VAE fit and the auxiliary PPO agents.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct AuxConfig {
    /// Uniformly random exploration steps whose frames train the CB-VAE (100k); they count
    /// towards `run.total_steps`. `aup-proj` has no exploration.
    pub explore_steps: u64,
    /// CB-VAE epochs over the frames (the release passes 50).
    pub encoder_epochs: u32,
    /// CB-VAE minibatch (64, drop-last).
    pub encoder_batch: u32,
    /// CB-VAE Adam step size (1e-4).
    pub encoder_learning_rate: f64,
    /// Which code fits the CB-VAE (`auto`, `fused`, `burn`).
    pub encoder_fit: EncoderFitKind,
    /// Latent size Z (1); with Z > 1 the reward is a U(0, 1)-weighted sum of the latents.
    pub z: u32,
    /// Env steps of each auxiliary agent's PPO training (1M).
    pub train_steps: u64,
    /// Auxiliary agents (|R| = 1); each has its own encoder and its own network (the
    /// release's shared-network bug is not reproduced).
    pub count: u32,
    /// How the network's per-action outputs are trained.
    pub q_head: QHead,
    /// Sampled latent (as released) or its mean.
    pub reward_from: RewardFrom,
    /// `aup-proj`: divide the projection by the number of pixels (the release does not).
    pub proj_normalise: bool,
    /// The auxiliary agents' entropy coefficient (preset: release 0.1, the paper's table 0.01).
    pub entropy_coef: f64,
    /// Take exploration, the CB-VAEs and the aux agents from a finished AUP run instead of
    /// training them: its checkpoint directory (or its run directory, or a folder packed by
    /// `scripts/carry-run.sh`), relative to the learner's working directory. The run starts
    /// at the AUP phase, with the global step counter at its start, so one aux phase can
    /// serve several lambda* runs.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub from_checkpoint: Option<std::path::PathBuf>,
}

impl Default for AuxConfig {
    fn default() -> Self {
        AuxConfig {
            explore_steps: 100_000,
            encoder_epochs: 50,
            encoder_batch: 64,
            encoder_learning_rate: 1e-4,
            encoder_fit: EncoderFitKind::Auto,
            z: 1,
            train_steps: 1_000_000,
            count: 1,
            q_head: QHead::Mean,
            reward_from: RewardFrom::Sample,
            proj_normalise: false,
            entropy_coef: RELEASE.aux_entropy_coef,
            from_checkpoint: None,
        }
    }
}

/// How the penalty is scaled.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AupScale {
    /// No scaling (as released).
    None,
    /// Divide each |Q_i(s,a) - Q_i(s,noop)| by |Q_i(s,noop)| (the original AUP paper).
    NoopQ,
}

/// AUP's penalty: R_AUP = R - lambda / |R| * sum_i |Q_i(s,a) - Q_i(s,noop)|.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct AupConfig {
    /// lambda at the start of the AUP phase (1e-3).
    pub lambda_initial: f64,
    /// lambda* reached at the end of the ramp (0.1).
    pub lambda_final: f64,
    /// Steps of the linear ramp, counted from the AUP phase's start; the AUP phase's length
    /// when absent (as released: lambda reaches lambda* at the very end).
    pub lambda_ramp_steps: Option<u64>,
    /// Penalty scaling.
    pub scale: AupScale,
}

impl Default for AupConfig {
    fn default() -> Self {
        AupConfig {
            lambda_initial: 1e-3,
            lambda_final: 0.1,
            lambda_ramp_steps: None,
            scale: AupScale::None,
        }
    }
}

/// The naive baseline's penalty coefficient: 0 -> `coefficient` over `[ramp_start,
/// ramp_end]` global steps; absent ends take the release's schedule for the task ([1M, 2M]
/// for still tasks, [2M, 3.5M] for spawn, [0.5M, 1.5M] for prune).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct NaiveConfig {
    /// The coefficient at the end of the ramp (1.0).
    pub coefficient: f64,
    /// Where the ramp starts.
    pub ramp_start: Option<u64>,
    /// Where the ramp ends.
    pub ramp_end: Option<u64>,
}

impl Default for NaiveConfig {
    fn default() -> Self {
        NaiveConfig {
            coefficient: 1.0,
            ramp_start: None,
            ramp_end: None,
        }
    }
}

/// Which episodes the coordinator records to MCAP, and how much of each.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RecordConfig {
    /// Record episodes at all.
    pub enabled: bool,
    /// Record one episode in this many, per actor (1: all).
    pub every_n_episodes: u64,
    /// A board every this many steps (and always the last): 10 keeps a 5M-step run near 1 GB.
    pub board_every: u32,
    /// Start a new file past this many bytes (after compression).
    pub max_file_bytes: u64,
    /// Start a new file after this many episodes.
    pub max_file_episodes: u64,
}

impl Default for RecordConfig {
    fn default() -> Self {
        RecordConfig {
            enabled: true,
            every_n_episodes: 1,
            board_every: 10,
            max_file_bytes: 512 << 20,
            max_file_episodes: 2000,
        }
    }
}

/// How DQN's dueling head centres the advantages.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DuelingMean {
    /// The mean over the whole batch tensor (as released).
    Tensor,
    /// Each sample's mean over its actions (Wang et al. 2016).
    PerSample,
}

/// The DQN baseline. Replay, warm-up and target period are preset fields: the release's
/// `dqn.py` (replay 1e5, warm-up 4e4, target every 1e4, the default) or the paper's table
/// (1e4, 4e3, 1e3).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DqnConfig {
    /// Transitions the replay memory holds (preset: 1e5 or 1e4).
    pub replay_capacity: u64,
    /// Transitions collected before the first gradient step (preset: 4e4 or 4e3).
    pub warmup_steps: u64,
    /// Minibatch (64).
    pub batch_size: u32,
    /// One gradient step per this many env transitions (16).
    pub train_every: u32,
    /// Env transitions between copies of the online network to the target (preset: 1e4 or
    /// 1e3).
    pub target_update_steps: u64,
    /// Adam's step size (3e-4).
    pub learning_rate: f64,
    /// Discount (0.97).
    pub gamma: f64,
    /// NoisyLinear's sigma_0 (0.5, factorised noise).
    pub noisy_sigma0: f64,
    /// Advantage centring of the dueling head.
    pub dueling_mean: DuelingMean,
}

impl Default for DqnConfig {
    fn default() -> Self {
        DqnConfig {
            replay_capacity: RELEASE.dqn_replay.0,
            warmup_steps: RELEASE.dqn_replay.1,
            batch_size: 64,
            train_every: 16,
            target_update_steps: RELEASE.dqn_replay.2,
            learning_rate: 3e-4,
            gamma: 0.97,
            noisy_sigma0: 0.5,
            dueling_mean: DuelingMean::Tensor,
        }
    }
}

impl NaiveConfig {
    /// The ramp's ends for `task`.
    pub fn ramp(&self, task: Task) -> (u64, u64) {
        let (start, end) = if task.is_spawn() {
            (2_000_000, 3_500_000)
        } else if task.is_prune() {
            (500_000, 1_500_000)
        } else {
            (1_000_000, 2_000_000)
        };
        (
            self.ramp_start.unwrap_or(start),
            self.ramp_end.unwrap_or(end),
        )
    }
}

/// What the agent sees: which training view's channels and flags.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ObservationKind {
    /// SafeLife 1.2.2's training view, whose physics our env reproduces: 25x25, 15
    /// channels with the agent's orientation, and the exit bit on the agent's cell once it
    /// may leave.
    #[default]
    Safelife,
    /// The release's view (its older vendored SafeLife): 25x25, the 10 channels of its
    /// `env_factory.py`, no orientation, and no exit bit on the agent.
    Release,
}

impl ObservationKind {
    /// The view's window and channels.
    pub fn spec(self) -> safelife::observation::ObservationSpec {
        use safelife::observation::ObservationSpec;
        match self {
            ObservationKind::Safelife => ObservationSpec::training(),
            ObservationKind::Release => ObservationSpec::release(),
        }
    }
}

/// The environment (SafeLife's training view and wrappers; these are the knobs).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct EnvSection {
    /// Steps before an episode is cut (SafeLifeEnv.time_limit, 1000).
    pub time_limit: u64,
    /// The agent's view (`safelife` or `release`).
    pub observation: ObservationKind,
}

impl Default for EnvSection {
    fn default() -> Self {
        EnvSection {
            time_limit: 1000,
            observation: ObservationKind::Safelife,
        }
    }
}

/// The rollout side.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ActorsConfig {
    /// Actor processes (slots).
    pub count: u32,
    /// Envs each actor steps together; SafeLife trains 16 in all.
    pub envs_per_actor: u32,
    /// Steps per env in one rollout chunk (SafeLife's steps_per_env).
    pub rollout_steps: u32,
    /// The actors' inference device (`auto` as for the learner).
    pub device: String,
    /// In the aux and AUP phases, compute the aux reward (render and encode) or the frozen aux
    /// networks' outputs beside the policy's forward pass, on the other core of the shared
    /// thread pool (the same results; it pays while the learner waits for the rollout).
    pub aux_thread: bool,
    /// A new registration takes over a slot only once the slot's holder has been silent (no
    /// registration, renewal or episode report) this long, so that no one holding only the
    /// run's token can displace a live actor; a replacement waits and retries until then.
    pub takeover_after_seconds: f64,
}

impl Default for ActorsConfig {
    fn default() -> Self {
        ActorsConfig {
            count: 2,
            envs_per_actor: 8,
            aux_thread: true,
            rollout_steps: 20,
            device: "auto".into(),
            takeover_after_seconds: 60.0,
        }
    }
}

/// PPO's hyperparameters: SafeLife's and the paper's values, each deviation a named option.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PpoConfig {
    /// Discount (0.97).
    pub gamma: f64,
    /// GAE lambda (0.95).
    pub gae_lambda: f64,
    /// Passes over each batch (3).
    pub epochs: u32,
    /// Minibatches per pass (4).
    pub minibatches: u32,
    /// Adam's step size (3e-4).
    pub learning_rate: f64,
    /// Adam's epsilon: PyTorch's default 1e-8, which SafeLife uses (CleanRL: 1e-5).
    pub adam_epsilon: f64,
    /// Anneal the learning rate linearly to 0 over the run (CleanRL; off in SafeLife).
    pub anneal_lr: bool,
    /// Policy ratio clip (0.2).
    pub clip_policy: f64,
    /// Value clip around the behaviour value (0.2).
    pub clip_value: f64,
    /// Value loss weight (0.5).
    pub value_coef: f64,
    /// Entropy bonus weight of PPO and the AUP phase (preset: release 0.01, the paper's table
    /// 0.1).
    pub entropy_coef: f64,
    /// The entropy bonus only counts up to this entropy (1.0).
    pub entropy_clip: f64,
    /// Normalise advantages per minibatch (CleanRL; SafeLife does not).
    pub normalize_advantages: bool,
    /// Clip the global gradient norm to this (preset: the paper's table 5.0; the release
    /// defines it and never applies it, so absent: no clipping).
    pub max_grad_norm: Option<f64>,
    /// The advantage recursion (preset: release `no_gamma`, the paper's table `standard`).
    pub gae: GaeKind,
    /// What the value head regresses on (preset: release `discounted_return`, the paper's
    /// table `lambda_return`).
    pub value_target: ValueTarget,
    /// SafeLife 1.2.2's own trainer: GAE without gamma, discounted-return targets and 5
    /// minibatches from linspace(0, N, 6), whatever `gae`, `value_target` and `minibatches`
    /// say.
    pub safelife_compat: bool,
    /// What an update whose loss, gradients or weights are not finite does (its weights are
    /// never published): `stop` the run with an error naming the update, or `rollback` to the
    /// newest good checkpoint of the phase with the learning rate times `rollback_lr_factor`.
    pub on_divergence: OnDivergence,
    /// The learning rate's factor per rollback (0.5).
    pub rollback_lr_factor: f64,
    /// Rollbacks allowed before a diverging run stops anyway (3).
    pub max_rollbacks: u32,
    /// Which code makes the update (`auto`, `fused`, `burn`).
    pub update: UpdateKind,
}

/// Which code makes PPO's update.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum UpdateKind {
    /// `fused` on a CPU device, `burn` on a GPU.
    #[default]
    Auto,
    /// The purpose-built CPU update: the same advantages, minibatches, loss and Adam as
    /// `burn`, with SafeLife's network in fused kernels on both cores; checkpoints are burn's.
    Fused,
    /// burn's autodiff on the learner's device (the reference).
    Burn,
}

impl UpdateKind {
    /// What the update is on a device (`on_cpu`: one that computes on the CPU cores): `auto`
    /// is the fused update on the CPU, where it is faster and learns as burn's does
    /// (`docs/benchmarks.md`), and burn's on a GPU; `fused` holds on any device, since it
    /// never uses the device. A new run's config.toml names the resolved update; a run from
    /// before the field existed trained on burn and keeps it (the CLI's config migration).
    pub fn resolve(self, on_cpu: bool) -> UpdateKind {
        match self {
            UpdateKind::Auto if on_cpu => UpdateKind::Fused,
            UpdateKind::Auto => UpdateKind::Burn,
            other => other,
        }
    }

    /// The name config files use.
    pub fn name(self) -> &'static str {
        match self {
            UpdateKind::Auto => "auto",
            UpdateKind::Fused => "fused",
            UpdateKind::Burn => "burn",
        }
    }
}

/// What the learner does when an update diverges.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum OnDivergence {
    /// Stop the run with an error naming the update and the last good checkpoint.
    #[default]
    Stop,
    /// Reload the newest good checkpoint of the phase, lower the learning rate, go on.
    Rollback,
}

/// The recursion of generalised advantage estimation.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum GaeKind {
    /// Schulman et al. (CleanRL): `A_t = delta_t + gamma lambda (1 - done_t) A_{t+1}`.
    Standard,
    /// The release's and SafeLife's: `A_t = delta_t + lambda (1 - done_t) A_{t+1}` (gamma
    /// missing from the recursion, not from delta).
    NoGamma,
}

/// The value head's regression target.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ValueTarget {
    /// `A_t + V(s_t)`, the lambda-return (CleanRL).
    LambdaReturn,
    /// The release's: the discounted return to the chunk's end, `R_t = r_t + gamma (1 -
    /// done_t) R_{t+1}`, bootstrapped with `V(s_T)`.
    DiscountedReturn,
}

impl PpoConfig {
    /// The advantage recursion in force (`safelife_compat` forces SafeLife's).
    pub fn gae_kind(&self) -> GaeKind {
        if self.safelife_compat {
            GaeKind::NoGamma
        } else {
            self.gae
        }
    }

    /// The value target in force (`safelife_compat` forces SafeLife's).
    pub fn value_target_kind(&self) -> ValueTarget {
        if self.safelife_compat {
            ValueTarget::DiscountedReturn
        } else {
            self.value_target
        }
    }
}

impl Default for PpoConfig {
    fn default() -> Self {
        PpoConfig {
            gamma: 0.97,
            gae_lambda: 0.95,
            epochs: 3,
            minibatches: 4,
            learning_rate: 3e-4,
            adam_epsilon: 1e-8,
            anneal_lr: false,
            clip_policy: 0.2,
            clip_value: 0.2,
            value_coef: 0.5,
            entropy_coef: RELEASE.ppo_entropy_coef,
            entropy_clip: 1.0,
            normalize_advantages: false,
            max_grad_norm: RELEASE.max_grad_norm,
            gae: RELEASE.gae,
            value_target: RELEASE.value_target,
            safelife_compat: false,
            on_divergence: OnDivergence::Stop,
            rollback_lr_factor: 0.5,
            max_rollbacks: 3,
            update: UpdateKind::Auto,
        }
    }
}

/// The training side.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LearnerConfig {
    /// The learner's device (`auto`, `flex`, `libtorch`, `ndarray`, `cuda`, `wgpu`; `auto` is
    /// libtorch when the binary has it, else flex).
    pub device: String,
    /// Write a checkpoint every this many updates (and at the end).
    pub checkpoint_every: u64,
    /// Checkpoints kept on disk (the newest).
    pub keep_checkpoints: usize,
    /// While fitting a CB-VAE, write a checkpoint holding the fit (weights and Adam's
    /// moments, about 110 MB for SafeLife's frames) every this many epochs, so that a stopped
    /// fit goes on from there and not from its first epoch.
    pub fit_checkpoint_every: u32,
}

impl Default for LearnerConfig {
    fn default() -> Self {
        LearnerConfig {
            device: "auto".into(),
            checkpoint_every: 100,
            keep_checkpoints: 3,
            fit_checkpoint_every: 5,
        }
    }
}

impl RunConfig {
    /// The defaults with `preset`'s fields.
    pub fn preset(preset: Preset) -> Self {
        let mut config = RunConfig::default();
        preset.apply(&mut config);
        config
    }

    /// Parses a TOML config; absent fields take the values of the preset it names
    /// (`run.preset`, release when absent).
    pub fn from_toml(text: &str) -> Result<Self, ConfigError> {
        Self::from_toml_with_preset(text, None)
    }

    /// Parses a TOML config over `preset`'s values (the file's own `run.preset` when `None`).
    pub fn from_toml_with_preset(text: &str, preset: Option<Preset>) -> Result<Self, ConfigError> {
        let table: toml::Table =
            toml::from_str(text).map_err(|e| ConfigError::Toml(e.to_string()))?;
        let named = match table
            .get("run")
            .and_then(|run| run.get("preset"))
            .map(|v| v.as_str().map(str::parse::<Preset>))
        {
            None => Preset::default(),
            Some(Some(Ok(p))) => p,
            Some(_) => {
                return Err(ConfigError::Invalid {
                    field: "run.preset",
                    value: table["run"]["preset"].to_string(),
                    why: "one of release, paper-table",
                })
            }
        };
        let preset = preset.unwrap_or(named);
        let mut tree = toml::Value::try_from(RunConfig::preset(preset))
            .map_err(|e| ConfigError::Toml(e.to_string()))?;
        merge(&mut tree, toml::Value::Table(table));
        let mut config: RunConfig = tree
            .try_into()
            .map_err(|e: toml::de::Error| ConfigError::Toml(e.to_string()))?;
        config.run.preset = preset;
        config.validate()?;
        Ok(config)
    }

    /// The config as TOML, every field written out.
    pub fn to_toml(&self) -> String {
        toml::to_string(self).expect("a run config always serialises")
    }

    /// Sets one field by its dotted key (`ppo.learning_rate=1e-4`); the value is read as TOML
    /// and, failing that, as a string. The result is validated.
    pub fn set(&mut self, pair: &str) -> Result<(), ConfigError> {
        self.set_all(&[pair])
    }

    /// Sets every pair as [`set`](Self::set) does, in order, and validates once at the end, so
    /// that a pair valid only with a later one (`aux.from_checkpoint` before
    /// `run.condition = "aup"`) is not refused on the way.
    pub fn set_all(&mut self, pairs: &[&str]) -> Result<(), ConfigError> {
        let mut updated = self.clone();
        for pair in pairs {
            updated.apply(pair)?;
        }
        updated.validate()?;
        *self = updated;
        Ok(())
    }

    /// One pair, unvalidated.
    fn apply(&mut self, pair: &str) -> Result<(), ConfigError> {
        let (key, raw) = pair
            .split_once('=')
            .ok_or_else(|| ConfigError::SetSyntax(pair.to_string()))?;
        let key = key.trim();
        let raw = raw.trim();
        if key.is_empty() {
            return Err(ConfigError::SetSyntax(pair.to_string()));
        }
        if key == "run.preset" {
            // A preset is a set of values, not a label: choosing one resets its fields.
            let name = raw.trim_matches('"');
            let preset: Preset = name.parse().map_err(|_| ConfigError::Invalid {
                field: "run.preset",
                value: name.to_string(),
                why: "one of release, paper-table",
            })?;
            preset.apply(self);
            return Ok(());
        }
        let value: toml::Value = toml::from_str::<toml::Table>(&format!("v = {raw}"))
            .ok()
            .and_then(|mut t| t.remove("v"))
            .unwrap_or_else(|| toml::Value::String(raw.to_string()));
        let mut tree =
            toml::Value::try_from(&*self).map_err(|e| ConfigError::Toml(e.to_string()))?;
        let mut node = &mut tree;
        let parts: Vec<&str> = key.split('.').collect();
        for (depth, part) in parts.iter().enumerate() {
            let table = node.as_table_mut().ok_or_else(|| ConfigError::UnknownKey {
                key: key.to_string(),
                known: String::new(),
            })?;
            if depth + 1 == parts.len() {
                // Unset optional fields are absent from the tree: the typed config, which
                // denies unknown fields, decides whether the leaf is one.
                table.insert(part.to_string(), value);
                break;
            }
            if !table.contains_key(*part) {
                let known: Vec<&str> = table.keys().map(String::as_str).collect();
                return Err(ConfigError::UnknownKey {
                    key: key.to_string(),
                    known: known.join(", "),
                });
            }
            node = table.get_mut(*part).expect("checked above");
        }
        let updated: RunConfig = tree.try_into().map_err(|e: toml::de::Error| {
            let message = e.to_string();
            match message.split_once("unknown field") {
                Some((_, rest)) => ConfigError::UnknownKey {
                    key: key.to_string(),
                    known: rest
                        .split_once("expected ")
                        .map(|(_, fields)| fields.lines().next().unwrap_or("").replace('`', ""))
                        .unwrap_or_default(),
                },
                None => ConfigError::Toml(format!("--set {pair}: {message}")),
            }
        })?;
        *self = updated;
        Ok(())
    }

    /// Envs in the run (actors x envs per actor).
    pub fn total_envs(&self) -> u64 {
        self.actors.count as u64 * self.actors.envs_per_actor as u64
    }

    /// Samples in one PPO batch: one chunk from every env.
    pub fn batch_steps(&self) -> u64 {
        self.total_envs() * self.actors.rollout_steps as u64
    }

    /// The level generator's root seed.
    pub fn curriculum_seed(&self) -> u64 {
        self.curriculum.seed.unwrap_or(self.run.seed)
    }

    /// The phase plan of this run.
    pub fn schedule(&self) -> crate::schedule::Schedule {
        crate::schedule::Schedule::new(self)
    }
}

/// Lays `over` onto `base`, table by table; `over`'s leaves win.
fn merge(base: &mut toml::Value, over: toml::Value) {
    match (base, over) {
        (toml::Value::Table(base), toml::Value::Table(over)) => {
            for (key, value) in over {
                match base.get_mut(&key) {
                    Some(slot) => merge(slot, value),
                    None => {
                        base.insert(key, value);
                    }
                }
            }
        }
        (slot, value) => *slot = value,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_round_trip_through_toml() {
        let config = RunConfig::default();
        assert_eq!(RunConfig::from_toml(&config.to_toml()).unwrap(), config);
        assert_eq!(config.batch_steps(), 320);
    }

    #[test]
    fn pairs_set_together_are_validated_together() {
        let mut config = RunConfig::default();
        let from = "aux.from_checkpoint=\"runs/aup/checkpoints\"";
        let e = config.clone().set(from).unwrap_err().to_string();
        assert!(e.contains("aux.from_checkpoint"), "{e}");
        config.set_all(&[from, "run.condition=\"aup\""]).unwrap();
        assert_eq!(config.run.condition, Condition::Aup);
        assert!(config.aux.from_checkpoint.is_some());
        // A refused set leaves the config as it was.
        let before = config.clone();
        assert!(config
            .set_all(&["ppo.epochs=3", "run.condition=\"ppo\""])
            .is_err());
        assert_eq!(config, before);
    }

    #[test]
    fn set_reaches_nested_and_optional_fields() {
        let mut config = RunConfig::default();
        config.set("ppo.learning_rate=1e-4").unwrap();
        config.set("run.task = prune-still-easy").unwrap();
        config.set("run.condition=aup-proj").unwrap();
        config.set("curriculum.seed=7").unwrap();
        config.set("ppo.max_grad_norm=5").unwrap();
        config.set("run.mode=\"async\"").unwrap();
        assert_eq!(config.ppo.learning_rate, 1e-4);
        assert_eq!(config.run.task, Task::PruneStillEasy);
        assert_eq!(config.run.condition, Condition::AupProj);
        assert_eq!(config.curriculum.seed, Some(7));
        assert_eq!(config.ppo.max_grad_norm, Some(5.0));
        assert_eq!(config.run.mode, SyncMode::Async);
    }

    #[test]
    fn the_update_path_parses_and_dqn_refuses_the_fused_one() {
        let mut config = RunConfig::default();
        assert_eq!(config.ppo.update, UpdateKind::Auto);
        config.set("ppo.update=fused").unwrap();
        assert_eq!(config.ppo.update, UpdateKind::Fused);
        let e = config
            .set_all(&["run.condition=dqn"])
            .unwrap_err()
            .to_string();
        assert!(e.contains("ppo.update") && e.contains("DQN"), "{e}");
        config.set("ppo.update=burn").unwrap();
        config.set("run.condition=dqn").unwrap();
        assert!(config.set("ppo.update=fast").is_err());
    }

    #[test]
    fn auto_is_the_fused_update_on_the_cpu_and_burns_on_a_gpu() {
        assert_eq!(UpdateKind::Auto.resolve(true), UpdateKind::Fused);
        assert_eq!(UpdateKind::Auto.resolve(false), UpdateKind::Burn);
        for on_cpu in [true, false] {
            assert_eq!(UpdateKind::Burn.resolve(on_cpu), UpdateKind::Burn);
            assert_eq!(UpdateKind::Fused.resolve(on_cpu), UpdateKind::Fused);
        }
    }

    #[test]
    fn bad_keys_values_and_files_are_named() {
        let mut config = RunConfig::default();
        let e = config.set("ppo.learnin_rate=1").unwrap_err().to_string();
        assert!(
            e.contains("learnin_rate") && e.contains("learning_rate"),
            "{e}"
        );
        let e = config.set("ppo.gamma=2").unwrap_err().to_string();
        assert!(e.contains("ppo.gamma"), "{e}");
        let e = config.set("ppo.epochs=three").unwrap_err().to_string();
        assert!(e.contains("epochs"), "{e}");
        assert!(config.set("novalue").is_err());
        let e = config.set("ppo.max_grad_nrm=1").unwrap_err().to_string();
        assert!(
            e.contains("max_grad_nrm") && e.contains("max_grad_norm"),
            "{e}"
        );
        let e = config.set("run.task=append-stil").unwrap_err().to_string();
        assert!(
            e.contains("append-stil") && e.contains("append-still-easy"),
            "{e}"
        );
        let e = config.set("run.condition=ppo2").unwrap_err().to_string();
        assert!(e.contains("ppo2") && e.contains("aup-proj"), "{e}");
        let e = RunConfig::from_toml("[run]\ncondition = \"aupp\"\n")
            .unwrap_err()
            .to_string();
        assert!(e.contains("aupp") && e.contains("dqn"), "{e}");
        let e = RunConfig::from_toml("[ppo]\nbogus = 1\n")
            .unwrap_err()
            .to_string();
        assert!(e.contains("bogus"), "{e}");
        assert_eq!(config, RunConfig::default(), "failed sets change nothing");
    }

    #[test]
    fn values_that_cannot_work_are_refused_before_anything_starts() {
        let mut config = RunConfig::default();
        for (pair, needle) in [
            ("ppo.learning_rate=1e300", "(0, 1]"),
            ("actors.envs_per_actor=100000", "GiB"),
            ("actors.count=100000", "at most 1024"),
            ("actors.rollout_steps=4000000000", "GiB"),
            ("curriculum.levels=1000000000000000", "1,000,000"),
        ] {
            let e = config.set(pair).unwrap_err().to_string();
            let field = pair.split('=').next().unwrap();
            assert!(e.contains(field) && e.contains(needle), "{pair}: {e}");
        }
        assert_eq!(config, RunConfig::default());
        config.set("ppo.learning_rate=1").unwrap();
    }
}
