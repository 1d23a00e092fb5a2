//! Agent steps per second on the crawling robot: each policy under REC-local,
//! λ = 0.9, one thread. Run with `cargo bench --bench agent_steps`.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;

use rec_lambda::agent::QLambdaParams;
use rec_lambda::control::RecParams;
use rec_lambda::experiment::{CellSpec, ControlSpec, EnvironmentSpec, Horizon, PolicyKind, PolicySpec, run_cell};

const STEPS: u64 = 100_000;

fn crawler(kind: PolicyKind) -> CellSpec {
    CellSpec {
        environment: EnvironmentSpec::Crawler { reward_noise_sd: 1.0 },
        agent: QLambdaParams::new(1.0, 0.95, 0.9).expect("valid parameters"),
        policy: PolicySpec::new(kind),
        control: ControlSpec::RecLocal(RecParams::defaults(kind.scale(), 1.0)),
        horizon: Horizon::Steps { steps: STEPS },
        curve_bin: 100,
    }
}

fn agent_steps(c: &mut Criterion) {
    // One thread: the figure is per core.
    let pool = rayon::ThreadPoolBuilder::new().num_threads(1).build().expect("a thread pool");
    let mut group = c.benchmark_group("crawler_rec_local_lambda_0.9");
    group.throughput(Throughput::Elements(STEPS));
    for kind in PolicyKind::ALL {
        let cell = crawler(kind);
        let mut run = 0;
        group.bench_function(kind.name(), |b| {
            b.iter(|| {
                run += 1;
                pool.install(|| black_box(run_cell(&cell, 1, run..run + 1, &|_| {})))
            })
        });
    }
    group.finish();
}

criterion_group!(benches, agent_steps);
criterion_main!(benches);
