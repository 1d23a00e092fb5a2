//! The mountain cars: hand-computed steps, Gymnasium equality over long
//! trajectories, the two-goal task's goals under random and planned
//! behaviour, and the grid encoder with its tabular adapter.

use rand::RngExt;
use rec_lambda::env::{
    ContinuousEnvironment, Environment, GridEncoder, GridError, MOUNTAIN_CAR_BINS, MountainCar, ObservationError,
    StateEncoder, Tabular, TwoGoalMountainCar, TwoGoalSettings, TwoGoalSettingsError,
};
use rec_lambda::run::{RunRng, run_rng};

fn rng() -> RunRng {
    run_rng(1, 0, 0)
}

/// `car` put at `(x, v)`.
fn at<E: ContinuousEnvironment>(mut car: E, x: f64, v: f64) -> E {
    car.set_state(&[x, v]).expect("a state on the track");
    car
}

// ---------------------------------------------------------------------------
// Classic mountain car: single steps by hand.
// ---------------------------------------------------------------------------

#[test]
fn classic_ordinary_step() {
    // x = −0.5, v = 0, action 2 (push +1):
    //   cos(3·−0.5) = cos(−1.5) = 0.0707372016677029
    //   v = 0 + (1·0.001 − 0.0707372016677029·0.0025)
    //     = 0.001 − 0.000176843004169257 = 0.000823156995830743
    //   x = −0.5 + 0.000823156995830743 = −0.499176843004169257
    let mut car = at(MountainCar::new(), -0.5, 0.0);
    let out = car.step(2, &mut rng());
    assert!((car.velocity() - 0.000823156995830743).abs() < 1e-17);
    assert!((car.position() - -0.49917684300416926).abs() < 1e-16);
    assert_eq!((out.reward, out.terminal), (-1.0, false));
}

#[test]
fn classic_left_wall_stops_the_car() {
    // x = −1.19, v = −0.02, action 0 (push −1):
    //   cos(3·−1.19) = cos(−3.57) = −0.9096285273579445, gravity term
    //   −0.0025·cos = +0.002274071318394861
    //   v = −0.02 + (−0.001 + 0.002274071318394861) = −0.018725928681605139
    //   x = −1.19 − 0.018725928681605139 = −1.208725… → clipped to −1.2
    //   x = −1.2 and v < 0 → v = 0 (the inelastic wall)
    let mut car = at(MountainCar::new(), -1.19, -0.02);
    let out = car.step(0, &mut rng());
    assert_eq!(car.observation(), &[-1.2, 0.0]);
    assert_eq!((out.reward, out.terminal), (-1.0, false));
}

#[test]
fn classic_velocity_and_right_end_clip() {
    // x = −1.0, v = 0.069, action 2: cos(−3) = −0.9899924966004454
    //   v = 0.069 + (0.001 + 0.0024749812415011136) = 0.072475 → clipped to 0.07
    //   x = −1.0 + 0.07
    let mut car = at(MountainCar::new(), -1.0, 0.069);
    car.step(2, &mut rng());
    assert_eq!(car.observation(), &[-1.0 + 0.07, 0.07]);
    // x = 0.58, v = 0.07, action 2: cos(1.74) = −0.168397…, so v grows past
    // 0.07 and is clipped; x = 0.65 → clipped to the right end 0.6.
    let mut car = at(MountainCar::new(), 0.58, 0.07);
    let out = car.step(2, &mut rng());
    assert_eq!(car.observation(), &[0.6, 0.07]);
    assert!(out.terminal);
}

#[test]
fn classic_right_goal_is_terminal() {
    // x = 0.49, v = 0.02, action 1 (no push): cos(1.47) = 0.10062573338693173
    //   v = 0.02 + (0 − 0.00025156433346732934) = 0.01974843566653267
    //   x = 0.49 + 0.01974843566653267 = 0.5097484356665327 ≥ 0.5, v ≥ 0
    let mut car = at(MountainCar::new(), 0.49, 0.02);
    let out = car.step(1, &mut rng());
    assert!((car.velocity() - 0.01974843566653267).abs() < 1e-17);
    assert!((car.position() - 0.5097484356665327).abs() < 1e-16);
    assert_eq!((out.reward, out.terminal), (-1.0, true));
    assert_eq!(car.goal_names()[car.goal_reached()], "goal");
    // Just short of the flag: x = 0.48 + 0.0197… < 0.5, not terminal.
    let mut car = at(MountainCar::new(), 0.48, 0.02);
    assert!(!car.step(1, &mut rng()).terminal);
}

