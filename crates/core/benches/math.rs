//! Nanoseconds per call of the platform's `f64::exp` and `f64::cos` against
//! `rec_lambda::math::{exp, cos}`, on arguments like the core's: `exp` of
//! (q - best)/τ in [-50, 0] (Softmax, Max-Boltzmann) and of θ in [-5, 5] (the
//! log scale), `cos` of 3 x with x in [-1.2, 0.6] (the mountain car). Run with
//! `cargo bench -p rec-lambda --bench math` (4,096 calls an iteration).

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;

use rec_lambda::math;

const CALLS: usize = 4096;

/// `CALLS` arguments spread evenly over [lo, hi]: in increasing order (as the
/// mountain car's position moves) or scrambled, so that a branch on the
/// argument's range is not predicted from the previous call.
fn arguments(lo: f64, hi: f64, scrambled: bool) -> Vec<f64> {
    (0..CALLS)
        .map(|i| {
            let j = if scrambled { (i * 2_654_435_761) % CALLS } else { i }; // a permutation of 0..CALLS
            lo + (hi - lo) * j as f64 / (CALLS - 1) as f64
        })
        .collect()
}

/// One benchmark: `f` on every argument, the results summed (generic, so that
/// an `#[inline]` function is inlined as at a real call site).
fn bench_one(c: &mut Criterion, group: &str, args: &[f64], label: &str, f: impl Fn(f64) -> f64) {
    let mut group = c.benchmark_group(group);
    group.throughput(Throughput::Elements(args.len() as u64));
    group.bench_function(label, |b| {
        b.iter(|| {
            let mut sum = 0.0;
            for &x in args {
                sum += f(black_box(x));
            }
            black_box(sum)
        })
    });
    group.finish();
}

fn benches(c: &mut Criterion) {
    for (group, lo, hi) in [("exp (q-best)/tau in [-50,0]", -50.0, 0.0), ("exp theta in [-5,5]", -5.0, 5.0)] {
        let args = arguments(lo, hi, true);
        bench_one(c, group, &args, "f64::exp", f64::exp);
        bench_one(c, group, &args, "math::exp", math::exp);
    }
    for (group, scrambled) in
        [("cos 3x, x in [-1.2,0.6] increasing", false), ("cos 3x, x in [-1.2,0.6] scrambled", true)]
    {
        let args = arguments(-3.6, 1.8, scrambled);
        bench_one(c, group, &args, "f64::cos", f64::cos);
        bench_one(c, group, &args, "math::cos", math::cos);
    }
}

criterion_group!(math_benches, benches);
criterion_main!(math_benches);
