//! A cell's fully resolved settings: everything one group of runs needs.

use serde::{Deserialize, Serialize};

use crate::agent::QLambdaParams;
use crate::control::RecParams;
use crate::env::{MountainCar, TwoGoalMountainCar, TwoGoalSettings, TwoGoalSettingsError};
use crate::error::{ParameterError, Range};
use crate::policy::{MaxBoltzmann, ParameterScale};

/// Which task, with its settings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum EnvironmentSpec {
    /// The crawling robot (SPEC §4).
    Crawler {
        /// Standard deviation of the Gaussian reward noise (the paper: 1).
        reward_noise_sd: f64,
    },
    /// Gymnasium's MountainCar-v0 on a position × velocity grid.
    MountainCar {
        /// Grid bins of position and velocity (default 20 × 20, ours).
        bins: [usize; 2],
    },
    /// The two-goal mountain car (SPEC §4, our reconstruction) on a grid.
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

    /// Checks the settings.
    pub fn validated(self) -> Result<Self, ParameterError> {
        match &self {
            EnvironmentSpec::Crawler { reward_noise_sd } => {
                Range::NonNegative.check("reward_noise_sd", *reward_noise_sd)?;
            }
            EnvironmentSpec::MountainCar { bins } => check_bins(bins)?,
            EnvironmentSpec::TwoGoalMountainCar { bins, settings } => {
                check_bins(bins)?;
                settings.validate().map_err(|e| match e {
                    TwoGoalSettingsError::Parameter(p) => p,
                    TwoGoalSettingsError::NoActions => ParameterError {
                        name: "accelerations",
                        value: 0.0,
                        allowed: "at least one acceleration".into(),
                    },
                })?;
            }
        }
        Ok(self)
    }
}

fn check_bins(bins: &[usize; 2]) -> Result<(), ParameterError> {
    for &b in bins {
        if b == 0 {
            return Err(ParameterError { name: "bins", value: 0.0, allowed: "at least 1 bin per dimension".into() });
        }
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

    /// Which values a fixed parameter may take: ε ∈ [0,1], τ and φ > 0.
    pub(crate) fn value_range(self) -> Range {
        match self.scale() {
            ParameterScale::Linear => Range::Closed(0.0, 1.0),
            ParameterScale::Log => Range::Positive,
        }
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
    /// Checks every setting, naming the first that is out of range.
    pub fn validated(self) -> Result<Self, ParameterError> {
        let environment = self.environment.validated()?;
        let agent = self.agent.validated()?;
        Range::Positive.check("boltzmann_temperature", self.policy.boltzmann_temperature)?;
        match self.control {
            ControlSpec::Fixed { value } => {
                self.policy.kind.value_range().check("value", value)?;
            }
            ControlSpec::RecLocal(rec) | ControlSpec::RecGlobal(rec) => {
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
        let canonical = serde_json::to_vec(self).expect("a CellSpec always serialises");
        canonical
            .iter()
            .fold(0xcbf2_9ce4_8422_2325, |hash, &byte| (hash ^ u64::from(byte)).wrapping_mul(0x0000_0100_0000_01b3))
    }
}