#[test]
fn classic_reset_draws_the_start_from_the_run_generator() {
    let mut rng = rng();
    let mut car = MountainCar::new();
    let mut starts = Vec::new();
    for _ in 0..1000 {
        car.reset(&mut rng);
        let x = car.position();
        assert!((-0.6..-0.4).contains(&x), "start {x}");
        assert_eq!(car.velocity(), 0.0);
        starts.push(x);
    }
    // Spread over the interval, and reproducible from the seed.
    let mean = starts.iter().sum::<f64>() / starts.len() as f64;
    assert!((mean - -0.5).abs() < 0.01, "mean start {mean}");
    let mut again = run_rng(1, 0, 0);
    car.reset(&mut again);
    assert_eq!(car.position(), starts[0]);
    assert_eq!(MountainCar::DEFAULT_MAX_STEPS, 200);
    assert_eq!(car.num_actions(), 3);
}

#[test]
fn set_state_refuses_impossible_states() {
    let mut car = MountainCar::new();
    assert_eq!(car.set_state(&[0.0]), Err(ObservationError::Length { expected: 2, got: 1 }));
    assert!(matches!(car.set_state(&[-1.3, 0.0]), Err(ObservationError::OutOfBounds { index: 0, .. })));
    assert!(matches!(car.set_state(&[0.0, 0.08]), Err(ObservationError::OutOfBounds { index: 1, .. })));
    assert!(car.set_state(&[f64::NAN, 0.0]).is_err());
    // Refused states leave the car where it was.
    assert_eq!(car.observation(), &[-0.5, 0.0]);
    assert!(car.set_state(&[-1.2, 0.07]).is_ok());
}

// ---------------------------------------------------------------------------
// Classic mountain car against an independent transcription of Gymnasium.
// ---------------------------------------------------------------------------

/// Gymnasium's `MountainCarEnv.step` (gymnasium/envs/classic_control/
/// mountain_car.py), transcribed line by line with Python's float semantics
/// (IEEE double; `np.clip` of a float64 is max-then-min):
///
/// ```text
/// velocity += (action - 1) * self.force + math.cos(3 * position) * (-self.gravity)
/// velocity = np.clip(velocity, -self.max_speed, self.max_speed)
/// position += velocity
/// position = np.clip(position, self.min_position, self.max_position)
/// if position == self.min_position and velocity < 0:
///     velocity = 0
/// terminated = bool(position >= self.goal_position and velocity >= self.goal_velocity)
/// reward = -1.0
/// ```
///
/// with force 0.001, gravity 0.0025, max_speed 0.07, positions [−1.2, 0.6],
/// goal_position 0.5, goal_velocity 0. `math.cos` is the platform's; here it
/// is the correctly rounded `rec_lambda::math::cos`, which glibc's `cos`
/// differs from on about 1 in 700 of the car's arguments (two of the
/// trajectories below meet one: the 9th and 17th seeded starts, at steps 117
/// and 99, where the velocities then differ in the last bit).
fn gymnasium_step(position: f64, velocity: f64, action: i64) -> (f64, f64, bool) {
    let (force, gravity, max_speed) = (0.001, 0.0025, 0.07);
    let (min_position, max_position, goal_position, goal_velocity) = (-1.2, 0.6, 0.5, 0.0);
    let mut velocity = velocity;
    let mut position = position;
    velocity += (action - 1) as f64 * force + rec_lambda::math::cos(3.0 * position) * (-gravity);
    velocity = f64::min(f64::max(velocity, -max_speed), max_speed);
    position += velocity;
    position = f64::min(f64::max(position, min_position), max_position);
    if position == min_position && velocity < 0.0 {
        velocity = 0.0;
    }
    let terminated = position >= goal_position && velocity >= goal_velocity;
    (position, velocity, terminated)
}

/// Runs `actions` from `(x, v)` in both implementations and compares every
/// step exactly. Returns (steps taken, wall stops, whether it ended).
fn compare_with_gymnasium(x: f64, v: f64, actions: impl Fn(usize, f64) -> usize, steps: usize) -> (usize, usize, bool) {
    let mut rng = rng();
    let mut car = at(MountainCar::new(), x, v);
    let (mut gx, mut gv) = (x, v);
    let mut wall_stops = 0;
    for t in 0..steps {
        let a = actions(t, gv);
        let out = car.step(a, &mut rng);
        let (nx, nv, done) = gymnasium_step(gx, gv, a as i64);
        let pre_clip = gx + (gv + ((a as f64 - 1.0) * 0.001 - (3.0 * gx).cos() * 0.0025));
        if nx == -1.2 && pre_clip < -1.2 {
            wall_stops += 1;
        }
        (gx, gv) = (nx, nv);
        assert_eq!(car.observation(), &[gx, gv], "step {t}");
        assert_eq!(out.terminal, done, "step {t}");
        assert_eq!(out.reward, -1.0);
        if done {
            return (t + 1, wall_stops, true);
        }
    }
    (steps, wall_stops, false)
}

