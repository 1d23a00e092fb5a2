//! `rec-lambda model` prints Gymnasium 1.4's toy-text transition tables,
//! entry for entry: against the checked-in copies in
//! `tests/golden/models/` (written by `scripts/gymnasium-models.py`), and,
//! where a Python with Gymnasium 1.4 is found (`GYMNASIUM_PYTHON`, else
//! `python3`), against the script's fresh output.

mod common;
use common::rec_lambda;

use std::path::Path;
use std::process::Command;

/// Each table: its file stem (as in the script's CASES) and the `model` arguments of the same task.
const CASES: [(&str, &[&str]); 9] = [
    ("frozen-lake-4x4", &["--env", "frozen-lake"]),
    ("frozen-lake-4x4-not-slippery", &["--env", "frozen-lake", "--set", "environment.is_slippery=false"]),
    ("frozen-lake-8x8", &["--env", "frozen-lake", "--set", "environment.map_name=8x8"]),
    (
        "frozen-lake-8x8-not-slippery",
        &["--env", "frozen-lake", "--set", "environment.map_name=8x8", "--set", "environment.is_slippery=false"],
    ),
    (
        "frozen-lake-custom",
        &[
            "--env",
            "frozen-lake",
            "--set",
            r#"environment.desc=["SFFHF", "FHFFF", "FFFHG"]"#,
            "--set",
            "environment.success_rate=0.5",
        ],
    ),
    ("cliff-walking", &["--env", "cliff-walking"]),
    ("cliff-walking-slippery", &["--env", "cliff-walking", "--set", "environment.is_slippery=true"]),
    ("taxi", &["--env", "taxi"]),
    ("taxi-rainy", &["--env", "taxi", "--set", "environment.is_rainy=true"]),
];

fn golden_dir() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/golden/models"))
}

fn model(args: &[&str]) -> String {
    let out = rec_lambda().arg("model").args(args).output().unwrap();
    assert!(out.status.success(), "{args:?}: {}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout).unwrap()
}

/// The first differing line of two tables, for a readable failure.
fn first_difference(ours: &str, theirs: &str) -> String {
    let (a, b): (Vec<&str>, Vec<&str>) = (ours.lines().collect(), theirs.lines().collect());
    match a.iter().zip(&b).position(|(x, y)| x != y) {
        Some(i) => format!("line {}: ours {:?}, Gymnasium's {:?}", i + 1, a[i], b[i]),
        None => format!("{} lines against {}", a.len(), b.len()),
    }
}

fn compare_with(dir: &Path) {
    for (stem, args) in CASES {
        let theirs = std::fs::read_to_string(dir.join(format!("{stem}.csv"))).unwrap();
        let ours = model(args);
        assert!(ours == theirs, "{stem}: {}", first_difference(&ours, &theirs));
    }
}

#[test]
fn each_toy_text_model_equals_gymnasiums_checked_in_table() {
    let mut stems: Vec<String> = std::fs::read_dir(golden_dir())
        .unwrap()
        .map(|e| e.unwrap().path().file_stem().unwrap().to_string_lossy().into_owned())
        .collect();
    stems.sort();
    let mut listed: Vec<&str> = CASES.iter().map(|(stem, _)| *stem).collect();
    listed.sort();
    assert_eq!(stems, listed, "every table in tests/golden/models is compared");
    compare_with(golden_dir());
}

#[test]
fn each_toy_text_model_equals_the_installed_gymnasiums_table() {
    let python = std::env::var("GYMNASIUM_PYTHON").unwrap_or_else(|_| "python3".into());
    let version = Command::new(&python).args(["-c", "import gymnasium; print(gymnasium.__version__)"]).output();
    let version = match version {
        Ok(out) if out.status.success() => String::from_utf8_lossy(&out.stdout).trim().to_string(),
        _ => {
            eprintln!("skipped: {python} has no gymnasium (set GYMNASIUM_PYTHON); the checked-in tables are compared");
            return;
        }
    };
    if !version.starts_with("1.4.") {
        eprintln!("skipped: {python} has gymnasium {version}; the tables are Gymnasium 1.4's");
        return;
    }
    let dir = tempfile::TempDir::new().unwrap();
    let script = concat!(env!("CARGO_MANIFEST_DIR"), "/scripts/gymnasium-models.py");
    let out = Command::new(&python).arg(script).arg(dir.path()).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    compare_with(dir.path());
}

#[test]
fn a_task_without_a_finite_model_says_so() {
    let out = rec_lambda().args(["model", "--env", "mountain-car"]).output().unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("no finite transition model"), "{err}");
    let out =
        rec_lambda().args(["model", "--env", "frozen-lake", "--set", r#"environment.desc=["FF", "FG"]"#]).output();
    let err = String::from_utf8_lossy(&out.unwrap().stderr).into_owned();
    assert!(err.contains("environment.desc") && err.contains("start tile S"), "{err}");
}
