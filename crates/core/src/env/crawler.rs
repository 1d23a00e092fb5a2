//! The crawling robot of Section 4.1: a 5 × 5 grid of joint positions.

use std::sync::LazyLock;

use rand::Rng;
use rand::distr::Distribution;

use super::{Environment, Step};
use crate::normal::StandardNormal;

/// Grid side: each of the two joints has this many positions.
pub const SIDE: usize = 5;

/// The robot's measured reward model, `data/crawler-reward-model.csv`
/// (wheel-encoder ticks per arm move, from the paper's first author's public
/// repository `micheltokic/crawlingrobot`), embedded at compile time.
const MEASURED_MODEL_CSV: &str = include_str!("../../data/crawler-reward-model.csv");

/// The four arm moves. UP decreases the row, LEFT decreases the column.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(usize)]
pub enum CrawlerAction {
    /// Row − 1.
    Up = 0,
    /// Row + 1.
    Down = 1,
    /// Column − 1.
    Left = 2,
    /// Column + 1.
    Right = 3,
}

impl CrawlerAction {
    /// All actions, in index order (the order of the model's columns).
    pub const ALL: [CrawlerAction; 4] = [Self::Up, Self::Down, Self::Left, Self::Right];

    /// Where this move leads from `state`: one step along its row or column,
    /// or `state` itself when that step would leave the grid.
    const fn apply(self, state: usize) -> usize {
        let (row, col) = (state / SIDE, state % SIDE);
        let (row, col) = match self {
            Self::Up => (row.saturating_sub(1), col),
            Self::Down => (if row + 1 < SIDE { row + 1 } else { row }, col),
            Self::Left => (row, col.saturating_sub(1)),
            Self::Right => (row, if col + 1 < SIDE { col + 1 } else { col }),
        };
        row * SIDE + col
    }
}

/// `SUCCESSORS[state][action]`: the grid's moves, worked out at compile time
/// so that a step reads one byte instead of dividing and branching.
const SUCCESSORS: [[u8; 4]; SIDE * SIDE] = successor_table();

// Every state fits a byte (the table's type), and every successor is a
// state: a step never leaves the grid.
const _: () = {
    assert!(SIDE * SIDE <= 1 << u8::BITS);
    let mut state = 0;
    while state < SIDE * SIDE {
        let mut a = 0;
        while a < CrawlerAction::ALL.len() {
            assert!((SUCCESSORS[state][a] as usize) < SIDE * SIDE);
            a += 1;
        }
        state += 1;
    }
};

const fn successor_table() -> [[u8; 4]; SIDE * SIDE] {
    let mut table = [[0; 4]; SIDE * SIDE];
    let mut state = 0;
    while state < SIDE * SIDE {
        let mut a = 0;
        while a < CrawlerAction::ALL.len() {
            table[state][a] = CrawlerAction::ALL[a].apply(state) as u8;
            a += 1;
        }
        state += 1;
    }
    table
}

/// The embedded model, parsed once on first use.
static MEASURED_MODEL: LazyLock<RewardModel> = LazyLock::new(|| {
    RewardModel::from_csv(MEASURED_MODEL_CSV.as_bytes())
        .expect("the embedded reward model is checked by the test suite")
});

/// A problem in a reward-model table.
#[derive(Debug, thiserror::Error)]
pub enum RewardModelError {
    /// The CSV could not be read.
    #[error("reward model: {0}")]
    Csv(#[from] csv::Error),
    /// A row names a state outside the 5 × 5 grid.
    #[error("reward model: state ({row}, {col}) is outside the {SIDE} x {SIDE} grid")]
    OutOfGrid {
        /// Row as written.
        row: usize,
        /// Column as written.
        col: usize,
    },
    /// A state appears twice or not at all.
    #[error("reward model: state ({row}, {col}) is {problem}; each of the 25 states needs exactly one row")]
    Coverage {
        /// Row of the offending state.
        row: usize,
        /// Column of the offending state.
        col: usize,
        /// "listed twice" or "missing".
        problem: &'static str,
    },
}

/// Expected reward of every (state, action): `rewards[state][action]`, with
/// `state = row · 5 + col`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RewardModel {
    rewards: [[f64; 4]; SIDE * SIDE],
}

#[derive(serde::Deserialize)]
struct ModelRow {
    row: usize,
    col: usize,
    up: f64,
    down: f64,
    left: f64,
    right: f64,
}

impl RewardModel {
    /// The measured model of the real robot shipped with the crate (parsed
    /// once, on the first call; every call returns a copy).
    ///
    /// ```
    /// use rec_lambda::env::{CrawlerAction, RewardModel};
    /// let model = RewardModel::measured();
    /// // (3,3) → DOWN pays 23 ticks, the largest entry of the table.
    /// assert_eq!(model.expected_reward(3 * 5 + 3, CrawlerAction::Down as usize), 23.0);
    /// ```
    pub fn measured() -> Self {
        *MEASURED_MODEL
    }