#[test]
fn classic_equals_gymnasium_over_a_fixed_action_pattern() {
    // 150 steps from (−0.5, 0): left 6, right 37, left 43 (which reaches the
    // left wall), then right, in a repeating pattern that also coasts.
    let pattern = |t: usize, _v: f64| match t {
        0..6 => 0,
        6..43 => 2,
        43..86 => 0,
        86..90 => 1,
        _ => 2,
    };
    let (steps, wall_stops, ended) = compare_with_gymnasium(-0.5, 0.0, pattern, 150);
    assert!(wall_stops >= 1, "the pattern should hit the left wall");
    // From standing at the left wall, full right reaches the flag.
    assert!(ended && steps <= 150, "steps {steps}");
    // A cycle of all three actions, never reaching the goal.
    let cycle = |t: usize, _v: f64| [0, 0, 1, 2, 2, 2, 1, 0][t % 8];
    let (steps, _, ended) = compare_with_gymnasium(-0.5, 0.0, cycle, 150);
    assert_eq!((steps, ended), (150, false));
    // Starts drawn as Gymnasium would, from 20 seeds.
    let mut rng = run_rng(99, 0, 0);
    for _ in 0..20 {
        let x = rng.random_range(-0.6..-0.4);
        let actions = |t: usize, _v: f64| (t / 7) % 3;
        compare_with_gymnasium(x, 0.0, actions, 150);
    }
}

#[test]
fn classic_equals_gymnasium_under_energy_pumping() {
    // Push in the direction of motion (left when at rest): the textbook
    // solution, which reaches the flag within Gymnasium's 200 steps.
    let pump = |_t: usize, v: f64| if v > 0.0 { 2 } else { 0 };
    let (steps, _, ended) = compare_with_gymnasium(-0.5, 0.0, pump, 200);
    assert!(ended, "energy pumping should reach the goal");
    assert!(steps <= MountainCar::DEFAULT_MAX_STEPS as usize, "steps {steps}");
}

// ---------------------------------------------------------------------------
// Two-goal mountain car: single steps by hand.
// ---------------------------------------------------------------------------

#[test]
fn two_goal_layout() {
    let car = TwoGoalMountainCar::default();
    assert_eq!(car.num_actions(), 5);
    assert_eq!(car.goal_names(), &["right_goal", "left_goal"]);
    assert_eq!(TwoGoalMountainCar::RIGHT_GOAL, 0);
    assert_eq!(TwoGoalMountainCar::LEFT_GOAL, 1);
    assert_eq!(TwoGoalMountainCar::DEFAULT_MAX_STEPS, 1000);
    assert_eq!(car.observation_bounds(), (&[-1.2, -0.07][..], &[0.6, 0.07][..]));
}

#[test]
fn two_goal_ordinary_step_with_half_push() {
    // From the start (−0.5, 0), action 1 = acceleration −0.5:
    //   v = 0 + (−0.5·0.001 − cos(−1.5)·0.0025)
    //     = −0.0005 − 0.000176843004169257 = −0.000676843004169257
    //   x = −0.5 − 0.000676843004169257 = −0.500676843004169257
    let mut rng = rng();
    let mut car = TwoGoalMountainCar::default();
    car.reset(&mut rng);
    assert_eq!(car.observation(), &[-0.5, 0.0]);
    let out = car.step(1, &mut rng);
    assert!((car.velocity() - -0.000676843004169257).abs() < 1e-17);
    assert!((car.position() - -0.5006768430041693).abs() < 1e-16);
    assert_eq!((out.reward, out.terminal), (-1.0, false));
}

#[test]
fn two_goal_left_goal() {
    // The classic wall step above: (−1.19, −0.02), action 0 = −1:
    // x + v = −1.2087… ≤ −1.2 → clipped to −1.2, v zeroed: the left goal.
    // Reward −1 + 50 = 49.
    let mut car = at(TwoGoalMountainCar::default(), -1.19, -0.02);
    let out = car.step(0, &mut rng());
    assert_eq!(car.observation(), &[-1.2, 0.0]);
    assert_eq!((out.reward, out.terminal), (49.0, true));
    assert_eq!(car.goal_reached(), TwoGoalMountainCar::LEFT_GOAL);
    assert_eq!(car.goal_names()[car.goal_reached()], "left_goal");
}

#[test]
fn two_goal_right_goal() {
    // The classic goal step above: (0.49, 0.02), action 2 = no push:
    // x = 0.5097… ≥ 0.5: the right goal. Reward −1 + 100 = 99.
    let mut car = at(TwoGoalMountainCar::default(), 0.49, 0.02);
    let out = car.step(2, &mut rng());
    assert!((car.position() - 0.5097484356665327).abs() < 1e-16);
    assert_eq!((out.reward, out.terminal), (99.0, true));
    assert_eq!(car.goal_reached(), TwoGoalMountainCar::RIGHT_GOAL);
}

