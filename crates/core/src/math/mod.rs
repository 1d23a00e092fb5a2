//! `exp`, `cos` and `ln` with the same bits on every CPU and operating system.
//!
//! The algorithmic core promises bit-identical results everywhere, but
//! `f64::exp` and `f64::cos` call the platform's libm. glibc even chooses, at
//! load time and by the CPU it finds, between an FMA build and a plain SSE2
//! build of each, and the two disagree in the last bit: glibc 2.36's FMA and
//! SSE2 `exp` differ on 680 of 10^6 arguments (q - best)/τ in [-50, 0] and on
//! 718 of 10^6 θ in [-5, 5], its two `cos` on 696 of 10^6 arguments 3x,
//! x in [-1.2, 0.6] (the sample below; `GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA`
//! selects the SSE2 builds). Other libms (musl, Apple's, the `libm` crate below) round
//! differently again.
//!
//! The functions here use only IEEE 754 binary64 additions, subtractions,
//! multiplications and comparisons, rounded to nearest (divisions only of
//! constants, folded at compile time), and integer operations, in a fixed
//! order. Nothing here calls `mul_add`, an FMA or the platform's libm; the
//! only intrinsics are SSE2's packed additions, subtractions and
//! multiplications on x86-64 (two `exp`s at once, for the policies), which
//! are the same IEEE 754 operations two at a time. Rust never fuses
//! `a * b + c` into an FMA on its own (it does not contract floating-point
//! expressions; only an explicit `mul_add` is fused), so every expression
//! is evaluated exactly as written and the
//! results are the same bits on every target whose `f64` arithmetic is
//! IEEE 754: all tier-1 targets, x86-64 with or without FMA, AArch64,
//! WebAssembly. (Not x87-only targets such as `i586`, where Rust's own `f64`
//! arithmetic keeps excess precision.) A NaN result is NaN everywhere, but
//! its sign and payload bits are the hardware's (x86 and ARM differ), as for
//! any Rust float operation.
//!
//! # Accuracy
//!
//! Measured against mpmath (200 bits; 1,300 for |x| >= 2^20), the error in
//! ulps of the exact value, on the sample `tests/math.rs`'s ignored
//! `dump_accuracy_sample` writes and `scripts/math-table.py accuracy` reads
//! (3.1 × 10^6 arguments of `exp`: 10^6 in [-50, 0], 10^6 in [-5, 5],
//! 5 × 10^5 over the normal results' range, 2 × 10^5 with subnormal results,
//! 2 × 10^5 with |x| in [2^-60, 1); 1.3 × 10^6 of `cos`: 10^6 of the mountain
//! car's 3x, 2 × 10^5 with |x| in [2^-30, 2^20), 10^5 up to 2^1023):
//!
//! * [`exp`]: at most 0.507 ulp (ARM's bound for this algorithm without FMA
//!   is 0.511), subnormal results included; 99.92% of the results are
//!   correctly rounded (2,446 of the 3.1 × 10^6 are not, 5 of them among the
//!   200,000 subnormal ones). glibc's FMA `exp` is slightly better (0.507 ulp,
//!   99.94%).
//! * [`cos`]: correctly rounded on every argument of the sample and of the
//!   table of `tests/data/math-bits.csv` (at most 0.5000 ulp). glibc's is not:
//!   its FMA build misrounds 1,393 of the car's 10^6 arguments (0.14%, about
//!   1 in 700; at most 0.515 ulp), so ours differs from glibc's, and from
//!   Gymnasium's `math.cos` on glibc, on exactly those.
//!
//! * [`ln`]: at most 0.760 ulp, not correctly rounded on 7.2% of 10^5
//!   arguments in (0, 1) (the normal sampler's tail takes the logarithm of
//!   such draws); within 1 ulp on all of the table's. It is off every hot
//!   path, so it is the short algorithm, not the most accurate one.
//!
//! # Why not the `libm` crate
//!
//! `libm` 0.2.16 (rust-lang's port of musl, well kept, already in our
//! dependency tree through `num-traits`) is pure Rust and deterministic for
//! `exp` and `cos` on every target where ours is: its `arch` feature swaps in
//! x87 code for `exp` only on x86 without SSE2, and otherwise only the
//! correctly rounded hardware `sqrt` and `fma`. Its errors stay below 1 ulp
//! (at most 0.894 ulp for `exp`, 0.747 for `cos` on a sample like the one
//! above), so it meets the letter of "within 1 ulp". We keep our own because,
//! on the same arguments:
//!
//! * its `exp` (FreeBSD's `e_exp`) is not correctly rounded on 7.9% of the
//!   arguments (ours: 0.08%), differs from glibc's on 9.7% of the (q - best)/τ
//!   above (ours: on the 0.07% where glibc's own two builds disagree), and is
//!   slower than ours. `exp` is the hot path of Softmax, Max-Boltzmann and
//!   VDBE-Softmax; ours, without FMA, is somewhat slower than glibc's FMA
//!   build, which is the price of the same bits everywhere;
//! * its `cos` (FreeBSD's `k_cos`) is faster than ours but misrounds 2.9% of
//!   the car's arguments. Ours is correctly rounded, so its bits are the one
//!   right answer: any other correctly rounded `cos` (CORE-MATH's, or our own
//!   near path below, which made ours faster without changing a bit) gives
//!   the same, and the mountain car agrees with Gymnasium on glibc wherever
//!   glibc rounds correctly (99.86% of the car's arguments). The price: the
//!   car calls `cos` once a step;
//! * a crate's bits are those of a version: `libm` has been replacing
//!   routines by correctly rounded ports, and a semver-compatible update
//!   could change every golden file unless pinned with `=`.
//!
//! # Sources
//!
//! * `exp` is ARM optimized-routines' `math/exp.c` (Szabolcs Nagy, 2018;
//!   MIT OR Apache-2.0 WITH LLVM-exception), which glibc (since 2.28) and
//!   musl (since 1.1.20) use too: operation for operation it is glibc's SSE2
//!   `exp` (the same bits on all 3.1 × 10^6 arguments above; glibc's FMA
//!   build differs on 1,698 of them).
//!   `x = k ln2/128 + r`, `|r| <= ln2/256`, `e^x = 2^(k/128) e^r`, with
//!   2^(k/128) from a 128-entry table and `e^r - 1` a degree-5 polynomial.
//! * `cos` of `|x| < 4` (the mountain car's arguments) writes `|x| = k/128 + t`,
//!   `|t| <= 1/256`, and combines cos(k/128) and sin(k/128) from a
//!   double-double table with Taylor polynomials in `t` (Tang's table method),
//!   without reducing by pi/2. That sum is returned when Ziv's rounding test
//!   ("Fast evaluation of elementary mathematical functions with correctly
//!   rounded last bit", ACM TOMS 17, 1991), with an absolute error bound of
//!   2^-66, shows that it rounds as the exact value does (on 99.7% of the
//!   arguments of a run of Figure 3's car).
//! * Otherwise `cos` reduces `x` to `r = x - n pi/2`, `|r| <= pi/4`, as a
//!   double-double: for `|x| < 2^20` by Cody and Waite's method with pi/2
//!   in four pieces (those of FreeBSD's `e_rem_pio2.c`), for larger `|x|` by
//!   Payne and Hanek's method ("Radian reduction for trigonometric
//!   functions", SIGNUM Newsletter 18, 1983) with 256 bits of 2/pi, in
//!   integer arithmetic. It then writes `r = k/128 + t` and combines the same
//!   table's entries with the same polynomials. That fast evaluation is
//!   returned when Ziv's test, with a relative error bound of 2^-64, shows
//!   that it rounds as the exact value does; otherwise a double-double
//!   evaluation of the same sum decides.
//!
//! * `ln` is FreeBSD's `e_log.c` (Sun's fdlibm, "freely granted" notice;
//!   the `libm` crate's `log` is the same port): `x = 2^k (1 + f)` with
//!   `sqrt(2)/2 < 1 + f < sqrt(2)`, `ln(1 + f)` from `s = f/(2 + f)` and a
//!   degree-14 polynomial in `s`. Its constants are written as bits here, so
//!   a crate update cannot change them.
//!
//! The tables are generated: `exp_table.rs` and `cos_tables.rs` are written
//! by `python3 scripts/math-table.py tables` (never by hand), which also
//! writes the test data of `tests/math.rs`; `python3 scripts/math-table.py
//! check` checks that the two files are what it writes.

mod cos;
mod cos_tables;
mod exp;
mod exp_table;
mod ln;

pub use cos::cos;
pub(crate) use exp::{EXP_FAST_LIMIT, exp_fast, exp_fast_pair};
pub use exp::{EXP_ZERO, exp};
pub use ln::ln;

/// `x` clipped into `[low, high]`: REC's bound[·] (Eq. 8-10) and the
/// mountain car's clips. Unlike `f64::clamp` it does not re-check
/// `low ≤ high` on every step (the bounds are validated once, when their
/// owner is built; a `debug_assert` keeps the check in tests); like it, it
/// compares in the same order and lets a NaN through, to be detected, not
/// hidden. Two selects, no branch (they compile to `maxsd` and `minsd`): a
/// drawn θ's clip is taken at random.
#[inline(always)]
pub(crate) fn clip(x: f64, low: f64, high: f64) -> f64 {
    debug_assert!(low <= high, "clip to [{low}, {high}]");
    let x = if x < low { low } else { x };
    if x > high { high } else { x }
}
