//! The learnable parameters λ and α (docs/MODEL.md §7): each a slot of the
//! learner with its own control, declared once here — name, settings,
//! defaults, validation and builder.
//!
//! `[meta.lambda]` and `[meta.alpha]` choose a slot's control (`fixed`, the
//! default, uses `agent.lambda` / `agent.alpha`; or `rec-local`,
//! `rec-global`, `rec-segment`) and its REC settings in θ space.

use serde::Serialize;

use super::controls::{ControlKind, ControlSpec, REC_ADVANTAGE_CLIP, REC_SETTINGS};
use crate::control::{RecBounds, RecParams};
use crate::error::ParameterError;
use crate::policy::ParameterScale;
use crate::run::Component;
use crate::settings::{Lookup, Setting, SettingError, SettingType, choice};

/// The section of the learnable parameters' settings: `meta.lambda.*`,
/// `meta.alpha.*`.
pub const META_SECTION: &str = "meta.";

/// The settings of one learnable parameter's slot, in the reference's order:
/// control, scale, step size, θ bounds, μ₀, σ₀, σ bounds.
macro_rules! meta_settings {
    ($p:literal, $sym:literal, $scale:literal, $theta_min:literal, $theta_max:literal, $mu:literal, $sigma:literal) => {{
        const READ_BY: &str = concat!("it is read only with meta.", $p, ".control other than \"fixed\"");
        const fn number(path: &'static str, default: &'static str, doc: &'static str) -> Setting {
            Setting { path, ty: SettingType::Number, sweepable: true, default, doc, read_by: READ_BY }
        }
        [
            Setting {
                path: concat!("meta.", $p, ".control"),
                ty: SettingType::Choice(&ControlKind::NAMES),
                sweepable: true,
                default: concat!("fixed (agent.", $p, ")"),
                doc: concat!(
                    "Who sets ",
                    $sym,
                    " (ours, docs/MODEL.md §7): fixed, or learned by REC per state, per episode or per segment."
                ),
                read_by: "",
            },
            Setting {
                path: concat!("meta.", $p, ".scale"),
                ty: SettingType::Choice(&ParameterScale::NAMES),
                sweepable: true,
                default: concat!($scale, " (ours)"),
                doc: concat!("How θ maps to ", $sym, ": ", $sym, " = θ (linear) or ", $sym, " = e^θ (log)."),
                read_by: READ_BY,
            },
            number(concat!("meta.", $p, ".step_size"), "rec.step_size", "REC step size of this slot (Eq. 9-12)."),
            number(concat!("meta.", $p, ".theta_min"), $theta_min, "Lower bound of θ and μ."),
            number(concat!("meta.", $p, ".theta_max"), $theta_max, "Upper bound of θ and μ."),
            number(concat!("meta.", $p, ".mu_init"), $mu, "Initial μ, in θ space."),
            number(concat!("meta.", $p, ".sigma_init"), $sigma, "Initial σ."),
            number(concat!("meta.", $p, ".sigma_min"), "0.001 (as rec.sigma_min)", "Lower bound of σ."),
            number(concat!("meta.", $p, ".sigma_max"), "5 (as rec.sigma_max)", "Upper bound of σ."),
        ]
    }};
}

const LAMBDA_SETTINGS: [Setting; 9] = meta_settings!(
    "lambda",
    "λ",
    "linear",
    "0 (linear) / ln 0.001 (log)",
    "1 (linear) / 0 (log)",
    "0.5 (linear) / ln 0.5 (log)",
    "0.5 (linear) / 1 (log)"
);
const ALPHA_SETTINGS: [Setting; 9] = meta_settings!(
    "alpha",
    "α",
    "log",
    "0.001 (linear) / ln 0.001 (log)",
    "1 (linear) / 0 (log)",
    "0.1 (linear) / ln 0.1 (log)",
    "0.1 (linear) / 1 (log)"
);

/// What a learnable parameter is, for the rest of the system.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MetaDecl {
    /// The name in settings and outputs: `lambda`, `alpha`.
    pub name: &'static str,
    /// The symbol: λ, α.
    pub symbol: &'static str,
    /// Its settings, `meta.<name>.*`: control, scale, step size, θ bounds,
    /// μ₀, σ₀, σ bounds.
    pub settings: &'static [Setting; 9],
    /// The scale when `scale` is not set.
    pub default_scale: ParameterScale,
    /// The values the parameter allows, in words.
    pub allowed: &'static str,
    /// Whether 0 is allowed (λ = 0 is; α = 0 is not).
    pub allows_zero: bool,
    /// The learner's slot, as errors name it.
    pub part: Component,
}

