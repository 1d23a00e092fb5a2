//! One run: the agent-environment loop of Algorithm 1, and the run's generator.
//!
//! [`Learner`] ties together the parts a run is made of, the Q(λ)
//! [`agent`](crate::agent), a [`policy`](crate::policy) and one
//! [`control`](crate::control) per learnable parameter (exploration, λ, α),
//! all as type parameters, so the step loop is monomorphised and dispatches
//! nothing at run time.

use std::fmt;
use std::num::NonZeroUsize;

use rand::{Rng, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

use crate::ParameterError;
use crate::agent::{QLambda, QLambdaParams, Transition, ValueChanges, max_value_fast};
use crate::control::{Fixed, ParameterControl, StepFeedback};
use crate::env::{Environment, Step};
use crate::policy::{ParameterScale, Policy};

/// The generator every run uses: xoshiro256++, portable and bit-identical on
/// every platform.
pub type RunRng = Xoshiro256PlusPlus;

/// The generator of run `run` of the cell with key `cell` in an experiment
/// with seed `seed`. Nothing else feeds it, so a run's result does not depend
/// on thread count, scheduling, or which other runs or cells are computed.
///
/// The three numbers are folded through SplitMix64's finaliser (a bijection
/// on u64, so distinct runs of a cell never share a stream), and the result
/// seeds xoshiro256++ through SplitMix64, as its authors recommend.
///
/// ```
/// use rand::Rng;
/// let a = rec_lambda::run::run_rng(1, 42, 0).next_u64();
/// assert_eq!(a, rec_lambda::run::run_rng(1, 42, 0).next_u64());
/// assert_ne!(a, rec_lambda::run::run_rng(1, 42, 1).next_u64());
/// ```
pub fn run_rng(seed: u64, cell: u64, run: u64) -> RunRng {
    let key = mix(mix(mix(seed) ^ cell) ^ run);
    Xoshiro256PlusPlus::seed_from_u64(key)
}

/// SplitMix64's output function (Steele, Lea & Flood 2014).
fn mix(x: u64) -> u64 {
    let mut z = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// How an episode ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EpisodeEnd {
    /// A terminal state: the index of the goal into the environment's
    /// [`goal_names`](Environment::goal_names).
    Goal(usize),
    /// The step limit cut it (a truncation: the last step still bootstrapped).
    StepLimit,
}

/// What one episode produced.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Episode {
    /// Undiscounted return `Σ_t r_t`.
    pub episode_return: f64,
    /// Number of steps taken.
    pub length: u64,
    /// How it ended.
    pub end: EpisodeEnd,
}

/// The values a learner's parameter slots gave for one step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepParameters {
    /// The policy's exploration parameter (ε, τ or φ).
    pub exploration: f64,
    /// The trace decay λ.
    pub lambda: f64,
    /// The step size α.
    pub alpha: f64,
}

/// A part of a learner, or the environment it runs on, as errors name it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Component {
    /// The environment.
    Environment,
    /// The Q(λ) agent.
    Agent,
    /// The policy.
    Policy,
    /// The control of the exploration parameter.
    ExplorationControl,
    /// The control of λ.
    LambdaControl,
    /// The control of α.
    AlphaControl,
}

impl fmt::Display for Component {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Component::Environment => "environment",
            Component::Agent => "agent",
            Component::Policy => "policy",
            Component::ExplorationControl => "exploration control",
            Component::LambdaControl => "λ control",
            Component::AlphaControl => "α control",
        })
    }
}

