//! Figures drawn from a real results directory, written by the sweep driver
//! as `rec-lambda run` writes it.

use std::fs::File;
use std::path::{Path, PathBuf};

use rec_lambda_report::plot::{
    Band, FIGURE_HEIGHT, HEATMAP_SIZE, HeatMapLabels, LineFigure, PANEL_WIDTH, PlotError, Runs, heatmap,
};
use rec_lambda_report::results::{ResultsError, ResultsTable};
use rec_lambda_sweep::config::{Experiment, Override};
use rec_lambda_sweep::driver::{self, NoProgress, RunOptions};
use tempfile::TempDir;

/// A small crawler experiment: 2 α × 3 λ × 4 policies, 5 runs of 500 steps.
fn results() -> TempDir {
    let dir = tempfile::tempdir().unwrap();
    let sets = ["run.runs=5", "agent.lambda=[0,0.5,1]", "run.steps=500"].map(|s| Override::parse(s).unwrap());
    let experiment = Experiment::from_toml(include_str!("../../../experiments/crawler.toml"), &sets).unwrap();
    driver::run(&experiment, &RunOptions::new(dir.path().join("crawler")), &NoProgress).unwrap();
    dir
}

fn figure_2() -> LineFigure {
    LineFigure::new("lambda", "mean")
        .series("policy")
        .panels("alpha")
        .band(Band::ci95())
        .title("Crawling robot, REC-local: reward per step against λ")
        .x_label("λ")
        .y_label("average reward per step")
}

fn learning_curves(runs: u64) -> LineFigure {
    LineFigure::new("end", "mean")
        .series("policy")
        .panels("alpha")
        .filter("lambda", "1")
        .band(Band::sem_of("mean", Runs::Count(runs)))
        .title("Crawling robot, REC-local, λ = 1: learning curves")
        .x_label("step")
        .y_label("reward per step (bin mean)")
}

fn png_size(path: &Path) -> (u32, u32) {
    let mut reader = png::Decoder::new(File::open(path).unwrap()).read_info().unwrap();
    let mut pixels = vec![0; reader.output_buffer_size()];
    let frame = reader.next_frame(&mut pixels).unwrap();
    (frame.width, frame.height)
}

fn check_figure(files: &[PathBuf], title: &str, policies: &[String], panels: u32) {
    assert_eq!(files.len(), 2);
    assert_eq!(files[0].extension().unwrap(), "png");
    assert_eq!(png_size(&files[0]), (panels * PANEL_WIDTH, FIGURE_HEIGHT));
    let svg = std::fs::read_to_string(&files[1]).unwrap();
    assert!(svg.contains(title), "the SVG has the title {title:?}");
    for policy in policies {
        assert!(svg.contains(policy.as_str()), "the SVG names {policy}");
    }
    assert!(svg.contains("α = 0.1") && svg.contains("α = 1"), "panel titles name α");
}

#[test]
fn figures_from_a_results_directory() {
    let dir = results();
    let results = dir.path().join("crawler");
    let summary = ResultsTable::summary(&results).unwrap();
    let curves = ResultsTable::curves(&results).unwrap();
    let policies = summary.distinct("policy").unwrap();
    assert_eq!(policies, ["egreedy", "softmax", "mbe", "vdbe-softmax"]);
    assert_eq!(summary.distinct("alpha").unwrap(), ["0.1", "1"]);

    let figure = figure_2();
    let files = figure.draw(&summary, &dir.path().join("figures/figure-2")).unwrap();
    check_figure(&files, &figure.title, &policies, 2);

    let runs = summary.number(0, "runs").unwrap() as u64;
    assert_eq!(runs, 5);
    let figure = learning_curves(runs);
    let files = figure.draw(&curves, &dir.path().join("figures/curves-lambda-1")).unwrap();
    check_figure(&files, &figure.title, &policies, 2);
}

#[test]
fn drawing_twice_gives_identical_files() {
    let dir = results();
    let results = dir.path().join("crawler");
    let summary = ResultsTable::summary(&results).unwrap();
    let curves = ResultsTable::curves(&results).unwrap();
    let draw_twice = |figure: &LineFigure, table: &ResultsTable, name: &str| {
        let first = figure.draw(table, &dir.path().join(format!("{name}-1"))).unwrap();
        let second = figure.draw(table, &dir.path().join(format!("{name}-2"))).unwrap();
        for (a, b) in first.iter().zip(&second) {
            assert_eq!(
                std::fs::read(a).unwrap(),
                std::fs::read(b).unwrap(),
                "{} and {} differ",
                a.display(),
                b.display()
            );
        }
    };
    draw_twice(&figure_2(), &summary, "figure-2");
    draw_twice(&learning_curves(5), &curves, "curves");
}

