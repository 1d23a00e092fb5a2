//! A cell's fully resolved settings: everything one group of runs needs.

use serde::{Deserialize, Serialize};

use crate::agent::QLambdaParams;
use crate::control::RecParams;
use crate::env::{ContinuousEnvironment, MountainCar, TwoGoalMountainCar, TwoGoalSettings, TwoGoalSettingsError};
use crate::error::{ParameterError, Range};
use crate::policy::{MaxBoltzmann, ParameterScale};

/// The largest reward scale a validated cell may have: `|step_reward|`,
/// `|left_goal_reward|`, `|right_goal_reward|` and `reward_noise_sd` are at
/// most this. Returns, action values, REC's `ρ − ρ̄` and the variances of the
/// results over runs then stay hundreds of orders of magnitude inside f64's
/// range (about 1.8e308), however long the runs; rewards near 1e154 already
/// overflow a variance.
pub const MAX_REWARD_SCALE: f64 = 1e100;

/// The most learning-curve points a run may record (steps or episodes over
/// `curve_bin`): every point is kept for every run being computed.
pub const MAX_CURVE_POINTS: u64 = 1_000_000;

/// The most state-action pairs a tabular task may have: the trace list
/// indexes them with 32 bits.
pub const MAX_STATE_ACTION_PAIRS: u64 = u32::MAX as u64 - 1;

/// Checks that a reward setting is at most [`MAX_REWARD_SCALE`] in magnitude
/// (and not negative, if `signed` is false).
fn check_reward_scale(name: &'static str, value: f64, signed: bool) -> Result<(), ParameterError> {
    let low = if signed { "-1e100" } else { "0" };
    if value.abs() <= MAX_REWARD_SCALE && (signed || value >= 0.0) {
        return Ok(());
    }
    Err(ParameterError {
        name,
        value,
        allowed: format!("{low} ≤ {name} ≤ 1e100 (larger rewards can overflow returns and their variances)"),
    })
}

/// Which task, with its settings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum EnvironmentSpec {
    /// The crawling robot (MODEL.md §4).
    Crawler {
        /// Standard deviation of the Gaussian reward noise (the paper: 1).
        reward_noise_sd: f64,
    },
    /// Gymnasium's MountainCar-v0 on a position × velocity grid.
    MountainCar {
        /// Grid bins of position and velocity (default 20 × 20, ours).
        bins: [usize; 2],
    },
    /// The two-goal mountain car (MODEL.md §4, our reconstruction) on a grid.
    TwoGoalMountainCar {
        /// Grid bins of position and velocity (default 20 × 20, ours).
        bins: [usize; 2],
        /// The task's numbers.
        settings: TwoGoalSettings,
    },
}

impl EnvironmentSpec {
    /// The `kind` name used in configuration files and outputs.
    pub fn kind(&self) -> &'static str {
        match self {
            EnvironmentSpec::Crawler { .. } => "crawler",
            EnvironmentSpec::MountainCar { .. } => "mountain-car",
            EnvironmentSpec::TwoGoalMountainCar { .. } => "two-goal-mountain-car",
        }
    }

    /// The episode step limit of the task when the experiment sets none:
    /// 200 for the classic car (Gymnasium), 1000 for two goals (ours);
    /// `None` for the continuing robot.
    pub fn default_max_episode_steps(&self) -> Option<u64> {
        match self {
            EnvironmentSpec::Crawler { .. } => None,
            EnvironmentSpec::MountainCar { .. } => Some(MountainCar::DEFAULT_MAX_STEPS),
            EnvironmentSpec::TwoGoalMountainCar { .. } => Some(TwoGoalMountainCar::DEFAULT_MAX_STEPS),
        }
    }

    /// Checks the settings: the task's own ([`TwoGoalSettings::validate`]),
    /// rewards of at most [`MAX_REWARD_SCALE`], and a grid of at most
    /// [`MAX_STATE_ACTION_PAIRS`] state-action pairs.
    pub fn validated(self) -> Result<Self, ParameterError> {
        match &self {
            EnvironmentSpec::Crawler { reward_noise_sd } => {
                check_reward_scale("reward_noise_sd", *reward_noise_sd, false)?;
            }
            EnvironmentSpec::MountainCar { bins } => check_bins(bins, MountainCar::new().num_actions())?,
            EnvironmentSpec::TwoGoalMountainCar { bins, settings } => {
                settings.validate().map_err(|e| match e {
                    TwoGoalSettingsError::Parameter(p) => p,
                    TwoGoalSettingsError::NoActions => ParameterError {
                        name: "accelerations",
                        value: 0.0,
                        allowed: "at least one acceleration".into(),
                    },
                })?;
                check_reward_scale("step_reward", settings.step_reward, true)?;
                check_reward_scale("left_goal_reward", settings.left_goal_reward, true)?;
                check_reward_scale("right_goal_reward", settings.right_goal_reward, true)?;
                check_bins(bins, settings.accelerations.len())?;
            }
        }
        Ok(self)
    }
}