/// Why a [`Learner`] could not be built, or not run on an environment: its
/// parts (or the environment) disagree. Each names the part, what it has and
/// what is needed.
///
/// ```
/// use rec_lambda::agent::{QLambda, QLambdaParams};
/// use rec_lambda::control::Fixed;
/// use rec_lambda::policy::EpsilonGreedy;
/// use rec_lambda::run::{Learner, LearnerError, Component};
///
/// let agent = QLambda::new(25, 4, QLambdaParams::new(0.1, 0.95, 0.9)?)?;
/// let err = Learner::new(agent, EpsilonGreedy::new(3), Fixed::new(0.1)).unwrap_err();
/// assert_eq!(err, LearnerError::Actions { part: Component::Policy, found: 3, reference: Component::Agent, expected: 4 });
/// assert_eq!(err.to_string(), "the policy is built for 3 actions but the agent has 4: build it for 4 actions");
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LearnerError {
    /// The agent could not be built with the environment's sizes and the
    /// parameters given ([`Learner::for_env`]).
    #[error("the agent cannot be built: {0}")]
    Agent(#[from] ParameterError),
    /// A part has another number of actions than the agent or environment.
    #[error(
        "the {part} is built for {found} actions but the {reference} has {expected}: build it for {expected} actions"
    )]
    Actions {
        /// The part at fault.
        part: Component,
        /// Its number of actions.
        found: usize,
        /// What it was compared with.
        reference: Component,
        /// The number of actions there.
        expected: usize,
    },
    /// A part with a per-state table has another number of states than the
    /// agent or environment.
    #[error(
        "the {part} is built for {found} states but the {reference} has {expected}: build it for {expected} states"
    )]
    States {
        /// The part at fault.
        part: Component,
        /// Its number of states.
        found: usize,
        /// What it was compared with.
        reference: Component,
        /// The number of states there.
        expected: usize,
    },
    /// The exploration control maps θ to the parameter on another scale
    /// than the policy's parameter has.
    #[error(
        "the exploration control is built for a {control}-scale parameter but the policy's parameter is \
         {policy}-scale: build the control with ParameterScale::{policy:?}"
    )]
    Scale {
        /// The control's scale.
        control: ParameterScale,
        /// The policy's scale.
        policy: ParameterScale,
    },
    /// A λ or α control can give values the parameter does not allow.
    #[error("the {part} gives values in [{low}, {high}], but allowed is {allowed}")]
    Values {
        /// The control at fault.
        part: Component,
        /// The smallest value it can give.
        low: f64,
        /// The largest value it can give.
        high: f64,
        /// What the parameter allows, in words.
        allowed: &'static str,
    },
}

/// A Q(λ) agent acting through policy `P`, with one control per learnable
/// parameter: `C` sets the policy's exploration parameter, `L` the trace
/// decay λ and `A` the step size α. `L` and `A` are [`Fixed`] at the
/// agent's [`QLambdaParams`] unless configured
/// ([`with_lambda_control`](Self::with_lambda_control),
/// [`with_alpha_control`](Self::with_alpha_control)).
///
/// The constructors refuse parts that disagree ([`LearnerError`]); the run
/// loops refuse an environment of other sizes.
///
/// # One step
///
/// A step is [`act`](Self::act) (A1:5-11), the environment's step (A1:12-13)
/// and [`learn`](Self::learn) (A1:14-36); [`run_continuing`](Self::run_continuing)
/// and [`run_episode`](Self::run_episode) loop over exactly these. Its
/// random draws come in this order: the exploration parameter (Eq. 8 under
/// REC-local), then λ, then α, then the policy's action selection, then the
/// environment. A [`Fixed`] control draws nothing. An episode starts with the
/// environment's reset, then the controls' `begin_episode` in the same order
/// (REC-global draws its θ there).
///
/// ```
/// use rec_lambda::agent::QLambdaParams;
/// use rec_lambda::control::Fixed;
/// use rec_lambda::env::{CrawlingRobot, Environment};
/// use rec_lambda::policy::EpsilonGreedy;
/// use rec_lambda::run::{run_rng, Learner};
///
/// let mut rng = run_rng(1, 0, 0);
/// let mut robot = CrawlingRobot::new(1.0);
/// let params = QLambdaParams::new(1.0, 0.95, 0.9)?;
/// let mut learner = Learner::for_env(&robot, params, EpsilonGreedy::new(4), Fixed::new(0.1))?;
/// let mut total = 0.0;
/// learner.run_continuing(&mut robot, 5000, &mut rng, |_, reward| total += reward)?;
/// assert!(total / 5000.0 > 2.0); // it learned to crawl (5.75 is the optimum)
/// # Ok::<(), rec_lambda::run::LearnerError>(())
/// ```
#[derive(Debug, Clone)]
pub struct Learner<P, C, L = Fixed, A = Fixed> {
    /// Action values and traces.
    pub agent: QLambda,
    /// How actions are chosen.
    pub policy: P,
    /// Who sets the policy's exploration parameter.
    pub control: C,
    /// Who sets λ.
    pub lambda_control: L,
    /// Who sets α.
    pub alpha_control: A,
    /// The state and parameters of the step [`act`](Self::act) began and
    /// [`learn`](Self::learn) has not finished.
    in_progress: Option<(usize, StepParameters)>,
}

