//! The environment registry: every task a cell can run, declared once.
//!
//! A built-in task is one [`EnvironmentKind`] variant: its declaration
//! ([`EnvironmentKind::decl`]: name, settings, horizon), its builder
//! ([`EnvironmentKind::build`]) and its arm in [`EnvironmentSpec::with_env`],
//! the one `match` that turns a spec into a concrete environment type. A
//! user's task implements [`CustomEnvironment`] and is registered with a
//! [`Registry`](super::Registry); it then runs through the same sweeps.

use serde::Serialize;

use super::job::ChunkRunner;
use crate::env::{
    CliffWalkingSettings, ContinuousEnvironment, CrawlingRobot, Environment, FROZEN_LAKE_GOALS, FixedActions,
    FrozenLakeError, FrozenLakeSettings, MOUNTAIN_CAR_BINS, ModelEnvironment, MountainCar, Tabular, TaxiSettings,
    TwoGoalMountainCar, TwoGoalSettings, TwoGoalSettingsError,
};
use crate::error::ParameterError;
use crate::settings::{Lookup, Setting, SettingError, SettingType, SettingValue, Values};

/// The largest reward scale a validated cell may have: `|step_reward|`,
/// `|left_goal_reward|`, `|right_goal_reward|` and `reward_noise_sd` are at
/// most this. Returns, action values, REC's `ρ − ρ̄` and the variances of the
/// results over runs then stay hundreds of orders of magnitude inside f64's
/// range (about 1.8e308), however long the runs; rewards near 1e154 already
/// overflow a variance.
pub const MAX_REWARD_SCALE: f64 = 1e100;

/// The most state-action pairs a tabular task may have
/// ([`TraceList::MAX_PAIRS`](crate::agent::TraceList::MAX_PAIRS)).
pub const MAX_STATE_ACTION_PAIRS: u64 = crate::agent::TraceList::MAX_PAIRS as u64;

const fn env_setting(path: &'static str, ty: SettingType, default: &'static str, doc: &'static str) -> Setting {
    Setting { path, ty, sweepable: true, default, doc, read_by: "the environment kind does not have this setting" }
}

/// `environment.kind`.
pub const ENVIRONMENT_KIND: Setting = Setting {
    path: "environment.kind",
    ty: SettingType::Choice(&EnvironmentKind::NAMES),
    sweepable: true,
    default: "required",
    doc: "The task.",
    read_by: "",
};

/// `environment.reward_noise_sd` (crawler).
pub const REWARD_NOISE_SD: Setting = env_setting(
    "environment.reward_noise_sd",
    SettingType::Number,
    "1.0 (paper)",
    "crawler: s.d. of the Gaussian reward noise.",
);

/// `environment.bins` (both mountain cars).
pub const BINS: Setting = env_setting(
    "environment.bins",
    SettingType::Counts(2),
    "[20, 20] (ours)",
    "Mountain cars: grid bins of position and velocity (the tabular state).",
);

