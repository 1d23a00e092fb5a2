//! The README stays true: its configuration reference is `rec-lambda keys`,
//! every command of its `console` blocks prints what the block quotes, and
//! what it quotes from the reproduction reports in `docs/` is what they say.

mod common;
use common::rec_lambda;

use std::fs;
use std::path::Path;

const README: &str = include_str!("../README.md");
const FIG2_REPORT: &str = include_str!("../docs/fig2-report.md");
const FIG3_REPORT: &str = include_str!("../docs/fig3-report.md");

#[test]
fn the_readme_documents_every_setting() {
    for key in rec_lambda_sweep::config::KEYS.iter() {
        assert!(
            README.contains(&format!("| `{}` |", key.path)),
            "README lacks `{}`: paste `rec-lambda keys`",
            key.path
        );
    }
    assert!(
        README.contains(&rec_lambda_sweep::config::reference_markdown()),
        "README's reference is stale: paste `rec-lambda keys`"
    );
}

/// The `$ command` lines of the README's ```` ```console ```` blocks, each
/// with the lines the README shows under it.
fn sessions() -> Vec<(String, Vec<String>)> {
    let mut sessions: Vec<(String, Vec<String>)> = Vec::new();
    let mut in_console = false;
    for line in README.lines() {
        if line == "```console" {
            in_console = true;
        } else if in_console && line.starts_with("```") {
            in_console = false;
        } else if in_console {
            match line.strip_prefix("$ ") {
                Some(command) => sessions.push((command.into(), Vec::new())),
                None => sessions.last_mut().expect("a console block starts with `$ `").1.push(line.into()),
            }
        }
    }
    sessions
}

/// What `command` prints, run from the repository with the binary of this
/// build; paths under `/tmp/` are made paths under `tmp`, and shown as
/// `/tmp/` again.
fn output_of(command: &str, tmp: &Path) -> String {
    assert!(!command.contains(['"', '\'', '|', '>', '<', '*', '$']), "{command}: this test runs plain commands only");
    let tmp_text = tmp.display().to_string();
    let words: Vec<String> = command.split_whitespace().map(|w| w.replace("/tmp/", &format!("{tmp_text}/"))).collect();
    let words: Vec<&str> = words.iter().map(String::as_str).collect();
    let args = match words.as_slice() {
        ["cargo", "run", "--release", "--", args @ ..] | ["rec-lambda", args @ ..] => args,
        ["cat", file] => return fs::read_to_string(file).unwrap_or_else(|e| panic!("{command}: {e}")),
        _ => panic!("{command}: not a command this test knows how to run"),
    };
    let output = rec_lambda().current_dir(env!("CARGO_MANIFEST_DIR")).args(args).output().unwrap();
    assert!(output.status.success(), "{command}: {}", String::from_utf8_lossy(&output.stderr));
    String::from_utf8(output.stdout).unwrap().replace(&tmp_text, "/tmp")
}

/// A run's summary line without what depends on the machine: the wall
/// time, the speed and the thread count.
fn steady(line: &str) -> String {
    match (line.find(" agent steps in "), line.find(" -> ")) {
        (Some(start), Some(end)) if start < end => format!("{} agent steps in … {}", &line[..start], &line[end..]),
        _ => line.into(),
    }
}

#[test]
fn every_console_command_prints_what_the_readme_quotes() {
    let sessions = sessions();
    assert!(sessions.len() >= 3, "the worked example and the trace are console blocks");
    let tmp = tempfile::tempdir().unwrap();
    for (command, quoted) in &sessions {
        let printed: Vec<String> = output_of(command, tmp.path()).lines().map(steady).collect();
        let quoted: Vec<String> = quoted.iter().map(|l| steady(l)).collect();
        assert_eq!(printed, quoted, "`{command}` prints something else than README.md shows: update README.md");
    }
}

/// The verdict rows (`| claim | **verdict** |`) of a report's or the README's table.
fn verdict_rows(text: &str) -> Vec<&str> {
    text.lines().filter(|l| l.starts_with("| ") && l.ends_with("** |")).collect()
}

/// The number after `before` in `text` (up to the next space).
fn number_after<'a>(text: &'a str, before: &str) -> &'a str {
    let start = text.find(before).unwrap_or_else(|| panic!("no `{before}`")) + before.len();
    text[start..].split([' ', ',']).next().unwrap()
}

/// The README as prose: every run of whitespace one space, so that a quoted
/// sentence may be wrapped anywhere.
fn prose() -> String {
    README.split_whitespace().collect::<Vec<_>>().join(" ")
}

