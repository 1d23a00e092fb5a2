//! State encoders: from a continuous observation to a tabular state index,
//! kept apart from the tasks so one task can be paired with any encoder (a
//! grid today, tile coding later).

use rand::Rng;

use super::{ContinuousEnvironment, Environment, ObservationBounds, Step};

/// Maps an observation to one of `0..num_states()` states.
///
/// ```
/// use rec_lambda::env::{GridEncoder, StateEncoder};
/// let grid = GridEncoder::new(&[0.0], &[1.0], &[4])?;
/// assert_eq!(grid.num_states(), 4);
/// assert_eq!(grid.encode(&[0.6]), 2);
/// # Ok::<(), rec_lambda::env::GridError>(())
/// ```
pub trait StateEncoder {
    /// Number of states; [`encode`](Self::encode) returns `0..num_states()`.
    fn num_states(&self) -> usize;

    /// The state of `observation`.
    fn encode(&self, observation: &[f64]) -> usize;
}

/// A grid that cannot be built.
///
/// ```
/// use rec_lambda::env::{GridEncoder, GridError};
/// let err = GridEncoder::new(&[0.0, 1.0], &[1.0, 1.0], &[4, 4]).unwrap_err();
/// assert_eq!(err, GridError::Range { dim: 1, low: 1.0, high: 1.0 });
/// assert_eq!(err.to_string(), "grid: dimension 1 has low = 1, high = 1; it needs finite low < high, with a finite high − low");
/// ```
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GridError {
    /// The three lists differ in length.
    #[error("grid: {lows} lows, {highs} highs and {bins} bin counts; each dimension needs one of each")]
    Lengths {
        /// Number of lows given.
        lows: usize,
        /// Number of highs given.
        highs: usize,
        /// Number of bin counts given.
        bins: usize,
    },
    /// No dimension at all.
    #[error("grid: no dimensions")]
    NoDimensions,
    /// A dimension with no bins.
    #[error("grid: dimension {dim} has 0 bins; it needs at least 1")]
    ZeroBins {
        /// The dimension, from 0.
        dim: usize,
    },
    /// A dimension whose range is empty or not finite (its ends, or their
    /// difference, which the edges are computed from).
    #[error(
        "grid: dimension {dim} has low = {low}, high = {high}; it needs finite low < high, with a finite high − low"
    )]
    Range {
        /// The dimension, from 0.
        dim: usize,
        /// Its low end.
        low: f64,
        /// Its high end.
        high: f64,
    },
    /// A dimension whose bins are narrower than f64 resolves there: two of
    /// its edges are the same double, so a bin would be empty.
    #[error(
        "grid: dimension {dim} cuts [{low}, {high}] into {bins} bins, narrower than f64 can tell apart there \
         (two edges are equal); it needs fewer bins or a wider range"
    )]
    Unresolvable {
        /// The dimension, from 0.
        dim: usize,
        /// Its low end.
        low: f64,
        /// Its high end.
        high: f64,
        /// Its bin count.
        bins: usize,
    },
    /// The product of the bin counts overflows `usize`.
    #[error("grid: the number of states overflows")]
    TooManyStates,
}

/// A regular grid: dimension `d` is cut into `bins[d]` equal bins over
/// `[lows[d], highs[d]]`.
///
/// * Bin `k` of dimension `d` is `[edge(d, k), edge(d, k + 1))`, with the
///   edges `edge(d, k) = low + (high − low)·(k / bins)` as computed in f64
///   ([`edge`](Self::edge)); the last bin also holds `high` itself. So a value
///   exactly on an inner edge goes to the upper bin.
/// * Values outside the range are clamped: below `low` to the first bin,
///   above `high` to the last.
/// * The state index is row-major with the **first dimension most
///   significant**: for two dimensions, `state = bin₀ · bins[1] + bin₁` (the
///   mountain cars: `position_bin · 20 + velocity_bin`).
///
/// ```
/// use rec_lambda::env::{GridEncoder, StateEncoder};
/// // Mountain car: 20 × 20 over position [−1.2, 0.6] and velocity [−0.07, 0.07].
/// let grid = GridEncoder::new(&[-1.2, -0.07], &[0.6, 0.07], &[20, 20])?;
/// assert_eq!(grid.num_states(), 400);
/// // x = −0.5 is in position bin 7 ([−0.57, −0.48)); v = 0 is on the middle
/// // edge and so in velocity bin 10.
/// assert_eq!(grid.encode(&[-0.5, 0.0]), 7 * 20 + 10);
/// # Ok::<(), rec_lambda::env::GridError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct GridEncoder {
    bins: Vec<usize>,
    num_states: usize,
    /// One per dimension, in order.
    axes: Vec<Axis>,
}