/// The two-goal car's numbers, in the field order of [`TwoGoalSettings`]
/// (each setting's [`name`](Setting::name) is the field's).
pub const TWO_GOAL_SETTINGS: [Setting; 13] = [
    env_setting(
        "environment.step_reward",
        SettingType::Number,
        "-1 (ours)",
        "two-goal-mountain-car: reward of every step.",
    ),
    env_setting(
        "environment.left_goal_reward",
        SettingType::Number,
        "50 (ours)",
        "two-goal-mountain-car: added on reaching the left goal.",
    ),
    env_setting(
        "environment.right_goal_reward",
        SettingType::Number,
        "100 (ours)",
        "two-goal-mountain-car: added on reaching the right goal.",
    ),
    env_setting(
        "environment.start_position",
        SettingType::Number,
        "-0.5 (ours)",
        "two-goal-mountain-car: the single start position.",
    ),
    env_setting(
        "environment.start_velocity",
        SettingType::Number,
        "0 (ours)",
        "two-goal-mountain-car: the start velocity.",
    ),
    env_setting(
        "environment.accelerations",
        SettingType::Numbers,
        "[-1, -0.5, 0, 0.5, 1] (ours)",
        "two-goal-mountain-car: action i pushes with accelerations[i] × force.",
    ),
    env_setting(
        "environment.force",
        SettingType::Number,
        "0.001 (Gymnasium)",
        "two-goal-mountain-car: push of multiplier 1.",
    ),
    env_setting(
        "environment.gravity",
        SettingType::Number,
        "0.0025 (Gymnasium)",
        "two-goal-mountain-car: the slope pulls with −cos(3x)·gravity.",
    ),
    env_setting(
        "environment.max_speed",
        SettingType::Number,
        "0.07 (Gymnasium)",
        "two-goal-mountain-car: speed limit.",
    ),
    env_setting(
        "environment.min_position",
        SettingType::Number,
        "-1.2 (Gymnasium)",
        "two-goal-mountain-car: the left wall.",
    ),
    env_setting(
        "environment.max_position",
        SettingType::Number,
        "0.6 (Gymnasium)",
        "two-goal-mountain-car: right end of the track.",
    ),
    env_setting(
        "environment.left_goal_position",
        SettingType::Number,
        "-1.2 (ours)",
        "two-goal-mountain-car: the left goal is x ≤ this.",
    ),
    env_setting(
        "environment.right_goal_position",
        SettingType::Number,
        "0.5 (Gymnasium's flag)",
        "two-goal-mountain-car: the right goal is x ≥ this.",
    ),
];

/// `environment.is_slippery` (frozen-lake, cliff-walking).
pub const IS_SLIPPERY: Setting = env_setting(
    "environment.is_slippery",
    SettingType::Bool,
    "true (frozen-lake) / false (cliff-walking); Gymnasium",
    "frozen-lake, cliff-walking: a move goes the intended way with probability success_rate (frozen-lake) or 1/3 \
     (cliff-walking), else to either side of it, equally.",
);

/// `environment.map_name` (frozen-lake).
pub const MAP_NAME: Setting = Setting {
    path: "environment.map_name",
    ty: SettingType::Choice(&["4x4", "8x8"]),
    sweepable: true,
    default: "4x4 (Gymnasium)",
    doc: "frozen-lake: Gymnasium's map; the 8x8 map's step limit is 200 (FrozenLake8x8-v1), others' 100.",
    read_by: "only frozen-lake reads it, and only when environment.desc is not set",
};

/// `environment.desc` (frozen-lake).
pub const DESC: Setting = env_setting(
    "environment.desc",
    SettingType::Texts,
    "map_name's map",
    "frozen-lake: a custom map as Gymnasium's desc, one string per row of S (start), F (frozen), H (hole), G (goal).",
);

/// `environment.success_rate` (frozen-lake).
pub const SUCCESS_RATE: Setting = env_setting(
    "environment.success_rate",
    SettingType::Number,
    "1/3 (Gymnasium)",
    "frozen-lake, slippery: probability of moving the intended way; each side gets half the rest.",
);

/// `environment.is_rainy` (taxi).
pub const IS_RAINY: Setting = env_setting(
    "environment.is_rainy",
    SettingType::Bool,
    "false (Gymnasium)",
    "taxi: a possible move goes the intended way with probability rainy_probability, else to either side, equally.",
);

/// `environment.rainy_probability` (taxi).
pub const RAINY_PROBABILITY: Setting = env_setting(
    "environment.rainy_probability",
    SettingType::Number,
    "0.8 (Gymnasium)",
    "taxi, rainy: probability of moving the intended way.",
);

/// What a task is, for the rest of the system.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct EnvironmentDecl {
    /// The `kind` name in experiment files and outputs.
    pub name: &'static str,
    /// The settings it reads (besides `environment.kind`).
    pub settings: &'static [&'static Setting],
    /// `None` for a continuing task (runs of `run.steps` steps); for an
    /// episodic one, the episode step limit when `run.max_episode_steps` is
    /// not set.
    pub default_max_episode_steps: Option<u64>,
    /// The terminal outcomes, in the order of
    /// [`Environment::goal_reached`]: the names of the `<goal>_rate` metrics.
    pub goal_names: &'static [&'static str],
}

