//! A cell's fully resolved settings: everything one group of runs needs, the
//! agent's settings, and the key that seeds its runs.

use serde::Serialize;

use super::controls::{
    ControlKind, ControlSpec, EXPLORATION_CONTROL, EXPLORATION_VALUE, REC_SETTINGS, REC_SHARED_SETTINGS, RecSettings,
};
use super::dispatch::LearnerSpec;
use super::environments::{ENVIRONMENT_KIND, EnvironmentKind, EnvironmentSpec};
use super::horizon::{CURVE_BIN, Horizon, MAX_EPISODE_STEPS, RUN_EPISODES, RUN_STEPS};
use super::meta::{MetaParam, MetaSpec};
use super::policies::{BOLTZMANN_TEMPERATURE, EXPLORATION_POLICY, PolicyKind, PolicySpec};
use super::record::MetricNames;
use crate::agent::QLambdaParams;
use crate::error::Range;
use crate::settings::{Lookup, Setting, SettingError, SettingType};

const fn agent_setting(path: &'static str, ty: SettingType, default: &'static str, doc: &'static str) -> Setting {
    Setting { path, ty, sweepable: true, default, doc, read_by: "" }
}

/// `agent.alpha`: the step size, and the value of the α slot when fixed.
pub const AGENT_ALPHA: Setting = agent_setting("agent.alpha", SettingType::Number, "required", "Step size α ∈ (0, 1].");
/// `agent.gamma`.
pub const AGENT_GAMMA: Setting = agent_setting("agent.gamma", SettingType::Number, "required", "Discount γ ∈ (0, 1].");
/// `agent.lambda`: the trace decay, and the value of the λ slot when fixed.
pub const AGENT_LAMBDA: Setting =
    agent_setting("agent.lambda", SettingType::Number, "required", "Trace decay λ ∈ [0, 1].");
/// `agent.trace_threshold`.
pub const TRACE_THRESHOLD: Setting = agent_setting(
    "agent.trace_threshold",
    SettingType::Number,
    "0.001 (ours)",
    "Θ > 0: traces below it leave the list.",
);
/// `agent.zero_other_traces`.
pub const ZERO_OTHER_TRACES: Setting = agent_setting(
    "agent.zero_other_traces",
    SettingType::Bool,
    "false (paper)",
    "Zero the traces of a visited state's other actions (Singh & Sutton).",
);

/// `agent.q_init`.
pub const Q_INIT: Setting = agent_setting(
    "agent.q_init",
    SettingType::Number,
    "0 (ours)",
    "Initial value of every Q(s,a); values above what the task can return make a greedy agent explore (optimism).",
);

/// The agent's numeric settings, as [`QLambdaParams::validated`] names them.
const AGENT_NUMBERS: [&Setting; 5] = [&AGENT_ALPHA, &AGENT_GAMMA, &AGENT_LAMBDA, &TRACE_THRESHOLD, &Q_INIT];

/// Every setting a cell reads, in sweep order (earlier settings vary slower
/// in a sweep): the task's, the exploration's, the agent's, REC's, the
/// run's length. Each concept's own file declares its settings; this is the
/// order they are listed in.
pub fn cell_settings() -> Vec<&'static Setting> {
    let mut all: Vec<&'static Setting> = vec![&ENVIRONMENT_KIND];
    all.extend(EnvironmentKind::all_settings());
    all.extend([&EXPLORATION_POLICY, &EXPLORATION_CONTROL, &EXPLORATION_VALUE, &BOLTZMANN_TEMPERATURE]);
    all.extend([&AGENT_ALPHA, &AGENT_GAMMA, &AGENT_LAMBDA, &TRACE_THRESHOLD, &ZERO_OTHER_TRACES, &Q_INIT]);
    all.extend(REC_SETTINGS.iter());
    all.extend(PolicyKind::ALL.iter().flat_map(|k| k.decl().rec_settings));
    all.extend(REC_SHARED_SETTINGS);
    all.extend(MetaParam::all_settings());
    all
}

/// Everything one cell of an experiment needs: its runs differ only in their
/// random streams.
#[derive(Debug, Clone, PartialEq, Serialize)]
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
    /// The λ and α slots (left out of the key when both are fixed).
    #[serde(skip_serializing_if = "MetaSpec::is_fixed")]
    pub meta: MetaSpec,
}

/// The required choice `setting` names, read with `from_name`.
fn choice<K>(
    lookup: &dyn Lookup,
    setting: &'static Setting,
    from_name: fn(&str) -> Option<K>,
) -> Result<K, SettingError> {
    crate::settings::choice(lookup, setting, from_name)?.ok_or(SettingError::Missing(setting))
}

/// The controls a continuing task allows, as a message lists them:
/// `"fixed", "rec-local" or "rec-segment"`.
fn continuing_controls() -> String {
    let names: Vec<String> =
        ControlKind::ALL.iter().filter(|k| !k.decl().needs_episodes).map(|k| format!("{:?}", k.decl().name)).collect();
    match names.split_last() {
        Some((last, [])) => last.clone(),
        Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
        None => String::new(),
    }
}