impl<P: Policy, C: ParameterControl> Learner<P, C> {
    /// Puts the parts together, with λ and α fixed at the agent's
    /// parameters. Refuses a policy or control built for other sizes than
    /// the agent, and a control on another scale than the policy's.
    pub fn new(agent: QLambda, policy: P, control: C) -> Result<Self, LearnerError> {
        let QLambdaParams { lambda, alpha, .. } = *agent.params();
        let (states, actions) = (agent.num_states(), agent.num_actions());
        let learner = Self {
            agent,
            policy,
            control,
            lambda_control: Fixed::new(lambda),
            alpha_control: Fixed::new(alpha),
            in_progress: None,
        };
        learner.check_parts(states, actions, Component::Agent)?;
        Ok(learner)
    }

    /// A learner for `env`: the agent gets the environment's numbers of
    /// states and actions and `params`; the policy and control are checked
    /// against the environment as [`new`](Self::new) checks them.
    pub fn for_env<E: Environment>(
        env: &E,
        params: QLambdaParams,
        policy: P,
        control: C,
    ) -> Result<Self, LearnerError> {
        let (states, actions) = (env.num_states(), env.num_actions());
        let agent = QLambda::new(states, actions, params)?;
        let learner = Self {
            agent,
            policy,
            control,
            lambda_control: Fixed::new(params.lambda),
            alpha_control: Fixed::new(params.alpha),
            in_progress: None,
        };
        learner.check_parts(states, actions, Component::Environment)?;
        Ok(learner)
    }
}

impl<P: Policy, C: ParameterControl, L: ParameterControl, A: ParameterControl> Learner<P, C, L, A> {
    /// The learner with `lambda_control` in its λ slot. Refuses a control
    /// for other states than the agent's, or one that can give a λ outside
    /// [0, 1].
    pub fn with_lambda_control<L2: ParameterControl>(
        self,
        lambda_control: L2,
    ) -> Result<Learner<P, C, L2, A>, LearnerError> {
        let Self { agent, policy, control, alpha_control, .. } = self;
        let learner = Learner { agent, policy, control, lambda_control, alpha_control, in_progress: None };
        learner.check_parts(learner.agent.num_states(), learner.agent.num_actions(), Component::Agent)?;
        Ok(learner)
    }

    /// The learner with `alpha_control` in its α slot. Refuses a control
    /// for other states than the agent's, or one that can give an α outside
    /// (0, 1].
    pub fn with_alpha_control<A2: ParameterControl>(
        self,
        alpha_control: A2,
    ) -> Result<Learner<P, C, L, A2>, LearnerError> {
        let Self { agent, policy, control, lambda_control, .. } = self;
        let learner = Learner { agent, policy, control, lambda_control, alpha_control, in_progress: None };
        learner.check_parts(learner.agent.num_states(), learner.agent.num_actions(), Component::Agent)?;
        Ok(learner)
    }

    /// Checks that the learner fits `env`: the agent, and every part with a
    /// size, has the environment's numbers of states and actions. The run
    /// loops call it first.
    pub fn check_env<E: Environment>(&self, env: &E) -> Result<(), LearnerError> {
        let (states, actions) = (env.num_states(), env.num_actions());
        let reference = Component::Environment;
        if self.agent.num_actions() != actions {
            return Err(LearnerError::Actions {
                part: Component::Agent,
                found: self.agent.num_actions(),
                reference,
                expected: actions,
            });
        }
        if self.agent.num_states() != states {
            let found = self.agent.num_states();
            return Err(LearnerError::States { part: Component::Agent, found, reference, expected: states });
        }
        self.check_parts(states, actions, reference)
    }

