//! Agent steps per second, one thread: the crawling robot (each policy under
//! REC-local, λ = 0.9) and the two-goal mountain car (each policy under
//! REC-global, λ = 0.9); Gymnasium's toy-text tasks (each policy under
//! REC-local, λ = 0.9, the settings of their experiment files). Run with
//! `cargo bench --bench agent_steps`.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;

use rec_lambda::agent::QLambdaParams;
use rec_lambda::control::RecParams;
use rec_lambda::env::{CliffWalkingSettings, FrozenLakeSettings, MOUNTAIN_CAR_BINS, TaxiSettings, TwoGoalSettings};
use rec_lambda::experiment::{
    CellSpec, ControlSpec, EnvironmentSpec, Horizon, MetaSpec, PolicyKind, PolicySpec, run_cell,
};

const STEPS: u64 = 100_000;

fn crawler(kind: PolicyKind) -> CellSpec {
    CellSpec {
        environment: EnvironmentSpec::Crawler { reward_noise_sd: 1.0 },
        agent: QLambdaParams::new(1.0, 0.95, 0.9).expect("valid parameters"),
        policy: PolicySpec::new(kind),
        control: ControlSpec::RecLocal(RecParams::defaults(kind.scale(), 1.0)),
        horizon: Horizon::Steps { steps: STEPS },
        curve_bin: 100,
        meta: MetaSpec::default(),
    }
}

fn two_goal_car(kind: PolicyKind) -> CellSpec {
    CellSpec {
        environment: EnvironmentSpec::TwoGoalMountainCar {
            bins: MOUNTAIN_CAR_BINS,
            settings: TwoGoalSettings::default(),
        },
        agent: QLambdaParams::new(0.5, 1.0, 0.9).expect("valid parameters"),
        policy: PolicySpec::new(kind),
        control: ControlSpec::RecGlobal(RecParams::defaults(kind.scale(), 0.5)),
        horizon: Horizon::Episodes { episodes: 100, max_steps: 1000 },
        curve_bin: 1,
        meta: MetaSpec::default(),
    }
}

/// A toy-text task's cell: REC-local, λ = 0.9, `episodes` episodes.
fn toy_text(environment: EnvironmentSpec, alpha: f64, gamma: f64, episodes: u64, kind: PolicyKind) -> CellSpec {
    let max_steps = environment.default_max_episode_steps().expect("episodic");
    CellSpec {
        environment,
        agent: QLambdaParams::new(alpha, gamma, 0.9).expect("valid parameters"),
        policy: PolicySpec::new(kind),
        control: ControlSpec::RecLocal(RecParams::defaults(kind.scale(), alpha)),
        horizon: Horizon::Episodes { episodes, max_steps },
        curve_bin: 1,
        meta: MetaSpec::default(),
    }
}

fn frozen_lake(kind: PolicyKind) -> CellSpec {
    toy_text(EnvironmentSpec::FrozenLake(FrozenLakeSettings::default()), 0.1, 0.99, 500, kind)
}

fn cliff_walking(kind: PolicyKind) -> CellSpec {
    toy_text(EnvironmentSpec::CliffWalking(CliffWalkingSettings::default()), 0.5, 1.0, 100, kind)
}

fn taxi(kind: PolicyKind) -> CellSpec {
    toy_text(EnvironmentSpec::Taxi(TaxiSettings::default()), 0.5, 1.0, 200, kind)
}

/// Benchmarks one run of `cell` per iteration; throughput counts the agent
/// steps the runs actually took (episodes end early at a goal).
fn bench_cells(c: &mut Criterion, group_name: &str, cell: fn(PolicyKind) -> CellSpec) {
    // One thread: the figure is per core.
    let pool = rayon::ThreadPoolBuilder::new().num_threads(1).build().expect("a thread pool");
    let mut group = c.benchmark_group(group_name);
    for kind in PolicyKind::ALL {
        let cell = cell(kind);
        // Steps of a typical run, measured on runs the benchmark does not time.
        let steps = pool.install(|| run_cell(&cell, 2, 0..8, &|_| {})).expect("finite").agent_steps / 8;
        group.throughput(Throughput::Elements(steps));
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

fn agent_steps(c: &mut Criterion) {
    bench_cells(c, "crawler_rec_local_lambda_0.9", crawler);
    bench_cells(c, "two_goal_car_rec_global_lambda_0.9", two_goal_car);
    bench_cells(c, "frozen_lake_rec_local_lambda_0.9", frozen_lake);
    bench_cells(c, "cliff_walking_rec_local_lambda_0.9", cliff_walking);
    bench_cells(c, "taxi_rec_local_lambda_0.9", taxi);
}

criterion_group!(benches, agent_steps);
criterion_main!(benches);
