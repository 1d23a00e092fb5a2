//! `rec-lambda reproduce all --quick`, `reproduce meta --quick`, `reproduce
//! sensitivity --quick` and `rec-lambda plot`, end to end.

mod common;
use common::rec_lambda;

use std::fs;
use std::path::Path;

use rec_lambda_report::sensitivity::{MATRIX_STEM, Plan, Profile, SENSITIVITY_DIR, variants};
use tempfile::TempDir;

/// Every PNG under `dir`, with its bytes.
fn pngs(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut files: Vec<(String, Vec<u8>)> = fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "png" || e == "svg"))
        .map(|p| (p.file_name().unwrap().to_string_lossy().into_owned(), fs::read(&p).unwrap()))
        .collect();
    files.sort();
    files
}

fn png_size(bytes: &[u8]) -> (u32, u32) {
    let decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    let reader = decoder.read_info().expect("a valid PNG");
    let info = reader.info();
    (info.width, info.height)
}

/// One quick reproduction serves both checks: running `reproduce fig2
/// --quick` a second time for the redraw would cost a third of this test.
#[test]
fn quick_reproduction_writes_figures_and_a_report_naming_every_claim_and_plot_redraws_them() {
    let dir = TempDir::new().unwrap();
    rec_lambda().args(["reproduce", "all", "--quick", "--out", dir.path().to_str().unwrap()]).assert().success();
    common::golden::check("reproduce-quick", dir.path());

    for (fig, claims, figures) in [
        (
            "fig2",
            &[
                "Robot, α = 0.1: the higher λ, the better, for every policy.",
                "Robot, α = 1.0: better than α = 0.1 overall.",
                "Robot, α = 1.0: λ matters little.",
                "Robot, α = 1.0: VDBE-Softmax is a bit better than the others.",
                "REC-local is robust: results depend little on which policy it adapts.",
            ][..],
            &[
                ("fig2-reward-vs-lambda.png", (1600, 600)),
                ("fig2-curves-lambda-1.png", (1600, 600)),
                ("fig2-mu-egreedy.png", (760, 600)),
                ("fig2-epsilon-vdbe-softmax.png", (760, 600)),
                ("fig2-fixed-softmax.png", (1600, 600)),
            ][..],
        ),
        (
            "fig3",
            &[
                "Mountain car: the higher λ, the more greedy the behaviour and the more episodes end at the left goal.",
                "Mountain car: for MBE traces hurt.",
                "Mountain car: VDBE-Softmax improves for 0.3 < λ < 0.5.",
                "Mountain car: VDBE-Softmax degrades as λ → 1.",
            ][..],
            &[
                ("fig3-return-vs-lambda.png", (800, 600)),
                ("fig3-right-goal-vs-lambda.png", (800, 600)),
                ("fig3-curves-lambda-0.png", (800, 600)),
                ("fig3-fixed-mbe.png", (800, 600)),
            ][..],
        ),
    ] {
        let root = dir.path().join(fig);
        for sub in ["rec", "fixed-egreedy", "fixed-softmax", "fixed-mbe", "fixed-vdbe-softmax"] {
            for file in ["summary.csv", "curves.csv", "states.csv", "manifest.json"] {
                assert!(root.join(sub).join(file).exists(), "{fig}/{sub}/{file}");
            }
        }
        let report = fs::read_to_string(root.join("report.md")).unwrap();
        for claim in claims {
            assert!(report.contains(&format!("### {claim}")), "{fig} report lacks the claim {claim}");
        }
        assert_eq!(report.matches("**Verdict: ").count(), claims.len(), "one verdict per claim");
        assert!(report.contains("## Beyond the paper: REC against the best fixed parameter"));
        assert!(report.contains("--quick"));
        for (name, size) in figures {
            let bytes = fs::read(root.join("figures").join(name)).unwrap_or_else(|e| panic!("{fig}/{name}: {e}"));
            assert_eq!(png_size(&bytes), *size, "{fig}/{name}");
            assert!(report.contains(&format!("(figures/{name})")), "the report shows {name}");
        }
    }
    // What the figures say: the fixed parameter by its symbol, the setup and the bands.
    let svg = |fig: &str, name: &str| fs::read_to_string(dir.path().join(fig).join("figures").join(name)).unwrap();
    let fixed = svg("fig2", "fig2-fixed-egreedy.svg");
    assert!(fixed.contains("ε = 0.01") && !fixed.contains("value"), "the legend names ε");
    assert!(fixed.contains("γ = 0.95, 5000 steps per run, 20 runs; bands: 95% confidence intervals over runs"));
    let fig3 = svg("fig3", "fig3-return-vs-lambda.svg");
    assert!(fig3.contains("α = 0.5, γ = 1, 100 episodes per run, 10 runs; bands: 95% confidence intervals over runs"));
    let curves = svg("fig3", "fig3-curves-lambda-0.svg");
    assert!(curves.contains("α = 0.5, γ = 1, bins of 1 episode, 10 runs; bands: 95% confidence intervals over runs"));
    assert!(svg("fig3", "fig3-fixed-mbe.svg").contains("ε = 0.5"));
    plot_redraws_identical_figures_and_report(&dir.path().join("fig2"));
}

