//! The crawling robot against MODEL.md §4.1.

use rand::RngExt;
use rec_lambda::env::{CrawlerAction, CrawlingRobot, Environment, RewardModel};
use rec_lambda::run::run_rng;

const UP: usize = CrawlerAction::Up as usize;
const DOWN: usize = CrawlerAction::Down as usize;
const LEFT: usize = CrawlerAction::Left as usize;
const RIGHT: usize = CrawlerAction::Right as usize;

fn s(row: usize, col: usize) -> usize {
    row * 5 + col
}

#[test]
fn sizes_start_and_action_indices() {
    let mut robot = CrawlingRobot::new(1.0);
    assert_eq!(robot.num_states(), 25);
    assert_eq!(robot.num_actions(), 4);
    let mut rng = run_rng(1, 0, 0);
    assert_eq!(robot.reset(&mut rng), s(0, 0));
    assert_eq!([UP, DOWN, LEFT, RIGHT], [0, 1, 2, 3]);
}

/// Row sums by hand from data/crawler-reward-model.csv:
///   rows 0-1: 4 + 6 = 10
///   row 2: 9 + 11 + 15 + (−3+17−10+12 = 16) + (−4+16−11 = 1) = 52
///   row 3: (−5+19+17 = 31) + (−9+20−8+17 = 20) + (−16+19−12+13 = 4)
///          + (−18+23−14+12 = 3) + (−16+23−18 = −11) = 47
///   row 4: (−8+14 = 6) + (−26−6+16 = −16) + (−18−14+9 = −23)
///          + (−26−15+10 = −31) + (−30−15 = −45) = −109
///   total 10 + 52 + 47 − 109 = 0
#[test]
fn reward_table_sums_to_zero() {
    let m = RewardModel::measured();
    let mut total = 0.0;
    let mut row_sums = [0.0; 5];
    for state in 0..25 {
        for a in 0..4 {
            let r = m.expected_reward(state, a);
            assert!(r.is_finite());
            total += r;
            row_sums[state / 5] += r;
        }
    }
    assert_eq!(row_sums, [0.0, 10.0, 52.0, 47.0, -109.0]);
    assert_eq!(total, 0.0);
}

/// UP decreases the row, LEFT decreases the column; moves into the border
/// leave the state unchanged. Corners and the centre by hand.
#[test]
fn transitions_at_corners_and_centre() {
    let cases = [
        // (0,0): UP, LEFT blocked
        (s(0, 0), [s(0, 0), s(1, 0), s(0, 0), s(0, 1)]),
        // (0,4): UP, RIGHT blocked
        (s(0, 4), [s(0, 4), s(1, 4), s(0, 3), s(0, 4)]),
        // (4,0): DOWN, LEFT blocked
        (s(4, 0), [s(3, 0), s(4, 0), s(4, 0), s(4, 1)]),
        // (4,4): DOWN, RIGHT blocked
        (s(4, 4), [s(3, 4), s(4, 4), s(4, 3), s(4, 4)]),
        // (2,2): all four moves
        (s(2, 2), [s(1, 2), s(3, 2), s(2, 1), s(2, 3)]),
        // (2,0) left edge, (0,2) top edge
        (s(2, 0), [s(1, 0), s(3, 0), s(2, 0), s(2, 1)]),
        (s(0, 2), [s(0, 2), s(1, 2), s(0, 1), s(0, 3)]),
    ];
    for (state, next) in cases {
        for (a, &want) in [UP, DOWN, LEFT, RIGHT].iter().zip(&next) {
            assert_eq!(CrawlingRobot::successor(state, *a), want, "successor({state}, {a})");
        }
    }
}

/// The compile-time successor table against the grid arithmetic, for every
/// (state, action): UP row − 1 and LEFT column − 1 stopping at 0, DOWN
/// row + 1 and RIGHT column + 1 stopping at 4.
#[test]
fn successor_table_matches_the_row_and_column_arithmetic() {
    for state in 0..25usize {
        let (row, col) = (state / 5, state % 5);
        let want = [
            (row.saturating_sub(1), col),
            ((row + 1).min(4), col),
            (row, col.saturating_sub(1)),
            (row, (col + 1).min(4)),
        ];
        for (a, (r, c)) in [UP, DOWN, LEFT, RIGHT].into_iter().zip(want) {
            assert_eq!(CrawlingRobot::successor(state, a), s(r, c), "successor({state}, {a})");
        }
    }
    // A few by hand.
    assert_eq!(CrawlingRobot::successor(0, UP), 0);
    assert_eq!(CrawlingRobot::successor(0, DOWN), 5);
    assert_eq!(CrawlingRobot::successor(0, LEFT), 0);
    assert_eq!(CrawlingRobot::successor(24, RIGHT), 24);
    assert_eq!(CrawlingRobot::successor(24, UP), 19);
    assert_eq!(CrawlingRobot::successor(12, LEFT), 11);
    assert_eq!(CrawlingRobot::successor(12, RIGHT), 13);
}