#[test]
fn two_goal_configured_goals_and_rewards() {
    let settings = TwoGoalSettings {
        step_reward: -2.0,
        left_goal_reward: 10.0,
        right_goal_reward: 30.0,
        left_goal_position: -1.1,
        right_goal_position: 0.4,
        accelerations: vec![-1.0, 0.0, 1.0],
        ..Default::default()
    };
    // (−1.05, −0.06), action 1 = no push: cos(−3.15) = −0.999964658471342
    //   v = −0.06 + 0.0025·0.999964658… = −0.05750008835382164
    //   x = −1.1075000883538217 ≤ −1.1: the left goal, on the open track
    //   (not clipped, velocity kept). Reward −2 + 10 = 8.
    let mut car = at(TwoGoalMountainCar::new(settings.clone()).unwrap(), -1.05, -0.06);
    let out = car.step(1, &mut rng());
    assert!((car.position() - -1.1075000883538217).abs() < 1e-15);
    assert!((car.velocity() - -0.05750008835382164).abs() < 1e-16);
    assert_eq!((out.reward, out.terminal, car.goal_reached()), (8.0, true, 1));
    // (0.39, 0.02) → x ≈ 0.41 ≥ 0.4: the right goal, reward −2 + 30.
    let mut car = at(TwoGoalMountainCar::new(settings).unwrap(), 0.39, 0.02);
    let out = car.step(1, &mut rng());
    assert_eq!((out.reward, out.terminal, car.goal_reached()), (28.0, true, 0));
}

#[test]
#[should_panic(expected = "action 5")]
fn two_goal_refuses_an_unknown_action() {
    TwoGoalMountainCar::default().step(5, &mut rng());
}

#[test]
fn two_goal_settings_validation() {
    let bad = |f: fn(&mut TwoGoalSettings)| {
        let mut s = TwoGoalSettings::default();
        f(&mut s);
        s.validate().unwrap_err()
    };
    let name = |e: TwoGoalSettingsError| match e {
        TwoGoalSettingsError::Parameter(p) => p.name,
        TwoGoalSettingsError::NoActions => "accelerations (empty)",
    };
    assert_eq!(name(bad(|s| s.start_position = -1.3)), "start_position");
    assert_eq!(name(bad(|s| s.start_position = 0.5)), "start_position");
    assert_eq!(name(bad(|s| s.accelerations.clear())), "accelerations (empty)");
    assert_eq!(name(bad(|s| s.accelerations[2] = f64::NAN)), "accelerations");
    assert_eq!(name(bad(|s| s.force = f64::INFINITY)), "force");
    assert_eq!(name(bad(|s| s.gravity = -0.1)), "gravity");
    assert_eq!(name(bad(|s| s.max_speed = 0.0)), "max_speed");
    assert_eq!(name(bad(|s| s.step_reward = f64::NAN)), "step_reward");
    assert_eq!(name(bad(|s| s.max_position = -1.2)), "max_position");
    assert_eq!(name(bad(|s| s.left_goal_position = -1.3)), "left_goal_position");
    assert_eq!(name(bad(|s| s.right_goal_position = 0.7)), "right_goal_position");
    assert_eq!(name(bad(|s| s.start_velocity = 0.08)), "start_velocity");
    let err = bad(|s| s.accelerations.clear());
    assert!(err.to_string().contains("accelerations is empty"), "{err}");
    assert!(TwoGoalMountainCar::new(TwoGoalSettings { max_speed: -1.0, ..Default::default() }).is_err());
}

#[test]
fn two_goal_settings_as_configuration() {
    let text = r#"
        step_reward = -1.0
        left_goal_reward = 50.0
        right_goal_reward = 100.0
        start_position = -0.5
        start_velocity = 0.0
        accelerations = [-1.0, -0.5, 0.0, 0.5, 1.0]
        force = 0.001
        gravity = 0.0025
        max_speed = 0.07
        min_position = -1.2
        max_position = 0.6
        left_goal_position = -1.2
        right_goal_position = 0.5
    "#;
    let full: TwoGoalSettings = toml::from_str(text).unwrap();
    assert_eq!(full, TwoGoalSettings::default());
    let empty: TwoGoalSettings = toml::from_str("").unwrap();
    assert_eq!(empty, TwoGoalSettings::default());
    assert!(toml::from_str::<TwoGoalSettings>("right_reward = 1.0").is_err());
    let json = serde_json::to_string(&TwoGoalSettings::default()).unwrap();
    let back: TwoGoalSettings = serde_json::from_str(&json).unwrap();
    assert_eq!(back, TwoGoalSettings::default());
}

