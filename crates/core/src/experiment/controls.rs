//! The control registry: who sets the exploration parameter, declared once.
//!
//! A control is one [`ControlKind`] variant: its declaration
//! ([`ControlKind::decl`]: name, settings, whether it needs episodes), its
//! builder ([`ControlSpec::build`]) and its arm in
//! [`with_learner`](super::with_learner).

use std::num::NonZeroU64;

use serde::{Deserialize, Serialize};

use super::policies::PolicyKind;
use crate::control::{Advantage, RecParams, Rho};
use crate::policy::ParameterScale;
use crate::settings::{Lookup, Setting, SettingError, SettingType, choice};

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
        read_by: "it is read only with control = \"rec-local\", \"rec-global\" or \"rec-segment\"",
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

/// `rec.advantage`: how every REC slot scales `ρ − ρ̄`.
pub const REC_ADVANTAGE: Setting = Setting {
    path: "rec.advantage",
    ty: SettingType::Choice(&Advantage::NAMES),
    sweepable: true,
    default: "raw (paper)",
    doc: "How REC scales the advantage ρ − ρ̄, in every slot: raw (Eq. 9-10) or normalized by its running \
          standard deviation and clipped (ours; docs/MODEL.md §7).",
    read_by: "it is read only by REC controls (of the exploration parameter, λ or α)",
};

/// `rec.advantage_clip`: the bound c of the normalized advantage.
pub const REC_ADVANTAGE_CLIP: Setting = Setting {
    path: "rec.advantage_clip",
    ty: SettingType::Number,
    sweepable: true,
    default: "3 (ours)",
    doc: "normalized: the bound c > 0 of |A| (docs/MODEL.md §7).",
    read_by: "it is read only with rec.advantage = \"normalized\"",
};

/// `rec.rho`: which ρ REC-local reinforces with.
pub const REC_RHO: Setting = Setting {
    path: "rec.rho",
    ty: SettingType::Choice(&Rho::NAMES),
    sweepable: true,
    default: "discounted (Algorithm 1 line 33)",
    doc: "rec-local's ρ: r + γ·max Q(s′) (discounted, Algorithm 1 line 33) or r + max Q(s′) (undiscounted, the \
          paper's Eq. 11).",
    read_by: "it is read only by rec-local controls (of the exploration parameter, λ or α)",
};

/// `rec.segment_steps`: the length of a rec-segment segment.
pub const REC_SEGMENT_STEPS: Setting = Setting {
    path: "rec.segment_steps",
    ty: SettingType::Count,
    sweepable: true,
    default: "100 (ours)",
    doc: "rec-segment: steps per segment; θ is drawn once per segment and reinforced with its mean reward.",
    read_by: "it is read only by rec-segment controls (of the exploration parameter, λ or α)",
};

/// The REC settings every slot shares (ours, docs/MODEL.md §7), in the
/// order of the reference.
pub const REC_SHARED_SETTINGS: [&Setting; 4] = [&REC_ADVANTAGE, &REC_ADVANTAGE_CLIP, &REC_RHO, &REC_SEGMENT_STEPS];

/// The default of `rec.advantage_clip`.
pub const DEFAULT_ADVANTAGE_CLIP: f64 = 3.0;
/// The default of `rec.segment_steps`.
pub const DEFAULT_SEGMENT_STEPS: NonZeroU64 = NonZeroU64::new(100).expect("100 > 0");

/// The settings a REC control of the exploration parameter reads: `[rec]`'s,
/// but for the θ bounds and μ₀ the policy's own section's (`[rec.softmax]`)
/// where a cell sets them.
#[derive(Debug, Clone, Copy)]
pub(super) struct RecSettings {
    /// `rec.theta_min` or `rec.<policy>.theta_min`.
    pub(super) theta_min: &'static Setting,
    /// `rec.theta_max` or `rec.<policy>.theta_max`.
    pub(super) theta_max: &'static Setting,
    /// `rec.mu_init` or `rec.<policy>.mu_init`.
    pub(super) mu_init: &'static Setting,
}

impl RecSettings {
    /// `[rec]`'s own, which a cell written out (no policy section) reads.
    pub(super) const SHARED: Self =
        Self { theta_min: &REC_SETTINGS[1], theta_max: &REC_SETTINGS[2], mu_init: &REC_SETTINGS[3] };

