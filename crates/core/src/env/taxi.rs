//! Gymnasium's Taxi-v4 (Gymnasium 1.4), as a [`TabularModel`].
//!
//! Dietterich's taxi on Gymnasium's 5 × 5 map with four pads R (0, 0),
//! G (0, 4), Y (4, 0), B (4, 3). The state of a taxi at (row, col) with the
//! passenger at pad 0-3 (or 4: in the taxi) going to pad `destination` is
//! `((row · 5 + col) · 5 + passenger) · 4 + destination`: 500 states.
//! Actions 0 south, 1 north, 2 east, 3 west, 4 pick up, 5 drop off. Every
//! step pays −1; picking up where the passenger is not, or dropping off
//! without the passenger or away from a pad, pays −10 and changes nothing;
//! dropping the passenger at the destination pays +20 and ends the episode
//! (dropping at another pad leaves the passenger there, −1). Episodes start
//! uniformly on the 300 states with the passenger at a pad other than the
//! destination. Rainy (v4's `is_rainy`, off by default): a possible move goes
//! the intended way with `rainy_probability`, else to its left or right with
//! half the rest each, walls blocking as Gymnasium checks them; a move into
//! a wall or the border stays put without drift. Gymnasium's
//! `fickle_passenger` changes the state outside the table (in `step`) and
//! is not modelled.

use serde::Serialize;

use super::tabular_model::{Outcome, TabularModel};

/// A Taxi task.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TaxiSettings {
    /// Whether moves drift sideways (Gymnasium's default: false).
    pub is_rainy: bool,
    /// With `is_rainy`, the probability of moving the intended way (Gymnasium's default: 0.8).
    pub rainy_probability: f64,
}

impl Default for TaxiSettings {
    /// Gymnasium's `Taxi-v4`: dry.
    fn default() -> Self {
        Self { is_rainy: false, rainy_probability: 0.8 }
    }
}

/// Why settings are not a taxi.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("rainy_probability = {0} is not a probability in [0, 1]")]
pub struct TaxiError(pub f64);

/// Gymnasium's map: `|` is a wall between two columns, `:` none.
const MAP: [&[u8]; 7] =
    [b"+---------+", b"|R: | : :G|", b"| : | : : |", b"| : : : : |", b"| | : | : |", b"|Y| : |B: |", b"+---------+"];

/// The pads R, G, Y, B as (row, column).
pub const TAXI_PADS: [(usize, usize); 4] = [(0, 0), (0, 4), (4, 0), (4, 3)];

const MAX: usize = 4;

/// The state of a taxi at (`row`, `col`), passenger at pad `passenger`
/// (4: in the taxi), going to pad `destination`: Gymnasium's `encode`.
pub fn taxi_state(row: usize, col: usize, passenger: usize, destination: usize) -> usize {
    ((row * 5 + col) * 5 + passenger) * 4 + destination
}

/// Whether no wall stands between column `c` and `c + 1` in `row`, as
/// Gymnasium reads its map (`desc[1 + row, 2 * c + 2]`).
fn open(row: usize, index: usize) -> bool {
    MAP[1 + row][index] == b':'
}

impl TaxiSettings {
    /// Gymnasium's step limit for Taxi-v4.
    pub const DEFAULT_MAX_STEPS: u64 = 200;

    /// Checks the rainy probability.
    ///
    /// # Errors
    /// One outside [0, 1].
    pub fn validate(&self) -> Result<(), TaxiError> {
        if (0.0..=1.0).contains(&self.rainy_probability) { Ok(()) } else { Err(TaxiError(self.rainy_probability)) }
    }

    /// The task's model, Gymnasium's `env.unwrapped.P` entry for entry.
    ///
    /// # Errors
    /// Settings that [`validate`](Self::validate) refuses.
    pub fn model(&self) -> Result<TabularModel, TaxiError> {
        self.validate()?;
        let start: Vec<(usize, f64)> = (0..500)
            .filter(|&s| {
                let (passenger, destination) = ((s / 4) % 5, s % 4);
                passenger < 4 && passenger != destination
            })
            .map(|s| (s, 1.0 / 300.0))
            .collect();
        let settings = *self;
        Ok(TabularModel::new(500, 6, &["goal"], &start, |s, a, list| {
            let (destination, passenger, col, row) = (s % 4, (s / 4) % 5, (s / 20) % 5, s / 100);
            if settings.is_rainy {
                rainy(row, col, passenger, destination, a, settings.rainy_probability, list);
            } else {
                dry(row, col, passenger, destination, a, list);
            }
        })
        .expect("the taxi is a model"))
    }
}

