//! The documents stay true. The README is the front door and `docs/` holds
//! the topics; across all of them (every `*.md` of the repository's root,
//! `docs/` and `rec-lambda-py/`):
//! - the configuration reference in `docs/CONFIG.md` is `rec-lambda keys`;
//! - every command of every `console` block prints what the block quotes;
//! - what they quote from the reproduction reports is what the reports say,
//!   and the README's speed table is `docs/PERFORMANCE.md`'s;
//! - the Python quick start is the same in the README and the package's page;
//! - every relative link reaches a file, and every `#anchor` a heading.

mod common;
use common::rec_lambda;

use std::fs;
use std::path::{Path, PathBuf};

/// A Markdown document of the repository.
struct Doc {
    /// Its path from the repository's root, e.g. `docs/CONFIG.md`.
    path: PathBuf,
    text: String,
}

impl Doc {
    /// The document at `path` (from the repository's root).
    fn read(path: impl Into<PathBuf>) -> Self {
        let path = path.into();
        let text = fs::read_to_string(repository().join(&path)).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        Self { path, text }
    }

    /// The text as prose: every run of whitespace one space, so that a
    /// quoted sentence may be wrapped anywhere.
    fn prose(&self) -> String {
        self.text.split_whitespace().collect::<Vec<_>>().join(" ")
    }

    /// The lines outside fenced code blocks, with their line numbers.
    fn lines_outside_code(&self) -> Vec<(usize, &str)> {
        let mut in_code = false;
        let mut lines = Vec::new();
        for (number, line) in self.text.lines().enumerate() {
            if line.starts_with("```") {
                in_code = !in_code;
            } else if !in_code {
                lines.push((number + 1, line));
            }
        }
        lines
    }

    /// The contents of the fenced blocks of `language` (```` ```python ````),
    /// in order.
    fn code_blocks(&self, language: &str) -> Vec<String> {
        let (mut blocks, mut current): (Vec<String>, Option<String>) = (Vec::new(), None);
        for line in self.text.lines() {
            match current.as_mut() {
                None if line == format!("```{language}") => current = Some(String::new()),
                Some(_) if line.starts_with("```") => blocks.extend(current.take()),
                Some(block) => *block += &format!("{line}\n"),
                None => {}
            }
        }
        blocks
    }
}

/// The repository's root, where the documents and the experiment files are.
fn repository() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// Every document: the `*.md` files of the root, `docs/` and
/// `rec-lambda-py/`, README.md first.
fn docs() -> Vec<Doc> {
    let mut paths = Vec::new();
    for dir in ["", "docs", "rec-lambda-py"] {
        for entry in fs::read_dir(repository().join(dir)).unwrap() {
            let name = entry.unwrap().file_name();
            if name.to_string_lossy().ends_with(".md") {
                paths.push(Path::new(dir).join(name));
            }
        }
    }
    paths.sort_by_key(|path| (path != Path::new("README.md"), path.clone()));
    paths.into_iter().map(Doc::read).collect()
}

/// Panics unless some document says `quoted` (as prose: wrapped anywhere).
fn assert_quoted(docs: &[Doc], quoted: &str) {
    assert!(docs.iter().any(|doc| doc.prose().contains(quoted)), "no document says: {quoted}");
}

#[test]
fn the_configuration_reference_documents_every_setting() {
    let config = Doc::read("docs/CONFIG.md");
    for key in rec_lambda_sweep::config::KEYS.iter() {
        assert!(
            config.text.contains(&format!("| `{}` |", key.path)),
            "docs/CONFIG.md lacks `{}`: paste `rec-lambda keys`",
            key.path
        );
    }
    assert!(
        config.text.contains(&rec_lambda_sweep::config::reference_markdown()),
        "docs/CONFIG.md's reference is stale: paste `rec-lambda keys`"
    );
}

