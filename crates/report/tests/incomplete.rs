//! Incomplete and malformed inputs to the reports: an empty summary is
//! refused with a message naming the file and the fix, and no table shape
//! (a missing column, a non-number, one row, a short row) makes a reader,
//! a claim checker or a figure panic.

use std::fs;
use std::path::{Path, PathBuf};

use rec_lambda::experiment::PolicyKind;
use rec_lambda_report::claims;
use rec_lambda_report::paper::{self, Paper, Setup};
use rec_lambda_report::results::{ResultsError, ResultsTable};
use tempfile::TempDir;

/// The golden results of `reproduce all --quick` for `paper`: every results
/// file a report reads, without the manifests.
fn golden(paper: Paper) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/golden/reproduce-quick").join(paper.name())
}

/// A copy of `from` (a directory tree of files) at `to`.
fn copy_tree(from: &Path, to: &Path) {
    fs::create_dir_all(to).unwrap();
    for entry in fs::read_dir(from).unwrap() {
        let entry = entry.unwrap();
        if entry.file_type().unwrap().is_dir() {
            copy_tree(&entry.path(), &to.join(entry.file_name()));
        } else {
            fs::copy(entry.path(), to.join(entry.file_name())).unwrap();
        }
    }
}

fn setup(paper: Paper) -> Setup {
    Setup {
        figure: paper.name().into(),
        command: format!("rec-lambda reproduce {} --quick", paper.name()),
        experiment_toml: String::new(),
        overrides: Vec::new(),
        fixed_note: String::new(),
    }
}

#[test]
fn an_empty_summary_is_refused_naming_the_file_and_the_fix() {
    let dir = TempDir::new().unwrap();
    fs::write(dir.path().join("summary.csv"), "env,policy,alpha,lambda,runs,mean,sem\n").unwrap();
    let error = ResultsTable::summary(dir.path()).unwrap_err();
    assert!(matches!(error, ResultsError::NoRows { .. }), "{error:?}");
    let message = error.to_string();
    assert!(message.contains(&dir.path().join("summary.csv").display().to_string()), "{message}");
    assert!(message.contains("has a header and no rows") && message.contains("rerun `rec-lambda run`"), "{message}");

    // The same in a reproduction directory, through the report.
    let root = dir.path().join("fig2");
    copy_tree(&golden(Paper::Figure2), &root);
    fs::write(root.join("rec/summary.csv"), "env,policy,alpha,lambda,runs,mean,sem\n").unwrap();
    let error = paper::write_report(&root, Paper::Figure2, &setup(Paper::Figure2)).unwrap_err();
    assert!(error.to_string().contains("has a header and no rows"), "{error}");
}

#[test]
fn a_missing_fixed_sweep_or_setting_is_named_and_no_report_is_written() {
    let dir = TempDir::new().unwrap();
    let root = dir.path().join("fig3");
    copy_tree(&golden(Paper::Figure3), &root);
    assert_eq!(paper::missing_results(&root).unwrap(), Vec::<String>::new(), "the golden directory is complete");

    fs::remove_dir_all(root.join("fixed-softmax")).unwrap();
    // Another sweep without its rows of one fixed value (ε = 0.2, 10 runs).
    let mbe = root.join("fixed-mbe/summary.csv");
    let text = fs::read_to_string(&mbe).unwrap();
    let without = text.lines().filter(|l| !l.contains(",0.2,10,")).collect::<Vec<_>>().join("\n") + "\n";
    assert_ne!(without, text, "rows were removed");
    fs::write(&mbe, without).unwrap();

    let missing = paper::missing_results(&root).unwrap();
    assert_eq!(missing.len(), 2, "{missing:?}");
    assert!(missing[0].contains("fixed-softmax") && missing[0].contains("not there"), "{missing:?}");
    assert!(missing[1].contains("fixed-mbe") && missing[1].contains("the first: alpha = "), "{missing:?}");

    let error = paper::write_report(&root, Paper::Figure3, &setup(Paper::Figure3)).unwrap_err();
    let message = error.to_string();
    assert!(message.contains("no report or figure was written"), "{message}");
    assert!(
        message.contains(&format!("rec-lambda reproduce fig3 --quick --out {}", dir.path().display())),
        "{message}"
    );
    assert!(!root.join("report.md").exists() && !root.join("figures").exists());
}

/// CSV text of `header` and `rows`.
fn csv_text(header: &[String], rows: &[Vec<String>]) -> String {
    let mut writer = csv::Writer::from_writer(Vec::new());
    writer.write_record(header).unwrap();
    for row in rows {
        writer.write_record(row).unwrap();
    }
    String::from_utf8(writer.into_inner().unwrap()).unwrap()
}