    /// Reads a model in the format of `data/crawler-reward-model.csv`:
    /// `#` comments, a header `row,col,up,down,left,right`, one row per state.
    pub fn from_csv<R: std::io::Read>(reader: R) -> Result<Self, RewardModelError> {
        let mut csv = csv::ReaderBuilder::new().comment(Some(b'#')).trim(csv::Trim::All).from_reader(reader);
        let mut rewards = [[0.0; 4]; SIDE * SIDE];
        let mut seen = [false; SIDE * SIDE];
        for record in csv.deserialize() {
            let r: ModelRow = record?;
            if r.row >= SIDE || r.col >= SIDE {
                return Err(RewardModelError::OutOfGrid { row: r.row, col: r.col });
            }
            let state = r.row * SIDE + r.col;
            if std::mem::replace(&mut seen[state], true) {
                return Err(RewardModelError::Coverage { row: r.row, col: r.col, problem: "listed twice" });
            }
            rewards[state] = [r.up, r.down, r.left, r.right];
        }
        if let Some(state) = seen.iter().position(|&s| !s) {
            let (row, col) = (state / SIDE, state % SIDE);
            return Err(RewardModelError::Coverage { row, col, problem: "missing" });
        }
        Ok(Self { rewards })
    }

    /// The model's reward for `action` in `state` (no noise).
    #[inline]
    pub fn expected_reward(&self, state: usize, action: usize) -> f64 {
        self.rewards[state][action]
    }
}

/// The crawling robot: 25 states `(row, col)`, start `(0, 0)`, four moves,
/// the measured reward plus Gaussian noise. Continuing (never terminal).
///
/// ```
/// use rec_lambda::env::{CrawlerAction, CrawlingRobot, Environment};
/// let mut rng = rec_lambda::run::run_rng(7, 0, 0);
/// let mut robot = CrawlingRobot::new(0.0); // no reward noise
/// let start = robot.reset(&mut rng);
/// assert_eq!(start, 0);
/// let step = robot.step(CrawlerAction::Down as usize, &mut rng);
/// assert_eq!((step.state, step.reward, step.terminal), (5, 0.0, false));
/// ```
#[derive(Debug, Clone)]
pub struct CrawlingRobot {
    model: RewardModel,
    noise_sd: f64,
    state: usize,
}

impl CrawlingRobot {
    /// The robot with the measured reward model and reward noise of standard
    /// deviation `noise_sd` (the paper: 1; 0 gives the noiseless model).
    pub fn new(noise_sd: f64) -> Self {
        Self::with_model(RewardModel::measured(), noise_sd)
    }

    /// The robot with a reward model of your own.
    pub fn with_model(model: RewardModel, noise_sd: f64) -> Self {
        Self { model, noise_sd, state: 0 }
    }

    /// The reward model.
    pub fn model(&self) -> &RewardModel {
        &self.model
    }

    /// Where `action` (a [`CrawlerAction`] index) leads from `state`: one
    /// row or column over; a move into the border stays put. Read from a
    /// table built at compile time.
    ///
    /// # Panics
    ///
    /// If `state` is not below 25 or `action` not below 4.
    #[inline]
    pub fn successor(state: usize, action: usize) -> usize {
        usize::from(SUCCESSORS[state][action])
    }
}

impl Environment for CrawlingRobot {
    fn num_states(&self) -> usize {
        SIDE * SIDE
    }

    fn num_actions(&self) -> usize {
        CrawlerAction::ALL.len()
    }

    fn reset<R: Rng + ?Sized>(&mut self, _rng: &mut R) -> usize {
        self.state = 0;
        self.state
    }

    // Into the learner's step loop: out of line it costs a call frame and
    // the generator's state leaves registers.
    #[inline(always)]
    fn step<R: Rng + ?Sized>(&mut self, action: usize, rng: &mut R) -> Step {
        let mut reward = self.model.rewards[self.state][action];
        // No draw at all when noise is off, so the noiseless robot consumes
        // none of the run's random stream.
        if self.noise_sd > 0.0 {
            let z: f64 = StandardNormal.sample(rng);
            reward += self.noise_sd * z;
        }
        self.state = usize::from(SUCCESSORS[self.state][action]);
        Step { state: self.state, reward, terminal: false }
    }
}

impl RewardModel {
    /// The best average reward per step of the [`measured`](Self::measured)
    /// model: the 4-cycle (3,0) →right (3,1) →down (4,1) →left (4,0) →up
    /// (3,0) pays 17 + 20 − 6 − 8 = 23 in 4 steps (docs/MODEL.md §4.1); no
    /// policy earns more.
    pub const MEASURED_BEST_AVERAGE_REWARD: f64 = 5.75;
}

#[cfg(test)]
mod best_average_reward_tests {
    use super::*;

    /// Average-reward value iteration on the measured model: after enough
    /// sweeps, the gain over `l` more (a multiple of every cycle length up
    /// to 7) is the best average reward, in every state.
    #[test]
    fn value_iteration_finds_the_stated_best_average_reward() {
        let model = RewardModel::measured();
        let sweep = |h: &[f64]| -> Vec<f64> {
            (0..SIDE * SIDE)
                .map(|s| {
                    (0..4)
                        .map(|a| model.expected_reward(s, a) + h[CrawlingRobot::successor(s, a)])
                        .fold(f64::NEG_INFINITY, f64::max)
                })
                .collect()
        };
        let (k, l) = (2000, 420);
        let mut h = vec![0.0; SIDE * SIDE];
        for _ in 0..k {
            h = sweep(&h);
        }
        let start = h.clone();
        for _ in 0..l {
            h = sweep(&h);
        }
        for (s, (end, start)) in h.iter().zip(&start).enumerate() {
            let gain = (end - start) / l as f64;
            assert!((gain - RewardModel::MEASURED_BEST_AVERAGE_REWARD).abs() < 1e-9, "state {s}: gain {gain}");
        }
    }
}