impl CellSpec {
    /// Builds a cell on `environment` from its other settings (defaults for
    /// those unset), validated: the policy, the control, the agent, the
    /// run's length. Every setting is read from its declaration.
    ///
    /// # Errors
    /// A missing required setting, a value out of range
    /// ([`SettingError::Invalid`], naming the setting it was read from: a
    /// policy's own `rec.softmax.theta_min` where the cell sets it), or a
    /// control the task cannot use.
    pub fn build(environment: EnvironmentSpec, lookup: &dyn Lookup) -> Result<Self, SettingError> {
        let alpha = lookup.required_number(&AGENT_ALPHA)?;
        let agent = QLambdaParams {
            alpha,
            gamma: lookup.required_number(&AGENT_GAMMA)?,
            lambda: lookup.required_number(&AGENT_LAMBDA)?,
            trace_threshold: lookup.number_or(&TRACE_THRESHOLD, QLambdaParams::DEFAULT_TRACE_THRESHOLD),
            zero_other_traces: lookup.bool_or(&ZERO_OTHER_TRACES, false),
            q_init: lookup.number_or(&Q_INIT, 0.0),
        };
        let kind = choice(lookup, &EXPLORATION_POLICY, PolicyKind::from_name)?;
        let policy = PolicySpec::build(kind, lookup);
        let control_kind = choice(lookup, &EXPLORATION_CONTROL, ControlKind::from_name)?;
        let control = ControlSpec::build(control_kind, kind, alpha, lookup)?;
        let decl = environment.decl();
        let count = |setting: &'static Setting, default: Option<u64>| {
            lookup.integer(setting).or(default).ok_or(SettingError::Missing(setting))
        };
        let horizon = match environment.default_max_episode_steps() {
            None => Horizon::Steps { steps: count(&RUN_STEPS, None)? },
            limit => Horizon::Episodes {
                episodes: count(&RUN_EPISODES, None)?,
                max_steps: count(&MAX_EPISODE_STEPS, limit)?,
            },
        };
        let default_bin = match horizon {
            Horizon::Steps { .. } => 100,
            Horizon::Episodes { .. } => 1,
        };
        let curve_bin = count(&CURVE_BIN, Some(default_bin))?;
        let meta = MetaSpec::build(alpha, lookup)?;
        let slots = std::iter::once((&EXPLORATION_CONTROL, control_kind)).chain(
            MetaParam::ALL.into_iter().filter_map(|p| Some((&p.decl().settings[0], meta.slot(p)?.control.kind()))),
        );
        for (setting, kind) in slots {
            if kind.decl().needs_episodes && !decl.is_episodic() {
                return Err(SettingError::Conflict {
                    setting,
                    value: format!("{:?}", kind.decl().name),
                    allowed: format!(
                        "{} for {}: {} learns from episode returns, and a continuing task has one endless episode",
                        continuing_controls(),
                        decl.name,
                        kind.decl().name
                    ),
                });
            }
        }
        // Read again where the control read them, only by a REC control:
        // the reader reports as unused what no cell reads.
        let rec_settings = match control.rec() {
            Some(_) => RecSettings::read(kind, lookup),
            None => RecSettings::SHARED,
        };
        CellSpec { environment, agent, policy, control, horizon, curve_bin, meta }.validated_with(&rec_settings)
    }

    /// Checks every setting, naming the first that is out of range: those of
    /// the parts, a fixed value in its policy's range (ε ∈ [0, 1], τ and
    /// φ > 0), REC's θ bounds in it too (ε ∈ [0, 1]; |log τ|, |log φ| ≤ 700),
    /// counts ≥ 1, and at most [`MAX_CURVE_POINTS`](super::MAX_CURVE_POINTS)
    /// learning-curve points.
    ///
    /// # Errors
    /// A [`SettingError::Invalid`] naming the setting of the value (REC's
    /// θ-space values as `[rec]`'s: a cell written out has no policy section).
    pub fn validated(self) -> Result<Self, SettingError> {
        self.validated_with(&RecSettings::SHARED)
    }

    /// [`validated`](Self::validated), naming REC's values by the settings
    /// `rec` they were read from.
    fn validated_with(self, rec: &RecSettings) -> Result<Self, SettingError> {
        let environment = self.environment.validated()?;
        let agent = self.agent.validated().map_err(|e| SettingError::invalid_in(AGENT_NUMBERS, e))?;
        Range::Positive
            .check(BOLTZMANN_TEMPERATURE.name(), self.policy.boltzmann_temperature)
            .map_err(|e| SettingError::invalid(&BOLTZMANN_TEMPERATURE, e))?;
        let control = self.control.validated(self.policy.kind, rec)?;
        let horizon = self.horizon.validated(self.curve_bin)?;
        let meta = self.meta.validated()?;
        Ok(Self { environment, agent, control, horizon, meta, ..self })
    }

    /// The cell's learner.
    pub fn learner(&self) -> LearnerSpec {
        LearnerSpec { agent: self.agent, policy: self.policy, control: self.control, meta: self.meta }
    }

    /// Whether the cell uses a setting added beyond the paper's — a learned
    /// λ or α, REC-segment, the normalized advantage or ρ without γ — and so
    /// records the [extended](MetricNames::extended) metrics.
    pub fn is_extended(&self) -> bool {
        let rec_extended = |rec: &crate::control::RecParams| !rec.advantage.is_raw() || !rec.rho.is_discounted();
        !self.meta.is_fixed()
            || self.control.kind() == ControlKind::RecSegment
            || self.control.rec().is_some_and(rec_extended)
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
        fnv1a(&serde_json::to_vec(self).expect("a CellSpec always serialises"))
    }
}

/// The metrics `cell` records ([extended](MetricNames::extended) if it
/// uses a setting added beyond the paper's: [`CellSpec::is_extended`]).
pub fn metric_names(cell: &CellSpec) -> MetricNames {
    let names = match cell.horizon {
        Horizon::Steps { .. } => MetricNames::continuing(),
        Horizon::Episodes { .. } => MetricNames::episodic(cell.environment.decl().goal_names),
    };
    if cell.is_extended() { names.extended() } else { names }
}

/// FNV-1a, the stable 64-bit hash behind cell keys and configuration hashes:
/// the same bytes give the same key on every platform and in every version.
pub fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |hash, &byte| (hash ^ u64::from(byte)).wrapping_mul(0x0000_0100_0000_01b3))
}