impl EnvironmentDecl {
    /// Whether runs are episodes (else a fixed number of steps).
    pub fn is_episodic(&self) -> bool {
        self.default_max_episode_steps.is_some()
    }
}

/// The built-in tasks.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum EnvironmentKind {
    /// The crawling robot (docs/MODEL.md §4.1): continuing, 25 states × 4 actions.
    Crawler,
    /// Gymnasium's MountainCar-v0 on a position × velocity grid.
    MountainCar,
    /// The two-goal mountain car (docs/MODEL.md §4, our reconstruction) on a grid.
    TwoGoalMountainCar,
    /// Gymnasium's FrozenLake-v1.
    FrozenLake,
    /// Gymnasium's CliffWalking-v1.
    CliffWalking,
    /// Gymnasium's Taxi-v4.
    Taxi,
}

const CRAWLER: EnvironmentDecl = EnvironmentDecl {
    name: "crawler",
    settings: &[&REWARD_NOISE_SD],
    default_max_episode_steps: None,
    goal_names: &["goal"],
};

const MOUNTAIN_CAR: EnvironmentDecl = EnvironmentDecl {
    name: "mountain-car",
    settings: &[&BINS],
    default_max_episode_steps: Some(MountainCar::DEFAULT_MAX_STEPS),
    goal_names: &["goal"],
};

const TWO_GOAL: EnvironmentDecl = EnvironmentDecl {
    name: "two-goal-mountain-car",
    settings: &[
        &BINS,
        &TWO_GOAL_SETTINGS[0],
        &TWO_GOAL_SETTINGS[1],
        &TWO_GOAL_SETTINGS[2],
        &TWO_GOAL_SETTINGS[3],
        &TWO_GOAL_SETTINGS[4],
        &TWO_GOAL_SETTINGS[5],
        &TWO_GOAL_SETTINGS[6],
        &TWO_GOAL_SETTINGS[7],
        &TWO_GOAL_SETTINGS[8],
        &TWO_GOAL_SETTINGS[9],
        &TWO_GOAL_SETTINGS[10],
        &TWO_GOAL_SETTINGS[11],
        &TWO_GOAL_SETTINGS[12],
    ],
    default_max_episode_steps: Some(TwoGoalMountainCar::DEFAULT_MAX_STEPS),
    goal_names: &TwoGoalMountainCar::GOAL_NAMES,
};

const FROZEN_LAKE: EnvironmentDecl = EnvironmentDecl {
    name: "frozen-lake",
    settings: &[&MAP_NAME, &DESC, &IS_SLIPPERY, &SUCCESS_RATE],
    default_max_episode_steps: Some(FrozenLakeSettings::DEFAULT_MAX_STEPS),
    goal_names: &FROZEN_LAKE_GOALS,
};

const CLIFF_WALKING: EnvironmentDecl = EnvironmentDecl {
    name: "cliff-walking",
    settings: &[&IS_SLIPPERY],
    default_max_episode_steps: Some(CliffWalkingSettings::DEFAULT_MAX_STEPS),
    goal_names: &["goal"],
};

const TAXI: EnvironmentDecl = EnvironmentDecl {
    name: "taxi",
    settings: &[&IS_RAINY, &RAINY_PROBABILITY],
    default_max_episode_steps: Some(TaxiSettings::DEFAULT_MAX_STEPS),
    goal_names: &["goal"],
};

impl EnvironmentKind {
    /// Every built-in task, in the order of the configuration reference.
    pub const ALL: [EnvironmentKind; 6] =
        [Self::Crawler, Self::MountainCar, Self::TwoGoalMountainCar, Self::FrozenLake, Self::CliffWalking, Self::Taxi];