/// The embedded model is parsed once: every call gives the same model, the
/// one the CSV reads to.
#[test]
fn measured_model_is_the_same_on_every_call() {
    let first = RewardModel::measured();
    let second = RewardModel::measured();
    assert_eq!(first, second);
    let csv = include_str!("../data/crawler-reward-model.csv");
    assert_eq!(RewardModel::from_csv(csv.as_bytes()).unwrap(), first);
    assert_eq!(*CrawlingRobot::new(1.0).model(), first);
}

/// The same through `step`: walk from (0,0) around all four corners.
#[test]
fn step_walks_the_border() {
    let mut robot = CrawlingRobot::new(0.0);
    let mut rng = run_rng(2, 0, 0);
    assert_eq!(robot.reset(&mut rng), 0);
    let walk = [
        (UP, s(0, 0)),
        (LEFT, s(0, 0)),
        (RIGHT, s(0, 1)),
        (RIGHT, s(0, 2)),
        (RIGHT, s(0, 3)),
        (RIGHT, s(0, 4)),
        (RIGHT, s(0, 4)),
        (UP, s(0, 4)),
        (DOWN, s(1, 4)),
        (DOWN, s(2, 4)),
        (DOWN, s(3, 4)),
        (DOWN, s(4, 4)),
        (DOWN, s(4, 4)),
        (RIGHT, s(4, 4)),
        (LEFT, s(4, 3)),
        (LEFT, s(4, 2)),
        (LEFT, s(4, 1)),
        (LEFT, s(4, 0)),
        (LEFT, s(4, 0)),
        (DOWN, s(4, 0)),
        (UP, s(3, 0)),
    ];
    for (i, (a, want)) in walk.into_iter().enumerate() {
        let step = robot.step(a, &mut rng);
        assert_eq!(step.state, want, "step {i}");
        assert!(!step.terminal, "continuing task");
    }
}

/// Karp's maximum mean cycle of the deterministic graph s →(a, r(s,a)) s'.
/// D_k(v) = best weight of a k-edge walk from node 0 to v (all nodes are
/// reachable: the grid is strongly connected);
/// λ* = max_v min_{k<n} (D_n(v) − D_k(v))/(n − k).
fn karp_max_mean_cycle(m: &RewardModel) -> f64 {
    let n = 25;
    let mut d = vec![vec![f64::NEG_INFINITY; n]; n + 1];
    d[0][0] = 0.0;
    for k in 1..=n {
        for u in 0..n {
            if d[k - 1][u] == f64::NEG_INFINITY {
                continue;
            }
            for a in 0..4 {
                let v = CrawlingRobot::successor(u, a);
                let w = d[k - 1][u] + m.expected_reward(u, a);
                if w > d[k][v] {
                    d[k][v] = w;
                }
            }
        }
    }
    let mut best = f64::NEG_INFINITY;
    for (v, &dn) in d[n].iter().enumerate() {
        if dn == f64::NEG_INFINITY {
            continue;
        }
        let mut worst = f64::INFINITY;
        for (k, dk) in d.iter().enumerate().take(n) {
            if dk[v] > f64::NEG_INFINITY {
                worst = worst.min((dn - dk[v]) / (n - k) as f64);
            }
        }
        best = best.max(worst);
    }
    best
}

/// Exhaustive search over every simple cycle (a maximum mean cycle can always
/// be taken simple). Each cycle is enumerated from its smallest node.
fn exhaustive_max_mean_cycle(m: &RewardModel) -> (f64, Vec<usize>) {
    fn dfs(
        m: &RewardModel,
        start: usize,
        u: usize,
        weight: f64,
        path: &mut Vec<usize>,
        on_path: &mut [bool; 25],
        best: &mut (f64, Vec<usize>),
    ) {
        for a in 0..4 {
            let v = CrawlingRobot::successor(u, a);
            let w = weight + m.expected_reward(u, a);
            if v == start {
                let mean = w / path.len() as f64;
                if mean > best.0 {
                    *best = (mean, path.clone());
                }
            } else if v > start && !on_path[v] {
                on_path[v] = true;
                path.push(v);
                dfs(m, start, v, w, path, on_path, best);
                path.pop();
                on_path[v] = false;
            }
        }
    }
    let mut best = (f64::NEG_INFINITY, Vec::new());
    for start in 0..25 {
        let mut on_path = [false; 25];
        on_path[start] = true;
        let mut path = vec![start];
        dfs(m, start, start, 0.0, &mut path, &mut on_path, &mut best);
    }
    best
}

#[test]
fn best_average_reward_is_5_75() {
    let m = RewardModel::measured();
    let karp = karp_max_mean_cycle(&m);
    assert!((karp - 5.75).abs() < 1e-9, "Karp: {karp}");
    let (best, cycle) = exhaustive_max_mean_cycle(&m);
    assert!((best - 5.75).abs() < 1e-9, "exhaustive: {best} on {cycle:?}");
    let mut nodes = cycle.clone();
    nodes.sort_unstable();
    assert_eq!(nodes, vec![s(3, 0), s(3, 1), s(4, 0), s(4, 1)], "best cycle {cycle:?}");
}