    /// Checks the policy and the controls against `states` and `actions` of
    /// `reference`, the scale of the exploration control against the
    /// policy's, and the values the λ and α controls can give. (Which values
    /// of the exploration parameter a policy allows is checked with the
    /// policy: [`CellSpec::validated`](crate::experiment::CellSpec::validated).)
    fn check_parts(&self, states: usize, actions: usize, reference: Component) -> Result<(), LearnerError> {
        if self.policy.num_actions() != actions {
            let found = self.policy.num_actions();
            return Err(LearnerError::Actions { part: Component::Policy, found, reference, expected: actions });
        }
        self.check_tables(states, reference)?;
        let policy = self.policy.scale();
        if let Some(control) = self.control.scale()
            && control != policy
        {
            return Err(LearnerError::Scale { control, policy });
        }
        check_values(Component::LambdaControl, self.lambda_control.value_range(), "0 ≤ λ ≤ 1", |low, high| {
            low >= 0.0 && high <= 1.0 && low <= high
        })?;
        let alpha = self.alpha_control.value_range();
        check_values(Component::AlphaControl, alpha, "0 < α ≤ 1", |low, high| {
            low > 0.0 && high <= 1.0 && low <= high
        })?;
        // The step loop credits every traced pair with a CONSTANT α slot's
        // one value (`ParameterControl::CONSTANT`).
        check_values(Component::AlphaControl, alpha, "one value, as the control is CONSTANT", |low, high| {
            !A::CONSTANT || low == high
        })
    }

    /// Checks every part with a table per state (the policy and the
    /// controls) against `states` of `reference`. Their `num_states()`
    /// never changes during a run ([`ParameterControl::num_states`],
    /// [`Policy::num_states`]), so a run checks them once, when it begins;
    /// the step loop then reads the controls' tables unchecked
    /// ([`ParameterControl::parameter_unchecked`]).
    fn check_tables(&self, states: usize, reference: Component) -> Result<(), LearnerError> {
        let tables = [
            (Component::Policy, self.policy.num_states()),
            (Component::ExplorationControl, self.control.num_states()),
            (Component::LambdaControl, self.lambda_control.num_states()),
            (Component::AlphaControl, self.alpha_control.num_states()),
        ];
        for (part, found) in tables {
            if let Some(found) = found
                && found != states
            {
                return Err(LearnerError::States { part, found, reference, expected: states });
            }
        }
        Ok(())
    }

    /// [`check_tables`](Self::check_tables) against the agent, for `act`
    /// and `learn`: the parts are public fields, and one built for other
    /// states may have been put there since the learner was built.
    fn check_tables_against_agent(&self) {
        if let Err(error) = self.check_tables(self.agent.num_states(), Component::Agent) {
            panic!("{error}");
        }
    }

    /// The parameters of the step [`act`](Self::act) began, until
    /// [`learn`](Self::learn) finishes it; `None` between steps.
    pub fn step_parameters(&self) -> Option<StepParameters> {
        self.in_progress.map(|(_, parameters)| parameters)
    }

    /// Starts an episode (or the one endless episode of a continuing task):
    /// clears the traces, then calls the controls' `begin_episode` in slot
    /// order (exploration, λ, α). Call it after the environment's reset, as
    /// the run loops do, to draw in the same order.
    pub fn begin_episode<R: Rng + ?Sized>(&mut self, rng: &mut R) {
        self.agent.begin_episode();
        self.control.begin_episode(rng);
        self.lambda_control.begin_episode(rng);
        self.alpha_control.begin_episode(rng);
        self.in_progress = None;
    }

    /// Ends an episode with undiscounted return `episode_return`: the
    /// controls learn from it (REC-global, Eq. 13), in slot order.
    pub fn end_episode(&mut self, episode_return: f64) {
        self.control.end_episode(episode_return);
        self.lambda_control.end_episode(episode_return);
        self.alpha_control.end_episode(episode_return);
    }

