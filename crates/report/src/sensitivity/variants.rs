//! The variants of a sensitivity run: the profiles' sizes, the open choices,
//! and every variant as data, the baseline first.

use crate::paper::Paper;

/// The name of the variant that changes nothing: the shipped settings.
pub const BASELINE: &str = "baseline";

/// Sizes of a sensitivity run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Profile {
    /// A smoke test for CI: a handful of runs, a coarse λ grid, short runs.
    Quick,
    /// The shipped experiments, trimmed so that some forty experiments fit
    /// on 2 shared cores: the robot's 500 of the 1000
    /// runs per cell (a run is the same run in a larger experiment, so these
    /// are the first 500 of Figure 2's); the two-goal car's 30 of the 200
    /// runs on the λ grid 0, 0.2, 0.4, 0.5, 0.6, 0.8, 1 (Figure 3: 0, 0.1, …,
    /// 1; 0.5 is where the fixed sweeps are), and its fixed-parameter sweeps
    /// (50 runs) for the baseline only. Run lengths, the robot's λ grid and
    /// the fixed grids as shipped.
    Full,
}

impl Profile {
    /// `quick` or `full`.
    pub fn name(self) -> &'static str {
        match self {
            Profile::Quick => "quick",
            Profile::Full => "full",
        }
    }

    /// What the profile changes in `paper`'s shipped experiment file, before
    /// any variant's overrides (`key=value`, as `--set`).
    pub fn overrides(self, paper: Paper) -> Vec<String> {
        let list: &[&str] = match (self, paper) {
            (Profile::Quick, Paper::Figure2) => &["run.runs=4", "run.steps=500", "agent.lambda=[0, 0.5, 1]"],
            (Profile::Quick, Paper::Figure3) => &["run.runs=2", "run.episodes=8", "agent.lambda=[0, 0.4, 1]"],
            (Profile::Full, Paper::Figure2) => &["run.runs=500"],
            (Profile::Full, Paper::Figure3) => &["run.runs=30", "agent.lambda=[0, 0.2, 0.4, 0.5, 0.6, 0.8, 1]"],
        };
        list.iter().map(|s| s.to_string()).collect()
    }

    /// Runs per cell of `paper`'s fixed-parameter sweeps and random
    /// reference.
    pub fn fixed_runs(self, paper: Paper) -> u64 {
        match (self, paper) {
            (Profile::Quick, Paper::Figure2) => 4,
            (Profile::Quick, Paper::Figure3) => 2,
            (Profile::Full, Paper::Figure2) => 500,
            (Profile::Full, Paper::Figure3) => 50,
        }
    }

    /// Whether a variant that changes settings the fixed cells read gets
    /// fixed-parameter sweeps of its own on `paper` (otherwise only the
    /// baseline has them, and such a variant is compared with no fixed
    /// value; a variant of `[rec]` settings only shares the baseline's).
    pub fn fixed_per_variant(self, paper: Paper) -> bool {
        match (self, paper) {
            (Profile::Quick, _) | (Profile::Full, Paper::Figure2) => true,
            (Profile::Full, Paper::Figure3) => false,
        }
    }

    /// The two-goal car's longer step limit (the default is 1000).
    fn step_limit(self) -> u64 {
        match self {
            Profile::Quick => 2000,
            Profile::Full => 5000,
        }
    }

    /// The default run length of `paper` under this profile: steps of the
    /// robot, episodes of the car.
    fn run_length(self, paper: Paper) -> u64 {
        match (self, paper) {
            (Profile::Quick, Paper::Figure2) => 500,
            (Profile::Quick, Paper::Figure3) => 8,
            (Profile::Full, Paper::Figure2) => 5000,
            (Profile::Full, Paper::Figure3) => 500,
        }
    }

    /// The shorter and the longer run of the run-length variants: steps of
    /// the robot, episodes of the car.
    fn run_lengths(self, paper: Paper) -> (u64, u64) {
        match (self, paper) {
            (Profile::Quick, Paper::Figure2) => (100, 2000),
            (Profile::Quick, Paper::Figure3) => (4, 16),
            (Profile::Full, Paper::Figure2) => (1000, 20000),
            (Profile::Full, Paper::Figure3) => (200, 2000),
        }
    }
}