/// `rec-lambda plot` on the reproduction directory `root` draws the same
/// figures and writes the same report again.
fn plot_redraws_identical_figures_and_report(root: &Path) {
    let before = pngs(&root.join("figures"));
    let report = fs::read(root.join("report.md")).unwrap();
    fs::remove_dir_all(root.join("figures")).unwrap();
    fs::remove_file(root.join("report.md")).unwrap();
    rec_lambda().args(["plot", root.to_str().unwrap()]).assert().success();
    assert_eq!(before.len(), pngs(&root.join("figures")).len());
    assert!(before == pngs(&root.join("figures")), "redrawn figures differ");
    assert_eq!(report, fs::read(root.join("report.md")).unwrap());
}

#[test]
fn plot_draws_a_run_directory() {
    let dir = TempDir::new().unwrap();
    let out = dir.path().join("run");
    rec_lambda()
        .args(["run", "experiments/crawler.toml", "--runs", "4", "--set", "run.steps=300"])
        .args(["--set", "agent.lambda=[0, 1]", "--out", out.to_str().unwrap()])
        .assert()
        .success();
    rec_lambda().args(["plot", out.to_str().unwrap()]).assert().success();
    let bytes = fs::read(out.join("figures").join("mean-vs-lambda.png")).unwrap();
    assert_eq!(png_size(&bytes), (1600, 600));
    // Titled with the experiment's name, not the directory's; the metric and
    // the axes in words, with units.
    let svg = fs::read_to_string(out.join("figures").join("mean-vs-lambda.svg")).unwrap();
    assert!(svg.contains("crawler: average reward per step (encoder ticks)"), "title");
    assert!(svg.contains("against λ (trace decay), 4 runs; bands: 95% confidence intervals over runs"), "subtitle");
    assert!(svg.contains("\nλ (trace decay)\n") && !svg.contains("\nlambda\n"), "x axis label");
}