/// At least one bin per dimension, and a table the trace list can index.
fn check_bins(bins: &[usize; 2], actions: usize) -> Result<(), ParameterError> {
    for &b in bins {
        if b == 0 {
            return Err(ParameterError { name: "bins", value: 0.0, allowed: "at least 1 bin per dimension".into() });
        }
    }
    let pairs = (bins[0] as u64).checked_mul(bins[1] as u64).and_then(|states| states.checked_mul(actions as u64));
    if pairs.is_none_or(|p| p > MAX_STATE_ACTION_PAIRS) {
        return Err(ParameterError {
            name: "bins",
            value: bins[0] as f64 * bins[1] as f64,
            allowed: format!(
                "fewer bins: {} × {} states × {actions} actions exceed the {MAX_STATE_ACTION_PAIRS} state-action pairs \
                 a table may have",
                bins[0], bins[1]
            ),
        });
    }
    Ok(())
}

/// The four policies of Section 3.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum PolicyKind {
    /// ε-Greedy (Eq. 4), parameter ε.
    Egreedy,
    /// Softmax (Eq. 5), parameter τ.
    Softmax,
    /// Max-Boltzmann, parameter ε.
    Mbe,
    /// VDBE-Softmax (Eq. 6-7), parameter φ.
    VdbeSoftmax,
}

impl PolicyKind {
    /// All four, in the paper's order.
    pub const ALL: [PolicyKind; 4] = [Self::Egreedy, Self::Softmax, Self::Mbe, Self::VdbeSoftmax];

    /// The name used in configuration files and outputs.
    pub fn name(self) -> &'static str {
        match self {
            PolicyKind::Egreedy => "egreedy",
            PolicyKind::Softmax => "softmax",
            PolicyKind::Mbe => "mbe",
            PolicyKind::VdbeSoftmax => "vdbe-softmax",
        }
    }

    /// How REC's θ maps to the policy's parameter.
    pub fn scale(self) -> ParameterScale {
        match self {
            PolicyKind::Egreedy | PolicyKind::Mbe => ParameterScale::Linear,
            PolicyKind::Softmax | PolicyKind::VdbeSoftmax => ParameterScale::Log,
        }
    }

    /// The policy named `name` in configuration files and outputs, if any.
    ///
    /// ```
    /// use rec_lambda::experiment::PolicyKind;
    /// assert_eq!(PolicyKind::from_name("vdbe-softmax"), Some(PolicyKind::VdbeSoftmax));
    /// assert_eq!(PolicyKind::from_name("greedy"), None);
    /// ```
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|k| k.name() == name)
    }

    /// The symbol of the explored parameter: ε, τ or φ.
    pub fn parameter_symbol(self) -> &'static str {
        match self {
            PolicyKind::Egreedy | PolicyKind::Mbe => "ε",
            PolicyKind::Softmax => "τ",
            PolicyKind::VdbeSoftmax => "φ",
        }
    }

    /// Which values a fixed parameter may take: ε ∈ [0,1], τ and φ > 0.
    pub(crate) fn value_range(self) -> Range {
        match self.scale() {
            ParameterScale::Linear => Range::Closed(0.0, 1.0),
            ParameterScale::Log => Range::Positive,
        }
    }

    /// Which θ REC may draw, so that its value is one `value_range` allows:
    /// ε = θ ∈ [0, 1]; τ, φ = e^θ with |θ| ≤ 700, so e^θ is a positive,
    /// finite number (e^±700 ≈ 1e±304).
    pub(crate) fn theta_range(self) -> Range {
        match self.scale() {
            ParameterScale::Linear => Range::Closed(0.0, 1.0),
            ParameterScale::Log => Range::Closed(-700.0, 700.0),
        }
    }

    /// `e`, with what the parameter is for this policy added to its allowed
    /// range: "(the ε of egreedy)", "(θ is the log of the τ of softmax)".
    fn explain(self, mut e: ParameterError, what: &str) -> ParameterError {
        e.allowed = format!("{} ({what} {} of {})", e.allowed, self.parameter_symbol(), self.name());
        e
    }
}

/// A policy and its settings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PolicySpec {
    /// Which policy.
    pub kind: PolicyKind,
    /// Temperature of MBE's and VDBE-Softmax's exploring Boltzmann actions
    /// over values scaled to [−1, 1] (default 1: the paper for VDBE, our
    /// choice for MBE).
    pub boltzmann_temperature: f64,
}