    /// Their names.
    pub const NAMES: [&'static str; 6] =
        [CRAWLER.name, MOUNTAIN_CAR.name, TWO_GOAL.name, FROZEN_LAKE.name, CLIFF_WALKING.name, TAXI.name];

    /// The task's declaration.
    pub const fn decl(self) -> &'static EnvironmentDecl {
        match self {
            EnvironmentKind::Crawler => &CRAWLER,
            EnvironmentKind::MountainCar => &MOUNTAIN_CAR,
            EnvironmentKind::TwoGoalMountainCar => &TWO_GOAL,
            EnvironmentKind::FrozenLake => &FROZEN_LAKE,
            EnvironmentKind::CliffWalking => &CLIFF_WALKING,
            EnvironmentKind::Taxi => &TAXI,
        }
    }

    /// Every built-in task's settings, each once (a setting several tasks
    /// read, like `environment.bins`, at its first), in declaration order.
    pub fn all_settings() -> Vec<&'static Setting> {
        let mut all: Vec<&'static Setting> = Vec::new();
        for setting in Self::ALL.iter().flat_map(|k| k.decl().settings.iter().copied()) {
            if !all.iter().any(|s| s.path == setting.path) {
                all.push(setting);
            }
        }
        all
    }

    /// The task named `name`, if it is built in.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|k| k.decl().name == name)
    }

    /// Builds the task's spec from a cell's settings (defaults for those
    /// unset), validated.
    ///
    /// # Errors
    /// A value out of its range, as a [`SettingError::Invalid`] naming the
    /// setting.
    pub fn build(self, lookup: &dyn Lookup) -> Result<EnvironmentSpec, SettingError> {
        let bins = || lookup.integers(&BINS).map_or(MOUNTAIN_CAR_BINS, |b| [b[0] as usize, b[1] as usize]);
        let spec = match self {
            EnvironmentKind::Crawler => {
                EnvironmentSpec::Crawler { reward_noise_sd: lookup.number_or(&REWARD_NOISE_SD, 1.0) }
            }
            EnvironmentKind::MountainCar => EnvironmentSpec::MountainCar { bins: bins() },
            EnvironmentKind::TwoGoalMountainCar => {
                let mut settings = TwoGoalSettings::default();
                let [
                    step,
                    left,
                    right,
                    start_x,
                    start_v,
                    accelerations,
                    force,
                    gravity,
                    speed,
                    min_x,
                    max_x,
                    left_x,
                    right_x,
                ] = &TWO_GOAL_SETTINGS;
                for (setting, field) in [
                    (step, &mut settings.step_reward),
                    (left, &mut settings.left_goal_reward),
                    (right, &mut settings.right_goal_reward),
                    (start_x, &mut settings.start_position),
                    (start_v, &mut settings.start_velocity),
                    (force, &mut settings.force),
                    (gravity, &mut settings.gravity),
                    (speed, &mut settings.max_speed),
                    (min_x, &mut settings.min_position),
                    (max_x, &mut settings.max_position),
                    (left_x, &mut settings.left_goal_position),
                    (right_x, &mut settings.right_goal_position),
                ] {
                    if let Some(x) = lookup.number(setting) {
                        *field = x;
                    }
                }
                if let Some(a) = lookup.numbers(accelerations) {
                    settings.accelerations = a;
                }
                EnvironmentSpec::TwoGoalMountainCar { bins: bins(), settings }
            }
            EnvironmentKind::FrozenLake => {
                let mut lake = match lookup.texts(&DESC) {
                    Some(desc) => FrozenLakeSettings { desc, ..FrozenLakeSettings::default() },
                    None => FrozenLakeSettings::named(&lookup.text(&MAP_NAME).unwrap_or_else(|| "4x4".into()))
                        .expect("map_name is one of the declared choices"),
                };
                lake.is_slippery = lookup.bool_or(&IS_SLIPPERY, true);
                lake.success_rate = lookup.number_or(&SUCCESS_RATE, lake.success_rate);
                if let Err(FrozenLakeError::BadMap { desc, allowed }) = lake.validate() {
                    return Err(SettingError::Conflict { setting: &DESC, value: format!("{desc:?}"), allowed });
                }
                EnvironmentSpec::FrozenLake(lake)
            }
            EnvironmentKind::CliffWalking => {
                EnvironmentSpec::CliffWalking(CliffWalkingSettings { is_slippery: lookup.bool_or(&IS_SLIPPERY, false) })
            }
            EnvironmentKind::Taxi => EnvironmentSpec::Taxi(TaxiSettings {
                is_rainy: lookup.bool_or(&IS_RAINY, false),
                rainy_probability: lookup.number_or(&RAINY_PROBABILITY, TaxiSettings::default().rainy_probability),
            }),
        };
        spec.validated()
    }
}