#[test]
fn what_the_readme_quotes_from_the_reports_is_what_they_say() {
    let readme = prose();
    let mut reports = verdict_rows(FIG2_REPORT);
    reports.extend(verdict_rows(FIG3_REPORT));
    assert_eq!(verdict_rows(README), reports, "README's verdict table is not the reports': copy it from docs/");

    // REC against the best fixed value: "Of 24 (policy, α, λ) settings, …, loses in 24".
    let beaten =
        |report: &str| (number_after(report, "loses in ").to_string(), number_after(report, "\nOf ").to_string());
    let (robot, car) = (beaten(FIG2_REPORT), beaten(FIG3_REPORT));
    let quoted = format!(
        "the best fixed value beats REC in {} of {} robot settings and {} of {} mountain-car settings",
        robot.0, robot.1, car.0, car.1
    );
    assert!(readme.contains(&quoted), "README should say: {quoted}");

    // The time of the paper's experiments, as the reports give it.
    let took = |report: &str| number_after(report, "the REC experiment took ").to_string();
    let quoted = format!("of which the paper's experiments took {} s and {} s", took(FIG2_REPORT), took(FIG3_REPORT));
    assert!(readme.contains(&quoted), "README should say: {quoted}");
    let quoted = format!("840 M agent steps) takes {} s on", took(FIG2_REPORT));
    assert!(readme.contains(&quoted), "README should say: {quoted}");

    // The left-goal rates of ε-Greedy at λ = 0, 0.9 and 1, to two digits.
    let row = FIG3_REPORT
        .lines()
        .skip_while(|l| !l.starts_with("**left-goal rate"))
        .find(|l| l.starts_with("| egreedy |"))
        .expect("the report's left-goal table has an egreedy row");
    let rates: Vec<f64> =
        row.split(" | ").skip(1).map(|cell| cell.split(' ').next().unwrap().parse().unwrap()).collect();
    let (first, at_09, last) = (rates[0], rates[rates.len() - 2], rates[rates.len() - 1]);
    let quoted = format!("(e.g. ε-Greedy {first:.2} → {at_09:.2}), then falls at λ = 1 ({last:.2})");
    assert!(readme.contains(&quoted), "README should say: {quoted}");
}

/// `x` to `decimals` decimals, with the README's minus sign.
fn fixed(x: f64, decimals: usize) -> String {
    format!("{x:.decimals$}").replace('-', "−")
}

/// The README's numbers of `experiments/mountain-car.toml` are those of a
/// full run: 100 runs of 3000 episodes, a quarter of the suite's time again.
#[test]
#[ignore = "a full run of 14 s, which .ci/run runs: cargo test --test readme -- --ignored"]
fn the_mountain_car_numbers_are_those_of_a_full_run() {
    let dir = tempfile::tempdir().unwrap();
    rec_lambda()
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args(["run", "experiments/mountain-car.toml", "--out"])
        .arg(dir.path())
        .assert()
        .success();
    let table = |name: &str| rec_lambda_report::results::ResultsTable::read(dir.path().join(name)).unwrap();
    let (summary, curves) = (table("summary.csv"), table("curves.csv"));
    let at = |t: &rec_lambda_report::results::ResultsTable, lambda: &str| {
        let rows = t.filter("lambda", lambda).unwrap();
        let last = rows.len() - 1; // the summary's one row, the curves' last bin
        (rows.number(last, "goal_rate").unwrap(), rows.number(last, "mean").unwrap(), rows.number(last, "sem").unwrap())
    };
    let ((goal_09, mean_09, sem_09), (goal_0, mean_0, sem_0)) = (at(&curves, "0.9"), at(&curves, "0"));
    let last_bin = format!(
        "reaches the flag in {}% of episodes with λ = 0.9 (mean return {} ± {}) and in {}% with λ = 0 ({} ± {}).",
        fixed(100.0 * goal_09, 2),
        fixed(mean_09, 1),
        fixed(sem_09, 1),
        fixed(100.0 * goal_0, 2),
        fixed(mean_0, 1),
        fixed(sem_0, 1)
    );
    let ((goal_09, mean_09, sem_09), (goal_0, mean_0, sem_0)) = (at(&summary, "0.9"), at(&summary, "0"));
    let all = format!(
        "a goal rate of {} and a mean return of {} ± {} with λ = 0.9, {} and {} ± {} with λ = 0.",
        fixed(goal_09, 3),
        fixed(mean_09, 1),
        fixed(sem_09, 1),
        fixed(goal_0, 3),
        fixed(mean_0, 1),
        fixed(sem_0, 1)
    );
    let readme = prose();
    for quoted in [last_bin, all] {
        assert!(readme.contains(&quoted), "README should say: {quoted}");
    }
}