    /// The settings `policy`'s cells read in `lookup`: the policy's section
    /// where it sets a value, else `[rec]`.
    pub(super) fn read(policy: PolicyKind, lookup: &dyn Lookup) -> Self {
        let [theta_min, theta_max, mu_init] = policy.decl().rec_settings;
        let own_or_shared = |own: &'static Setting, shared| if lookup.get(own).is_some() { own } else { shared };
        Self {
            theta_min: own_or_shared(theta_min, Self::SHARED.theta_min),
            theta_max: own_or_shared(theta_max, Self::SHARED.theta_max),
            mu_init: own_or_shared(mu_init, Self::SHARED.mu_init),
        }
    }

    /// Every setting a REC control's [`RecParams`] are read from: these, the
    /// rest of [`REC_SETTINGS`] and [`REC_ADVANTAGE_CLIP`].
    fn all(&self) -> [&'static Setting; 8] {
        let [step_size, _, _, _, sigma_init, sigma_min, sigma_max] = &REC_SETTINGS;
        [step_size, self.theta_min, self.theta_max, self.mu_init, sigma_init, sigma_min, sigma_max, &REC_ADVANTAGE_CLIP]
    }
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
const REC_SEGMENT: ControlDecl = ControlDecl { name: "rec-segment", settings: &REC, needs_episodes: false };

/// The controls of a parameter slot (the exploration parameter, λ or α).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ControlKind {
    /// A constant parameter.
    Fixed,
    /// REC's local variant: a Gaussian per state, updated every step (Eq. 8-12).
    RecLocal,
    /// REC's global variant: one Gaussian, updated every episode (Eq. 13).
    RecGlobal,
    /// REC by segments (ours): one Gaussian, updated every `rec.segment_steps` steps.
    RecSegment,
}

impl ControlKind {
    /// Every control, in the order of the reference.
    pub const ALL: [ControlKind; 4] = [Self::Fixed, Self::RecLocal, Self::RecGlobal, Self::RecSegment];

    /// Their names.
    pub const NAMES: [&'static str; 4] = [FIXED.name, REC_LOCAL.name, REC_GLOBAL.name, REC_SEGMENT.name];

    /// The control's declaration.
    pub const fn decl(self) -> &'static ControlDecl {
        match self {
            ControlKind::Fixed => &FIXED,
            ControlKind::RecLocal => &REC_LOCAL,
            ControlKind::RecGlobal => &REC_GLOBAL,
            ControlKind::RecSegment => &REC_SEGMENT,
        }
    }

    /// The control named `name`, if any.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|k| k.decl().name == name)
    }
}

/// REC-segment's settings: REC's and the segment length.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SegmentParams {
    /// REC's settings.
    #[serde(flatten)]
    pub rec: RecParams,
    /// Steps per segment.
    pub segment_steps: NonZeroU64,
}

/// Who sets a parameter slot (the exploration parameter; λ or α).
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
    /// REC by segments.
    RecSegment(SegmentParams),
}

impl ControlSpec {
    /// Which control.
    pub fn kind(&self) -> ControlKind {
        match self {
            ControlSpec::Fixed { .. } => ControlKind::Fixed,
            ControlSpec::RecLocal(_) => ControlKind::RecLocal,
            ControlSpec::RecGlobal(_) => ControlKind::RecGlobal,
            ControlSpec::RecSegment(_) => ControlKind::RecSegment,
        }
    }

    /// REC's settings, for a REC control.
    pub fn rec(&self) -> Option<&RecParams> {
        match self {
            ControlSpec::Fixed { .. } => None,
            ControlSpec::RecLocal(rec) | ControlSpec::RecGlobal(rec) => Some(rec),
            ControlSpec::RecSegment(segment) => Some(&segment.rec),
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
            let [step_size, _, _, _, sigma_init, sigma_min, sigma_max] = &REC_SETTINGS;
            let defaults = RecParams::defaults(policy.scale(), lookup.number_or(step_size, alpha));
            let RecSettings { theta_min, theta_max, mu_init } = RecSettings::read(policy, lookup);
            let mut rec = defaults;
            let b = &mut rec.bounds;
            b.theta_min = lookup.number_or(theta_min, defaults.bounds.theta_min);
            b.theta_max = lookup.number_or(theta_max, defaults.bounds.theta_max);
            b.sigma_min = lookup.number_or(sigma_min, defaults.bounds.sigma_min);
            b.sigma_max = lookup.number_or(sigma_max, defaults.bounds.sigma_max);
            rec.mu_init = lookup.number_or(mu_init, defaults.mu_init);
            rec.sigma_init = lookup.number_or(sigma_init, defaults.sigma_init);
            rec
        };
        Self::build_rec(kind, lookup, rec, || lookup.required_number(&EXPLORATION_VALUE))
    }