// ---------------------------------------------------------------------------
// Two-goal mountain car: random and planned behaviour.
// ---------------------------------------------------------------------------

/// Counts of how `episodes` episodes of a random policy ended:
/// (right goal, left goal, step limit). Each random action is held for
/// `hold` steps.
fn random_outcomes(episodes: usize, max_steps: usize, hold: usize, seed: u64) -> [usize; 3] {
    let mut rng = run_rng(seed, 0, 0);
    let mut car = TwoGoalMountainCar::default();
    let mut counts = [0; 3];
    for _ in 0..episodes {
        car.reset(&mut rng);
        let mut end = 2;
        let mut action = 0;
        for t in 0..max_steps {
            if t % hold == 0 {
                action = rng.random_range(0..car.num_actions());
            }
            if car.step(action, &mut rng).terminal {
                end = car.goal_reached();
                break;
            }
        }
        counts[end] += 1;
    }
    counts
}

#[test]
fn random_actions_mostly_run_out_of_time_and_never_find_the_right_goal() {
    // Uniform random actions, drawn anew every step, average to no push: the
    // car jitters near the valley floor. Measured with this seed: right 0,
    // left 3, step limit 297 (other seeds: left 0-4).
    let [right, left, limit] = random_outcomes(300, 1000, 1, 1);
    assert_eq!(right, 0, "right {right}, left {left}, limit {limit}");
    assert!(left >= right);
    assert!(limit >= 280, "right {right}, left {left}, limit {limit}");
}

#[test]
fn random_actions_without_a_limit_end_at_the_left_goal() {
    // The same random walk, left to run until a goal (cap 100 000 steps):
    // the left hill needs far less energy (height sin(3x): 0.44 at −1.2,
    // 1.0 at 0.5), so the random walk of the energy crosses it first.
    // Measured with this seed: right 1, left 299, none capped.
    let [right, left, limit] = random_outcomes(300, 100_000, 1, 1);
    assert_eq!(limit, 0);
    assert!(left >= 285 && right <= 10, "right {right}, left {left}");
}

#[test]
fn persistent_random_actions_prefer_the_left_goal() {
    // Random actions held for 10 steps (persistence builds momentum), the
    // the model document's 1000-step limit. Measured with this seed: right 32, left 214,
    // step limit 54 (seeds 1-5: right 32-45, left 198-214).
    let [right, left, limit] = random_outcomes(300, 1000, 10, 1);
    assert!(left >= 3 * right, "right {right}, left {left}, limit {limit}");
    assert!(left >= 150, "right {right}, left {left}, limit {limit}");
}

/// Runs an open-loop plan (`plan(t)` is the action at step `t`) from the
/// start: (steps, return, goal or None at the limit).
fn run_plan(plan: impl Fn(usize) -> usize) -> (usize, f64, Option<usize>) {
    let mut rng = rng();
    let mut car = TwoGoalMountainCar::default();
    car.reset(&mut rng);
    let mut ret = 0.0;
    for t in 0..TwoGoalMountainCar::DEFAULT_MAX_STEPS as usize {
        let out = car.step(plan(t), &mut rng);
        ret += out.reward;
        if out.terminal {
            return (t + 1, ret, Some(car.goal_reached()));
        }
    }
    (TwoGoalMountainCar::DEFAULT_MAX_STEPS as usize, ret, None)
}

#[test]
fn best_plans_reach_each_goal() {
    // Actions 0 (full left) and 4 (full right). The quickest bang-bang plans
    // with up to three switches (searched exhaustively, each phase 0-89
    // steps): right goal: right 13, left 39, right to the flag: 102 steps,
    // return −102 + 100 = −2, the model document's "≈ −2, ≈ 100 steps".
    let right_plan = |t: usize| match t {
        0..13 => 4,
        13..52 => 0,
        _ => 4,
    };
    assert_eq!(run_plan(right_plan), (102, -2.0, Some(TwoGoalMountainCar::RIGHT_GOAL)));
    // Left goal: left 6, right 37, left to the wall: 86 steps, −86 + 50 = −36.
    let left_plan = |t: usize| match t {
        0..6 => 0,
        6..43 => 4,
        _ => 0,
    };
    assert_eq!(run_plan(left_plan), (86, -36.0, Some(TwoGoalMountainCar::LEFT_GOAL)));
}