/// Each case: a name and the text of a summary, made from the golden
/// summary's `header` and `rows`.
fn malformed(header: &[String], rows: &[Vec<String>]) -> Vec<(&'static str, String)> {
    let index = |name: &str| header.iter().position(|c| c == name).unwrap();
    let drop_column = |name: &str| -> String {
        let i = index(name);
        let without = |cells: &[String]| [&cells[..i], &cells[i + 1..]].concat();
        csv_text(&without(header), &rows.iter().map(|r| without(r)).collect::<Vec<_>>())
    };
    let with_cell = |name: &str, value: &str| -> String {
        let i = index(name);
        let rows: Vec<Vec<String>> = rows
            .iter()
            .map(|r| {
                let mut r = r.clone();
                r[i] = value.into();
                r
            })
            .collect();
        csv_text(header, &rows)
    };
    let one_policy: Vec<Vec<String>> = rows.iter().filter(|r| r[index("policy")] == "mbe").cloned().collect();
    let full = csv_text(header, rows);
    let short_row = rows[0][..rows[0].len() - 1].join(",");
    vec![
        ("an empty file", String::new()),
        ("a header only", csv_text(header, &[])),
        ("one row", csv_text(header, &rows[..1])),
        ("one policy", csv_text(header, &one_policy)),
        ("no mean column", drop_column("mean")),
        ("no sem column", drop_column("sem")),
        ("no lambda column", drop_column("lambda")),
        ("no alpha column", drop_column("alpha")),
        ("no policy column", drop_column("policy")),
        ("no runs column", drop_column("runs")),
        ("a mean that is not a number", with_cell("mean", "abc")),
        ("a lambda that is not a number", with_cell("lambda", "x")),
        ("an alpha that is not a number", with_cell("alpha", "")),
        ("NaN means", with_cell("mean", "NaN")),
        ("infinite means", with_cell("mean", "inf")),
        ("an unknown policy", with_cell("policy", "greedy")),
        ("a short row", format!("{full}{short_row}\n")),
    ]
}

#[test]
fn no_malformed_summary_makes_a_report_panic() {
    let mut cases = Vec::new();
    for paper in [Paper::Figure2, Paper::Figure3] {
        let mut reader = csv::Reader::from_path(golden(paper).join("rec/summary.csv")).unwrap();
        let header: Vec<String> = reader.headers().unwrap().iter().map(String::from).collect();
        let rows: Vec<Vec<String>> = reader.records().map(|r| r.unwrap().iter().map(String::from).collect()).collect();
        cases.extend(malformed(&header, &rows).into_iter().map(|(case, summary)| (paper, case, summary)));
    }
    // A thread per case: a panic ends only its thread, and the figures of
    // all cases are drawn in parallel.
    let panicked: Vec<String> = std::thread::scope(|scope| {
        let threads: Vec<_> = cases
            .iter()
            .map(|(paper, case, summary)| {
                let thread = scope.spawn(move || read_everything(*paper, summary));
                (format!("{}: {case}", paper.name()), thread)
            })
            .collect();
        threads.into_iter().filter_map(|(name, thread)| thread.join().is_err().then_some(name)).collect()
    });
    assert!(panicked.is_empty(), "panicked on: {panicked:?}");
}

/// Everything that reads REC's summary of a reproduction of `paper` whose
/// `rec/summary.csv` is `summary`; errors are expected, panics are not.
fn read_everything(paper: Paper, summary: &str) {
    let dir = TempDir::new().unwrap();
    // Only `rec/` is copied: the fixed sweeps' figures do not read REC's
    // summary, and the checks below read the golden sweeps in place.
    let root = dir.path().join(paper.name());
    copy_tree(&golden(paper).join("rec"), &root.join("rec"));
    fs::write(root.join("rec/summary.csv"), summary).unwrap();
    let fixed: Vec<_> =
        PolicyKind::ALL.into_iter().map(|p| (p, golden(paper).join(format!("fixed-{}", p.name())))).collect();
    let fixed_dirs: Vec<PathBuf> = fixed.iter().map(|(_, d)| d.clone()).collect();
    let _ = paper::missing_results(&root);
    let _ = paper::draw_figures(&root, paper);
    let _ = paper::check_claims_in(&root.join("rec"), &fixed_dirs, paper);
    let _ = paper::write_report(&root, paper, &setup(paper));
    if let Ok(table) = ResultsTable::parse("summary.csv", summary) {
        let _ = claims::figure2(&table);
        let _ = claims::figure3(&table);
        let _ = paper::fixed_comparisons(&table, &fixed);
    }
}