    /// Checks the control of `policy`'s exploration parameter: a fixed
    /// value in the policy's range (ε ∈ [0, 1], τ and φ > 0); REC's θ bounds
    /// in it too (ε ∈ [0, 1]; |log τ|, |log φ| ≤ 700), and REC's own
    /// settings. Errors name the setting each value was read from
    /// (`rec_settings`).
    pub(super) fn validated(self, policy: PolicyKind, rec_settings: &RecSettings) -> Result<Self, SettingError> {
        match self {
            ControlSpec::Fixed { value } => {
                policy
                    .value_range()
                    .check(EXPLORATION_VALUE.name(), value)
                    .map_err(|e| SettingError::invalid(&EXPLORATION_VALUE, policy.explain(e, "the")))?;
            }
            ControlSpec::RecLocal(rec)
            | ControlSpec::RecGlobal(rec)
            | ControlSpec::RecSegment(SegmentParams { rec, .. }) => {
                let what = match policy.scale() {
                    ParameterScale::Linear => "θ is the",
                    ParameterScale::Log => "θ is the log of the",
                };
                let theta = policy.theta_range();
                for (setting, value) in
                    [(rec_settings.theta_min, rec.bounds.theta_min), (rec_settings.theta_max, rec.bounds.theta_max)]
                {
                    theta
                        .check(setting.name(), value)
                        .map_err(|e| SettingError::invalid(setting, policy.explain(e, what)))?;
                }
                rec.validated().map_err(|e| SettingError::invalid_in(rec_settings.all(), e))?;
            }
        }
        Ok(self)
    }

    /// The control `kind` with REC's settings `rec()` (read only for a REC
    /// control), the fixed value `fixed()` (read only for a fixed one), and
    /// the settings every REC slot shares ([`REC_SHARED_SETTINGS`]), each
    /// read only by the controls that use it.
    pub(super) fn build_rec(
        kind: ControlKind,
        lookup: &dyn Lookup,
        rec: impl FnOnce() -> RecParams,
        fixed: impl FnOnce() -> Result<f64, SettingError>,
    ) -> Result<Self, SettingError> {
        // Each read only by the controls that use it, so the reader reports
        // it unused elsewhere.
        let advantage = || -> Result<Advantage, SettingError> {
            let parse = |name: &str| Advantage::from_name(name, DEFAULT_ADVANTAGE_CLIP);
            Ok(match choice(lookup, &REC_ADVANTAGE, parse)?.unwrap_or_default() {
                Advantage::Raw => Advantage::Raw,
                Advantage::Normalized { .. } => {
                    Advantage::Normalized { clip: lookup.number_or(&REC_ADVANTAGE_CLIP, DEFAULT_ADVANTAGE_CLIP) }
                }
            })
        };
        let shared = |mut rec: RecParams| -> Result<RecParams, SettingError> {
            rec.advantage = advantage()?;
            if kind == ControlKind::RecLocal {
                rec.rho = choice(lookup, &REC_RHO, Rho::from_name)?.unwrap_or_default();
            }
            Ok(rec)
        };
        Ok(match kind {
            ControlKind::Fixed => ControlSpec::Fixed { value: fixed()? },
            ControlKind::RecLocal => ControlSpec::RecLocal(shared(rec())?),
            ControlKind::RecGlobal => ControlSpec::RecGlobal(shared(rec())?),
            ControlKind::RecSegment => {
                let segment_steps =
                    lookup.integer(&REC_SEGMENT_STEPS).and_then(NonZeroU64::new).unwrap_or(DEFAULT_SEGMENT_STEPS);
                ControlSpec::RecSegment(SegmentParams { rec: shared(rec())?, segment_steps })
            }
        })
    }
}