/// Which task, with its settings: what a cell runs on.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum EnvironmentSpec {
    /// The crawling robot (docs/MODEL.md §4.1).
    Crawler {
        /// Standard deviation of the Gaussian reward noise (the paper: 1).
        reward_noise_sd: f64,
    },
    /// Gymnasium's MountainCar-v0 on a position × velocity grid.
    MountainCar {
        /// Grid bins of position and velocity (default 20 × 20, ours).
        bins: [usize; 2],
    },
    /// The two-goal mountain car (docs/MODEL.md §4, our reconstruction) on a grid.
    TwoGoalMountainCar {
        /// Grid bins of position and velocity (default 20 × 20, ours).
        bins: [usize; 2],
        /// The task's numbers.
        settings: TwoGoalSettings,
    },
    /// Gymnasium's FrozenLake-v1.
    FrozenLake(FrozenLakeSettings),
    /// Gymnasium's CliffWalking-v1.
    CliffWalking(CliffWalkingSettings),
    /// Gymnasium's Taxi-v4.
    Taxi(TaxiSettings),
    /// A user's task, registered with a [`Registry`](super::Registry).
    #[serde(untagged)]
    Custom(CustomSpec),
}

/// Something that does one thing with a concrete environment: the argument
/// of [`EnvironmentSpec::with_env`], which calls it with the cell's task as
/// its own type, so that what it runs is monomorphised for that task.
pub trait EnvironmentVisitor {
    /// What the visit returns.
    type Output;
    /// Called once with the built task. It borrows nothing (`'static`), so
    /// the visitor may also keep it, boxed, beyond the visit.
    fn visit<E: Environment + Clone + Send + Sync + 'static>(self, env: E) -> Self::Output;
}

