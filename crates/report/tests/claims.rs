//! The claim checker on synthetic summaries built to agree and to disagree,
//! so a checker that always says "agrees" fails here.

use rec_lambda::experiment::PolicyKind;
use rec_lambda_report::claims::{self, Verdict, spearman};
use rec_lambda_report::results::{ResultsError, ResultsTable};

use PolicyKind::{Egreedy, Mbe, Softmax, VdbeSoftmax};

/// A robot summary whose mean is `mean(policy, alpha, lambda)`, sem 0.01.
fn robot(mean: impl Fn(PolicyKind, f64, f64) -> f64) -> ResultsTable {
    let mut text = String::from("env,policy,control,alpha,lambda,gamma,runs,mean,sem,ci95_low,ci95_high\n");
    for policy in PolicyKind::ALL {
        for alpha in [0.1, 1.0] {
            for k in 0..=4 {
                let lambda = k as f64 / 4.0;
                let m = mean(policy, alpha, lambda);
                text += &format!(
                    "crawler,{},rec-local,{alpha},{lambda},0.95,1000,{m},0.01,{},{}\n",
                    policy.name(),
                    m - 0.02,
                    m + 0.02
                );
            }
        }
    }
    ResultsTable::parse("summary.csv", &text).unwrap()
}

fn verdict(claims: &[claims::Claim], id: &str) -> Verdict {
    claims.iter().find(|c| c.id == id).unwrap_or_else(|| panic!("no claim {id}")).verdict
}

/// The paper's picture: at α = 0.1 reward rises with λ; α = 1 is higher and
/// flat; VDBE-Softmax is best at α = 1.
fn as_the_paper_says(policy: PolicyKind, alpha: f64, lambda: f64) -> f64 {
    if alpha < 0.5 { 0.5 + lambda } else { 3.0 + 0.05 * lambda + if policy == VdbeSoftmax { 0.5 } else { 0.0 } }
}

#[test]
fn figure2_claims_agree_with_a_summary_built_to_agree() {
    let claims = claims::figure2(&robot(as_the_paper_says)).unwrap();
    for id in
        ["fig2-low-alpha-lambda", "fig2-high-alpha-better", "fig2-high-alpha-lambda-matters-little", "fig2-vdbe-best"]
    {
        assert_eq!(verdict(&claims, id), Verdict::Agrees, "{id}: {:?}", claims.iter().find(|c| c.id == id));
    }
}

#[test]
fn figure2_claims_disagree_with_a_summary_built_to_disagree() {
    // The opposite: reward falls with λ at α = 0.1, α = 1 is worse and steep,
    // and VDBE-Softmax is the worst.
    let opposite = |policy: PolicyKind, alpha: f64, lambda: f64| {
        if alpha < 0.5 { 2.0 - lambda } else { 1.0 - 3.0 * lambda - if policy == VdbeSoftmax { 0.5 } else { 0.0 } }
    };
    let claims = claims::figure2(&robot(opposite)).unwrap();
    for id in
        ["fig2-low-alpha-lambda", "fig2-high-alpha-better", "fig2-high-alpha-lambda-matters-little", "fig2-vdbe-best"]
    {
        assert_eq!(verdict(&claims, id), Verdict::Disagrees, "{id}");
    }
}

#[test]
fn figure2_claims_are_not_resolved_within_noise() {
    // Everything equal up to 0.001 with sem 0.01: no claimed difference is visible.
    let flat = |_: PolicyKind, _: f64, lambda: f64| 1.0 + 0.001 * lambda;
    let claims = claims::figure2(&robot(flat)).unwrap();
    assert_eq!(verdict(&claims, "fig2-low-alpha-lambda"), Verdict::NotResolved);
    assert_eq!(verdict(&claims, "fig2-high-alpha-better"), Verdict::NotResolved);
    assert_eq!(verdict(&claims, "fig2-vdbe-best"), Verdict::NotResolved);
}

#[test]
fn one_policy_against_the_claim_makes_it_disagree() {
    let mixed = |policy: PolicyKind, alpha: f64, lambda: f64| {
        if policy == Mbe && alpha < 0.5 { 2.0 - lambda } else { as_the_paper_says(policy, alpha, lambda) }
    };
    let claims = claims::figure2(&robot(mixed)).unwrap();
    assert_eq!(verdict(&claims, "fig2-low-alpha-lambda"), Verdict::Disagrees);
    let evidence = &claims.iter().find(|c| c.id == "fig2-low-alpha-lambda").unwrap().evidence;
    assert!(evidence.iter().any(|e| e.starts_with("mbe:") && e.ends_with("disagrees")), "{evidence:?}");
}