const LAMBDA: MetaDecl = MetaDecl {
    name: "lambda",
    symbol: "λ",
    settings: &LAMBDA_SETTINGS,
    default_scale: ParameterScale::Linear,
    allowed: "0 ≤ λ ≤ 1",
    allows_zero: true,
    part: Component::LambdaControl,
};
const ALPHA: MetaDecl = MetaDecl {
    name: "alpha",
    symbol: "α",
    settings: &ALPHA_SETTINGS,
    default_scale: ParameterScale::Log,
    allowed: "0 < α ≤ 1",
    allows_zero: false,
    part: Component::AlphaControl,
};

/// A learnable parameter of Q(λ) besides the exploration parameter.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum MetaParam {
    /// The trace decay λ: per state, λ(s′) decays the traces on entering s′.
    Lambda,
    /// The step size α: per pair, kept with the pair's trace.
    Alpha,
}

impl MetaParam {
    /// Both, in slot order.
    pub const ALL: [MetaParam; 2] = [Self::Lambda, Self::Alpha];

    /// The declaration.
    pub const fn decl(self) -> &'static MetaDecl {
        match self {
            MetaParam::Lambda => &LAMBDA,
            MetaParam::Alpha => &ALPHA,
        }
    }

    /// Every setting of both slots, in the reference's order.
    pub fn all_settings() -> impl Iterator<Item = &'static Setting> {
        Self::ALL.into_iter().flat_map(|p| p.decl().settings.iter())
    }

    /// The default θ bounds, μ₀ and σ₀ on `scale` (ours, docs/MODEL.md §7).
    pub fn defaults(self, scale: ParameterScale) -> (RecBounds, f64, f64) {
        let ln = f64::ln;
        let (theta_min, theta_max, mu_init, sigma_init) = match (self, scale) {
            (MetaParam::Lambda, ParameterScale::Linear) => (0.0, 1.0, 0.5, 0.5),
            (MetaParam::Lambda, ParameterScale::Log) => (ln(0.001), 0.0, ln(0.5), 1.0),
            (MetaParam::Alpha, ParameterScale::Linear) => (0.001, 1.0, 0.1, 0.1),
            (MetaParam::Alpha, ParameterScale::Log) => (ln(0.001), 0.0, ln(0.1), 1.0),
        };
        (RecBounds { theta_min, theta_max, sigma_min: 0.001, sigma_max: 5.0 }, mu_init, sigma_init)
    }

    /// Reads the slot from a cell: `None` for a fixed slot (the agent's
    /// value), else its control and scale. The step size defaults to
    /// `rec.step_size`, itself `alpha` (the agent's) by default.
    ///
    /// # Errors
    /// An unknown control or scale name.
    pub fn build(self, alpha: f64, lookup: &dyn Lookup) -> Result<Option<MetaSlot>, SettingError> {
        let decl = self.decl();
        let [control, scale, step_size, theta_min, theta_max, mu_init, sigma_init, sigma_min, sigma_max] =
            decl.settings;
        let kind = choice(lookup, control, ControlKind::from_name)?.unwrap_or(ControlKind::Fixed);
        if kind == ControlKind::Fixed {
            return Ok(None);
        }
        let scale = choice(lookup, scale, ParameterScale::from_name)?.unwrap_or(decl.default_scale);
        let (bounds, mu, sigma) = self.defaults(scale);
        let rec = || RecParams {
            bounds: RecBounds {
                theta_min: lookup.number_or(theta_min, bounds.theta_min),
                theta_max: lookup.number_or(theta_max, bounds.theta_max),
                sigma_min: lookup.number_or(sigma_min, bounds.sigma_min),
                sigma_max: lookup.number_or(sigma_max, bounds.sigma_max),
            },
            mu_init: lookup.number_or(mu_init, mu),
            sigma_init: lookup.number_or(sigma_init, sigma),
            step_size: lookup.number_or(step_size, lookup.number_or(&REC_SETTINGS[0], alpha)),
            ..RecParams::defaults(scale, alpha)
        };
        // `kind` is a REC control here, which has no fixed value to read.
        let control = ControlSpec::build_rec(kind, lookup, rec, || Err(SettingError::Missing(control)))?;
        Ok(Some(MetaSlot { control, scale }))
    }
}

