//! The sensitivity report on synthetic results where one claim flips in one
//! variant (a checker that printed the same verdict everywhere fails here),
//! bad input, and the variants. `rec-lambda reproduce sensitivity --quick`
//! end to end is tested with the command line, in the workspace's
//! `tests/reproduce.rs`.

use std::fs;
use std::path::Path;

use rec_lambda_report::sensitivity::{Choice, MATRIX_STEM, Overrides, Plan, Profile, Variant, variants, write_report};
use tempfile::TempDir;

/// One synthetic two-goal-car summary row: (policy, λ, mean return, left-goal rate).
type Row = (&'static str, f64, f64, f64);

/// A REC-global summary of the car with a standard error of 5 on every return
/// and 0.01 on every rate, 30 runs.
fn car_summary(rows: &[Row]) -> String {
    let mut text = String::from(
        "env,policy,control,alpha,lambda,gamma,runs,mean,sem,ci95_low,ci95_high,right_goal_rate,right_goal_rate_sem,left_goal_rate,left_goal_rate_sem\n",
    );
    for (policy, lambda, mean, left) in rows {
        text += &format!(
            "two-goal-mountain-car,{policy},rec-global,0.5,{lambda},1,30,{mean},5,{},{},0.05,0.01,{left},0.01\n",
            mean - 10.2,
            mean + 10.2
        );
    }
    text
}

/// The baseline: every car claim agrees. Left-goal rates rise with λ for
/// every policy, MBE is best at λ = 0, VDBE-Softmax best at λ = 0.4 and
/// worse at λ = 1.
fn baseline_rows() -> Vec<Row> {
    let mut rows = Vec::new();
    for policy in ["egreedy", "softmax"] {
        rows.extend([(policy, 0.0, -400.0, 0.5), (policy, 0.4, -390.0, 0.6), (policy, 1.0, -380.0, 0.7)]);
    }
    rows.extend([("mbe", 0.0, -300.0, 0.5), ("mbe", 0.4, -350.0, 0.6), ("mbe", 1.0, -360.0, 0.7)]);
    rows.extend([
        ("vdbe-softmax", 0.0, -400.0, 0.5),
        ("vdbe-softmax", 0.4, -300.0, 0.6),
        ("vdbe-softmax", 1.0, -450.0, 0.7),
    ]);
    rows
}

fn car_variant(name: &str, choice: Choice) -> Variant {
    Variant {
        name: name.into(),
        label: name.into(),
        choice,
        description: format!("synthetic {name}"),
        robot: None,
        car: Some(Overrides::default()),
    }
}

fn plan(variants: Vec<Variant>) -> Plan {
    Plan {
        profile: Profile::Quick,
        command: "synthetic".into(),
        variants,
        threads: 1,
        wall_seconds: 0.0,
        invocations: 1,
        total_wall_seconds: 0.0,
        resumed: Vec::new(),
    }
}

fn write_summary(root: &Path, variant: &str, rows: &[Row]) {
    let dir = root.join("fig3").join(variant).join("rec");
    fs::create_dir_all(&dir).unwrap();
    fs::write(dir.join("summary.csv"), car_summary(rows)).unwrap();
}

/// The cells of the Markdown verdict table's row for `claim`, after the
/// claim and its two counts.
fn table_row<'a>(report: &'a str, claim: &str) -> Vec<&'a str> {
    let line = report
        .lines()
        .find(|l| l.starts_with(&format!("| {claim} |")))
        .unwrap_or_else(|| panic!("no table row for {claim}"));
    line.trim_matches('|').split('|').map(str::trim).collect()
}

const DEGRADES: &str = "Mountain car: VDBE-Softmax degrades as λ → 1.";
const OTHERS: [&str; 3] = [
    "Mountain car: the higher λ, the more greedy the behaviour and the more episodes end at the left goal.",
    "Mountain car: for MBE traces hurt.",
    "Mountain car: VDBE-Softmax improves for 0.3 < λ < 0.5.",
];