/// One dimension of a [`GridEncoder`], as [`bin`](GridEncoder::bin) reads
/// it on every step: what it needs in one place.
#[derive(Debug, Clone, PartialEq)]
struct Axis {
    /// Edge 0.
    low: f64,
    /// Edge `bins`.
    high: f64,
    /// `bins / (high − low)`: the first guess of the bin, which the edges
    /// then settle.
    scale: f64,
    /// The inner edges 1..bins ([`edge`](GridEncoder::edge)), computed once,
    /// strictly increasing between `low` and `high`: the bin of a value is
    /// the number of them at or below it.
    inner: Box<[f64]>,
}

impl Axis {
    /// `bins` ≥ 1 bins over `[low, high]`, finite `low < high`.
    fn new(low: f64, high: f64, bins: usize) -> Self {
        // `k / bins` first ([`GridEncoder::edge`]).
        let inner = (1..bins).map(|k| low + (high - low) * (k as f64 / bins as f64)).collect();
        Self { low, high, scale: bins as f64 / (high - low), inner }
    }

    /// Whether every edge, `low` and `high` included, is above the one
    /// before it (else some bin is empty, and [`bin`](Self::bin)'s clamping
    /// would disagree with the rule).
    fn edges_increase(&self) -> bool {
        let edges = || std::iter::once(self.low).chain(self.inner.iter().copied());
        edges().zip(edges().skip(1).chain([self.high])).all(|(a, b)| a < b)
    }

    /// The number of bins.
    fn bins(&self) -> usize {
        self.inner.len() + 1
    }

    /// Edge `k`, `k` in `0..=bins` ([`GridEncoder::edge`]).
    fn edge(&self, k: usize) -> f64 {
        if k == 0 { self.low } else { self.inner.get(k - 1).copied().unwrap_or(self.high) }
    }

    /// The bin of `value` in this dimension, `dim` ([`GridEncoder::bin`]).
    #[inline]
    fn bin(&self, dim: usize, value: f64) -> usize {
        assert!(!value.is_nan(), "grid: NaN in dimension {dim}");
        let last = self.inner.len();
        // The arithmetic guess can be one off next to an edge; settle it
        // against the edges themselves, so the documented rule holds exactly
        // (and the bin does not depend on how the guess was rounded). That
        // settling also clamps: the edges increase strictly from `low` to
        // `high`, so a value at or below `low` stays in bin 0 and one at or
        // above `high` climbs to the last, with no tests of their own. `as
        // i64` truncates toward 0 and saturates (±∞ included).
        let mut k = ((((value - self.low) * self.scale) as i64).max(0) as usize).min(last);
        // Up while edge k + 1 is at or below the value, down while edge k is
        // above it.
        while let Some(&edge) = self.inner.get(k) {
            if value < edge {
                break;
            }
            k += 1;
        }
        while let Some(&edge) = k.checked_sub(1).and_then(|i| self.inner.get(i)) {
            if value >= edge {
                break;
            }
            k -= 1;
        }
        k
    }
}

