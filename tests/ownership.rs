//! Which directories the binary writes into (issue 28): a new or empty one,
//! or one marked as its own by `rec-lambda-output.json`; and a plan that
//! cannot fit in memory refused before anything is written.

mod common;
use common::rec_lambda;
use common::tree::contents;

use std::fs;
use std::path::{Path, PathBuf};

use predicates::prelude::*;
use tempfile::TempDir;

/// Two cells of one run each: the smallest experiment that shards in two.
const A: &str = r#"
name = "a"
environment.kind = "crawler"
agent = { alpha = 1.0, gamma = 0.95, lambda = [0.0, 0.9] }
exploration = { policy = "egreedy", control = "rec-local" }
run = { runs = 1, steps = 100 }
"#;

/// Another configuration of the same task.
fn b() -> String {
    A.replace("name = \"a\"", "name = \"b\"").replace("steps = 100", "steps = 120")
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let path = dir.join(name);
    fs::write(&path, text).unwrap();
    path
}

fn run(file: &Path, out: &Path, extra: &[&str]) -> assert_cmd::assert::Assert {
    rec_lambda().arg("run").arg(file).arg("--out").arg(out).args(extra).assert()
}

/// `file` in two shards under `dir`, merged into `dir/<merged>`.
fn merged(dir: &Path, file: &Path, merged: &str) -> PathBuf {
    let shards = [dir.join(format!("{merged}-1")), dir.join(format!("{merged}-2"))];
    for (i, shard) in shards.iter().enumerate() {
        run(file, shard, &["--shard", &format!("{}/2", i + 1)]).success();
    }
    let out = dir.join(merged);
    rec_lambda().arg("merge").args(&shards).arg("--out").arg(&out).assert().success();
    out
}

fn marker(dir: &Path) -> serde_json::Value {
    serde_json::from_slice(&fs::read(dir.join("rec-lambda-output.json")).unwrap()).unwrap()
}

#[test]
fn every_output_is_marked_with_its_kind_and_configuration() {
    let dir = TempDir::new().unwrap();
    let file = write(dir.path(), "a.toml", A);
    let out = dir.path().join("out");
    run(&file, &out, &[]).success();
    let merged = merged(dir.path(), &file, "merged");
    let config_hash = |d: &Path| {
        let config: serde_json::Value =
            serde_json::from_slice(&fs::read(d.join("parts/config.json")).unwrap()).unwrap();
        format!("{:016x}", config["config_hash"].as_u64().unwrap())
    };
    for (d, kind) in [(&out, "run"), (&dir.path().join("merged-1"), "shard"), (&merged, "merge")] {
        let m = marker(d);
        assert_eq!(m["kind"], kind, "{}", d.display());
        assert_eq!(m["experiment"], "a");
        assert_eq!(m["config_hash"].as_str().unwrap(), config_hash(&out), "one configuration, one hash");
    }
    // The shards' hash is that of the experiment, whichever shard.
    assert_eq!(config_hash(&dir.path().join("merged-2")), config_hash(&out));
}

/// `run` into a directory of a user's files, with names rec-lambda writes
/// among them: refused, with or without `--force`, and nothing touched.
#[test]
fn a_directory_of_a_users_files_is_refused_even_with_force() {
    let dir = TempDir::new().unwrap();
    let file = write(dir.path(), "a.toml", A);
    let out = dir.path().join("mine");
    fs::create_dir_all(out.join("parts")).unwrap();
    write(&out, "summary.csv", "a user's table\n");
    write(&out, "parts/notes.txt", "a user's notes\n");
    let before = contents(&out);
    for extra in [&[][..], &["--force"]] {
        run(&file, &out, extra).failure().stderr(
            predicate::str::contains("not marked as rec-lambda's")
                .and(predicate::str::contains("parts, summary.csv"))
                .and(predicate::str::contains("choose another --out")),
        );
        assert_eq!(contents(&out), before, "nothing written, nothing deleted");
    }
    let shards = [dir.path().join("s1"), dir.path().join("s2")];
    for (i, shard) in shards.iter().enumerate() {
        run(&file, shard, &["--shard", &format!("{}/2", i + 1)]).success();
    }
    rec_lambda()
        .arg("merge")
        .args(&shards)
        .args(["--force", "--out"])
        .arg(&out)
        .assert()
        .failure()
        .stderr(predicate::str::contains("not marked as rec-lambda's"));
    assert_eq!(contents(&out), before);
}

