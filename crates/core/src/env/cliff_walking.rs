//! Gymnasium's CliffWalking-v1 (Gymnasium 1.4), as a [`TabularModel`].
//!
//! A 4 × 12 grid, state `row · 12 + col`, start (3, 0) = 36, goal (3, 11) =
//! 47, the cliff along (3, 1..=10). Actions 0 UP, 1 RIGHT, 2 DOWN, 3 LEFT; a
//! move into the border stays put. Every step pays −1 and entering the goal
//! ends the episode; stepping into the cliff pays −100 and sends the agent
//! back to the start, *without* ending the episode (as in v0). Slippery
//! (v1's option, off by default): directions `a − 1`, `a`, `a + 1` (mod 4)
//! with probability 1/3 each. Every one of the 48 states has its outcomes,
//! the cliff and the goal included, as in Gymnasium's table.

use serde::Serialize;

use super::tabular_model::{Outcome, TabularModel};

/// A CliffWalking task.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct CliffWalkingSettings {
    /// Whether moves slip (Gymnasium's default: false).
    pub is_slippery: bool,
}

/// Rows of the grid.
pub const CLIFF_ROWS: usize = 4;
/// Columns of the grid.
pub const CLIFF_COLS: usize = 12;
/// The start state, (3, 0).
pub const CLIFF_START: usize = 36;
/// The goal state, (3, 11).
pub const CLIFF_GOAL: usize = 47;

/// The four moves as (row, column) steps, by action.
const MOVES: [(isize, isize); 4] = [(-1, 0), (0, 1), (1, 0), (0, -1)];

impl CliffWalkingSettings {
    /// Our episode step limit: Gymnasium registers CliffWalking-v1 without one.
    pub const DEFAULT_MAX_STEPS: u64 = 500;

    /// The task's model, Gymnasium's `env.unwrapped.P` entry for entry.
    pub fn model(&self) -> TabularModel {
        let slippery = self.is_slippery;
        TabularModel::new(CLIFF_ROWS * CLIFF_COLS, 4, &["goal"], &[(CLIFF_START, 1.0)], |s, a, list| {
            let (row, col) = (s / CLIFF_COLS, s % CLIFF_COLS);
            let directions: &[usize] = if slippery { &[(a + 3) % 4, a, (a + 1) % 4] } else { &[a] };
            let probability = 1.0 / directions.len() as f64;
            for &d in directions {
                let (dr, dc) = MOVES[d];
                let r = row.saturating_add_signed(dr).min(CLIFF_ROWS - 1);
                let c = col.saturating_add_signed(dc).min(CLIFF_COLS - 1);
                let next = r * CLIFF_COLS + c;
                let cliff = r == CLIFF_ROWS - 1 && (1..CLIFF_COLS - 1).contains(&c);
                list.push(if cliff {
                    Outcome { probability, next_state: CLIFF_START, reward: -100.0, terminal: false, goal: 0 }
                } else {
                    Outcome { probability, next_state: next, reward: -1.0, terminal: next == CLIFF_GOAL, goal: 0 }
                });
            }
        })
        .expect("the cliff is a model")
    }
}
