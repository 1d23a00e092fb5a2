//! Gymnasium's toy-text tasks, checked by hand: the transitions the issue
//! names, the start distributions, sampling, and a step loop that does not
//! allocate. (`tests/toy_text_models.rs` compares the full tables with
//! Gymnasium's.)

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use rec_lambda::env::{
    CLIFF_GOAL, CLIFF_START, CliffWalkingSettings, Environment, FROZEN_LAKE_8X8, FrozenLakeSettings, ModelEnvironment,
    Outcome, TabularModel, TaxiSettings, taxi_state,
};
use rec_lambda::experiment::EnvironmentKind;
use rec_lambda::run::run_rng;
use rec_lambda::settings::{SettingValue, Values};

/// Counts each thread's allocations (tests run on several threads at once).
struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

// SAFETY: every allocation and deallocation is the system allocator's,
// which upholds `GlobalAlloc`'s contract; counting allocates nothing.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.with(|n| n.set(n.get() + 1));
        // SAFETY: the caller's promise for `layout`, passed on.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: `ptr` came from `alloc` above, so from `System`, with this `layout`.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn outcome(probability: f64, next_state: usize, reward: f64, terminal: bool) -> Outcome {
    Outcome { probability, next_state, reward, terminal, goal: 0 }
}

const UP: usize = 0;
const RIGHT: usize = 1;
const DOWN: usize = 2;

#[test]
fn the_cliff_sends_the_agent_back_to_the_start_with_minus_100() {
    let model = CliffWalkingSettings::default().model();
    assert_eq!((model.num_states(), model.num_actions()), (48, 4));
    // From the start, right is the cliff: back to the start, −100, the episode goes on.
    assert_eq!(model.outcomes(CLIFF_START, RIGHT), [outcome(1.0, CLIFF_START, -100.0, false)]);
    // From above the cliff's middle, down too.
    assert_eq!(model.outcomes(2 * 12 + 5, DOWN), [outcome(1.0, CLIFF_START, -100.0, false)]);
    // Up from the start is an ordinary step; down into the border stays put.
    assert_eq!(model.outcomes(CLIFF_START, UP), [outcome(1.0, 24, -1.0, false)]);
    assert_eq!(model.outcomes(CLIFF_START, DOWN), [outcome(1.0, CLIFF_START, -1.0, false)]);
    // Down from above the goal ends the episode with −1.
    assert_eq!(model.outcomes(35, DOWN), [outcome(1.0, CLIFF_GOAL, -1.0, true)]);
    assert_eq!(model.start_distribution().collect::<Vec<_>>(), [(CLIFF_START, 1.0)]);
}

#[test]
fn a_slippery_cliff_moves_to_each_of_three_directions_with_probability_one_third() {
    let model = CliffWalkingSettings { is_slippery: true }.model();
    // Up from (2, 5): left (2, 4), up (1, 5), right (2, 6).
    let third = 1.0 / 3.0;
    assert_eq!(
        model.outcomes(2 * 12 + 5, UP),
        [outcome(third, 28, -1.0, false), outcome(third, 17, -1.0, false), outcome(third, 30, -1.0, false)]
    );
}

#[test]
fn slippery_frozen_lake_moves_to_each_of_the_three_directions_with_probability_one_third() {
    let model = FrozenLakeSettings::default().model().unwrap();
    assert_eq!((model.num_states(), model.num_actions()), (16, 4));
    // State 9 = (2, 1), action DOWN (1): Gymnasium lists LEFT (8), DOWN (13), RIGHT (10).
    let outcomes = model.outcomes(9, 1);
    assert_eq!(outcomes.iter().map(|o| o.next_state).collect::<Vec<_>>(), [8, 13, 10]);
    for o in outcomes {
        assert!((o.probability - 1.0 / 3.0).abs() < 1e-15, "{o:?}");
        assert_eq!((o.reward, o.terminal), (0.0, false));
    }
    // Gymnasium's own floating-point values: 1/3 for the intended move and
    // (1 − 1/3)/2 = 0.33333333333333337 for each side.
    assert_eq!(outcomes[1].probability, 1.0 / 3.0);
    assert_eq!(outcomes[0].probability, 0.333_333_333_333_333_37);
    assert_eq!(outcomes[2].probability, 0.333_333_333_333_333_37);
    // Drawn from the run's generator, each direction comes up a third of the time.
    let mut rng = run_rng(1, 2, 3);
    let mut counts = [0usize; 16];
    let n = 30_000;
    for _ in 0..n {
        counts[model.sample(9, 1, &mut rng).next_state] += 1;
    }
    for s in [8, 13, 10] {
        let share = counts[s] as f64 / n as f64;
        assert!((share - 1.0 / 3.0).abs() < 0.012, "state {s}: {share}");
    }
}