/// A two-goal summary with the given return and left-goal rate per (policy, λ).
fn car(values: impl Fn(PolicyKind, f64) -> (f64, f64)) -> ResultsTable {
    let mut text = String::from(
        "env,policy,control,alpha,lambda,gamma,runs,mean,sem,ci95_low,ci95_high,right_goal_rate,right_goal_rate_sem,left_goal_rate,left_goal_rate_sem\n",
    );
    for policy in PolicyKind::ALL {
        for k in 0..=10 {
            let lambda = k as f64 / 10.0;
            let (ret, left) = values(policy, lambda);
            text += &format!(
                "two-goal-mountain-car,{},rec-global,0.5,{lambda},1,200,{ret},1,{},{},0.1,0.01,{left},0.01\n",
                policy.name(),
                ret - 2.0,
                ret + 2.0
            );
        }
    }
    ResultsTable::parse("summary.csv", &text).unwrap()
}

#[test]
fn figure3_claims_agree_and_disagree() {
    let paper = |policy: PolicyKind, lambda: f64| {
        let ret = match policy {
            Mbe => -100.0 - 100.0 * lambda,
            VdbeSoftmax => -100.0 - 200.0 * (lambda - 0.4).abs(),
            Egreedy | Softmax => -150.0,
        };
        (ret, 0.3 + 0.5 * lambda)
    };
    let claims = claims::figure3(&car(paper)).unwrap();
    for c in &claims {
        assert_eq!(c.verdict, Verdict::Agrees, "{}: {:?}", c.id, c.evidence);
    }
    let opposite = |policy: PolicyKind, lambda: f64| {
        let ret = match policy {
            Mbe => -200.0 + 100.0 * lambda,
            VdbeSoftmax => -300.0 + 200.0 * (lambda - 0.4).abs(),
            Egreedy | Softmax => -150.0,
        };
        (ret, 0.8 - 0.5 * lambda)
    };
    let claims = claims::figure3(&car(opposite)).unwrap();
    for c in &claims {
        assert_eq!(c.verdict, Verdict::Disagrees, "{}: {:?}", c.id, c.evidence);
    }
}

#[test]
fn spearman_by_hand() {
    assert_eq!(spearman(&[1.0, 2.0, 3.0]), 1.0);
    assert_eq!(spearman(&[3.0, 2.0, 1.0]), -1.0);
    // Ranks of [1, 3, 2] are [0, 2, 1]; against [0, 1, 2]: cov 1, var 2 → 0.5.
    assert!((spearman(&[1.0, 3.0, 2.0]) - 0.5).abs() < 1e-15);
}

#[test]
fn robustness_compares_policy_spread_with_fixed_value_spread() {
    let rec = robot(|_, _, _| 1.0);
    let fixed = |spread: f64| {
        let mut text = String::from("env,policy,control,alpha,lambda,gamma,value,runs,mean,sem,ci95_low,ci95_high\n");
        for alpha in [0.1, 1.0] {
            for lambda in [0.0, 0.5, 1.0] {
                for (i, value) in [0.01, 0.1, 0.5].iter().enumerate() {
                    let m = 1.0 + spread * i as f64;
                    text += &format!("crawler,egreedy,fixed,{alpha},{lambda},0.95,{value},100,{m},0.01,0,2\n");
                }
            }
        }
        ResultsTable::parse("fixed/summary.csv", &text).unwrap()
    };
    assert_eq!(claims::robustness(&rec, &[fixed(0.5)]).unwrap().verdict, Verdict::Agrees);
    let varied = robot(|policy, _, _| if policy == Mbe { 3.0 } else { 1.0 });
    assert_eq!(claims::robustness(&varied, &[fixed(0.5)]).unwrap().verdict, Verdict::Disagrees);
    assert_eq!(claims::robustness(&rec, &[]).unwrap().verdict, Verdict::NotResolved);
}

#[test]
fn a_policy_name_the_core_does_not_know_is_an_error() {
    let summary = ResultsTable::parse(
        "summary.csv",
        "env,policy,control,alpha,lambda,gamma,runs,mean,sem,ci95_low,ci95_high\n\
         crawler,egreedy,rec-local,0.1,0,0.95,10,1,0.1,0.8,1.2\n\
         crawler,greedy,rec-local,0.1,0,0.95,10,1,0.1,0.8,1.2\n",
    )
    .unwrap();
    let error = claims::figure2(&summary).unwrap_err();
    assert!(matches!(&error, ResultsError::UnknownPolicy { row: 1, value, .. } if value == "greedy"), "{error}");
    assert!(error.to_string().contains("egreedy, softmax, mbe, vdbe-softmax"), "{error}");
}