/// The open choices a variant can change (docs/MODEL.md marks each *ours*
/// or names the two readings of the paper).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Choice {
    /// Nothing: the baseline.
    None,
    /// Steps per run of the robot, episodes per run of the car.
    RunLength,
    /// REC-local's ρ with γ (A1:33) or without (Eq. 11).
    Rho,
    /// REC's initial μ.
    MuInit,
    /// REC's initial σ.
    SigmaInit,
    /// The θ bounds of Softmax and VDBE-Softmax.
    ThetaBounds,
    /// The trace threshold Θ.
    TraceThreshold,
    /// Whether a visit zeroes the other actions' traces.
    ZeroOtherTraces,
    /// The two-goal car's reward per step.
    CarStepReward,
    /// The two-goal car's goal rewards.
    CarGoalRewards,
    /// The two-goal car's step limit.
    CarStepLimit,
    /// The two-goal car's Q-learning α.
    CarAlpha,
    /// REC's advantage scaling.
    Advantage,
}

impl Choice {
    /// The choice in words.
    pub fn describe(self) -> &'static str {
        match self {
            Choice::None => "none",
            Choice::RunLength => "run length",
            Choice::Rho => "REC-local's ρ",
            Choice::MuInit => "REC's initial μ",
            Choice::SigmaInit => "REC's initial σ",
            Choice::ThetaBounds => "θ bounds of Softmax and VDBE-Softmax",
            Choice::TraceThreshold => "trace threshold Θ",
            Choice::ZeroOtherTraces => "zero_other_traces",
            Choice::CarStepReward => "car: step reward",
            Choice::CarGoalRewards => "car: goal rewards",
            Choice::CarStepLimit => "car: step limit",
            Choice::CarAlpha => "car: Q-learning α",
            Choice::Advantage => "REC's advantage scaling",
        }
    }
}

/// What a variant sets in one figure's experiments (`key=value`, as
/// `--set`, applied after the profile's sizes).
#[derive(Debug, Clone, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Overrides {
    /// Settings every cell reads: applied to the REC experiment, the
    /// fixed-parameter sweeps and the random reference.
    pub shared: Vec<String>,
    /// Settings only REC cells read (`[rec]`): applied to the REC experiment
    /// only, so a variant with only these shares the baseline's fixed sweeps.
    pub rec: Vec<String>,
}

impl Overrides {
    fn shared(set: &[&str]) -> Self {
        Self { shared: set.iter().map(|s| s.to_string()).collect(), rec: Vec::new() }
    }

    fn rec(set: &[&str]) -> Self {
        Self { shared: Vec::new(), rec: set.iter().map(|s| s.to_string()).collect() }
    }

    /// Every setting, the shared ones first.
    pub fn all(&self) -> Vec<String> {
        self.shared.iter().chain(&self.rec).cloned().collect()
    }
}

/// One change of one open choice, or the baseline.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Variant {
    /// Its directory name and id: letters, digits, `-` and `.`.
    pub name: String,
    /// A short label, for the verdict matrix's columns.
    pub label: String,
    /// The open choice it varies (variants of one choice share it).
    pub choice: Choice,
    /// What it changes, in words, with the default it departs from.
    pub description: String,
    /// What it sets in the robot's experiments (Figure 2); `None`: it does
    /// not apply there.
    pub robot: Option<Overrides>,
    /// What it sets in the two-goal car's experiments (Figure 3).
    pub car: Option<Overrides>,
}

impl Variant {
    /// Whether this is the baseline.
    pub fn is_baseline(&self) -> bool {
        self.choice == Choice::None
    }

    /// Its overrides for `paper`; `None` if it does not apply there.
    pub fn overrides(&self, paper: Paper) -> Option<&Overrides> {
        match paper {
            Paper::Figure2 => self.robot.as_ref(),
            Paper::Figure3 => self.car.as_ref(),
        }
    }