#[test]
fn frozen_lake_ends_in_holes_and_at_the_goal_which_pays_one() {
    let model = FrozenLakeSettings { is_slippery: false, ..FrozenLakeSettings::default() }.model().unwrap();
    // (0, 1) DOWN into the hole (1, 1) = 5: terminal, reward 0, outcome "hole".
    assert_eq!(model.outcomes(1, 1), [Outcome { goal: 1, ..outcome(1.0, 5, 0.0, true) }]);
    // (3, 2) RIGHT onto the goal 15: terminal, reward 1, outcome "goal".
    assert_eq!(model.outcomes(14, 2), [outcome(1.0, 15, 1.0, true)]);
    // Holes and the goal are absorbing in Gymnasium's table.
    assert_eq!(model.outcomes(15, 0), [outcome(1.0, 15, 0.0, true)]);
    assert_eq!(model.outcomes(5, 3), [Outcome { goal: 1, ..outcome(1.0, 5, 0.0, true) }]);
    assert_eq!(model.goal_names(), ["goal", "hole"]);
    let mut env = ModelEnvironment::new(model);
    let mut rng = run_rng(1, 0, 0);
    assert_eq!(env.reset(&mut rng), 0);
    assert_eq!(env.step(2, &mut rng).state, 1);
    let step = env.step(1, &mut rng);
    assert!(step.terminal && env.goal_reached() == 1, "{step:?}");
}

#[test]
fn a_custom_lake_starts_uniformly_on_its_start_tiles() {
    let lake = FrozenLakeSettings { desc: vec!["SFS".into(), "HFG".into()], ..FrozenLakeSettings::default() };
    let model = lake.model().unwrap();
    assert_eq!(model.start_distribution().collect::<Vec<_>>(), [(0, 0.5), (2, 0.5)]);
    let mut env = ModelEnvironment::new(model);
    let mut rng = run_rng(4, 5, 6);
    let starts: Vec<usize> = (0..2000).map(|_| env.reset(&mut rng)).collect();
    let at_0 = starts.iter().filter(|&&s| s == 0).count();
    assert!(starts.iter().all(|&s| s == 0 || s == 2) && (900..1100).contains(&at_0), "{at_0}");
    for bad in [vec![], vec!["SF".to_string(), "F".into()], vec!["SX".into()], vec!["FF".into()]] {
        assert!(FrozenLakeSettings { desc: bad.clone(), ..lake.clone() }.model().is_err(), "{bad:?}");
    }
    assert!(FrozenLakeSettings { success_rate: 1.5, ..lake }.model().is_err());
}