/// `reproduce meta --quick`: every part runs, the report states each goal
/// with a verdict per setting, and its figures are real PNGs.
#[test]
fn quick_meta_reproduction_reports_every_goal_and_draws_its_figures() {
    let dir = TempDir::new().unwrap();
    rec_lambda().args(["reproduce", "meta", "--quick", "--out", dir.path().to_str().unwrap()]).assert().success();
    let meta = dir.path().join("meta");
    let report = fs::read_to_string(meta.join("report.md")).unwrap();
    for heading in [
        "## Crawling robot",
        "## Two-goal mountain car",
        "### Learned λ against fixed λ (G1)",
        "### Learned α against fixed α (G1)",
        "### All three learned (G2)",
        "### Reward scale (G4)",
    ] {
        assert!(report.contains(heading), "report lacks {heading}");
    }
    // Robot: 2 α × 2 advantages × 2 variants for λ; car: 2 × 3. Every row ends in a verdict.
    let verdict_rows = |prefix: &str| {
        report
            .lines()
            .filter(|l| l.starts_with(prefix))
            .filter(|l| ["**met**", "**not met**", "**not resolved**"].iter().any(|v| l.ends_with(&format!("{v} |"))))
            .count()
    };
    assert_eq!(verdict_rows("| α = 0.1, raw advantage, λ by "), 2);
    assert_eq!(verdict_rows("| α = 0.5, normalized advantage, λ by "), 3);
    assert_eq!(verdict_rows("| raw advantage, λ by rec-global, α by rec-segment |"), 1);
    // The scale check ran at every factor, from its own directories.
    for factor in ["× 0.01", "× 1 ", "× 100"] {
        assert!(report.contains(&format!("| normalized | {factor}")), "no row for {factor}");
    }
    assert!(meta.join("mountain-car-two-goals/scale-100/fixed/summary.csv").exists());
    // Every part is listed with its changes, so it can be rerun by hand.
    assert!(report.contains("| crawler/joint-fixed | the fixed grid of exploration parameter, λ and α |"));
    let figures = meta.join("figures");
    for (png, size) in [
        ("meta-crawler-lambda.png", (3200, 600)),
        ("meta-mountain-car-two-goals-alpha.png", (1600, 600)),
        ("meta-mountain-car-two-goals-mu-lambda.png", (1600, 600)),
        ("meta-crawler-lambda-map-normalized.png", (760, 600)),
    ] {
        let bytes = fs::read(figures.join(png)).unwrap_or_else(|e| panic!("{png}: {e}"));
        assert_eq!(png_size(&bytes), size, "{png}");
        assert!(report.contains(&format!("(figures/{png})")), "report does not show {png}");
    }
}

#[test]
fn quick_sensitivity_runs_every_variant_and_writes_the_report_and_matrix() {
    let dir = TempDir::new().unwrap();
    let out = dir.path().to_str().unwrap();
    rec_lambda().args(["reproduce", "sensitivity", "--quick", "--out", out]).assert().success();
    let root = dir.path().join(SENSITIVITY_DIR);
    let report = fs::read_to_string(root.join("report.md")).unwrap();
    assert!(report.starts_with("# Sensitivity of the findings"));
    assert!(report.lines().nth(2).is_some_and(|l| l.starts_with("**Headline.**")), "the headline comes first");
    for claim in [
        "Robot, α = 0.1: the higher λ, the better, for every policy.",
        "Robot, α = 1.0: better than α = 0.1 overall.",
        "Robot, α = 1.0: λ matters little.",
        "Robot, α = 1.0: VDBE-Softmax is a bit better than the others.",
        "REC-local is robust: results depend little on which policy it adapts.",
        "Mountain car: the higher λ, the more greedy the behaviour and the more episodes end at the left goal.",
        "Mountain car: for MBE traces hurt.",
        "Mountain car: VDBE-Softmax improves for 0.3 < λ < 0.5.",
        "Mountain car: VDBE-Softmax degrades as λ → 1.",
    ] {
        let row = report.lines().find(|l| l.starts_with(&format!("| {claim} |")));
        let row = row.unwrap_or_else(|| panic!("no table row for {claim}"));
        // The claim, two counts, then one mark per variant: one bar more than cells.
        assert_eq!(row.matches('|').count(), 4 + variants(Profile::Quick).len(), "{claim}: {row}");
    }
    for section in [
        "## Does REC-local learn at all on the robot at α = 0.1?",
        "### Why REC-local at α = 0.1 scores below random",
        "## Absolute levels in every variant",
        "## REC against the best, the median and the worst fixed value",
    ] {
        assert!(report.contains(section), "the report lacks {section}");
    }
    let (width, height) = png_size(&fs::read(root.join("figures").join(format!("{MATRIX_STEM}.png"))).unwrap());
    assert!(width > 1000 && height > 500);
    assert!(root.join("figures").join(format!("{MATRIX_STEM}.svg")).exists());
    let plan: Plan = serde_json::from_str(&fs::read_to_string(root.join("plan.json")).unwrap()).unwrap();
    assert_eq!((plan.profile, plan.invocations), (Profile::Quick, 1));

    // A second invocation reads every result back and counts itself.
    rec_lambda().args(["reproduce", "sensitivity", "--quick", "--out", out]).assert().success();
    let again: Plan = serde_json::from_str(&fs::read_to_string(root.join("plan.json")).unwrap()).unwrap();
    assert_eq!(again.invocations, 2);
    assert_eq!(again.resumed.len(), again.variants.len(), "{:?}", again.resumed);
    assert!(again.total_wall_seconds >= plan.total_wall_seconds);
}