    /// Everything it sets in `paper`'s REC experiment; `None` if it does not
    /// apply there.
    pub fn set(&self, paper: Paper) -> Option<Vec<String>> {
        self.overrides(paper).map(Overrides::all)
    }

    /// Whether it applies to `paper`.
    pub fn applies_to(&self, paper: Paper) -> bool {
        self.overrides(paper).is_some()
    }

    /// The overrides for `paper`'s fixed-parameter sweeps (and the random
    /// reference): the shared ones, not the `[rec]` settings no fixed cell
    /// reads.
    pub fn fixed_set(&self, paper: Paper) -> Vec<String> {
        self.overrides(paper).map(|o| o.shared.clone()).unwrap_or_default()
    }

    /// Whether its fixed sweeps are the baseline's: it changes only `[rec]`
    /// settings in `paper`.
    pub fn shares_fixed(&self, paper: Paper) -> bool {
        !self.is_baseline() && self.fixed_set(paper).is_empty()
    }
}

fn variant(
    name: &str,
    label: &str,
    choice: Choice,
    description: &str,
    robot: Option<Overrides>,
    car: Option<Overrides>,
) -> Variant {
    Variant { name: name.into(), label: label.into(), choice, description: description.into(), robot, car }
}

/// Every variant of `profile`, the baseline first: one open choice changed at
/// a time, around the shipped defaults (docs/MODEL.md marks them "ours").
pub fn variants(profile: Profile) -> Vec<Variant> {
    use Paper::{Figure2 as F2, Figure3 as F3};
    let (short_steps, long_steps) = profile.run_lengths(F2);
    let (short_episodes, long_episodes) = profile.run_lengths(F3);
    let (short2, long2) = (format!("run.steps={short_steps}"), format!("run.steps={long_steps}"));
    let (short3, long3) = (format!("run.episodes={short_episodes}"), format!("run.episodes={long_episodes}"));
    let limit = profile.step_limit();
    let limit_set = format!("run.max_episode_steps={limit}");
    let (default_steps, default_episodes) = (profile.run_length(F2), profile.run_length(F3));
    let shared = |set: &[&str]| Some(Overrides::shared(set));
    let rec = |set: &[&str]| Some(Overrides::rec(set));
    let mu_low =
        ["rec.egreedy.mu_init=0.1", "rec.mbe.mu_init=0.1", "rec.softmax.mu_init=-2", "rec.vdbe-softmax.mu_init=-2"];
    let mu_high =
        ["rec.egreedy.mu_init=0.9", "rec.mbe.mu_init=0.9", "rec.softmax.mu_init=2", "rec.vdbe-softmax.mu_init=2"];
    let bounds = [
        "rec.softmax.theta_min=-2",
        "rec.softmax.theta_max=2",
        "rec.vdbe-softmax.theta_min=-2",
        "rec.vdbe-softmax.theta_max=2",
    ];
    vec![
        variant(
            BASELINE,
            "baseline",
            Choice::None,
            "The shipped settings (docs/MODEL.md §5).",
            shared(&[]),
            shared(&[]),
        ),
        variant(
            "shorter-runs",
            "shorter runs",
            Choice::RunLength,
            &format!(
                "Robot: {short_steps} steps per run; car: {short_episodes} episodes per run (defaults \
                 {default_steps} and {default_episodes}, ours)."
            ),
            shared(&[short2.as_str()]),
            shared(&[short3.as_str()]),
        ),
        variant(
            "longer-runs",
            "longer runs",
            Choice::RunLength,
            &format!(
                "Robot: {long_steps} steps per run; car: {long_episodes} episodes per run (defaults {default_steps} \
                 and {default_episodes}, ours)."
            ),
            shared(&[long2.as_str()]),
            shared(&[long3.as_str()]),
        ),
        variant(
            "rho-undiscounted",
            "ρ without γ",
            Choice::Rho,
            "REC-local learns from ρ = r + max Q(s′) (Eq. 11) instead of r + γ·max Q(s′) (A1:33, the default; \
             `rec.rho`, docs/MODEL.md §7). REC-global (the car) learns from returns and has no ρ.",
            rec(&["rec.rho=undiscounted"]),
            None,
        ),
        variant(
            "mu-init-low",
            "μ₀ low",
            Choice::MuInit,
            "μ₀ = 0.1 for ε (egreedy, mbe) and −2 for log τ, log φ (softmax, vdbe-softmax); defaults 0.5 and 0 (ours).",
            rec(&mu_low),
            rec(&mu_low),
        ),
        variant(
            "mu-init-high",
            "μ₀ high",
            Choice::MuInit,
            "μ₀ = 0.9 for ε (egreedy, mbe) and 2 for log τ, log φ (softmax, vdbe-softmax); defaults 0.5 and 0 (ours).",
            rec(&mu_high),
            rec(&mu_high),
        ),
        variant(
            "sigma-init-0.1",
            "σ₀ 0.1",
            Choice::SigmaInit,
            "σ₀ = 0.1 (default 0.5, ours).",
            rec(&["rec.sigma_init=0.1"]),
            rec(&["rec.sigma_init=0.1"]),
        ),
        variant(
            "sigma-init-2",
            "σ₀ 2",
            Choice::SigmaInit,
            "σ₀ = 2 (default 0.5, ours).",
            rec(&["rec.sigma_init=2"]),
            rec(&["rec.sigma_init=2"]),
        ),
        variant(
            "theta-bounds-2",
            "θ bounds ±2",
            Choice::ThetaBounds,
            "log τ and log φ bounded to [−2, 2] (default [−5, 5], ours); ε keeps [0, 1] (paper).",
            rec(&bounds),
            rec(&bounds),
        ),
        variant(
            "trace-threshold-1e-6",
            "Θ 1e-6",
            Choice::TraceThreshold,
            "Θ = 1e-6 (default 1e-3, ours): traces are kept about twice as long.",
            shared(&["agent.trace_threshold=1e-6"]),
            shared(&["agent.trace_threshold=1e-6"]),
        ),
        variant(
            "zero-other-traces",
            "zero other traces",
            Choice::ZeroOtherTraces,
            "A visited state's other actions' traces are zeroed (Singh & Sutton); default off (paper).",
            shared(&["agent.zero_other_traces=true"]),
            shared(&["agent.zero_other_traces=true"]),
        ),
        variant(
            "car-step-reward-0",
            "car: step reward 0",
            Choice::CarStepReward,
            "Two-goal car: 0 per step instead of −1 (ours).",
            None,
            shared(&["environment.step_reward=0"]),
        ),
        variant(
            "car-goal-rewards-1-2",
            "car: goals 1/2",
            Choice::CarGoalRewards,
            "Two-goal car: the left goal pays 1 and the right 2, instead of 50 and 100 (ours); with −1 per step \
             the left goal (86 steps) is now the better one.",
            None,
            shared(&["environment.left_goal_reward=1", "environment.right_goal_reward=2"]),
        ),
        variant(
            "car-step-limit",
            &format!("car: limit {limit}"),
            Choice::CarStepLimit,
            &format!("Two-goal car: episodes cut at {limit} steps instead of 1000 (ours)."),
            None,
            shared(&[limit_set.as_str()]),
        ),
        variant(
            "car-alpha-0.1",
            "car: α 0.1",
            Choice::CarAlpha,
            "Two-goal car: α = 0.1 instead of 0.5 (ours); REC's step size follows α (A1:34-36).",
            None,
            shared(&["agent.alpha=0.1"]),
        ),
        variant(
            "advantage-normalized",
            "advantage normalised",
            Choice::Advantage,
            "REC divides its advantage ρ − ρ̄ by its running root mean square, clips it to ±3 and moves σ on a \
             log scale (`rec.advantage = normalized`, docs/MODEL.md §7.6) instead of the raw update of Eq. 9-10 \
             (the default).",
            rec(&["rec.advantage=normalized"]),
            rec(&["rec.advantage=normalized"]),
        ),
    ]
}