#[test]
fn taxis_illegal_pick_up_and_drop_off_cost_ten_and_change_nothing() {
    let model = TaxiSettings::default().model().unwrap();
    assert_eq!((model.num_states(), model.num_actions()), (500, 6));
    let (pick_up, drop_off) = (4, 5);
    // Taxi at (2, 2), passenger at R (0), going to G (1): no passenger here.
    let s = taxi_state(2, 2, 0, 1);
    assert_eq!(model.outcomes(s, pick_up), [outcome(1.0, s, -10.0, false)]);
    assert_eq!(model.outcomes(s, drop_off), [outcome(1.0, s, -10.0, false)]);
    // At R with the passenger there: picked up, −1.
    let at_r = taxi_state(0, 0, 0, 1);
    assert_eq!(model.outcomes(at_r, pick_up), [outcome(1.0, taxi_state(0, 0, 4, 1), -1.0, false)]);
    // In the taxi, at G, the destination: delivered, +20, terminal.
    assert_eq!(model.outcomes(taxi_state(0, 4, 4, 1), drop_off), [outcome(1.0, taxi_state(0, 4, 1, 1), 20.0, true)]);
    // In the taxi at Y, not the destination: left there, −1.
    assert_eq!(model.outcomes(taxi_state(4, 0, 4, 1), drop_off), [outcome(1.0, taxi_state(4, 0, 2, 1), -1.0, false)]);
    // In the taxi away from every pad: −10.
    let s = taxi_state(2, 2, 4, 1);
    assert_eq!(model.outcomes(s, drop_off), [outcome(1.0, s, -10.0, false)]);
    // Walls: east from (0, 1) is blocked, east from (0, 2) is not.
    assert_eq!(model.outcomes(taxi_state(0, 1, 0, 1), 2)[0].next_state, taxi_state(0, 1, 0, 1));
    assert_eq!(model.outcomes(taxi_state(0, 2, 0, 1), 2)[0].next_state, taxi_state(0, 3, 0, 1));
    // 300 start states, uniformly: the passenger at a pad other than the destination.
    let start: Vec<(usize, f64)> = model.start_distribution().collect();
    assert_eq!(start.len(), 300);
    assert!(start.iter().all(|&(s, p)| (p - 1.0 / 300.0).abs() < 1e-12 && (s / 4) % 5 < 4 && (s / 4) % 5 != s % 4));
}

#[test]
fn the_step_limits_are_gymnasiums_and_the_8x8_map_gets_200() {
    let spec = |values: Values| EnvironmentKind::FrozenLake.build(&values).unwrap();
    let four = spec(Values::default());
    assert_eq!(four.default_max_episode_steps(), Some(100));
    let eight = spec(Values::new([("environment.map_name", SettingValue::Text("8x8".into()))]));
    assert_eq!(eight.default_max_episode_steps(), Some(200));
    let custom = spec(Values::new([(
        "environment.desc",
        SettingValue::Texts(FROZEN_LAKE_8X8.iter().map(|r| r.to_string()).collect()),
    )]));
    assert_eq!(custom, eight, "the 8x8 map given as a desc is the 8x8 task");
    let taxi = EnvironmentKind::Taxi.build(&Values::default()).unwrap();
    assert_eq!(taxi.default_max_episode_steps(), Some(200));
    let cliff = EnvironmentKind::CliffWalking.build(&Values::default()).unwrap();
    assert_eq!(cliff.default_max_episode_steps(), Some(500));
}

#[test]
fn a_step_allocates_nothing() {
    let probe = ALLOCATIONS.with(Cell::get);
    drop(std::hint::black_box(vec![1u8]));
    assert_eq!(ALLOCATIONS.with(Cell::get), probe + 1, "the counter counts");
    for model in [
        FrozenLakeSettings::default().model().unwrap(),
        CliffWalkingSettings { is_slippery: true }.model(),
        TaxiSettings { is_rainy: true, ..TaxiSettings::default() }.model().unwrap(),
    ] {
        let actions = model.num_actions();
        let mut env = ModelEnvironment::new(model);
        let mut rng = run_rng(7, 8, 9);
        let before = ALLOCATIONS.with(Cell::get);
        let mut total = 0.0;
        for t in 0..10_000 {
            let step = env.step(t % actions, &mut rng);
            total += step.reward;
            if step.terminal {
                env.reset(&mut rng);
            }
        }
        assert_eq!(ALLOCATIONS.with(Cell::get), before, "after {total}");
    }
}

#[test]
fn a_model_refuses_what_is_not_a_distribution() {
    let one = |p: f64| move |_: usize, _: usize, list: &mut Vec<Outcome>| list.push(outcome(p, 0, 0.0, false));
    assert!(TabularModel::new(1, 1, &["goal"], &[(0, 1.0)], one(1.0)).is_ok());
    assert!(TabularModel::new(1, 1, &["goal"], &[(0, 1.0)], one(0.5)).is_err());
    assert!(TabularModel::new(1, 1, &["goal"], &[(0, 0.5)], one(1.0)).is_err());
    assert!(TabularModel::new(1, 1, &["goal"], &[(0, 1.0)], |_, _, _| {}).is_err());
    let far = |_: usize, _: usize, list: &mut Vec<Outcome>| list.push(outcome(1.0, 3, 0.0, false));
    assert!(TabularModel::new(1, 1, &["goal"], &[(0, 1.0)], far).is_err());
}