#[test]
fn heat_map_is_a_png_of_the_stated_size() {
    let dir = tempfile::tempdir().unwrap();
    let mu: Vec<f64> = (0..25).map(|s| 0.05 + 0.9 * ((s * 7) % 25) as f64 / 24.0).collect();
    let labels = HeatMapLabels {
        title: "Learned μ(s), VDBE-Softmax".into(),
        value: "μ(s)".into(),
        rows: "row".into(),
        cols: "column".into(),
    };
    let stem = dir.path().join("mu");
    let files = heatmap(&mu, 5, 5, &labels, &stem).unwrap();
    assert_eq!(png_size(&files[0]), HEATMAP_SIZE);
    let svg = std::fs::read_to_string(&files[1]).unwrap();
    assert!(svg.contains("Learned μ(s)") && svg.contains("0.0500"));

    let again = heatmap(&mu, 5, 5, &labels, &dir.path().join("mu-again")).unwrap();
    assert_eq!(std::fs::read(&files[0]).unwrap(), std::fs::read(&again[0]).unwrap());
    assert!(matches!(heatmap(&mu, 5, 4, &labels, &stem), Err(PlotError::Shape { len: 25, rows: 5, cols: 4 })));
}

#[test]
fn a_missing_column_names_the_column_and_the_file() {
    let dir = results();
    let results = dir.path().join("crawler");
    let summary = ResultsTable::summary(&results).unwrap();
    let error = LineFigure::new("lambda", "right_goal_rate").draw(&summary, &dir.path().join("x")).unwrap_err();
    let message = error.to_string();
    assert!(message.contains("right_goal_rate") && message.contains("summary.csv"), "{message}");
    assert!(
        matches!(error, PlotError::Results(ResultsError::MissingColumn { ref column, .. }) if column == "right_goal_rate")
    );

    let curves = ResultsTable::curves(&results).unwrap();
    let error = learning_curves(5).panels("epsilon0").draw(&curves, &dir.path().join("y")).unwrap_err();
    let message = error.to_string();
    assert!(message.contains("epsilon0") && message.contains("curves.csv"), "{message}");

    let error = summary.number(0, "median").unwrap_err().to_string();
    assert!(error.contains("median") && error.contains("summary.csv"), "{error}");
}

#[test]
fn rows_sharing_an_x_name_the_columns_that_differ() {
    let dir = results();
    let curves = ResultsTable::curves(dir.path().join("crawler")).unwrap();
    // Without the λ filter, each (α, policy) line has three rows per bin.
    let figure = LineFigure::new("end", "mean").series("policy").panels("alpha");
    let error = figure.draw(&curves, &dir.path().join("z")).unwrap_err();
    assert!(matches!(&error, PlotError::Ambiguous { varying, count: 3, .. } if varying == &["lambda"]), "{error}");
    // A filter that matches nothing is reported as such.
    let error = figure.filter("lambda", "0.25").draw(&curves, &dir.path().join("z")).unwrap_err();
    assert!(matches!(error, PlotError::NoRows { .. }), "{error}");
}

#[test]
fn episodic_metrics_get_a_t_band_from_their_sem_column() {
    // The shape of an episodic summary: extra metric pairs after ci95_high.
    let summary = ResultsTable::parse(
        "summary.csv",
        "env,policy,control,alpha,lambda,gamma,runs,mean,sem,ci95_low,ci95_high,right_goal_rate,right_goal_rate_sem\n\
         mountain-car,softmax,fixed,0.1,0,1,5,-300,10,-327,-273,0.2,0.1\n\
         mountain-car,softmax,fixed,0.1,0.9,1,5,-200,10,-227,-173,0.6,NaN\n\
         mountain-car,mbe,fixed,0.1,0,1,5,-310,12,-343,-277,0.4,0.1\n\
         mountain-car,mbe,fixed,0.1,0.9,1,5,-210,9,-235,-185,0.8,0.05\n",
    )
    .unwrap();
    let dir = tempfile::tempdir().unwrap();
    let figure = LineFigure::new("lambda", "right_goal_rate")
        .series("policy")
        .title("Mountain car: right-goal rate")
        .y_label("episodes ending at the right goal (fraction)");
    let files = figure.draw(&summary, &dir.path().join("goal")).unwrap();
    assert_eq!(png_size(&files[0]), (PANEL_WIDTH, FIGURE_HEIGHT));
    let svg = std::fs::read_to_string(&files[1]).unwrap();
    assert!(svg.contains("Mountain car: right-goal rate") && svg.contains("softmax") && svg.contains("mbe"));
    // Band::Auto found right_goal_rate_sem: the band polygons are there.
    assert!(svg.contains("<polygon"));
}