#[test]
fn energy_pumping_falls_into_the_left_goal() {
    // The classic solution (push with the motion, left at rest) builds enough
    // energy on its second swing left to reach the wall: the local optimum.
    // Starting with a push right instead reaches the right goal, later than
    // the best plan. Measured: 128 steps at the left (return −78); 124 steps
    // at the right (return −24).
    let pump = |first_right: bool| {
        let mut rng = rng();
        let mut car = TwoGoalMountainCar::default();
        car.reset(&mut rng);
        let mut ret = 0.0;
        for t in 1..=1000 {
            let v = car.velocity();
            let right = v > 0.0 || (v == 0.0 && first_right);
            let out = car.step(if right { 4 } else { 0 }, &mut rng);
            ret += out.reward;
            if out.terminal {
                return (t, ret, car.goal_reached());
            }
        }
        panic!("energy pumping should end");
    };
    assert_eq!(pump(false), (128, -78.0, TwoGoalMountainCar::LEFT_GOAL));
    assert_eq!(pump(true), (124, -24.0, TwoGoalMountainCar::RIGHT_GOAL));
}

// ---------------------------------------------------------------------------
// Discretisation.
// ---------------------------------------------------------------------------

fn mountain_grid() -> GridEncoder {
    GridEncoder::new(&[-1.2, -0.07], &[0.6, 0.07], &[20, 20]).unwrap()
}

/// The largest double below `x`.
fn below(x: f64) -> f64 {
    if x > 0.0 {
        f64::from_bits(x.to_bits() - 1)
    } else if x < 0.0 {
        f64::from_bits(x.to_bits() + 1)
    } else {
        -f64::from_bits(1)
    }
}

#[test]
fn grid_edges_are_the_nominal_ones() {
    let grid = mountain_grid();
    assert_eq!(grid.num_states(), 400);
    assert_eq!(grid.dimension(), 2);
    for k in 0..=20 {
        // Position bins are 0.09 wide, velocity bins 0.007.
        assert!((grid.edge(0, k) - (-1.2 + 0.09 * k as f64)).abs() < 1e-12);
        assert!((grid.edge(1, k) - (-0.07 + 0.007 * k as f64)).abs() < 1e-12);
    }
    assert_eq!((grid.edge(0, 0), grid.edge(0, 20)), (-1.2, 0.6));
    assert_eq!(grid.edge(1, 10), 0.0);
}

#[test]
fn grid_values_on_edges_go_up() {
    let grid = mountain_grid();
    for dim in 0..2 {
        for k in 1..20 {
            let edge = grid.edge(dim, k);
            assert_eq!(grid.bin(dim, edge), k, "dim {dim} edge {k}");
            assert_eq!(grid.bin(dim, below(edge)), k - 1, "dim {dim} below edge {k}");
        }
        // The ends: low is bin 0, high belongs to the last bin.
        assert_eq!(grid.bin(dim, grid.edge(dim, 0)), 0);
        assert_eq!(grid.bin(dim, grid.edge(dim, 20)), 19);
        assert_eq!(grid.bin(dim, below(grid.edge(dim, 20))), 19);
    }
    // At rest: v = 0 is the middle edge, the first non-negative bin.
    assert_eq!(grid.bin(1, 0.0), 10);
    assert_eq!(grid.bin(1, -1e-9), 9);
    // Mid-bin values.
    assert_eq!(grid.bin(0, -0.5), 7); // [−0.57, −0.48)
    assert_eq!(grid.bin(0, 0.5), 18); // [0.42, 0.51)
}

#[test]
fn grid_clamps_values_outside_the_range() {
    let grid = mountain_grid();
    assert_eq!(grid.bin(0, -5.0), 0);
    assert_eq!(grid.bin(0, f64::NEG_INFINITY), 0);
    assert_eq!(grid.bin(0, 0.61), 19);
    assert_eq!(grid.bin(1, f64::INFINITY), 19);
    assert_eq!(grid.encode(&[-9.0, 9.0]), 19);
    assert_eq!(grid.encode(&[9.0, -9.0]), 19 * 20);
}

#[test]
fn grid_index_is_row_major_first_dimension_most_significant() {
    let grid = mountain_grid();
    assert_eq!(grid.encode(&[-1.2, -0.07]), 0);
    assert_eq!(grid.encode(&[0.6, 0.07]), 399);
    // Position bin 3, velocity bin 17.
    let (x, v) = (grid.edge(0, 3) + 0.01, grid.edge(1, 17) + 0.001);
    assert_eq!(grid.encode(&[x, v]), 3 * 20 + 17);
    // Three dimensions: 2 × 3 × 4.
    let cube = GridEncoder::new(&[0.0; 3], &[1.0; 3], &[2, 3, 4]).unwrap();
    assert_eq!(cube.num_states(), 24);
    assert_eq!(cube.encode(&[0.9, 0.5, 0.3]), 12 + 4 + 1);
    // Every state is reached by some observation, and only once.
    let mut seen = vec![false; 400];
    for i in 0..20 {
        for j in 0..20 {
            let centre = [grid.edge(0, i) + 0.045, grid.edge(1, j) + 0.0035];
            let s = grid.encode(&centre);
            assert!(!seen[s]);
            seen[s] = true;
        }
    }
    assert!(seen.iter().all(|&s| s));
}