impl GridEncoder {
    /// The grid with `bins[d]` bins over `[lows[d], highs[d]]` in dimension
    /// `d`. Refused for lists of different lengths, no dimensions, a bin
    /// count of 0, a range with `low ≥ high` or a non-finite end, bins too
    /// narrow for f64 to tell their edges apart, or more states than `usize`
    /// holds.
    ///
    /// ```
    /// use rec_lambda::env::{GridEncoder, GridError};
    /// assert!(GridEncoder::new(&[0.0, 0.0], &[1.0, 2.0], &[3, 4]).is_ok());
    /// assert_eq!(GridEncoder::new(&[0.0], &[1.0], &[0]), Err(GridError::ZeroBins { dim: 0 }));
    /// assert!(matches!(GridEncoder::new(&[1.0], &[1.0], &[2]), Err(GridError::Range { dim: 0, .. })));
    /// ```
    pub fn new(lows: &[f64], highs: &[f64], bins: &[usize]) -> Result<Self, GridError> {
        if lows.len() != highs.len() || lows.len() != bins.len() {
            return Err(GridError::Lengths { lows: lows.len(), highs: highs.len(), bins: bins.len() });
        }
        if bins.is_empty() {
            return Err(GridError::NoDimensions);
        }
        let mut num_states = 1usize;
        for (dim, ((&low, &high), &n)) in lows.iter().zip(highs).zip(bins).enumerate() {
            if n == 0 {
                return Err(GridError::ZeroBins { dim });
            }
            // Written so that NaN fails too. A width beyond f64::MAX would make
            // every inner edge infinite, and every value bin 0.
            if !(low.is_finite() && high.is_finite() && low < high && (high - low).is_finite()) {
                return Err(GridError::Range { dim, low, high });
            }
            num_states = num_states.checked_mul(n).ok_or(GridError::TooManyStates)?;
        }
        let axes: Vec<Axis> =
            lows.iter().zip(highs).zip(bins).map(|((&low, &high), &n)| Axis::new(low, high, n)).collect();
        if let Some((dim, axis)) = axes.iter().enumerate().find(|(_, axis)| !axis.edges_increase()) {
            return Err(GridError::Unresolvable { dim, low: axis.low, high: axis.high, bins: axis.bins() });
        }
        Ok(Self { bins: bins.to_vec(), num_states, axes })
    }

    /// The grid with `bins` over `env`'s
    /// [`observation_bounds`](ContinuousEnvironment::observation_bounds).
    ///
    /// ```
    /// use rec_lambda::env::{GridEncoder, MountainCar, StateEncoder};
    /// let grid = GridEncoder::for_environment(&MountainCar::new(), &[20, 20])?;
    /// assert_eq!(grid.edge(0, 0), -1.2);
    /// assert_eq!(grid.edge(1, 20), 0.07);
    /// # Ok::<(), rec_lambda::env::GridError>(())
    /// ```
    pub fn for_environment<E: ContinuousEnvironment>(env: &E, bins: &[usize]) -> Result<Self, GridError> {
        let (lows, highs) = env.observation_bounds();
        Self::new(lows, highs, bins)
    }

    /// Number of dimensions.
    ///
    /// ```
    /// use rec_lambda::env::GridEncoder;
    /// assert_eq!(GridEncoder::new(&[0.0, 0.0], &[1.0, 1.0], &[2, 3])?.dimension(), 2);
    /// # Ok::<(), rec_lambda::env::GridError>(())
    /// ```
    pub fn dimension(&self) -> usize {
        self.bins.len()
    }

    /// The bin counts, one per dimension.
    ///
    /// ```
    /// use rec_lambda::env::GridEncoder;
    /// assert_eq!(GridEncoder::new(&[0.0, 0.0], &[1.0, 1.0], &[2, 3])?.bins(), &[2, 3]);
    /// # Ok::<(), rec_lambda::env::GridError>(())
    /// ```
    pub fn bins(&self) -> &[usize] {
        &self.bins
    }

    /// Edge `k` of dimension `dim`, `k` in `0..=bins[dim]`: `low` for 0,
    /// `high` for `bins[dim]`, `low + (high − low)·(k / bins)` between. Bin
    /// `k` starts at edge `k`. Computing `k / bins` first keeps the edges
    /// exact where that ratio is a binary fraction (the middle edge of a
    /// symmetric range is exactly 0).
    ///
    /// ```
    /// use rec_lambda::env::GridEncoder;
    /// let grid = GridEncoder::new(&[-0.07], &[0.07], &[20])?;
    /// assert_eq!(grid.edge(0, 10), 0.0);
    /// assert!((grid.edge(0, 1) - -0.063).abs() < 1e-15);
    /// # Ok::<(), rec_lambda::env::GridError>(())
    /// ```
    ///
    /// # Panics
    ///
    /// If `dim` is not a dimension or `k > bins[dim]`.
    pub fn edge(&self, dim: usize, k: usize) -> f64 {
        let n = self.bins[dim];
        assert!(k <= n, "grid: edge {k} of dimension {dim}, which has {n} bins");
        self.axes[dim].edge(k)
    }