/// A learned λ or α slot: its REC control and the scale θ maps through.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MetaSlot {
    /// The control (a REC variant).
    pub control: ControlSpec,
    /// θ ↦ the parameter.
    pub scale: ParameterScale,
}

impl MetaSlot {
    /// Checks the slot of `param`: REC's settings, and that every value it
    /// can draw is one the parameter allows (θ bounds through the scale).
    ///
    /// # Errors
    /// A [`SettingError::Invalid`] naming the slot's setting
    /// (`meta.alpha.theta_max`).
    pub fn validated(self, param: MetaParam) -> Result<Self, SettingError> {
        let decl = param.decl();
        let [control, _, _, theta_min_setting, theta_max_setting, ..] = decl.settings;
        let rec = self.control.rec().copied().ok_or_else(|| {
            SettingError::invalid(
                control,
                ParameterError {
                    name: control.name(),
                    value: f64::NAN,
                    allowed: "a REC control (a fixed slot uses the agent's value)".into(),
                },
            )
        })?;
        rec.validated().map_err(|e| SettingError::invalid_in(decl.settings.iter().chain([&REC_ADVANTAGE_CLIP]), e))?;
        let RecBounds { theta_min, theta_max, .. } = rec.bounds;
        let theta_limit = match self.scale {
            ParameterScale::Linear => 1.0,
            ParameterScale::Log => 0.0,
        };
        if theta_max > theta_limit {
            return Err(SettingError::invalid(
                theta_max_setting,
                ParameterError {
                    name: theta_max_setting.name(),
                    value: theta_max,
                    allowed: format!(
                        "theta_max ≤ {theta_limit}: on the {} scale larger θ give {} > 1 ({})",
                        self.scale, decl.symbol, decl.allowed
                    ),
                },
            ));
        }
        let low_ok = match self.scale {
            ParameterScale::Linear if decl.allows_zero => theta_min >= 0.0,
            ParameterScale::Linear => theta_min > 0.0,
            ParameterScale::Log => theta_min >= -700.0,
        };
        if !low_ok {
            let bound = match (self.scale, decl.allows_zero) {
                (ParameterScale::Linear, true) => "theta_min ≥ 0",
                (ParameterScale::Linear, false) => "theta_min > 0",
                (ParameterScale::Log, _) => "theta_min ≥ −700 (e^θ would underflow to 0)",
            };
            return Err(SettingError::invalid(
                theta_min_setting,
                ParameterError {
                    name: theta_min_setting.name(),
                    value: theta_min,
                    allowed: format!("{bound} ({} = θ{}; {})", decl.symbol, self.scale_text(), decl.allowed),
                },
            ));
        }
        Ok(self)
    }

    fn scale_text(&self) -> &'static str {
        match self.scale {
            ParameterScale::Linear => "",
            ParameterScale::Log => " through e^θ",
        }
    }
}

/// The learner's λ and α slots: `None` is fixed at the agent's value.
///
/// Left out of a cell's serialised form when both are fixed, so the cells of
/// the paper's configurations keep their keys.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct MetaSpec {
    /// The λ slot.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lambda: Option<MetaSlot>,
    /// The α slot.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub alpha: Option<MetaSlot>,
}

impl MetaSpec {
    /// Both fixed.
    pub fn is_fixed(&self) -> bool {
        self.lambda.is_none() && self.alpha.is_none()
    }

    /// The slot of `param`.
    pub fn slot(&self, param: MetaParam) -> Option<&MetaSlot> {
        match param {
            MetaParam::Lambda => self.lambda.as_ref(),
            MetaParam::Alpha => self.alpha.as_ref(),
        }
    }

    /// Reads both slots from a cell.
    ///
    /// # Errors
    /// As [`MetaParam::build`].
    pub fn build(alpha: f64, lookup: &dyn Lookup) -> Result<Self, SettingError> {
        Ok(Self { lambda: MetaParam::Lambda.build(alpha, lookup)?, alpha: MetaParam::Alpha.build(alpha, lookup)? })
    }

    /// Checks both slots ([`MetaSlot::validated`]).
    ///
    /// # Errors
    /// As [`MetaSlot::validated`].
    pub fn validated(self) -> Result<Self, SettingError> {
        Ok(Self {
            lambda: self.lambda.map(|s| s.validated(MetaParam::Lambda)).transpose()?,
            alpha: self.alpha.map(|s| s.validated(MetaParam::Alpha)).transpose()?,
        })
    }
}
