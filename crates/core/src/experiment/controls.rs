//! The control registry: who sets the exploration parameter, declared once.
//!
//! A control is one [`ControlKind`] variant: its declaration
//! ([`ControlKind::decl`]: name, settings, whether it needs episodes), its
//! builder ([`ControlSpec::build`]) and its arm in
//! [`with_learner`](super::with_learner).

use serde::{Deserialize, Serialize};

use super::policies::PolicyKind;
use crate::control::RecParams;
use crate::settings::{Lookup, Setting, SettingError, SettingType};

/// `exploration.control`.
pub const EXPLORATION_CONTROL: Setting = Setting {
    path: "exploration.control",
    ty: SettingType::Choice(&ControlKind::NAMES),
    sweepable: true,
    default: "required",
    doc: "Who sets the exploration parameter (docs/MODEL.md §3).",
    read_by: "",
};

/// `exploration.value` (fixed).
pub const EXPLORATION_VALUE: Setting = Setting {
    path: "exploration.value",
    ty: SettingType::Number,
    sweepable: true,
    default: "required with fixed",
    doc: "fixed: ε (egreedy, mbe) in [0,1], or τ (softmax) / φ (vdbe-softmax) > 0.",
    read_by: "it is read only with control = \"fixed\"",
};

const fn rec_setting(path: &'static str, default: &'static str, doc: &'static str) -> Setting {
    Setting {
        path,
        ty: SettingType::Number,
        sweepable: true,
        default,
        doc,
        read_by: "it is read only with control = \"rec-local\" or \"rec-global\"",
    }
}

/// REC's settings (rec-local, rec-global), in the order of the reference.
pub const REC_SETTINGS: [Setting; 7] = [
    rec_setting("rec.step_size", "agent.alpha", "REC step size α in Eq. 9-12 (α_R = α·σ²)."),
    rec_setting("rec.theta_min", "0 (ε, paper) / −5 (log τ, φ; ours)", "Lower bound of θ and μ."),
    rec_setting("rec.theta_max", "1 (ε, paper) / 5 (log τ, φ; ours)", "Upper bound of θ and μ."),
    rec_setting("rec.mu_init", "0.5 (ε) / 0 (log τ, φ); ours", "Initial μ, in θ space."),
    rec_setting("rec.sigma_init", "0.5 (ours)", "Initial σ."),
    rec_setting("rec.sigma_min", "0.001 (paper)", "Lower bound of σ."),
    rec_setting("rec.sigma_max", "5 (paper)", "Upper bound of σ."),
];

/// The θ-space REC settings that a policy's own section overrides
/// (`[rec.softmax] theta_max = 2`): their paths are `rec.<policy>.<name>`.
#[macro_export]
#[doc(hidden)]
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

/// What a control is, for the rest of the system.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ControlDecl {
    /// The name in experiment files and outputs.
    pub name: &'static str,
    /// The settings it reads.
    pub settings: &'static [&'static Setting],
    /// Whether it learns from episode returns, so a continuing task (one
    /// endless episode) cannot use it.
    pub needs_episodes: bool,
}

const REC: [&Setting; 7] = [
    &REC_SETTINGS[0],
    &REC_SETTINGS[1],
    &REC_SETTINGS[2],
    &REC_SETTINGS[3],
    &REC_SETTINGS[4],
    &REC_SETTINGS[5],
    &REC_SETTINGS[6],
];
const FIXED: ControlDecl = ControlDecl { name: "fixed", settings: &[&EXPLORATION_VALUE], needs_episodes: false };
const REC_LOCAL: ControlDecl = ControlDecl { name: "rec-local", settings: &REC, needs_episodes: false };
const REC_GLOBAL: ControlDecl = ControlDecl { name: "rec-global", settings: &REC, needs_episodes: true };

/// The exploration controls.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ControlKind {
    /// A constant parameter.
    Fixed,
    /// REC's local variant: a Gaussian per state, updated every step (Eq. 8-12).
    RecLocal,
    /// REC's global variant: one Gaussian, updated every episode (Eq. 13).
    RecGlobal,
}

impl ControlKind {
    /// All three.
    pub const ALL: [ControlKind; 3] = [Self::Fixed, Self::RecLocal, Self::RecGlobal];

    /// Their names.
    pub const NAMES: [&'static str; 3] = [FIXED.name, REC_LOCAL.name, REC_GLOBAL.name];

    /// The control's declaration.
    pub const fn decl(self) -> &'static ControlDecl {
        match self {
            ControlKind::Fixed => &FIXED,
            ControlKind::RecLocal => &REC_LOCAL,
            ControlKind::RecGlobal => &REC_GLOBAL,
        }
    }

    /// The control named `name`, if any.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|k| k.decl().name == name)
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
    /// Which control.
    pub fn kind(&self) -> ControlKind {
        match self {
            ControlSpec::Fixed { .. } => ControlKind::Fixed,
            ControlSpec::RecLocal(_) => ControlKind::RecLocal,
            ControlSpec::RecGlobal(_) => ControlKind::RecGlobal,
        }
    }

    /// The name used in configuration files and outputs.
    pub fn name(&self) -> &'static str {
        self.kind().decl().name
    }

    /// Reads `kind`'s settings from a cell for `policy` (REC's defaults
    /// depend on the policy's scale, its step size on the agent's α).
    ///
    /// # Errors
    /// [`SettingError::Missing`] for a fixed control without its value.
    pub fn build(kind: ControlKind, policy: PolicyKind, alpha: f64, lookup: &dyn Lookup) -> Result<Self, SettingError> {
        let rec = || {
            let [step_size, theta_min, theta_max, mu_init, sigma_init, sigma_min, sigma_max] = &REC_SETTINGS;
            let defaults = RecParams::defaults(policy.scale(), lookup.number_or(step_size, alpha));
            // The policy's own section first, then [rec], then the default.
            let [own_theta_min, own_theta_max, own_mu_init] = policy.decl().rec_settings;
            let theta = |own: &'static Setting, shared: &'static Setting, default: f64| {
                lookup.number(own).unwrap_or_else(|| lookup.number_or(shared, default))
            };
            let mut rec = defaults;
            let b = &mut rec.bounds;
            b.theta_min = theta(own_theta_min, theta_min, defaults.bounds.theta_min);
            b.theta_max = theta(own_theta_max, theta_max, defaults.bounds.theta_max);
            b.sigma_min = lookup.number_or(sigma_min, defaults.bounds.sigma_min);
            b.sigma_max = lookup.number_or(sigma_max, defaults.bounds.sigma_max);
            rec.mu_init = theta(own_mu_init, mu_init, defaults.mu_init);
            rec.sigma_init = lookup.number_or(sigma_init, defaults.sigma_init);
            rec
        };
        Ok(match kind {
            ControlKind::Fixed => ControlSpec::Fixed { value: lookup.required_number(&EXPLORATION_VALUE)? },
            ControlKind::RecLocal => ControlSpec::RecLocal(rec()),
            ControlKind::RecGlobal => ControlSpec::RecGlobal(rec()),
        })
    }
}
