//! The policy registry: every action-selection policy, declared once.
//!
//! A policy is one [`PolicyKind`] variant: its declaration
//! ([`PolicyKind::decl`]: name, parameter, scale, settings) and its arm in
//! [`with_learner`](super::with_learner), which builds it as its own type.

use serde::{Deserialize, Serialize};

use crate::error::{ParameterError, Range};
use crate::policy::{MaxBoltzmann, ParameterScale};
use crate::settings::{Lookup, Setting, SettingType};

/// `exploration.policy`.
pub const EXPLORATION_POLICY: Setting = Setting {
    path: "exploration.policy",
    ty: SettingType::Choice(&PolicyKind::NAMES),
    sweepable: true,
    default: "required",
    doc: "Action-selection policy (docs/MODEL.md §2).",
    read_by: "",
};

/// `exploration.boltzmann_temperature` (mbe, vdbe-softmax).
pub const BOLTZMANN_TEMPERATURE: Setting = Setting {
    path: "exploration.boltzmann_temperature",
    ty: SettingType::Number,
    sweepable: true,
    default: "1.0 (paper for VDBE; ours for MBE)",
    doc: "Temperature of the exploring Boltzmann actions of mbe and vdbe-softmax over values scaled to [−1, 1].",
    read_by: "",
};

/// What a policy is, for the rest of the system.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PolicyDecl {
    /// The name in experiment files and outputs.
    pub name: &'static str,
    /// The symbol of its exploration parameter: ε, τ or φ.
    pub symbol: &'static str,
    /// How REC's θ maps to the parameter.
    pub scale: ParameterScale,
    /// The settings it reads besides the exploration parameter.
    pub settings: &'static [&'static Setting],
    /// Its own section of REC's θ-space settings, `[rec.<name>]`:
    /// `theta_min`, `theta_max`, `mu_init`, each overriding `[rec]`'s for
    /// this policy's cells.
    pub rec_settings: [&'static Setting; 3],
}

/// The θ-space REC settings that a policy's own section overrides
/// (`[rec.softmax] theta_max = 2`): their paths are `rec.<policy>.<name>`.
macro_rules! policy_rec_settings {
    ($policy:literal) => {
        [
            $crate::settings::Setting {
                path: concat!("rec.", $policy, ".theta_min"),
                ty: $crate::settings::SettingType::Number,
                sweepable: true,
                default: "rec.theta_min",
                doc: concat!($policy, ": rec.theta_min for this policy's cells (a mixed sweep's bounds per policy)."),
                read_by: concat!(
                    "it is read only by cells with policy = \"",
                    $policy,
                    "\" under rec-local or rec-global"
                ),
            },
            $crate::settings::Setting {
                path: concat!("rec.", $policy, ".theta_max"),
                ty: $crate::settings::SettingType::Number,
                sweepable: true,
                default: "rec.theta_max",
                doc: concat!($policy, ": rec.theta_max for this policy's cells."),
                read_by: concat!(
                    "it is read only by cells with policy = \"",
                    $policy,
                    "\" under rec-local or rec-global"
                ),
            },
            $crate::settings::Setting {
                path: concat!("rec.", $policy, ".mu_init"),
                ty: $crate::settings::SettingType::Number,
                sweepable: true,
                default: "rec.mu_init",
                doc: concat!($policy, ": rec.mu_init for this policy's cells."),
                read_by: concat!(
                    "it is read only by cells with policy = \"",
                    $policy,
                    "\" under rec-local or rec-global"
                ),
            },
        ]
    };
}

const EGREEDY_REC: [Setting; 3] = policy_rec_settings!("egreedy");
const SOFTMAX_REC: [Setting; 3] = policy_rec_settings!("softmax");
const MBE_REC: [Setting; 3] = policy_rec_settings!("mbe");
const VDBE_SOFTMAX_REC: [Setting; 3] = policy_rec_settings!("vdbe-softmax");

const EGREEDY: PolicyDecl = PolicyDecl {
    name: "egreedy",
    symbol: "ε",
    scale: ParameterScale::Linear,
    settings: &[],
    rec_settings: [&EGREEDY_REC[0], &EGREEDY_REC[1], &EGREEDY_REC[2]],
};
const SOFTMAX: PolicyDecl = PolicyDecl {
    name: "softmax",
    symbol: "τ",
    scale: ParameterScale::Log,
    settings: &[],
    rec_settings: [&SOFTMAX_REC[0], &SOFTMAX_REC[1], &SOFTMAX_REC[2]],
};
const MBE: PolicyDecl = PolicyDecl {
    name: "mbe",
    symbol: "ε",
    scale: ParameterScale::Linear,
    settings: &[&BOLTZMANN_TEMPERATURE],
    rec_settings: [&MBE_REC[0], &MBE_REC[1], &MBE_REC[2]],
};
const VDBE_SOFTMAX: PolicyDecl = PolicyDecl {
    name: "vdbe-softmax",
    symbol: "φ",
    scale: ParameterScale::Log,
    settings: &[&BOLTZMANN_TEMPERATURE],
    rec_settings: [&VDBE_SOFTMAX_REC[0], &VDBE_SOFTMAX_REC[1], &VDBE_SOFTMAX_REC[2]],
};

/// The policies of the paper's Section 3.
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
    /// Every policy, in the paper's order.
    pub const ALL: [PolicyKind; 4] = [Self::Egreedy, Self::Softmax, Self::Mbe, Self::VdbeSoftmax];

    /// Their names.
    pub const NAMES: [&'static str; 4] = [EGREEDY.name, SOFTMAX.name, MBE.name, VDBE_SOFTMAX.name];

    /// The policy's declaration.
    pub const fn decl(self) -> &'static PolicyDecl {
        match self {
            PolicyKind::Egreedy => &EGREEDY,
            PolicyKind::Softmax => &SOFTMAX,
            PolicyKind::Mbe => &MBE,
            PolicyKind::VdbeSoftmax => &VDBE_SOFTMAX,
        }
    }

    /// The name used in configuration files and outputs.
    pub fn name(self) -> &'static str {
        self.decl().name
    }

    /// How REC's θ maps to the policy's parameter.
    pub fn scale(self) -> ParameterScale {
        self.decl().scale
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
        self.decl().symbol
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
    pub(super) fn explain(self, mut e: ParameterError, what: &str) -> ParameterError {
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

    /// Reads `kind`'s settings from a cell (defaults for those unset).
    pub fn build(kind: PolicyKind, lookup: &dyn Lookup) -> Self {
        let spec = Self::new(kind);
        // Read for every policy, as since the first release: it is part of
        // every cell's key, so reading it only for mbe and vdbe-softmax would
        // change the numbers of existing files that set it.
        Self { boltzmann_temperature: lookup.number_or(&BOLTZMANN_TEMPERATURE, spec.boltzmann_temperature), ..spec }
    }
}