/// The documented rule, by a scan over the edges: clamped at both ends, and
/// inside the range the number of inner edges at or below the value.
fn bin_by_scan(grid: &GridEncoder, dim: usize, value: f64) -> usize {
    let n = grid.bins()[dim];
    if value <= grid.edge(dim, 0) {
        0
    } else if value >= grid.edge(dim, n) {
        n - 1
    } else {
        (1..n).filter(|&k| grid.edge(dim, k) <= value).count()
    }
}

proptest::proptest! {
    /// `bin`'s guess and settling give the rule's bin: for any range and
    /// bin count, on every edge, its neighbours a few steps away, anywhere in
    /// the range and outside it.
    #[test]
    fn grid_bin_is_the_rule(
        low in -1e3f64..1e3,
        width in 1e-6f64..1e4,
        bins in 1usize..60,
        edge in 0usize..60,
        steps in -3i64..=3,
        uniform in -0.1f64..1.1,
    ) {
        let grid = GridEncoder::new(&[low], &[low + width], &[bins]).unwrap();
        let at_edge = grid.edge(0, edge.min(bins));
        let near_edge = (0..steps.unsigned_abs()).fold(at_edge, |x, _| if steps < 0 { x.next_down() } else { x.next_up() });
        for value in [at_edge, near_edge, low + width * uniform, f64::INFINITY, f64::NEG_INFINITY, f64::MAX, -f64::MAX] {
            proptest::prop_assert_eq!(grid.bin(0, value), bin_by_scan(&grid, 0, value), "value {}", value);
        }
    }
}

#[test]
fn grid_constructor_errors() {
    assert_eq!(GridEncoder::new(&[0.0], &[1.0], &[0]), Err(GridError::ZeroBins { dim: 0 }));
    assert!(matches!(GridEncoder::new(&[0.0, 2.0], &[1.0, 1.0], &[2, 2]), Err(GridError::Range { dim: 1, .. })));
    assert!(matches!(GridEncoder::new(&[0.0], &[0.0], &[2]), Err(GridError::Range { .. })));
    assert!(matches!(GridEncoder::new(&[f64::NAN], &[1.0], &[2]), Err(GridError::Range { .. })));
    assert!(matches!(GridEncoder::new(&[0.0], &[f64::INFINITY], &[2]), Err(GridError::Range { .. })));
    // Finite ends whose difference overflows: 1e308 − (−1e308) = ∞.
    assert!(matches!(GridEncoder::new(&[-1e308], &[1e308], &[2]), Err(GridError::Range { dim: 0, .. })));
    assert!(GridEncoder::new(&[-8e307], &[8e307], &[2]).is_ok());
    assert!(matches!(GridEncoder::new(&[0.0], &[1.0, 2.0], &[2]), Err(GridError::Lengths { .. })));
    assert_eq!(GridEncoder::new(&[], &[], &[]), Err(GridError::NoDimensions));
    assert_eq!(GridEncoder::new(&[0.0, 0.0], &[1.0, 1.0], &[usize::MAX, 2]), Err(GridError::TooManyStates));
    let err = GridEncoder::new(&[0.0], &[1.0], &[0]).unwrap_err();
    assert_eq!(err.to_string(), "grid: dimension 0 has 0 bins; it needs at least 1");
    // Doubles next to 1e16 are 2 apart: 8 bins over [1e16, 1e16 + 4] would
    // have equal edges (1e16 + 0.5 rounds to 1e16), 2 bins do not.
    let err = GridEncoder::new(&[0.0, 1e16], &[1.0, 1e16 + 4.0], &[2, 8]).unwrap_err();
    assert_eq!(err, GridError::Unresolvable { dim: 1, low: 1e16, high: 1e16 + 4.0, bins: 8 });
    assert_eq!(
        err.to_string(),
        "grid: dimension 1 cuts [10000000000000000, 10000000000000004] into 8 bins, narrower than f64 can tell apart \
         there (two edges are equal); it needs fewer bins or a wider range"
    );
    let two = GridEncoder::new(&[1e16], &[1e16 + 4.0], &[2]).unwrap();
    assert_eq!([two.bin(0, 1e16), two.bin(0, 1e16 + 2.0), two.bin(0, 1e16 + 4.0)], [0, 1, 1]);
    // Nor may an inner edge reach `high`: 3 bins over [1, 1 + 3 ulp] are an
    // ulp each and fine, over [1, 1 + 2 ulp] two edges meet.
    assert!(GridEncoder::new(&[1.0], &[1.0 + 3.0 * f64::EPSILON], &[3]).is_ok());
    assert!(matches!(
        GridEncoder::new(&[1.0], &[1.0 + 2.0 * f64::EPSILON], &[3]),
        Err(GridError::Unresolvable { dim: 0, bins: 3, .. })
    ));
}