    /// The bin of `value` in dimension `dim` (clamped into the range).
    ///
    /// ```
    /// use rec_lambda::env::GridEncoder;
    /// let grid = GridEncoder::new(&[0.0], &[1.0], &[4])?;
    /// assert_eq!(grid.bin(0, 0.25), 1); // on an edge: the upper bin
    /// assert_eq!(grid.bin(0, 1.0), 3); // the high end: the last bin
    /// assert_eq!(grid.bin(0, -5.0), 0); // outside: clamped
    /// # Ok::<(), rec_lambda::env::GridError>(())
    /// ```
    ///
    /// # Panics
    ///
    /// If `value` is NaN, or `dim` is not a dimension.
    #[inline]
    pub fn bin(&self, dim: usize, value: f64) -> usize {
        self.axes[dim].bin(dim, value)
    }
}

impl StateEncoder for GridEncoder {
    fn num_states(&self) -> usize {
        self.num_states
    }

    /// # Panics
    ///
    /// If `observation` does not have [`dimension`](GridEncoder::dimension)
    /// components, or one is NaN.
    #[inline]
    fn encode(&self, observation: &[f64]) -> usize {
        assert_eq!(
            observation.len(),
            self.bins.len(),
            "grid: observation has {} components, the grid {} dimensions",
            observation.len(),
            self.bins.len()
        );
        observation
            .iter()
            .zip(&self.axes)
            .enumerate()
            .fold(0, |state, (dim, (&value, axis))| state * axis.bins() + axis.bin(dim, value))
    }
}

/// A [`ContinuousEnvironment`] seen through a [`StateEncoder`]: a tabular
/// [`Environment`] whose states are the encoder's, ready for
/// [`QLambda`](crate::agent::QLambda). Actions, rewards, terminal flags and
/// goals are the task's own.
///
/// ```
/// use rec_lambda::env::{Environment, MOUNTAIN_CAR_BINS, Tabular, TwoGoalMountainCar};
/// let mut rng = rec_lambda::run::run_rng(1, 0, 0);
/// let mut task = Tabular::grid(TwoGoalMountainCar::default(), &MOUNTAIN_CAR_BINS)?;
/// assert_eq!((task.num_states(), task.num_actions()), (400, 5));
/// assert_eq!(task.reset(&mut rng), 7 * 20 + 10); // x = −0.5, v = 0
/// let step = task.step(0, &mut rng); // full push left: v < 0
/// assert_eq!((step.state, step.reward, step.terminal), (7 * 20 + 9, -1.0, false));
/// # Ok::<(), rec_lambda::env::GridError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Tabular<E, S> {
    env: E,
    encoder: S,
}

impl<E, S> Tabular<E, S> {
    /// `env` seen through `encoder`. The encoder should cover `env`'s
    /// observations (a [`GridEncoder`] clamps whatever it does not).
    ///
    /// ```
    /// use rec_lambda::env::{GridEncoder, MountainCar, Tabular};
    /// let car = MountainCar::new();
    /// let grid = GridEncoder::for_environment(&car, &[10, 10])?;
    /// let task = Tabular::new(car, grid);
    /// assert_eq!(task.encoder().bins(), &[10, 10]);
    /// # Ok::<(), rec_lambda::env::GridError>(())
    /// ```
    pub fn new(env: E, encoder: S) -> Self {
        Self { env, encoder }
    }

    /// The task.
    ///
    /// ```
    /// use rec_lambda::env::{MountainCar, Tabular};
    /// let task = Tabular::grid(MountainCar::new(), &[20, 20])?;
    /// assert_eq!(task.env().position(), -0.5);
    /// # Ok::<(), rec_lambda::env::GridError>(())
    /// ```
    pub fn env(&self) -> &E {
        &self.env
    }