    /// The first half of a step, A1:5-11: the slots draw this step's
    /// parameters (exploration, then λ, then α) and the policy selects the
    /// action in `state`, which is returned. The parameters are kept for
    /// [`learn`](Self::learn).
    ///
    /// # Panics
    ///
    /// If `state` is not one of the agent's, or if a part with a table per
    /// state has been replaced by one for other states than the agent's.
    pub fn act<R: Rng + ?Sized>(&mut self, state: usize, rng: &mut R) -> usize {
        let states = self.agent.num_states();
        assert!(state < states, "state {state} of a learner for {states} states");
        self.check_tables_against_agent();
        // SAFETY: the state and the controls' tables are checked just now.
        let parameters = unsafe { self.parameters(state, rng) };
        // SAFETY: the state is checked just now; the width is the agent's.
        let action = unsafe { self.select(state, self.agent.num_actions(), &parameters, rng) };
        self.in_progress = Some((state, parameters));
        action
    }

    /// The second half of a step, A1:14-36, for the transition from the
    /// state [`act`](Self::act) was called with: the Q(λ) update with the
    /// step's λ and α, VDBE's Eq. 7 with the step's exploration parameter,
    /// and REC-local's feedback ρ. After a terminal transition (or when the
    /// caller cuts an episode), call [`end_episode`](Self::end_episode).
    ///
    /// # Panics
    ///
    /// Without an `act` before it (each `act` allows one `learn`), if the
    /// transition starts in another state than that `act`, if its action or
    /// successor is not one of the agent's, or if a part with a table per
    /// state has been replaced by one for other states than the agent's.
    pub fn learn(&mut self, transition: &Transition) {
        let Some((state, parameters)) = self.in_progress.take() else {
            panic!("learn without act: call act(state) first, then learn with the transition it led to");
        };
        assert_eq!(transition.state, state, "the transition must start in the state act was called with");
        let states = self.agent.num_states();
        assert!(transition.next_state < states, "successor {} of a learner for {states} states", transition.next_state);
        // Checked again, not only by act: `agent` is a public field, and a
        // smaller table may have been put there since; so are the parts.
        assert!(state < states, "state {state} of a learner for {states} states");
        self.check_tables_against_agent();
        // SAFETY: both states and the controls' tables checked just now; the
        // width is the agent's. Not `A::CONSTANT`: between steps the caller may have
        // listed pairs with another α through the public `agent`.
        unsafe { self.update(transition, self.agent.num_actions(), &parameters, false) };
    }

    /// A1:5-6 — this step's parameters: the exploration parameter (Eq. 8
    /// under REC-local), then λ, then α.
    ///
    /// # Safety
    ///
    /// `state` is one of the agent's, and the controls' tables are the
    /// agent's size ([`check_tables`](Self::check_tables) has passed).
    #[inline(always)]
    unsafe fn parameters<R: Rng + ?Sized>(&mut self, state: usize, rng: &mut R) -> StepParameters {
        // SAFETY: `state` is below every control's `num_states()`, by the
        // caller's promise.
        unsafe {
            let exploration = self.control.parameter_unchecked(state, rng);
            let lambda = self.lambda_control.parameter_unchecked(state, rng);
            let alpha = self.alpha_control.parameter_unchecked(state, rng);
            StepParameters { exploration, lambda, alpha }
        }
    }

    /// A1:7-11 — the policy's action in `state`, from a row of `actions`
    /// values (the agent's number of actions; see [`step`](Self::step)).
    ///
    /// # Safety
    ///
    /// `state` is one of the agent's and `actions` its number of actions
    /// ([`QLambda::row_unchecked`]).
    #[inline(always)]
    unsafe fn select<R: Rng + ?Sized>(
        &mut self,
        state: usize,
        actions: usize,
        parameters: &StepParameters,
        rng: &mut R,
    ) -> usize {
        // SAFETY: the caller's promise.
        let values = unsafe { self.agent.row_unchecked(state, actions) };
        self.policy.select(values, state, parameters.exploration, rng)
    }