/// `plot` of a reproduction with a fixed sweep deleted refuses, naming the
/// sweep and the command that makes it, and leaves the last report and
/// figures as they were; a redraw removes a figure of an earlier report
/// that the new one does not draw, and only files under names it writes.
#[test]
fn plot_refuses_an_incomplete_reproduction_and_removes_only_its_own_stale_figures() {
    use predicates::prelude::*;

    let dir = TempDir::new().unwrap();
    rec_lambda().args(["reproduce", "all", "--quick", "--out", dir.path().to_str().unwrap()]).assert().success();

    let fig3 = dir.path().join("fig3");
    fs::remove_dir_all(fig3.join("fixed-softmax")).unwrap();
    let (figures, report) = (pngs(&fig3.join("figures")), fs::read(fig3.join("report.md")).unwrap());
    let command = format!("rec-lambda reproduce fig3 --quick --out {}", dir.path().display());
    rec_lambda()
        .args(["plot", fig3.to_str().unwrap()])
        .assert()
        .code(1)
        .stderr(predicate::str::contains(
            "fixed-softmax/summary.csv: the fixed-parameter sweep of softmax is not there",
        ))
        .stderr(predicate::str::contains(command))
        .stderr(predicate::str::contains("panicked").not());
    assert!(figures == pngs(&fig3.join("figures")), "the figures were left as they were");
    assert_eq!(report, fs::read(fig3.join("report.md")).unwrap());

    let figures = dir.path().join("fig2/figures");
    let stale = ["fig2-curves-lambda-0.25.png", "fig2-curves-lambda-0.25.svg", "fig2-mu-egreedy.svg"];
    let foreign = ["notes.png", "fig2-curves-lambda-mine.png", "fig2-reward-vs-lambda.png.bak", "fig3-fixed-mbe.png"];
    fs::remove_file(figures.join("fig2-mu-egreedy.svg")).unwrap();
    fs::create_dir(figures.join("fig2-fixed-softmax-old.svg")).unwrap();
    for name in stale.iter().chain(&foreign) {
        fs::write(figures.join(name), "not a figure of this report").unwrap();
    }
    // The heat map of ε-Greedy is no longer drawn once its states are gone.
    let states = dir.path().join("fig2/rec/states.csv");
    let text = fs::read_to_string(&states).unwrap();
    let kept: String = text.lines().filter(|l| !l.contains(",egreedy,")).map(|l| format!("{l}\n")).collect();
    fs::write(&states, kept).unwrap();
    rec_lambda().args(["plot", dir.path().join("fig2").to_str().unwrap()]).assert().success();
    for name in stale.iter().chain(&["fig2-mu-egreedy.png"]) {
        assert!(!figures.join(name).exists(), "{name} is stale and was left");
    }
    for name in foreign {
        assert_eq!(fs::read_to_string(figures.join(name)).unwrap(), "not a figure of this report", "{name}");
    }
    assert!(figures.join("fig2-fixed-softmax-old.svg").is_dir() && figures.join("fig2-mu-mbe.png").exists());
    assert!(!fs::read_to_string(dir.path().join("fig2/report.md")).unwrap().contains("fig2-mu-egreedy"));
}