impl EnvironmentSpec {
    /// The task's declaration.
    pub fn decl(&self) -> &'static EnvironmentDecl {
        match self {
            EnvironmentSpec::Crawler { .. } => EnvironmentKind::Crawler.decl(),
            EnvironmentSpec::MountainCar { .. } => EnvironmentKind::MountainCar.decl(),
            EnvironmentSpec::TwoGoalMountainCar { .. } => EnvironmentKind::TwoGoalMountainCar.decl(),
            EnvironmentSpec::FrozenLake(_) => EnvironmentKind::FrozenLake.decl(),
            EnvironmentSpec::CliffWalking(_) => EnvironmentKind::CliffWalking.decl(),
            EnvironmentSpec::Taxi(_) => EnvironmentKind::Taxi.decl(),
            EnvironmentSpec::Custom(custom) => custom.entry.decl,
        }
    }

    /// The `kind` name used in configuration files and outputs.
    pub fn kind(&self) -> &'static str {
        self.decl().name
    }

    /// The episode step limit of the task when the experiment sets none;
    /// `None` for a continuing task.
    pub fn default_max_episode_steps(&self) -> Option<u64> {
        match self {
            EnvironmentSpec::FrozenLake(lake) => Some(lake.default_max_episode_steps()),
            _ => self.decl().default_max_episode_steps,
        }
    }

    /// Builds the task and hands it to `visitor`: the one place that turns
    /// each kind of task into its concrete type.
    ///
    /// A built-in spec is validated when built
    /// ([`EnvironmentKind::build`]); a custom one by its own builder.
    pub fn with_env<V: EnvironmentVisitor>(&self, visitor: V) -> V::Output {
        match self {
            EnvironmentSpec::Crawler { reward_noise_sd } => visitor.visit(CrawlingRobot::new(*reward_noise_sd)),
            EnvironmentSpec::MountainCar { bins } => {
                visitor.visit(Tabular::grid(MountainCar::new(), bins).expect("bins are validated"))
            }
            EnvironmentSpec::TwoGoalMountainCar { bins, settings } => {
                let car = TwoGoalMountainCar::new(settings.clone()).expect("settings are validated");
                let car = Tabular::grid(car, bins).expect("bins are validated");
                // The default accelerations get the loop compiled for their
                // number of actions; other counts the general one.
                match FixedActions::<_, { TwoGoalSettings::DEFAULT_ACCELERATIONS.len() }>::new(car) {
                    Ok(car) => visitor.visit(car),
                    Err(car) => visitor.visit(car),
                }
            }
            EnvironmentSpec::FrozenLake(lake) => {
                visitor.visit(ModelEnvironment::new(lake.model().expect("the lake is validated")))
            }
            EnvironmentSpec::CliffWalking(cliff) => visitor.visit(ModelEnvironment::new(cliff.model())),
            EnvironmentSpec::Taxi(taxi) => {
                visitor.visit(ModelEnvironment::new(taxi.model().expect("the taxi is validated")))
            }
            EnvironmentSpec::Custom(_) => {
                unreachable!("a custom task runs through its registry entry, never through with_env")
            }
        }
    }

    /// Checks the settings: the task's own ([`TwoGoalSettings::validate`]),
    /// rewards of at most [`MAX_REWARD_SCALE`], and a grid of at most
    /// [`MAX_STATE_ACTION_PAIRS`] state-action pairs.
    ///
    /// # Errors
    /// The first setting out of its range, as a [`SettingError::Invalid`]
    /// naming it.
    pub fn validated(self) -> Result<Self, SettingError> {
        match &self {
            EnvironmentSpec::Crawler { reward_noise_sd } => {
                check_reward_scale(&REWARD_NOISE_SD, *reward_noise_sd, false)?;
            }
            EnvironmentSpec::MountainCar { bins } => check_bins(bins, MountainCar::new().num_actions())?,
            EnvironmentSpec::TwoGoalMountainCar { bins, settings } => {
                let [step, left, right, _, _, accelerations, ..] = &TWO_GOAL_SETTINGS;
                settings.validate().map_err(|e| match e {
                    TwoGoalSettingsError::Parameter(p) => {
                        SettingError::invalid_in(TWO_GOAL.settings.iter().copied(), p)
                    }
                    TwoGoalSettingsError::NoActions => SettingError::invalid(
                        accelerations,
                        ParameterError {
                            name: accelerations.name(),
                            value: 0.0,
                            allowed: "at least one acceleration".into(),
                        },
                    ),
                })?;
                check_reward_scale(step, settings.step_reward, true)?;
                check_reward_scale(left, settings.left_goal_reward, true)?;
                check_reward_scale(right, settings.right_goal_reward, true)?;
                check_bins(bins, settings.accelerations.len())?;
            }
            EnvironmentSpec::FrozenLake(lake) => lake.validate().map_err(|e| match e {
                FrozenLakeError::SuccessRate(x) => SettingError::invalid(
                    &SUCCESS_RATE,
                    ParameterError { name: SUCCESS_RATE.name(), value: x, allowed: "a probability in [0, 1]".into() },
                ),
                other => SettingError::invalid(
                    &DESC,
                    ParameterError { name: DESC.name(), value: f64::NAN, allowed: other.to_string() },
                ),
            })?,
            EnvironmentSpec::CliffWalking(_) => {}
            EnvironmentSpec::Taxi(taxi) => taxi.validate().map_err(|e| {
                SettingError::invalid(
                    &RAINY_PROBABILITY,
                    ParameterError {
                        name: RAINY_PROBABILITY.name(),
                        value: e.0,
                        allowed: "a probability in [0, 1]".into(),
                    },
                )
            })?,
            EnvironmentSpec::Custom(_) => {}
        }
        Ok(self)
    }
}

