//! Settings that the registry adds: REC's θ-space settings per policy, and
//! initial action values; new settings at their defaults keep cells' keys.

use rec_lambda_sweep::config::{Experiment, Override};

const FOUR_POLICIES: &str = include_str!("../../../experiments/crawler.toml");

fn experiment(text: &str, sets: &[&str]) -> Result<Experiment, String> {
    let overrides: Vec<Override> = sets.iter().map(|s| Override::parse(s).unwrap()).collect();
    Experiment::from_toml(text, &overrides).map_err(|e| e.to_string())
}

fn theta_max(experiment: &Experiment, policy: &str) -> Vec<f64> {
    experiment
        .cells
        .iter()
        .filter(|c| c.spec.policy.kind.name() == policy)
        .map(|c| c.spec.control.rec().expect("REC cells only").bounds.theta_max)
        .collect()
}

#[test]
fn a_policy_section_sets_rec_bounds_for_that_policy_only() {
    let base = experiment(FOUR_POLICIES, &[]).unwrap();
    let own = experiment(FOUR_POLICIES, &["rec.softmax.theta_max=2", "rec.vdbe-softmax.mu_init=-1"]).unwrap();
    assert!(theta_max(&own, "softmax").iter().all(|&t| t == 2.0));
    assert!(theta_max(&own, "vdbe-softmax").iter().all(|&t| t == 5.0), "log-scale default untouched");
    assert!(theta_max(&own, "egreedy").iter().all(|&t| t == 1.0), "ε keeps the paper's bound");
    for (a, b) in base.cells.iter().zip(&own.cells) {
        let policy = a.spec.policy.kind.name();
        let same = a.spec.key() == b.spec.key();
        assert_eq!(same, policy == "egreedy" || policy == "mbe", "{policy}: only the policies set change");
    }
    // [rec] itself still applies to every policy: θ_max = 2 is no ε.
    let err = experiment(FOUR_POLICIES, &["rec.theta_max=2"]).unwrap_err();
    assert!(err.contains("rec.theta_max") && err.contains("egreedy"), "{err}");
    // The policy's own value wins over [rec]'s.
    let both = experiment(FOUR_POLICIES, &["rec.theta_min=-3", "rec.egreedy.theta_min=0", "rec.mbe.theta_min=0"]);
    assert!(both.is_ok(), "{both:?}");
}

#[test]
fn a_policy_section_no_cell_reads_or_does_not_know_is_refused() {
    let err = experiment(FOUR_POLICIES, &["exploration.policy=egreedy", "rec.softmax.theta_max=2"]).unwrap_err();
    assert!(err.contains("`rec.softmax.theta_max` is set but no cell uses it"), "{err}");
    let err = experiment(FOUR_POLICIES, &["rec.softmax.sigma_max=2"]).unwrap_err();
    assert!(err.contains("unknown setting `rec.softmax.sigma_max`") && err.contains("theta_min, theta_max, mu_init"));
    let err = experiment(FOUR_POLICIES, &["rec.greedy.theta_max=2"]).unwrap_err();
    assert!(
        err.contains("unknown setting `rec.greedy`") && err.contains("egreedy, softmax, mbe, vdbe-softmax"),
        "{err}"
    );
}

#[test]
fn initial_values_sweep_and_keep_the_keys_of_cells_at_the_default() {
    let base = experiment(FOUR_POLICIES, &["exploration.policy=egreedy"]).unwrap();
    let swept = experiment(FOUR_POLICIES, &["exploration.policy=egreedy", "agent.q_init=[0, 5]"]).unwrap();
    assert_eq!(swept.cells.len(), 2 * base.cells.len());
    assert!(swept.columns.contains(&"q_init".to_string()));
    let at_default: Vec<u64> =
        swept.cells.iter().filter(|c| c.spec.agent.q_init == 0.0).map(|c| c.spec.key()).collect();
    let before: Vec<u64> = base.cells.iter().map(|c| c.spec.key()).collect();
    assert_eq!(at_default, before, "q_init = 0 is the old cell, same key, same streams");
    assert!(swept.cells.iter().filter(|c| c.spec.agent.q_init == 5.0).all(|c| !before.contains(&c.spec.key())));
}