/// Gymnasium's `_pickup`: the passenger's new place and the reward.
fn pickup(taxi: (usize, usize), passenger: usize, reward: f64) -> (usize, f64) {
    if passenger < 4 && taxi == TAXI_PADS[passenger] { (4, reward) } else { (passenger, -10.0) }
}

/// Gymnasium's `_dropoff`: the passenger's new place, the reward, terminal.
fn dropoff(taxi: (usize, usize), passenger: usize, destination: usize, reward: f64) -> (usize, f64, bool) {
    if taxi == TAXI_PADS[destination] && passenger == 4 {
        (destination, 20.0, true)
    } else if let Some(pad) = TAXI_PADS.iter().position(|&p| p == taxi).filter(|_| passenger == 4) {
        (pad, reward, false)
    } else {
        (passenger, -10.0, false)
    }
}

/// Gymnasium's `_build_dry_transitions`.
fn dry(row: usize, col: usize, passenger: usize, destination: usize, action: usize, list: &mut Vec<Outcome>) {
    let (mut new_row, mut new_col, mut new_passenger) = (row, col, passenger);
    let (mut reward, mut terminal) = (-1.0, false);
    match action {
        0 => new_row = (row + 1).min(MAX),
        1 => new_row = row.saturating_sub(1),
        2 if open(row, 2 * col + 2) => new_col = (col + 1).min(MAX),
        3 if open(row, 2 * col) => new_col = col.saturating_sub(1),
        4 => (new_passenger, reward) = pickup((row, col), passenger, reward),
        5 => (new_passenger, reward, terminal) = dropoff((row, col), passenger, destination, reward),
        _ => {}
    }
    let next_state = taxi_state(new_row, new_col, new_passenger, destination);
    list.push(Outcome { probability: 1.0, next_state, reward, terminal, goal: 0 });
}

/// Gymnasium's `_calc_new_position`: a sideways drift, blocked by walls.
fn drift(row: usize, col: usize, (dr, dc): (isize, isize)) -> (usize, usize) {
    let new_row = row.saturating_add_signed(dr).min(MAX);
    let new_col = col.saturating_add_signed(dc).min(MAX);
    if (dc == 1 && !open(new_row, 2 * new_col)) || (dc == -1 && !open(new_row, 2 * new_col + 2)) {
        return (row, col);
    }
    (new_row, new_col)
}

/// Gymnasium's `_build_rainy_transitions`.
fn rainy(row: usize, col: usize, passenger: usize, destination: usize, action: usize, p: f64, list: &mut Vec<Outcome>) {
    // (forward, left, right) of each heading, as Gymnasium lists them.
    const MOVES: [[(isize, isize); 3]; 4] =
        [[(1, 0), (0, 1), (0, -1)], [(-1, 0), (0, -1), (0, 1)], [(0, 1), (-1, 0), (1, 0)], [(0, -1), (1, 0), (-1, 0)]];
    let (mut new_row, mut new_col, mut new_passenger) = (row, col, passenger);
    let (mut left, mut right) = ((row, col), (row, col));
    let (mut reward, mut terminal) = (-1.0, false);
    let possible = match action {
        0 => row < MAX,
        1 => row > 0,
        2 => open(row, 2 * col + 2),
        3 => open(row, 2 * col),
        _ => false,
    };
    if possible {
        let (dr, dc) = MOVES[action][0];
        new_row = row.saturating_add_signed(dr).min(MAX);
        new_col = col.saturating_add_signed(dc).min(MAX);
        left = drift(row, col, MOVES[action][1]);
        right = drift(row, col, MOVES[action][2]);
    } else if action == 4 {
        (new_passenger, reward) = pickup((row, col), passenger, reward);
    } else if action == 5 {
        (new_passenger, reward, terminal) = dropoff((row, col), passenger, destination, reward);
    }
    if action <= 3 {
        let lateral = (1.0 - p) / 2.0;
        for (probability, (r, c)) in [(p, (new_row, new_col)), (lateral, left), (lateral, right)] {
            let next_state = taxi_state(r, c, new_passenger, destination);
            list.push(Outcome { probability, next_state, reward: -1.0, terminal, goal: 0 });
        }
    } else {
        let next_state = taxi_state(new_row, new_col, new_passenger, destination);
        list.push(Outcome { probability: 1.0, next_state, reward, terminal, goal: 0 });
    }
}