#[test]
fn a_claim_that_flips_in_one_variant_is_reported_as_hinging_on_that_choice() {
    let dir = TempDir::new().unwrap();
    let root = dir.path();
    write_summary(root, "baseline", &baseline_rows());
    // The same, but VDBE-Softmax at λ = 1 now beats λ = 0.4: only "degrades
    // as λ → 1" can change.
    let flipped: Vec<Row> = baseline_rows()
        .into_iter()
        .map(|r| if r.0 == "vdbe-softmax" && r.1 == 1.0 { (r.0, r.1, -250.0, r.3) } else { r })
        .collect();
    write_summary(root, "flip", &flipped);
    // A third variant equal to the baseline.
    write_summary(root, "same", &baseline_rows());
    let plan = plan(vec![
        car_variant("baseline", Choice::None),
        car_variant("flip", Choice::CarStepLimit),
        car_variant("same", Choice::CarAlpha),
    ]);
    let report_path = write_report(root, &plan).unwrap();
    let report = fs::read_to_string(report_path).unwrap();

    // claim | agrees in | same as baseline | baseline | flip | same
    assert_eq!(table_row(&report, DEGRADES), [DEGRADES, "2 of 3", "2 of 3", "✓", "✗", "✓"]);
    for claim in OTHERS {
        assert_eq!(table_row(&report, claim), [claim, "3 of 3", "3 of 3", "✓", "✓", "✓"], "{claim}");
    }
    let headline = report.lines().find(|l| l.starts_with("**Headline.**")).expect("a headline");
    assert!(headline.contains("Of the paper's 4 claims, 3 keep their verdict"), "{headline}");
    assert!(
        headline.contains(&format!(
            "1 claim hinges on one choice: *{DEGRADES}* (agrees in the baseline, disagrees with flip)"
        )),
        "{headline}"
    );
    // The evidence of the changed verdict is shown, with the variant's numbers.
    assert!(report.contains("**flip: disagrees.**"), "{report}");
    assert!(report.contains("-250"), "the flipped variant's number is in the evidence");
    // The matrix is drawn in both formats.
    for extension in ["png", "svg"] {
        assert!(root.join("figures").join(format!("{MATRIX_STEM}.{extension}")).exists());
    }
    // No robot results, said so rather than failing.
    assert!(report.contains("No baseline robot results."));
}

#[test]
fn a_missing_result_file_is_an_error_naming_it() {
    let dir = TempDir::new().unwrap();
    write_summary(dir.path(), "baseline", &baseline_rows());
    let plan = plan(vec![car_variant("baseline", Choice::None), car_variant("missing", Choice::CarAlpha)]);
    let error = write_report(dir.path(), &plan).unwrap_err().to_string();
    assert!(error.contains("missing") && error.contains("summary.csv"), "{error}");
}

#[test]
fn a_manifest_without_a_field_the_report_reads_is_an_error_naming_the_field() {
    let dir = TempDir::new().unwrap();
    write_summary(dir.path(), "baseline", &baseline_rows());
    let rec = dir.path().join("fig3/baseline/rec");
    fs::write(rec.join("manifest.json"), r#"{"seed": 1, "runs": 30, "cells": []}"#).unwrap();
    let error = write_report(dir.path(), &plan(vec![car_variant("baseline", Choice::None)])).unwrap_err();
    let chain = format!("{error}: {}", std::error::Error::source(&error).map_or(String::new(), |e| e.to_string()));
    assert!(chain.contains("manifest.json") && chain.contains("crate_version"), "{chain}");
}

#[test]
fn the_variants_change_one_choice_each_and_only_rec_settings_share_the_fixed_sweeps() {
    for profile in [Profile::Quick, Profile::Full] {
        let all = variants(profile);
        assert!(all[0].is_baseline() && all.iter().filter(|v| v.is_baseline()).count() == 1);
        let mut names: Vec<&str> = all.iter().map(|v| v.name.as_str()).collect();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), all.len(), "variant names are unique");
        for v in &all[1..] {
            assert!(v.robot.is_some() || v.car.is_some(), "{} applies somewhere", v.name);
            for o in v.robot.iter().chain(&v.car) {
                assert!(o.rec.iter().all(|s| s.starts_with("rec.")), "{}: {:?}", v.name, o.rec);
                assert!(o.shared.iter().all(|s| !s.starts_with("rec.")), "{}: {:?}", v.name, o.shared);
                assert!(!o.all().is_empty(), "{} changes something", v.name);
            }
        }
    }
}