#[test]
#[should_panic(expected = "components")]
fn grid_refuses_an_observation_of_the_wrong_length() {
    mountain_grid().encode(&[0.0]);
}

// ---------------------------------------------------------------------------
// The tabular adapter.
// ---------------------------------------------------------------------------

#[test]
fn tabular_encodes_after_reset_and_step() {
    let mut rng = rng();
    let mut task = Tabular::grid(TwoGoalMountainCar::default(), &MOUNTAIN_CAR_BINS).unwrap();
    assert_eq!((task.num_states(), task.num_actions()), (400, 5));
    // Start (−0.5, 0): position bin 7, velocity bin 10.
    assert_eq!(task.reset(&mut rng), 7 * 20 + 10);
    // Full push right: v = 0.000823… (bin 10, [0, 0.007)), x = −0.49918 (bin 7).
    let step = task.step(4, &mut rng);
    assert_eq!((step.state, step.reward, step.terminal), (7 * 20 + 10, -1.0, false));
    assert_eq!(step.state, task.encoder().encode(task.env().observation()));
    // Fast on the right slope, (0.3, 0.0665), full push right: cos(0.9) =
    // 0.62161, v = 0.0665 + (0.001 − 0.0015540) = 0.065946 (bin 19,
    // [0.063, 0.07]), x = 0.365946 (bin 17, [0.33, 0.42)).
    task.env_mut().set_state(&[0.3, 0.0665]).unwrap();
    let step = task.step(4, &mut rng);
    let obs = task.env().observation().to_vec();
    assert_eq!(task.encoder().bin(0, obs[0]), 17);
    assert_eq!(task.encoder().bin(1, obs[1]), 19);
    assert_eq!(step.state, 17 * 20 + 19);
}

#[test]
fn tabular_forwards_goals() {
    let mut rng = rng();
    let mut task = Tabular::grid(TwoGoalMountainCar::default(), &MOUNTAIN_CAR_BINS).unwrap();
    assert_eq!(task.goal_names(), &["right_goal", "left_goal"]);
    task.env_mut().set_state(&[-1.19, -0.02]).unwrap();
    let step = task.step(0, &mut rng);
    // (−1.2, 0): position bin 0, velocity bin 10.
    assert_eq!((step.state, step.reward, step.terminal), (10, 49.0, true));
    assert_eq!(task.goal_reached(), TwoGoalMountainCar::LEFT_GOAL);
    task.env_mut().set_state(&[0.49, 0.02]).unwrap();
    let step = task.step(2, &mut rng);
    assert_eq!((step.reward, step.terminal), (99.0, true));
    assert_eq!(task.goal_reached(), TwoGoalMountainCar::RIGHT_GOAL);
}

#[test]
fn tabular_clones_step_alike() {
    let mut a = Tabular::grid(MountainCar::new(), &MOUNTAIN_CAR_BINS).unwrap();
    let mut ra = rng();
    a.reset(&mut ra);
    let mut b = a.clone();
    let mut rb = ra.clone();
    for t in 0..100 {
        let action = t % 3;
        assert_eq!(a.step(action, &mut ra), b.step(action, &mut rb));
    }
    assert_eq!(a, b);
}

#[test]
fn tabular_two_goal_task_runs_under_q_lambda() {
    use rec_lambda::agent::{QLambda, QLambdaParams};
    use rec_lambda::control::Fixed;
    use rec_lambda::policy::EpsilonGreedy;
    use rec_lambda::run::{EpisodeEnd, Learner};

    let mut rng = rng();
    let mut task = Tabular::grid(TwoGoalMountainCar::default(), &MOUNTAIN_CAR_BINS).unwrap();
    let agent =
        QLambda::new(task.num_states(), task.num_actions(), QLambdaParams::new(0.5, 1.0, 0.9).unwrap()).unwrap();
    let mut learner = Learner::new(agent, EpsilonGreedy::new(5), Fixed::new(0.1)).unwrap();
    let mut goals = 0;
    for _ in 0..20 {
        let episode = learner.run_episode(&mut task, TwoGoalMountainCar::DEFAULT_MAX_STEPS, &mut rng).unwrap();
        assert!(episode.length <= TwoGoalMountainCar::DEFAULT_MAX_STEPS);
        if let EpisodeEnd::Goal(g) = episode.end {
            assert!(g < 2);
            goals += 1;
        }
    }
    // Q = 0 is optimistic under −1 per step, so the learner explores its way
    // to a goal in most episodes.
    assert!(goals >= 10, "goals {goals}");
}
