//! Where and how a [`run`](super::run()) works: its output directory,
//! threads and shard.

use std::fmt;
use std::path::PathBuf;
use std::str::FromStr;

/// Which part of the work one invocation does: shard `index` of `count`.
///
/// Parsed from `I/N` text:
///
/// ```
/// use rec_lambda_sweep::driver::Shard;
/// let shard: Shard = "2/8".parse()?;
/// assert_eq!((shard.index(), shard.count()), (2, 8));
/// assert!("9/8".parse::<Shard>().is_err());
/// assert!("1/10001".parse::<Shard>().is_err()); // more than MAX_SHARDS
/// # Ok::<(), rec_lambda_sweep::driver::InvalidShard>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    index: usize,
    count: usize,
}

/// The most shards the work may be split into. Each shard is a process,
/// usually a machine, with an output directory of its own, and `merge` takes
/// every one of them on its command line: 10 000 directories of 40 bytes
/// fill 400 kB of the 2 MB that Linux allows a command line. Planning the
/// work costs cells × shards steps when there are fewer cells than shards,
/// so this bound also keeps it under 10⁸ (an unbounded count spins for ever
/// before any work).
pub const MAX_SHARDS: usize = 10_000;

impl Shard {
    /// Shard `index` (1-based) of `count`: `None` unless 1 ≤ index ≤ count
    /// ≤ [`MAX_SHARDS`].
    pub fn new(index: usize, count: usize) -> Option<Self> {
        ((1..=count).contains(&index) && count <= MAX_SHARDS).then_some(Self { index, count })
    }

    /// The 1-based index.
    pub fn index(&self) -> usize {
        self.index
    }

    /// The number of shards.
    pub fn count(&self) -> usize {
        self.count
    }
}

impl fmt::Display for Shard {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

/// Text that is not a shard `I/N`.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("`{text}`: use I/N with 1 ≤ I ≤ N ≤ {MAX_SHARDS} (the most shards), e.g. 2/8")]
pub struct InvalidShard {
    /// The text given.
    pub text: String,
}

impl FromStr for Shard {
    type Err = InvalidShard;

    fn from_str(text: &str) -> Result<Self, InvalidShard> {
        let bad = || InvalidShard { text: text.into() };
        let (i, n) = text.split_once('/').ok_or_else(bad)?;
        let (index, count) = (i.trim().parse().map_err(|_| bad())?, n.trim().parse().map_err(|_| bad())?);
        Self::new(index, count).ok_or_else(bad)
    }
}

/// Where and how [`run`](super::run()) works. Built with
/// [`RunOptions::new`] and the setters below.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub struct RunOptions {
    /// The output directory.
    pub out: PathBuf,
    /// Worker threads; `None` for one per core. The results do not depend on it.
    pub threads: Option<usize>,
    /// Only this shard's work; `None` for all of it.
    pub shard: Option<Shard>,
    /// Discard parts of another configuration, sharding or version found in
    /// `out` instead of refusing to run.
    pub force: bool,
    /// Also save every run's learned Q table and greedy policy, one file per
    /// cell in `out/q/` and `out/policy/` (see [`crate::output::q_tables`]).
    /// Nothing else changes: not the result files, not the configuration
    /// hash, not a random draw.
    pub save_q: bool,
    /// The memory the run may use, in bytes, instead of what the system
    /// says is available ([`Budget::detect`](super::Budget::detect)).
    pub max_memory: Option<u64>,
}

impl RunOptions {
    /// All the work into `out`, on every core, refusing foreign parts.
    pub fn new(out: impl Into<PathBuf>) -> Self {
        Self { out: out.into(), threads: None, shard: None, force: false, save_q: false, max_memory: None }
    }

    /// On `threads` worker threads.
    pub fn threads(mut self, threads: usize) -> Self {
        self.threads = Some(threads);
        self
    }

    /// Only `shard`'s work.
    pub fn shard(mut self, shard: Shard) -> Self {
        self.shard = Some(shard);
        self
    }

    /// Discard foreign parts (see [`RunOptions::force`]).
    pub fn force(mut self, force: bool) -> Self {
        self.force = force;
        self
    }

    /// Save the learned Q tables and greedy policies (see [`RunOptions::save_q`]).
    pub fn save_q(mut self, save_q: bool) -> Self {
        self.save_q = save_q;
        self
    }

    /// With a memory budget of `bytes` ([`RunOptions::max_memory`]).
    pub fn max_memory(mut self, bytes: u64) -> Self {
        self.max_memory = Some(bytes);
        self
    }
}