/// `merge` over another experiment's results exited 0, overwrote them and
/// left the old `parts/` behind. Now refused; `--force` replaces the old
/// results whole (no old parts left), and keeps a user's file.
#[test]
fn merge_over_another_experiments_results_is_refused_and_forced_whole() {
    let dir = TempDir::new().unwrap();
    let a = write(dir.path(), "a.toml", A);
    let b = write(dir.path(), "b.toml", &b());
    let out = dir.path().join("out");
    run(&a, &out, &[]).success();
    write(&out, "notes.txt", "the user's notes\n");
    let shards = [dir.path().join("b1"), dir.path().join("b2")];
    for (i, shard) in shards.iter().enumerate() {
        run(&b, shard, &["--shard", &format!("{}/2", i + 1)]).success();
    }
    let before = contents(&out);
    let merge = |force: bool| {
        let mut command = rec_lambda();
        command.arg("merge").args(&shards).arg("--out").arg(&out);
        if force {
            command.arg("--force");
        }
        command.assert()
    };
    merge(false).failure().stderr(
        predicate::str::contains("holds the results of `a` written by rec-lambda run")
            .and(predicate::str::contains("--force to replace them")),
    );
    assert_eq!(contents(&out), before, "refused before anything was written");
    merge(true).success();
    assert!(!out.join("parts").exists(), "the old experiment's parts are gone with its results");
    assert_eq!(marker(&out)["kind"], "merge");
    assert_eq!(marker(&out)["experiment"], "b");
    assert_eq!(fs::read_to_string(out.join("notes.txt")).unwrap(), "the user's notes\n");
    // The directory is consistent: the merged experiment's results, which
    // a run of it reproduces byte for byte, and which `a` may not replace.
    let summary = fs::read(out.join("summary.csv")).unwrap();
    let fresh = dir.path().join("fresh");
    run(&b, &fresh, &[]).success();
    assert_eq!(fs::read(fresh.join("summary.csv")).unwrap(), summary);
    run(&a, &out, &[]).failure().stderr(predicate::str::contains("written by rec-lambda merge"));
}

/// `run other.toml --out MERGED` replaced merged results without
/// `--force`; the README promises that another configuration is refused.
#[test]
fn run_of_another_configuration_over_merged_results_is_refused() {
    let dir = TempDir::new().unwrap();
    let b = write(dir.path(), "b.toml", &b());
    let a = write(dir.path(), "a.toml", A);
    let out = merged(dir.path(), &b, "merged");
    let before = contents(&out);
    run(&a, &out, &[]).failure().stderr(
        predicate::str::contains("holds the results of `b` written by rec-lambda merge")
            .and(predicate::str::contains("not this configuration")),
    );
    assert_eq!(contents(&out), before);
    // The same configuration is its own: the run resumes nothing (merged
    // directories keep no parts) and writes the same bytes.
    run(&b, &out, &[]).success();
    assert_eq!(Some(fs::read(out.join("summary.csv")).unwrap()), before[Path::new("summary.csv")]);
}

/// The two-goal car at 2000 × 2000 bins grew to 24 GB and was killed. Now
/// the plan is predicted and refused, before anything is written, naming
/// what drives it.
#[test]
fn a_plan_above_the_memory_budget_is_refused_before_anything_is_written() {
    let dir = TempDir::new().unwrap();
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("experiments/mountain-car-two-goals.toml");
    let out = dir.path().join("out");
    let huge = [
        "--set",
        "environment.bins=[2000, 2000]",
        "--set",
        "run.episodes=2",
        "--runs",
        "2",
        "--threads",
        "2",
        "--max-memory",
        "1G",
    ];
    run(&file, &out, &huge).failure().stderr(
        predicate::str::contains("this run needs about")
            .and(predicate::str::contains("on 2 thread(s)"))
            .and(predicate::str::contains("4000000 states × 5 actions"))
            .and(predicate::str::contains("1.0 GiB it may use (--max-memory)"))
            .and(predicate::str::contains("environment.bins")),
    );
    assert!(!out.exists(), "nothing written");
    // A plan that fits runs under the same flag.
    let a = write(dir.path(), "a.toml", A);
    run(&a, &out, &["--max-memory", "1G"]).success();
    rec_lambda()
        .arg("run")
        .arg(&a)
        .args(["--max-memory", "lots"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("use a size such as 512M, 4G or 1.5GiB"));
}

/// A merge that fails while writing (here: a shard's part that does not
/// read back) left every result file's `….tmp` behind; now only the marker
/// and the lock.
#[test]
fn a_failed_merge_leaves_no_half_written_files() {
    let dir = TempDir::new().unwrap();
    let file = write(dir.path(), "a.toml", A);
    let shards = [dir.path().join("s1"), dir.path().join("s2")];
    for (i, shard) in shards.iter().enumerate() {
        run(&file, shard, &["--shard", &format!("{}/2", i + 1)]).success();
    }
    let mut parts = fs::read_dir(shards[1].join("parts")).unwrap().map(|e| e.unwrap().path());
    let part = parts.find(|p| p.file_name().unwrap().to_string_lossy().starts_with("cell-")).unwrap();
    // Its header still reads (the merge starts writing), its statistics
    // do not: as a part of an earlier build without per-run values.
    let text = fs::read_to_string(&part).unwrap();
    assert!(text.contains("\"per_run\""));
    fs::write(&part, text.replace("\"per_run\"", "\"per_run_of_another_build\"")).unwrap();
    let out = dir.path().join("merged");
    rec_lambda()
        .arg("merge")
        .args(&shards)
        .arg("--out")
        .arg(&out)
        .assert()
        .failure()
        .stderr(predicate::str::contains("is damaged"));
    let mut names: Vec<String> =
        fs::read_dir(&out).unwrap().map(|e| e.unwrap().file_name().into_string().unwrap()).collect();
    names.sort();
    assert_eq!(names, ["rec-lambda-output.json", "rec-lambda.lock"]);
}