impl PolicySpec {
    /// `kind` with the default Boltzmann temperature.
    pub fn new(kind: PolicyKind) -> Self {
        Self { kind, boltzmann_temperature: MaxBoltzmann::DEFAULT_TEMPERATURE }
    }
}

/// Who sets the exploration parameter.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "control", rename_all = "kebab-case")]
pub enum ControlSpec {
    /// A constant, in value space (ε, τ or φ).
    Fixed {
        /// The constant.
        value: f64,
    },
    /// REC's local variant.
    RecLocal(RecParams),
    /// REC's global variant.
    RecGlobal(RecParams),
}

impl ControlSpec {
    /// The name used in configuration files and outputs.
    pub fn name(&self) -> &'static str {
        match self {
            ControlSpec::Fixed { .. } => "fixed",
            ControlSpec::RecLocal(_) => "rec-local",
            ControlSpec::RecGlobal(_) => "rec-global",
        }
    }
}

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

/// Everything one cell of an experiment needs: its runs differ only in their
/// random streams.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CellSpec {
    /// The task.
    pub environment: EnvironmentSpec,
    /// Q(λ)'s parameters.
    pub agent: QLambdaParams,
    /// The policy.
    pub policy: PolicySpec,
    /// The exploration control.
    pub control: ControlSpec,
    /// Length of a run.
    pub horizon: Horizon,
    /// Learning-curve bin width: steps (continuing) or episodes (episodic).
    pub curve_bin: u64,
}

impl CellSpec {
    /// Checks every setting, naming the first that is out of range: those of
    /// the parts, a fixed value in its policy's range (ε ∈ [0, 1], τ and
    /// φ > 0), REC's θ bounds in it too (ε ∈ [0, 1]; |log τ|, |log φ| ≤ 700),
    /// counts ≥ 1, and at most [`MAX_CURVE_POINTS`] learning-curve points.
    pub fn validated(self) -> Result<Self, ParameterError> {
        let environment = self.environment.validated()?;
        let agent = self.agent.validated()?;
        Range::Positive.check("boltzmann_temperature", self.policy.boltzmann_temperature)?;
        let kind = self.policy.kind;
        match self.control {
            ControlSpec::Fixed { value } => {
                kind.value_range().check("value", value).map_err(|e| kind.explain(e, "the"))?;
            }
            ControlSpec::RecLocal(rec) | ControlSpec::RecGlobal(rec) => {
                let what = match kind.scale() {
                    ParameterScale::Linear => "θ is the",
                    ParameterScale::Log => "θ is the log of the",
                };
                let theta = kind.theta_range();
                theta.check("theta_min", rec.bounds.theta_min).map_err(|e| kind.explain(e, what))?;
                theta.check("theta_max", rec.bounds.theta_max).map_err(|e| kind.explain(e, what))?;
                rec.validated()?;
            }
        }
        let positive = |name, v: u64| {
            if v == 0 { Err(ParameterError { name, value: 0.0, allowed: format!("{name} ≥ 1") }) } else { Ok(v) }
        };
        match self.horizon {
            Horizon::Steps { steps } => positive("steps", steps)?,
            Horizon::Episodes { episodes, max_steps } => {
                positive("episodes", episodes)?;
                positive("max_episode_steps", max_steps)?
            }
        };
        positive("curve_bin", self.curve_bin)?;
        let (length, unit) = match self.horizon {
            Horizon::Steps { steps } => (steps, "steps"),
            Horizon::Episodes { episodes, .. } => (episodes, "episodes"),
        };
        if length.div_ceil(self.curve_bin) > MAX_CURVE_POINTS {
            let least = length.div_ceil(MAX_CURVE_POINTS);
            return Err(ParameterError {
                name: "curve_bin",
                value: self.curve_bin as f64,
                allowed: format!(
                    "curve_bin ≥ {least}, so that the {length} {unit} make at most {MAX_CURVE_POINTS} curve points"
                ),
            });
        }
        Ok(Self { environment, agent, ..self })
    }

    /// Agent steps in one run (an upper bound for episodic tasks).
    pub fn steps_per_run(&self) -> u64 {
        match self.horizon {
            Horizon::Steps { steps } => steps,
            Horizon::Episodes { episodes, max_steps } => episodes.saturating_mul(max_steps),
        }
    }

    /// A key that identifies the cell by its settings alone (FNV-1a over the
    /// canonical JSON of the spec). Runs are seeded from it, so a cell gives
    /// the same numbers in any sweep that contains it, in any position.
    pub fn key(&self) -> u64 {
        super::fnv1a(&serde_json::to_vec(self).expect("a CellSpec always serialises"))
    }
}
