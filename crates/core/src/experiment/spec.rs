//! A cell's fully resolved settings: everything one group of runs needs.

use serde::{Deserialize, Serialize};

use super::controls::{ControlKind, ControlSpec, EXPLORATION_CONTROL};
use super::environments::{ENVIRONMENT_KIND, EnvironmentSpec};
use super::meta::{MetaParam, MetaSpec};
use super::policies::{EXPLORATION_POLICY, PolicyKind, PolicySpec};
use crate::agent::QLambdaParams;
use crate::error::{ParameterError, Range};
use crate::policy::ParameterScale;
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

/// `run.steps` (continuing tasks).
pub const RUN_STEPS: Setting = Setting {
    path: "run.steps",
    ty: SettingType::Count,
    sweepable: false,
    default: "required for continuing tasks",
    doc: "Steps per run of a continuing task (crawler).",
    read_by: "only continuing tasks (the crawler) run for steps; episodic tasks use run.episodes",
};
/// `run.episodes` (episodic tasks).
pub const RUN_EPISODES: Setting = Setting {
    path: "run.episodes",
    ty: SettingType::Count,
    sweepable: false,
    default: "required for episodic tasks",
    doc: "Episodes per run of an episodic task (all but the crawler).",
    read_by: "only episodic tasks (all but the crawler) have episodes",
};
/// `run.max_episode_steps` (episodic tasks).
pub const MAX_EPISODE_STEPS: Setting = Setting {
    path: "run.max_episode_steps",
    ty: SettingType::Count,
    sweepable: false,
    default: "200 (mountain-car, taxi; Gymnasium) / 100, 200 on the 8x8 map (frozen-lake, Gymnasium) / 1000 (two-goal, ours) / 500 (cliff-walking, ours)",
    doc: "Step limit of an episode: a truncation, which still bootstraps.",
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

/// Every setting a cell reads, in sweep order (earlier settings vary slower
/// in a sweep): the task's, the exploration's, the agent's, REC's, the
/// run's length. Each concept's own file declares its settings; this is the
/// order they are listed in.
pub fn cell_settings() -> Vec<&'static Setting> {
    use super::environments::EnvironmentKind;
    use super::policies::BOLTZMANN_TEMPERATURE;
    let mut all: Vec<&'static Setting> = vec![&ENVIRONMENT_KIND];
    all.extend(EnvironmentKind::all_settings());
    all.extend([
        &EXPLORATION_POLICY,
        &EXPLORATION_CONTROL,
        &super::controls::EXPLORATION_VALUE,
        &BOLTZMANN_TEMPERATURE,
    ]);
    all.extend([&AGENT_ALPHA, &AGENT_GAMMA, &AGENT_LAMBDA, &TRACE_THRESHOLD, &ZERO_OTHER_TRACES, &Q_INIT]);
    all.extend(super::controls::REC_SETTINGS.iter());
    all.extend(PolicyKind::ALL.iter().flat_map(|k| k.decl().rec_settings));
    all.extend(super::controls::REC_SHARED_SETTINGS);
    all.extend(MetaParam::all_settings());
    all
}

/// The run-length settings of a cell, after the experiment's own `run.runs`
/// and `run.seed` in the reference.
pub const HORIZON_SETTINGS: [&Setting; 4] = [&RUN_STEPS, &RUN_EPISODES, &MAX_EPISODE_STEPS, &CURVE_BIN];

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

/// Checks that a reward setting is at most [`MAX_REWARD_SCALE`] in magnitude
/// (and not negative, if `signed` is false).
pub(super) fn check_reward_scale(name: &'static str, value: f64, signed: bool) -> Result<(), ParameterError> {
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
    /// ([`SettingError::Invalid`], naming the setting by its
    /// [`name`](Setting::name)), or a control the task cannot use.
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
        Ok(CellSpec { environment, agent, policy, control, horizon, curve_bin, meta }.validated()?)
    }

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
            ControlSpec::RecLocal(rec)
            | ControlSpec::RecGlobal(rec)
            | ControlSpec::RecSegment(super::SegmentParams { rec, .. }) => {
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
        let meta = self.meta.validated()?;
        Ok(Self { environment, agent, meta, ..self })
    }

    /// Whether the cell uses a setting added beyond the paper's — a learned
    /// λ or α, REC-segment, the normalized advantage or ρ without γ — and so
    /// records the [extended](super::MetricNames::extended) metrics.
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
        super::fnv1a(&serde_json::to_vec(self).expect("a CellSpec always serialises"))
    }
}