/// Average-reward value iteration on the deterministic model:
/// h_k(s) = max_a r(s,a) + h_{k−1}(s'). For large k the gain is
/// (h_{k+L}(s) − h_k(s))/L; with L = 4·3·5·7 = 420 (a multiple of every short
/// cycle length) and k = 2000 it must be the optimal 5.75 in every state.
#[test]
fn value_iteration_gain_is_5_75() {
    let m = RewardModel::measured();
    let mut h = vec![0.0f64; 25];
    let mut snapshot = Vec::new();
    let (k, l) = (2000, 420);
    for iter in 1..=k + l {
        let next: Vec<f64> = (0..25)
            .map(|s| {
                (0..4)
                    .map(|a| m.expected_reward(s, a) + h[CrawlingRobot::successor(s, a)])
                    .fold(f64::NEG_INFINITY, f64::max)
            })
            .collect();
        h = next;
        if iter == k {
            snapshot = h.clone();
        }
    }
    for s in 0..25 {
        let gain = (h[s] - snapshot[s]) / l as f64;
        assert!((gain - 5.75).abs() < 1e-9, "gain in state {s}: {gain}");
    }
}

/// (3,0) →R→ (3,1) →D→ (4,1) →L→ (4,0) →U→ (3,0): 17 + 20 − 6 − 8 = 23.
#[test]
fn the_optimal_four_cycle_pays_23() {
    let m = RewardModel::measured();
    let cycle = [(s(3, 0), RIGHT, 17.0), (s(3, 1), DOWN, 20.0), (s(4, 1), LEFT, -6.0), (s(4, 0), UP, -8.0)];
    let mut total = 0.0;
    for (i, &(state, a, r)) in cycle.iter().enumerate() {
        assert_eq!(m.expected_reward(state, a), r, "r(s = {state}, a = {a})");
        let next = cycle[(i + 1) % 4].0;
        assert_eq!(CrawlingRobot::successor(state, a), next);
        total += m.expected_reward(state, a);
    }
    assert_eq!(total, 23.0);
    assert_eq!(total / 4.0, 5.75);
}

/// sd 0: every reward is exactly the table entry, and every successor the
/// table's, for every state and action (the step reads both tables by its
/// state without a bounds check).
#[test]
fn noiseless_reward_equals_the_table() {
    let m = RewardModel::measured();
    let mut robot = CrawlingRobot::new(0.0);
    let mut rng = run_rng(3, 0, 0);
    let mut actions = run_rng(3, 1, 0);
    let mut state = robot.reset(&mut rng);
    let mut seen = [[false; 4]; 25];
    for _ in 0..5000 {
        let a = actions.random_range(0..4);
        let step = robot.step(a, &mut rng);
        assert_eq!(step.reward, m.expected_reward(state, a));
        assert_eq!(step.state, CrawlingRobot::successor(state, a));
        seen[state][a] = true;
        state = step.state;
    }
    assert!(seen.iter().flatten().all(|&s| s), "the walk tried every action in every state");
}

/// The step reads its tables by state unchecked, but not by action: an
/// action past the four is a panic, from any state.
#[test]
#[should_panic(expected = "index out of bounds: the len is 4 but the index is 4")]
fn a_step_refuses_a_fifth_action() {
    let mut robot = CrawlingRobot::new(0.0);
    let mut rng = run_rng(3, 0, 0);
    robot.reset(&mut rng);
    robot.step(DOWN, &mut rng);
    robot.step(4, &mut rng);
}

/// Noise = reward − table entry. With sd σ over N = 200 000 steps the sample
/// mean has SE σ/√N and the sample variance SE ≈ σ²·√(2/N); allow 5 SE.
fn check_noise(sd: f64, seed: u64) {
    const N: usize = 200_000;
    let m = RewardModel::measured();
    let mut robot = CrawlingRobot::new(sd);
    let mut rng = run_rng(seed, 0, 0);
    let mut actions = run_rng(seed, 1, 0);
    let mut state = robot.reset(&mut rng);
    let mut noise = Vec::with_capacity(N);
    for _ in 0..N {
        let a = actions.random_range(0..4);
        let step = robot.step(a, &mut rng);
        noise.push(step.reward - m.expected_reward(state, a));
        state = step.state;
    }
    let n = N as f64;
    let mean = noise.iter().sum::<f64>() / n;
    let var = noise.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0);
    assert!(mean.abs() <= 5.0 * sd / n.sqrt(), "sd {sd}: noise mean {mean}");
    assert!((var - sd * sd).abs() <= 5.0 * sd * sd * (2.0 / n).sqrt(), "sd {sd}: noise variance {var}");
    // Gaussian shape: P(|z| < 1) = 0.682689
    let inside = noise.iter().filter(|x| x.abs() < sd).count() as f64 / n;
    let p = 0.682689492137086;
    assert!((inside - p).abs() <= 5.0 * (p * (1.0 - p) / n).sqrt(), "sd {sd}: P(|noise| < sd) = {inside}");
}

#[test]
fn reward_noise_has_mean_zero_and_variance_one() {
    check_noise(1.0, 4);
}

#[test]
fn reward_noise_sd_is_configurable() {
    check_noise(2.5, 5);
}
