//! A run's length: steps or episodes, the learning curve's bins, and their
//! settings.

use serde::{Deserialize, Serialize};

use super::record::bin_count;
use crate::error::ParameterError;
use crate::settings::{Setting, SettingError, SettingType};

/// `run.steps` (continuing tasks).
pub const RUN_STEPS: Setting = Setting {
    path: "run.steps",
    ty: SettingType::Count,
    sweepable: false,
    default: "required for continuing tasks",
    doc: "Steps per run of a continuing task (crawler); at most 10^12: a run is never split, and 10^12 steps take about 9 hours on one core.",
    read_by: "only continuing tasks (the crawler) run for steps; episodic tasks use run.episodes",
};
/// `run.episodes` (episodic tasks).
pub const RUN_EPISODES: Setting = Setting {
    path: "run.episodes",
    ty: SettingType::Count,
    sweepable: false,
    default: "required for episodic tasks",
    doc: "Episodes per run of an episodic task (all but the crawler); episodes × max_episode_steps ≤ 10^12 (as run.steps).",
    read_by: "only episodic tasks (all but the crawler) have episodes",
};
/// `run.max_episode_steps` (episodic tasks).
pub const MAX_EPISODE_STEPS: Setting = Setting {
    path: "run.max_episode_steps",
    ty: SettingType::Count,
    sweepable: false,
    default: "200 (mountain-car, taxi; Gymnasium) / 100, 200 on the 8x8 map (frozen-lake, Gymnasium) / 1000 (two-goal, ours) / 500 (cliff-walking, ours)",
    doc: "Step limit of an episode: a truncation, which still bootstraps; episodes × max_episode_steps ≤ 10^12.",
    read_by: "only episodic tasks (all but the crawler) have episodes",
};
/// `run.curve_bin`.
pub const CURVE_BIN: Setting = Setting {
    path: "run.curve_bin",
    ty: SettingType::Count,
    sweepable: false,
    default: "100 steps / 1 episode",
    doc: "Learning-curve bin width.",
    read_by: "",
};

/// The run-length settings of a cell, after the experiment's own `run.runs`
/// and `run.seed` in the reference.
pub const HORIZON_SETTINGS: [&Setting; 4] = [&RUN_STEPS, &RUN_EPISODES, &MAX_EPISODE_STEPS, &CURVE_BIN];

/// The most learning-curve points a run may record (steps or episodes over
/// `curve_bin`): every point is kept for every run being computed.
pub const MAX_CURVE_POINTS: u64 = 1_000_000;

/// The most agent steps one run may take (`run.steps`, or `run.episodes` ×
/// `run.max_episode_steps`). A run is the unit of work that is never split
/// (not across threads, chunks or shards), and the progress a front end
/// shows counts finished runs; at the fastest rate measured
/// (docs/PERFORMANCE.md: about 3·10⁷ steps a second on one core), 10¹² steps
/// take about 9 hours, so a longer run would show no progress for a day or
/// more, or never finish. It also keeps a cell's step count (runs ×
/// steps; the experiment reader allows at most 10⁶ runs) far inside a `u64`.
pub const MAX_RUN_STEPS: u64 = 1_000_000_000_000;

/// Why [`MAX_RUN_STEPS`], for messages.
const MAX_RUN_STEPS_WHY: &str = "a run is never split, and one of 10^12 steps takes about 9 hours on one core";

/// How long a run is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Horizon {
    /// A continuing task: this many steps.
    Steps {
        /// Steps per run.
        steps: u64,
    },
    /// An episodic task: this many episodes of at most `max_steps` steps.
    Episodes {
        /// Episodes per run.
        episodes: u64,
        /// Step limit of an episode (a truncation, not a terminal state).
        max_steps: u64,
    },
}

impl Horizon {
    /// The number of learning-curve bins of a run of bin width `curve_bin`.
    pub(super) fn bins(self, curve_bin: u64) -> usize {
        match self {
            Horizon::Steps { steps } => bin_count(steps, curve_bin),
            Horizon::Episodes { episodes, .. } => bin_count(episodes, curve_bin),
        }
    }

    /// Checks the run's length with learning-curve bins of `curve_bin`:
    /// counts ≥ 1, at most [`MAX_RUN_STEPS`] steps a run (an episodic run
    /// may take every episode to its step limit), and at most
    /// [`MAX_CURVE_POINTS`] points.
    pub(super) fn validated(self, curve_bin: u64) -> Result<Self, SettingError> {
        let positive = |setting: &'static Setting, v: u64| {
            let name = setting.name();
            if v == 0 {
                Err(SettingError::invalid(setting, ParameterError { name, value: 0.0, allowed: format!("{name} ≥ 1") }))
            } else {
                Ok(v)
            }
        };
        match self {
            Horizon::Steps { steps } => positive(&RUN_STEPS, steps)?,
            Horizon::Episodes { episodes, max_steps } => {
                positive(&RUN_EPISODES, episodes)?;
                positive(&MAX_EPISODE_STEPS, max_steps)?
            }
        };
        positive(&CURVE_BIN, curve_bin)?;
        let too_long = |setting: &'static Setting, value: u64, most: u64, why: String| {
            let name = setting.name();
            Err(SettingError::invalid(
                setting,
                ParameterError { name, value: value as f64, allowed: format!("{name} ≤ {most}{why}") },
            ))
        };
        match self {
            Horizon::Steps { steps } if steps > MAX_RUN_STEPS => {
                return too_long(&RUN_STEPS, steps, MAX_RUN_STEPS, format!(" ({MAX_RUN_STEPS_WHY})"));
            }
            Horizon::Episodes { episodes, .. } if episodes > MAX_RUN_STEPS => {
                return too_long(&RUN_EPISODES, episodes, MAX_RUN_STEPS, format!(" ({MAX_RUN_STEPS_WHY})"));
            }
            Horizon::Episodes { episodes, max_steps } if episodes.saturating_mul(max_steps) > MAX_RUN_STEPS => {
                let most = MAX_RUN_STEPS / episodes;
                let why = format!(
                    ", so that the {episodes} episodes of a run take at most {MAX_RUN_STEPS} steps ({MAX_RUN_STEPS_WHY})"
                );
                return too_long(&MAX_EPISODE_STEPS, max_steps, most, why);
            }
            _ => {}
        }
        let (length, unit) = match self {
            Horizon::Steps { steps } => (steps, "steps"),
            Horizon::Episodes { episodes, .. } => (episodes, "episodes"),
        };
        if length.div_ceil(curve_bin) > MAX_CURVE_POINTS {
            let least = length.div_ceil(MAX_CURVE_POINTS);
            return Err(SettingError::invalid(
                &CURVE_BIN,
                ParameterError {
                    name: CURVE_BIN.name(),
                    value: curve_bin as f64,
                    allowed: format!(
                        "curve_bin ≥ {least}, so that the {length} {unit} make at most {MAX_CURVE_POINTS} curve points"
                    ),
                },
            ));
        }
        Ok(self)
    }
}