/// The `$ command` lines of a document's ```` ```console ```` blocks, each
/// with the lines the document shows under it.
fn sessions(doc: &Doc) -> Vec<(String, Vec<String>)> {
    let mut sessions: Vec<(String, Vec<String>)> = Vec::new();
    for block in doc.code_blocks("console") {
        for line in block.lines() {
            match line.strip_prefix("$ ") {
                Some(command) => sessions.push((command.into(), Vec::new())),
                None => sessions
                    .last_mut()
                    .unwrap_or_else(|| panic!("{}: a console block starts with `$ `", doc.path.display()))
                    .1
                    .push(line.into()),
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
    let output = rec_lambda().current_dir(repository()).args(args).output().unwrap();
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
fn every_console_command_prints_what_the_documents_quote() {
    let tmp = tempfile::tempdir().unwrap();
    let mut commands = 0;
    for doc in docs() {
        for (command, quoted) in sessions(&doc) {
            let printed: Vec<String> = output_of(&command, tmp.path()).lines().map(steady).collect();
            let quoted: Vec<String> = quoted.iter().map(|l| steady(l)).collect();
            let path = doc.path.display();
            assert_eq!(printed, quoted, "`{command}` prints something else than {path} shows: update {path}");
            commands += 1;
        }
    }
    assert!(commands >= 4, "the worked example (run, cat), `trace` and `model` are console blocks");
}

/// The verdict rows (`| claim | **agrees** |`) of a report's or a document's table.
fn verdict_rows(text: &str) -> Vec<&str> {
    let verdicts = ["| **agrees** |", "| **disagrees** |", "| **not resolved** |"];
    text.lines().filter(|l| l.starts_with("| ") && verdicts.iter().any(|v| l.ends_with(v))).collect()
}

/// The number after `before` in `text` (up to the next space, comma or parenthesis).
fn number_after<'a>(text: &'a str, before: &str) -> &'a str {
    let start = text.find(before).unwrap_or_else(|| panic!("no `{before}`")) + before.len();
    text[start..].split([' ', ',', ')']).next().unwrap()
}

#[test]
fn what_the_documents_quote_from_the_reports_is_what_they_say() {
    let docs = docs();
    let (fig2, fig3) = (Doc::read("docs/fig2-report.md").text, Doc::read("docs/fig3-report.md").text);
    let mut reports = verdict_rows(&fig2);
    reports.extend(verdict_rows(&fig3));
    assert_eq!(verdict_rows(&docs[0].text), reports, "README's verdict table is not the reports': copy it from docs/");
    let is_report = |doc: &&Doc| doc.path.to_string_lossy().ends_with("-report.md");
    for doc in docs.iter().filter(|doc| !is_report(doc)) {
        let rows = verdict_rows(&doc.text);
        assert!(rows.is_empty() || rows == reports, "{}'s verdict table is not the reports'", doc.path.display());
    }

    // REC against the best fixed value: "Of 24 (policy, α, λ) settings, …, loses in 24".
    let beaten =
        |report: &str| (number_after(report, "loses in ").to_string(), number_after(report, "\nOf ").to_string());
    let (robot, car) = (beaten(&fig2), beaten(&fig3));
    assert_quoted(
        &docs,
        &format!(
            "the best fixed value beats REC in {} of {} robot settings and {} of {} mountain-car settings",
            robot.0, robot.1, car.0, car.1
        ),
    );

    // The README's table of REC against the grid's best, median and worst value.
    for (row, wins, loses) in [
        ("best value, chosen in hindsight", "chosen in hindsight in ", "loses in "),
        ("median value", "median value of the grid in ", "loses to it in "),
        ("worst value", "the worst value in ", "loses in "),
    ] {
        let outcomes = |report: &str| grid_outcomes(report, wins, loses);
        let quoted = format!("| {row} | {} | {} |", outcomes(&fig2), outcomes(&fig3));
        assert!(docs[0].text.contains(&quoted), "README should have the row: {quoted}");
    }

    // The time of the paper's experiments, as the reports give it.
    let took = |report: &str| number_after(report, "the REC experiment took ").to_string();
    assert_quoted(&docs, &format!("the paper's experiments took {} s and {} s", took(&fig2), took(&fig3)));
    assert_quoted(&docs, &format!("840 M agent steps) takes {} s on", took(&fig2)));
    let meta = Doc::read("docs/meta-report.md").text;
    assert_quoted(&docs, &format!("The full run took {} s", number_after(&meta, "this invocation took ")));

    // The left-goal rates of ε-Greedy at λ = 0, 0.9 and 1, to two digits.
    let row = fig3
        .lines()
        .skip_while(|l| !l.starts_with("**left-goal rate"))
        .find(|l| l.starts_with("| egreedy |"))
        .expect("the report's left-goal table has an egreedy row");
    let rates: Vec<f64> =
        row.split(" | ").skip(1).map(|cell| cell.split(' ').next().unwrap().parse().unwrap()).collect();
    let (first, at_09, last) = (rates[0], rates[rates.len() - 2], rates[rates.len() - 1]);
    assert_quoted(&docs, &format!("(e.g. ε-Greedy {first:.2} → {at_09:.2}), then falls at λ = 1 ({last:.2})"));
}

/// REC against one value of the fixed grid, "wins / within noise / loses",
/// from a report's sentence "Of 24 … settings, REC beats the best fixed
/// value chosen in hindsight in 0, loses in 24, and is within noise in 0
/// …: REC beats the median value of the grid in 8 of 24 settings (loses to
/// it in 11, within noise in 5) and the worst value in 21 (loses in 0,
/// within noise in 3)." `wins` starts the value's clause and precedes its
/// wins; `loses` precedes its losses.
fn grid_outcomes(report: &str, wins: &str, loses: &str) -> String {
    let sentence = &report[report.find("\nOf ").expect("the report compares REC with the fixed grid")..];
    let clause = &sentence[sentence.find(wins).unwrap_or_else(|| panic!("no `{wins}`"))..];
    format!(
        "{} / {} / {}",
        number_after(clause, wins),
        number_after(clause, "within noise in "),
        number_after(clause, loses)
    )
}

#[test]
fn the_readme_quotes_the_performance_document() {
    let (readme, performance) = (Doc::read("README.md"), Doc::read("docs/PERFORMANCE.md"));
    let table = |text: &str| -> Vec<String> {
        text.lines()
            .skip_while(|l| !l.starts_with("| Figure 2's α = 1, λ = 0.9 cell |"))
            .take_while(|l| l.starts_with('|'))
            .map(String::from)
            .collect()
    };
    let shown = table(&readme.text);
    assert!(shown.len() >= 3, "README shows the instructions per step against the C version");
    assert_eq!(shown, table(&performance.text), "README's speed table is not docs/PERFORMANCE.md's: copy it");
}

#[test]
fn the_python_quick_start_is_the_same_on_the_packages_page() {
    let (readme, package) = (Doc::read("README.md"), Doc::read("rec-lambda-py/README.md"));
    let script = readme.code_blocks("python").into_iter().next().expect("README has a Python quick start");
    assert!(script.contains("print("), "the quick start is a script that prints");
    assert!(
        package.code_blocks("python").contains(&script),
        "rec-lambda-py/README.md's quick start is not README.md's: copy it"
    );
}

/// GitHub's anchor of a heading: lower case, punctuation dropped, spaces
/// made hyphens.
fn anchor(heading: &str) -> String {
    heading
        .trim()
        .to_lowercase()
        .chars()
        .filter(|c| c.is_alphanumeric() || matches!(c, '-' | '_' | ' '))
        .map(|c| if c == ' ' { '-' } else { c })
        .collect()
}

/// The anchors of a document's headings.
fn anchors(doc: &Doc) -> Vec<String> {
    doc.lines_outside_code()
        .into_iter()
        .filter_map(|(_, line)| line.strip_prefix('#'))
        .map(|heading| anchor(heading.trim_start_matches('#')))
        .collect()
}

/// The targets of a line's inline links and images, `[text](target)`.
fn link_targets(line: &str) -> Vec<&str> {
    line.match_indices("](")
        .filter_map(|(at, _)| line[at + 2..].split_once(')').map(|(target, _)| target))
        .filter(|target| !target.contains(' '))
        .collect()
}

#[test]
fn every_relative_link_resolves() {
    let docs = docs();
    let mut links = 0;
    for doc in &docs {
        let dir = doc.path.parent().unwrap();
        for (number, line) in doc.lines_outside_code() {
            for target in link_targets(line) {
                if target.contains("://") || target.starts_with("mailto:") {
                    continue;
                }
                let at = format!("{}:{number}: `{target}`", doc.path.display());
                let (file, fragment) = target.split_once('#').unwrap_or((target, ""));
                let linked = if file.is_empty() { doc.path.clone() } else { normalise(&dir.join(file)) };
                assert!(repository().join(&linked).exists(), "{at}: no such file");
                if !fragment.is_empty() {
                    assert!(
                        linked.extension().is_some_and(|e| e == "md"),
                        "{at}: an anchor in a file that is not Markdown"
                    );
                    let target_doc = Doc::read(&linked);
                    assert!(anchors(&target_doc).iter().any(|a| a == fragment), "{at}: no heading with that anchor");
                }
                links += 1;
            }
        }
    }
    assert!(links > 50, "the documents link to each other: found only {links} links");
}

/// `path` without its `..` and `.` components (`docs/../README.md` is `README.md`).
fn normalise(path: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for part in path.components() {
        match part {
            std::path::Component::ParentDir => assert!(out.pop(), "{} leaves the repository", path.display()),
            std::path::Component::CurDir => {}
            other => out.push(other),
        }
    }
    out
}

/// `x` to `decimals` decimals, with the documents' minus sign.
fn fixed(x: f64, decimals: usize) -> String {
    format!("{x:.decimals$}").replace('-', "−")
}

/// The numbers the documents give for `experiments/mountain-car.toml` are
/// those of a full run: 100 runs of 3000 episodes.
#[test]
#[ignore = "a full run of several seconds, which .ci/run runs: cargo test --test readme -- --ignored"]
fn the_mountain_car_numbers_are_those_of_a_full_run() {
    let dir = tempfile::tempdir().unwrap();
    rec_lambda()
        .current_dir(repository())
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
    let docs = docs();
    for quoted in [last_bin, all] {
        assert_quoted(&docs, &quoted);
    }
}
