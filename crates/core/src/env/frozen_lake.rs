//! Gymnasium's FrozenLake-v1 (Gymnasium 1.4), as a [`TabularModel`].
//!
//! A grid of tiles, `S` start, `F` frozen, `H` hole, `G` goal; state
//! `row · ncol + col`; actions 0 LEFT, 1 DOWN, 2 RIGHT, 3 UP, a move into the
//! border staying put. Entering a hole or the goal ends the episode; the
//! goal pays 1, everything else 0 (Gymnasium's default `reward_schedule`).
//! On a slippery lake an action moves the intended way with probability
//! `success_rate` and to each perpendicular side with `(1 − success_rate)/2`,
//! listed as Gymnasium lists them: directions `a − 1`, `a`, `a + 1` (mod 4),
//! a repeated successor being a repeated outcome. Holes and the goal are
//! absorbing (probability 1, reward 0, terminal), as in Gymnasium's table.
//! Episodes start uniformly on the `S` tiles.

use serde::Serialize;

use super::tabular_model::{ModelError, Outcome, TabularModel};

/// Gymnasium's `MAPS["4x4"]`.
pub const FROZEN_LAKE_4X4: [&str; 4] = ["SFFF", "FHFH", "FFFH", "HFFG"];

/// Gymnasium's `MAPS["8x8"]`.
pub const FROZEN_LAKE_8X8: [&str; 8] =
    ["SFFFFFFF", "FFFFFFFF", "FFFHFFFF", "FFFFFHFF", "FFFHFFFF", "FHHFFFHF", "FHFFHFHF", "FFFHFFFG"];

/// A FrozenLake task: the map and how slippery it is.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FrozenLakeSettings {
    /// The map's rows, top first (Gymnasium's `desc`).
    pub desc: Vec<String>,
    /// Whether moves slip (Gymnasium's default: true).
    pub is_slippery: bool,
    /// Probability of moving the intended way on a slippery lake (Gymnasium's default: 1/3).
    pub success_rate: f64,
}

impl Default for FrozenLakeSettings {
    /// Gymnasium's `FrozenLake-v1`: the 4 × 4 map, slippery, success rate 1/3.
    fn default() -> Self {
        Self::named("4x4").expect("a built-in map")
    }
}

/// Why settings are not a lake.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FrozenLakeError {
    /// An unknown map name.
    #[error("no map named {0:?}: the maps are 4x4 and 8x8")]
    UnknownMap(String),
    /// A map that is not a rectangle of S, F, H, G with a start.
    #[error("map {desc:?} is not allowed: use {allowed}")]
    BadMap {
        /// The map.
        desc: Vec<String>,
        /// What to use instead.
        allowed: String,
    },
    /// A success rate outside [0, 1].
    #[error("success_rate = {0} is not a probability in [0, 1]")]
    SuccessRate(f64),
}

/// The outcome kinds: reaching the goal, falling into a hole.
pub const FROZEN_LAKE_GOALS: [&str; 2] = ["goal", "hole"];

/// The four moves as (row, column) steps, by action.
const MOVES: [(isize, isize); 4] = [(0, -1), (1, 0), (0, 1), (-1, 0)];

impl FrozenLakeSettings {
    /// Gymnasium's step limit for FrozenLake-v1 (the TimeLimit of its registration).
    pub const DEFAULT_MAX_STEPS: u64 = 100;
    /// Gymnasium's step limit for FrozenLake8x8-v1.
    pub const DEFAULT_MAX_STEPS_8X8: u64 = 200;

    /// The built-in map `name` ("4x4" or "8x8"), slippery, success rate 1/3.
    ///
    /// # Errors
    /// An unknown name.
    pub fn named(name: &str) -> Result<Self, FrozenLakeError> {
        let desc: &[&str] = match name {
            "4x4" => &FROZEN_LAKE_4X4,
            "8x8" => &FROZEN_LAKE_8X8,
            _ => return Err(FrozenLakeError::UnknownMap(name.into())),
        };
        Ok(Self { desc: desc.iter().map(|r| r.to_string()).collect(), is_slippery: true, success_rate: 1.0 / 3.0 })
    }