    /// A1:14-36 for `t` with this step's `parameters`, on rows of `actions`
    /// values (the agent's number of actions).
    ///
    /// Always inlined, and with it [`QLambda::learn`] and the trace list's
    /// pass: the step loop then compiles as one function, as it did before
    /// `step` was split into act and learn.
    ///
    /// `uniform_alpha` is [`QLambda::learn_unchecked`]'s: every listed pair
    /// has this step's α.
    ///
    /// # Safety
    ///
    /// Both states of `t` are the agent's and `actions` is its number of
    /// actions ([`QLambda::learn_unchecked`]); the controls' tables are the
    /// agent's size ([`check_tables`](Self::check_tables) has passed).
    #[inline(always)]
    unsafe fn update(&mut self, t: &Transition, actions: usize, parameters: &StepParameters, uniform_alpha: bool) {
        // A1:14-31 — Q(λ) update with the step's λ and α; VDBE adapts ε(s_e)
        // from each change with the step's φ (Eq. 7).
        let StepParameters { exploration, lambda, alpha } = *parameters;
        let policy = &mut self.policy;
        let width = NonZeroUsize::new(actions).expect("a learner has at least one action");
        // SAFETY: the caller's promise.
        unsafe {
            self.agent.learn_unchecked(
                t,
                width,
                lambda,
                alpha,
                uniform_alpha,
                P::OBSERVES_VALUE_CHANGES.then_some(
                    #[inline(always)]
                    |changes| match changes {
                        ValueChanges::One((s_e, change)) => policy.observe_value_change(s_e, change, exploration),
                        ValueChanges::Two(two) => policy.observe_value_change_pair(two, exploration),
                    },
                ),
            )
        };
        // A1:32-36 — local REC, with ρ from the updated values (and
        // REC-segment, with the reward).
        if self.control.wants_step_feedback()
            || self.lambda_control.wants_step_feedback()
            || self.alpha_control.wants_step_feedback()
        {
            // SAFETY: the caller's promise.
            let next_row = unsafe { self.agent.row_unchecked(t.next_state, actions) };
            let next_value = (!t.terminal).then(|| max_value_fast(next_row));
            let feedback = StepFeedback { reward: t.reward, next_value, gamma: self.agent.params().gamma };
            // SAFETY: the caller's promise.
            unsafe {
                self.control.observe_step_unchecked(t.state, &feedback);
                self.lambda_control.observe_step_unchecked(t.state, &feedback);
                self.alpha_control.observe_step_unchecked(t.state, &feedback);
            }
        }
    }

    /// One pass through Algorithm 1's loop body (lines 5-36) from `state`:
    /// act, the environment's step, learn, on rows of `actions` values.
    ///
    /// `actions` is the environment's `num_actions()`, read once by
    /// [`begin_run`](Self::begin_run), not the agent's stored count: for a
    /// task whose action set is fixed it is a constant, so this loop is
    /// compiled for it, every scan over a row unrolled. Tasks whose action
    /// count is known only at run time (the toy-text tables, a configured
    /// two-goal car) run it with that width. No row read costs a bounds
    /// check: each state is checked once, when the environment gives it.
    ///
    /// # Safety
    ///
    /// `state` is one of the agent's states, `actions` its number of
    /// actions, and the controls' tables are the agent's size
    /// ([`check_tables`](Self::check_tables) has passed). The successor
    /// returned is then one of its states too.
    #[inline(always)]
    unsafe fn step<E: Environment, R: Rng + ?Sized>(
        &mut self,
        env: &mut E,
        state: usize,
        actions: usize,
        rng: &mut R,
    ) -> Step {
        // A1:5-11
        // SAFETY: the caller's promise.
        let parameters = unsafe { self.parameters(state, rng) };
        // SAFETY: the caller's promise.
        let action = unsafe { self.select(state, actions, &parameters, rng) };
        // A1:12-13
        let step = env.step(action, rng);
        self.check_state(step.state);
        // A1:14-36
        let transition =
            Transition { state, action, reward: step.reward, next_state: step.state, terminal: step.terminal };
        // SAFETY: `state` and the tables by the caller's promise, the
        // successor checked just now. A fixed α slot lists every pair with
        // its one α: the loops that call this begin with an empty trace list
        // (`begin_run`), and nothing else can list a pair during them.
        unsafe { self.update(&transition, actions, &parameters, A::CONSTANT) };
        step
    }