    /// The task, to change (e.g. to [`set_state`](ContinuousEnvironment::set_state)).
    ///
    /// ```
    /// use rec_lambda::env::{ContinuousEnvironment, MountainCar, Tabular};
    /// let mut task = Tabular::grid(MountainCar::new(), &[20, 20])?;
    /// task.env_mut().set_state(&[0.0, 0.01]).unwrap();
    /// assert_eq!(task.env().observation(), &[0.0, 0.01]);
    /// # Ok::<(), rec_lambda::env::GridError>(())
    /// ```
    pub fn env_mut(&mut self) -> &mut E {
        &mut self.env
    }

    /// The encoder.
    ///
    /// ```
    /// use rec_lambda::env::{MountainCar, StateEncoder, Tabular};
    /// let task = Tabular::grid(MountainCar::new(), &[20, 20])?;
    /// assert_eq!(task.encoder().num_states(), 400);
    /// # Ok::<(), rec_lambda::env::GridError>(())
    /// ```
    pub fn encoder(&self) -> &S {
        &self.encoder
    }

    /// The task and the encoder, taken apart.
    ///
    /// ```
    /// use rec_lambda::env::{MountainCar, Tabular};
    /// let (car, grid) = Tabular::grid(MountainCar::new(), &[20, 20])?.into_parts();
    /// assert_eq!((car.velocity(), grid.dimension()), (0.0, 2));
    /// # Ok::<(), rec_lambda::env::GridError>(())
    /// ```
    pub fn into_parts(self) -> (E, S) {
        (self.env, self.encoder)
    }
}

impl<E: ContinuousEnvironment, S: StateEncoder> Tabular<E, S> {
    /// The state of the task's current observation.
    ///
    /// ```
    /// use rec_lambda::env::{MountainCar, Tabular};
    /// let task = Tabular::grid(MountainCar::new(), &[20, 20])?;
    /// assert_eq!(task.state(), 7 * 20 + 10); // x = −0.5, v = 0
    /// # Ok::<(), rec_lambda::env::GridError>(())
    /// ```
    pub fn state(&self) -> usize {
        self.encoder.encode(self.env.observation())
    }
}

impl<E: ContinuousEnvironment> Tabular<E, GridEncoder> {
    /// `env` through a [`GridEncoder`] with `bins` over its observation
    /// bounds (for the mountain cars the model document's grid is
    /// [`MOUNTAIN_CAR_BINS`](super::MOUNTAIN_CAR_BINS)).
    ///
    /// ```
    /// use rec_lambda::env::{Environment, MountainCar, Tabular};
    /// assert_eq!(Tabular::grid(MountainCar::new(), &[5, 8])?.num_states(), 40);
    /// assert!(Tabular::grid(MountainCar::new(), &[5]).is_err()); // two dimensions
    /// # Ok::<(), rec_lambda::env::GridError>(())
    /// ```
    pub fn grid(env: E, bins: &[usize]) -> Result<Self, GridError> {
        let encoder = GridEncoder::for_environment(&env, bins)?;
        Ok(Self::new(env, encoder))
    }
}

impl<E: ContinuousEnvironment, S: StateEncoder> Environment for Tabular<E, S> {
    fn num_states(&self) -> usize {
        self.encoder.num_states()
    }

    fn num_actions(&self) -> usize {
        self.env.num_actions()
    }

    fn reset<R: Rng + ?Sized>(&mut self, rng: &mut R) -> usize {
        self.env.reset(rng);
        self.state()
    }

    #[inline]
    fn step<R: Rng + ?Sized>(&mut self, action: usize, rng: &mut R) -> Step {
        let outcome = self.env.step(action, rng);
        Step { state: self.state(), reward: outcome.reward, terminal: outcome.terminal }
    }

    fn goal_names(&self) -> &'static [&'static str] {
        self.env.goal_names()
    }

    fn goal_reached(&self) -> usize {
        self.env.goal_reached()
    }

    fn continuous_observation(&self) -> Option<(&[f64], ObservationBounds<'_>)> {
        Some((self.env.observation(), self.env.observation_bounds()))
    }
}