    /// The episode step limit Gymnasium registers: 200 on the 8 × 8 map
    /// (FrozenLake8x8-v1), else 100 (FrozenLake-v1, custom maps too).
    pub fn default_max_episode_steps(&self) -> u64 {
        if self.desc.iter().map(String::as_str).eq(FROZEN_LAKE_8X8) {
            Self::DEFAULT_MAX_STEPS_8X8
        } else {
            Self::DEFAULT_MAX_STEPS
        }
    }

    /// Checks the map (a non-empty rectangle of `S`, `F`, `H`, `G` with at
    /// least one `S`) and the success rate.
    ///
    /// # Errors
    /// The first problem.
    pub fn validate(&self) -> Result<(), FrozenLakeError> {
        let bad = |allowed: &str| Err(FrozenLakeError::BadMap { desc: self.desc.clone(), allowed: allowed.into() });
        let ncol = self.desc.first().map_or(0, |r| r.len());
        if ncol == 0 {
            return bad("at least one row of at least one tile");
        }
        if self.desc.iter().any(|r| r.len() != ncol) {
            return bad("rows of one length");
        }
        if self.desc.iter().flat_map(|r| r.chars()).any(|c| !"SFHG".contains(c)) {
            return bad("the tiles S (start), F (frozen), H (hole) and G (goal) only");
        }
        if !self.desc.iter().any(|r| r.contains('S')) {
            return bad("a map with a start tile S");
        }
        if self.desc.len().saturating_mul(ncol) > u32::MAX as usize / 8 {
            return bad("fewer tiles");
        }
        if !(0.0..=1.0).contains(&self.success_rate) {
            return Err(FrozenLakeError::SuccessRate(self.success_rate));
        }
        Ok(())
    }

    /// The task's model, Gymnasium's `env.unwrapped.P` entry for entry.
    ///
    /// # Errors
    /// Settings that [`validate`](Self::validate) refuses.
    pub fn model(&self) -> Result<TabularModel, FrozenLakeError> {
        self.validate()?;
        let tiles: Vec<&[u8]> = self.desc.iter().map(|r| r.as_bytes()).collect();
        let (nrow, ncol) = (tiles.len(), tiles[0].len());
        let starts = tiles.iter().flat_map(|r| r.iter()).filter(|&&t| t == b'S').count();
        let start: Vec<(usize, f64)> =
            (0..nrow * ncol).filter(|s| tiles[s / ncol][s % ncol] == b'S').map(|s| (s, 1.0 / starts as f64)).collect();
        let success = self.success_rate;
        let fail = (1.0 - success) / 2.0;
        let slippery = self.is_slippery;
        let to = |row: usize, col: usize, direction: usize| {
            let (dr, dc) = MOVES[direction];
            let r = row.saturating_add_signed(dr).min(nrow - 1);
            let c = col.saturating_add_signed(dc).min(ncol - 1);
            let tile = tiles[r][c];
            (r * ncol + c, tile)
        };
        let outcome = |probability: f64, (next_state, tile): (usize, u8)| Outcome {
            probability,
            next_state,
            reward: if tile == b'G' { 1.0 } else { 0.0 },
            terminal: tile == b'G' || tile == b'H',
            goal: usize::from(tile == b'H'),
        };
        TabularModel::new(nrow * ncol, 4, &FROZEN_LAKE_GOALS, &start, |s, a, list| {
            let (row, col) = (s / ncol, s % ncol);
            let tile = tiles[row][col];
            if tile == b'G' || tile == b'H' {
                list.push(Outcome { reward: 0.0, ..outcome(1.0, (s, tile)) });
            } else if slippery {
                for b in [(a + 3) % 4, a, (a + 1) % 4] {
                    list.push(outcome(if b == a { success } else { fail }, to(row, col, b)));
                }
            } else {
                list.push(outcome(1.0, to(row, col, a)));
            }
        })
        .map_err(|e: ModelError| unreachable!("a valid lake is a model: {e}"))
    }
}