    /// Panics unless `state`, which the environment gave, is one of the
    /// agent's (and so of the environment's, [`check_env`](Self::check_env)).
    #[inline(always)]
    fn check_state(&self, state: usize) {
        // (A constant message: a formatted one grows the step loop.)
        assert!(state < self.agent.num_states(), "the environment gave a state outside its num_states()");
    }

    /// The start of a run: checks the environment's sizes
    /// ([`check_env`](Self::check_env)), resets it and begins an episode.
    /// Returns the start state and the row width of the run's steps, both
    /// checked against the agent.
    fn begin_run<E: Environment, R: Rng + ?Sized>(
        &mut self,
        env: &mut E,
        rng: &mut R,
    ) -> Result<(usize, usize), LearnerError> {
        self.check_env(env)?;
        // Read once and checked: an environment whose count changed since
        // `check_env` read it must not widen the rows.
        let actions = env.num_actions();
        assert_eq!(actions, self.agent.num_actions(), "the environment's num_actions() changed during the run");
        let state = env.reset(rng);
        self.check_state(state);
        self.begin_episode(rng);
        Ok((state, actions))
    }

    /// A continuing task for `steps` steps from the environment's start
    /// state; `on_reward(t, r)` sees every reward. Refuses an environment of
    /// other sizes ([`check_env`](Self::check_env)) before it draws anything.
    pub fn run_continuing<E: Environment, R: Rng + ?Sized>(
        &mut self,
        env: &mut E,
        steps: u64,
        rng: &mut R,
        mut on_reward: impl FnMut(u64, f64),
    ) -> Result<(), LearnerError> {
        self.run_continuing_observed(env, steps, rng, |t, reward, _| on_reward(t, reward))
    }

    /// [`run_continuing`](Self::run_continuing), with `on_step(t, r, self)`
    /// after every step: what a recorder that reads the learner (its learned
    /// means, say) needs. The draws and results are the same.
    pub fn run_continuing_observed<E: Environment, R: Rng + ?Sized>(
        &mut self,
        env: &mut E,
        steps: u64,
        rng: &mut R,
        mut on_step: impl FnMut(u64, f64, &Self),
    ) -> Result<(), LearnerError> {
        let (mut state, actions) = self.begin_run(env, rng)?;
        for t in 0..steps {
            // SAFETY: the start state, the width and the controls' tables
            // are checked by `begin_run` (`check_env`), every later state by
            // the step that returned it; nothing can replace a part meanwhile.
            let step = unsafe { self.step(env, state, actions, rng) };
            on_step(t, step.reward, self);
            state = step.state;
        }
        Ok(())
    }

    /// One episode of at most `max_steps` steps. Refuses an environment of
    /// other sizes ([`check_env`](Self::check_env)) before it draws anything.
    pub fn run_episode<E: Environment, R: Rng + ?Sized>(
        &mut self,
        env: &mut E,
        max_steps: u64,
        rng: &mut R,
    ) -> Result<Episode, LearnerError> {
        let (mut state, actions) = self.begin_run(env, rng)?;
        let mut episode = Episode { episode_return: 0.0, length: 0, end: EpisodeEnd::StepLimit };
        while episode.length < max_steps {
            // SAFETY: as in `run_continuing_observed`.
            let step = unsafe { self.step(env, state, actions, rng) };
            episode.episode_return += step.reward;
            episode.length += 1;
            if step.terminal {
                episode.end = EpisodeEnd::Goal(env.goal_reached());
                break;
            }
            state = step.state;
        }
        self.end_episode(episode.episode_return);
        Ok(episode)
    }
}

/// Checks that the values `[low, high]` a control can give are allowed.
fn check_values(
    part: Component,
    (low, high): (f64, f64),
    allowed: &'static str,
    allows: impl Fn(f64, f64) -> bool,
) -> Result<(), LearnerError> {
    if allows(low, high) { Ok(()) } else { Err(LearnerError::Values { part, low, high, allowed }) }
}