/// Checks that the reward `setting` is at most [`MAX_REWARD_SCALE`] in
/// magnitude (and not negative, if `signed` is false).
fn check_reward_scale(setting: &'static Setting, value: f64, signed: bool) -> Result<(), SettingError> {
    let low = if signed { "-1e100" } else { "0" };
    if value.abs() <= MAX_REWARD_SCALE && (signed || value >= 0.0) {
        return Ok(());
    }
    let name = setting.name();
    Err(SettingError::invalid(
        setting,
        ParameterError {
            name,
            value,
            allowed: format!("{low} ≤ {name} ≤ 1e100 (larger rewards can overflow returns and their variances)"),
        },
    ))
}

/// At least one bin per dimension, and a table the trace list can index.
fn check_bins(bins: &[usize; 2], actions: usize) -> Result<(), SettingError> {
    let invalid = |value, allowed| SettingError::invalid(&BINS, ParameterError { name: BINS.name(), value, allowed });
    for &b in bins {
        if b == 0 {
            return Err(invalid(0.0, "at least 1 bin per dimension".into()));
        }
    }
    let pairs = (bins[0] as u64).checked_mul(bins[1] as u64).and_then(|states| states.checked_mul(actions as u64));
    if pairs.is_none_or(|p| p > MAX_STATE_ACTION_PAIRS) {
        return Err(invalid(
            bins[0] as f64 * bins[1] as f64,
            format!(
                "fewer bins: {} × {} states × {actions} actions exceed the {MAX_STATE_ACTION_PAIRS} state-action pairs \
                 a table may have",
                bins[0], bins[1]
            ),
        ));
    }
    Ok(())
}

/// A user's task, runnable by the sweep machinery: its declaration and its
/// builder. Register it with [`Registry::register`](super::Registry::register).
///
/// The settings it declares live in `[environment]` (their paths must start
/// with `environment.`); its cells are keyed by `kind` and those settings
/// that a cell sets, so adding a setting later (with a default) keeps the
/// numbers of existing experiment files.
pub trait CustomEnvironment: Environment + Clone + Send + Sync + 'static {
    /// Its declaration: name, settings, horizon, goals.
    const DECL: EnvironmentDecl;

    /// Builds the task from a cell's settings.
    ///
    /// # Errors
    /// A setting out of its range or a combination that cannot work.
    fn build(lookup: &dyn Lookup) -> Result<Self, SettingError>;
}

/// The registry entry of a [`CustomEnvironment`]: its declaration and its
/// runner, monomorphised for the task when it was registered.
#[derive(Debug)]
pub struct CustomEntry {
    /// The task's declaration.
    pub decl: &'static EnvironmentDecl,
    /// Builds the task and runs one chunk of a cell on it (the cell's
    /// policy and control dispatched statically inside).
    pub(super) run: ChunkRunner,
    /// Builds the task alone, to check a cell's settings.
    pub(super) check: fn(&Values) -> Result<(usize, usize), SettingError>,
}

/// A user's task with the values a cell sets.
#[derive(Debug, Clone)]
pub struct CustomSpec {
    /// The task's registry entry.
    pub entry: &'static CustomEntry,
    /// The declared settings the cell sets, in declaration order.
    pub values: Values,
}

impl PartialEq for CustomSpec {
    fn eq(&self, other: &Self) -> bool {
        std::ptr::eq(self.entry, other.entry) && self.values == other.values
    }
}

impl Serialize for CustomSpec {
    /// `{"kind": name, <setting name>: value, …}`: only the settings the
    /// cell sets, so a key does not change when the task gains a setting.
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut map = serializer.serialize_map(None)?;
        map.serialize_entry("kind", self.entry.decl.name)?;
        for (path, value) in self.values.iter() {
            let name = path.rsplit('.').next().unwrap_or(path);
            match value {
                SettingValue::Text(t) => map.serialize_entry(name, t)?,
                SettingValue::Number(x) => map.serialize_entry(name, x)?,
                SettingValue::Integer(i) => map.serialize_entry(name, i)?,
                SettingValue::Bool(b) => map.serialize_entry(name, b)?,
                SettingValue::Integers(v) => map.serialize_entry(name, v)?,
                SettingValue::Numbers(v) => map.serialize_entry(name, v)?,
                SettingValue::Texts(v) => map.serialize_entry(name, v)?,
            }
        }
        map.end()
    }
}
