//! A three-step episodic chain for hand-computed tests:
//! s0 →(r=1) s1 →(r=2) s2 →(r=4) terminal s3, whatever the action.

use rec_lambda::env::{Environment, Step};

/// The chain, with `actions` actions that all do the same.
pub struct Chain {
    state: usize,
    actions: usize,
}

impl Chain {
    /// At s0.
    pub fn new(actions: usize) -> Self {
        Self { state: 0, actions }
    }
}

impl Environment for Chain {
    fn num_states(&self) -> usize {
        4
    }
    fn num_actions(&self) -> usize {
        self.actions
    }
    fn reset<R: rand::Rng + ?Sized>(&mut self, _rng: &mut R) -> usize {
        self.state = 0;
        0
    }
    fn step<R: rand::Rng + ?Sized>(&mut self, _action: usize, _rng: &mut R) -> Step {
        let reward = [1.0, 2.0, 4.0][self.state];
        self.state += 1;
        Step { state: self.state, reward, terminal: self.state == 3 }
    }
}
