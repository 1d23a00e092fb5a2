//! `rec-lambda reproduce` and `rec-lambda plot`: the paper's figures and a
//! claim-by-claim report, from the shipped experiment files.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, Result, bail};
use clap::{Args, ValueEnum};

use rec_lambda::experiment::PolicyKind;
use rec_lambda_report::labels::column_label;
use rec_lambda_report::paper::{self, Paper, Setup};
use rec_lambda_report::plot::LineFigure;
use rec_lambda_report::results::ResultsTable;
use rec_lambda_sweep::config::{Experiment, Override};

use super::run::{MAX_INTEGER, Options, execute, thread_count};

/// The shipped experiment files, compiled in so `reproduce` works from any directory.
const FIG2_TOML: &str = include_str!("../../experiments/crawler.toml");
const FIG3_TOML: &str = include_str!("../../experiments/mountain-car-two-goals.toml");

#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
enum Which {
    /// Figure 2: the crawling robot under REC-local.
    Fig2,
    /// Figure 3: the two-goal mountain car under REC-global.
    Fig3,
    /// Both.
    All,
    /// Every claim of both again under one-at-a-time changes of the choices the paper left open.
    Sensitivity,
    /// Beyond the paper: REC learns λ and α too, against fixed grids (docs/MODEL.md §7).
    Meta,
}

#[derive(Args)]
pub struct ReproduceArgs {
    /// Which figure.
    #[arg(value_enum)]
    which: Which,
    /// A small profile (few runs, a coarse λ grid) through the same code path: seconds, not minutes.
    #[arg(long)]
    quick: bool,
    /// Base directory: results go to <OUT>/fig2 and <OUT>/fig3 (sensitivity: <OUT>/sensitivity; meta: <OUT>/meta).
    #[arg(long, default_value = "results")]
    out: PathBuf,
    /// Worker threads [default: all cores].
    #[arg(long)]
    threads: Option<usize>,
    /// Experiment seed, 0 to 9223372036854775807 (overrides run.seed of every experiment).
    #[arg(long, value_parser = clap::value_parser!(u64).range(..=MAX_INTEGER))]
    seed: Option<u64>,
}

/// Runs the chosen figures' experiments, then draws and reports.
pub fn reproduce(args: &ReproduceArgs) -> Result<()> {
    let threads = thread_count(args.threads)?;
    let figures: &[Paper] = match args.which {
        Which::Fig2 => &[Paper::Figure2],
        Which::Fig3 => &[Paper::Figure3],
        Which::All => &[Paper::Figure2, Paper::Figure3],
        Which::Sensitivity => return super::sensitivity::reproduce(&args.out, args.quick, args.seed, threads),
        Which::Meta => return super::meta::reproduce(&args.out, args.quick, args.seed, threads),
    };
    for &figure in figures {
        let start = Instant::now();
        let dir = args.out.join(figure.name());
        let setup = run_figure(figure, &dir, args, threads)?;
        let report = paper::write_report(&dir, figure, &setup)?;
        std::fs::write(dir.join("setup.json"), serde_json::to_string_pretty(&setup)? + "\n")
            .with_context(|| format!("cannot write {}", dir.join("setup.json").display()))?;
        println!("{}: done in {:.1} s -> {}", figure.name(), start.elapsed().as_secs_f64(), report.display());
    }
    Ok(())
}

/// The settings `--quick` changes, per figure.
fn quick_overrides(figure: Paper) -> &'static [&'static str] {
    match figure {
        Paper::Figure2 => &["run.runs=20", "agent.lambda=[0, 0.5, 1]"],
        Paper::Figure3 => &["run.runs=10", "run.episodes=100", "agent.lambda=[0, 0.4, 1]"],
    }
}

/// The shipped experiment file of `figure`.
pub(super) fn figure_toml(figure: Paper) -> &'static str {
    match figure {
        Paper::Figure2 => FIG2_TOML,
        Paper::Figure3 => FIG3_TOML,
    }
}

fn run_figure(figure: Paper, dir: &Path, args: &ReproduceArgs, threads: usize) -> Result<Setup> {
    let text = figure_toml(figure);
    let mut changes: Vec<String> = Vec::new();
    if args.quick {
        changes.extend(quick_overrides(figure).iter().map(|s| s.to_string()));
    }
    if let Some(seed) = args.seed {
        changes.push(format!("run.seed={seed}"));
    }
    let rec = run_rec(figure, &dir.join("rec"), &changes, threads)?;
    // As many runs as the REC experiment, at most 50 on the car.
    let fixed_runs = match figure {
        Paper::Figure2 => rec.runs,
        Paper::Figure3 => rec.runs.min(50),
    };
    run_fixed(figure, dir, &changes, fixed_runs, threads)?;
    let mut command = format!("rec-lambda reproduce {}", figure.name());
    if args.quick {
        command += " --quick";
    }
    if let Some(seed) = args.seed {
        command += &format!(" --seed {seed}");
    }
    Ok(Setup {
        figure: figure.name().into(),
        command,
        experiment_toml: text.into(),
        overrides: changes,
        fixed_note: format!(
            "Beyond the paper, each policy also ran under fixed control (our choice of grid: ε ∈ {{{}}} for \
             egreedy and mbe, τ ∈ {{{}}} for softmax, φ ∈ {{{}}} for vdbe-softmax) at λ ∈ {{0, 0.5, 1}} with \
             {fixed_runs} runs per cell, otherwise as above.",
            join(paper::fixed_grid(PolicyKind::Egreedy)),
            join(paper::fixed_grid(PolicyKind::Softmax)),
            join(paper::fixed_grid(PolicyKind::VdbeSoftmax)),
        ),
    })
}

/// How `reproduce` treats an output directory: it resumes an interrupted
/// reproduction of the same profile and replaces another profile's results.
pub(super) const RESUME: Options = Options { shard: None, force: true };

/// Runs `figure`'s shipped experiment file with `changes` into `out`.
pub(super) fn run_rec(figure: Paper, out: &Path, changes: &[String], threads: usize) -> Result<Experiment> {
    let rec = experiment(figure_toml(figure), changes)?;
    execute(&rec, out, threads, RESUME)?;
    Ok(rec)
}

/// Beyond the paper: each policy of `figure` under fixed parameters, on a
/// coarse λ grid, into `dir/fixed-<policy>`, with `changes` and `fixed_runs`
/// runs per cell.
pub(super) fn run_fixed(figure: Paper, dir: &Path, changes: &[String], fixed_runs: u64, threads: usize) -> Result<()> {
    let text = figure_toml(figure);
    for policy in PolicyKind::ALL {
        let name = policy.name();
        let values: Vec<String> = paper::fixed_grid(policy).iter().map(f64::to_string).collect();
        let mut fixed_changes = changes.to_vec();
        fixed_changes.extend([
            format!("exploration.policy={name}"),
            "exploration.control=fixed".into(),
            format!("exploration.value=[{}]", values.join(", ")),
            "agent.lambda=[0, 0.5, 1]".into(),
            format!("run.runs={fixed_runs}"),
        ]);
        let fixed = experiment(text, &fixed_changes)?;
        execute(&fixed, &dir.join(format!("fixed-{name}")), threads, RESUME)?;
    }
    Ok(())
}

fn join(values: &[f64]) -> String {
    values.iter().map(f64::to_string).collect::<Vec<_>>().join(", ")
}

/// Experiment `text` with `changes` (`key=value`, as `--set`) applied.
pub(super) fn experiment(text: &str, changes: &[String]) -> Result<Experiment> {
    let overrides = changes.iter().map(|c| Override::parse(c)).collect::<Result<Vec<_>, _>>()?;
    Ok(Experiment::from_toml(text, &overrides)?)
}

#[derive(Args)]
pub struct PlotArgs {
    /// A results directory: one written by `reproduce` (figures and report are redrawn), or by `run`.
    dir: PathBuf,
    /// For a `run` directory: the metric on the y axis.
    #[arg(long, default_value = "mean")]
    metric: String,
    /// For a `run` directory: the x axis column.
    #[arg(long, default_value = "lambda")]
    x: String,
    /// For a `run` directory: one line per value of this column.
    #[arg(long, default_value = "policy")]
    series: String,
    /// For a `run` directory: one panel per value of this column.
    #[arg(long, default_value = "alpha")]
    panels: String,
    /// For a `run` directory: keep only rows with column = value (repeatable).
    #[arg(long = "filter", value_name = "COLUMN=VALUE")]
    filters: Vec<String>,
}

/// Redraws figures (and the report) from a results directory.
pub fn plot(args: &PlotArgs) -> Result<()> {
    let setup_file = args.dir.join("setup.json");
    if setup_file.exists() {
        let text = std::fs::read_to_string(&setup_file)?;
        let setup: Setup = serde_json::from_str(&text).with_context(|| format!("{}", setup_file.display()))?;
        let figure = Paper::from_name(&setup.figure)
            .with_context(|| format!("{}: unknown figure {:?}", setup_file.display(), setup.figure))?;
        let report = paper::write_report(&args.dir, figure, &setup)?;
        println!("redrew {} -> {}", args.dir.join("figures").display(), report.display());
        return Ok(());
    }
    let dir = args.dir.display();
    if !args.dir.is_dir() {
        bail!("{dir} is not a directory: give a results directory written by `rec-lambda run` or `reproduce`");
    }
    if !args.dir.join("summary.csv").exists() {
        bail!(
            "{dir} is not a results directory: it has neither summary.csv (written by `rec-lambda run`; a shard's \
             directory has none until `rec-lambda merge`) nor setup.json (written by `rec-lambda reproduce`)"
        );
    }
    let summary = ResultsTable::summary(&args.dir)?;
    let runs = summary.number(0, "runs")?;
    let (metric, x) = (column_label(&args.metric, &summary), column_label(&args.x, &summary));
    let mut figure = LineFigure::new(&args.x, &args.metric)
        .series(&args.series)
        .title(&format!("{}: {metric}", experiment_name(&args.dir)))
        .subtitle(&format!("against {x}, {runs} runs; bands: 95% confidence intervals over runs"))
        .x_label(&x)
        .y_label(&metric);
    if summary.distinct(&args.panels)?.len() > 1 {
        figure = figure.panels(&args.panels);
    }
    for filter in &args.filters {
        let (column, value) = filter.split_once('=').with_context(|| format!("--filter {filter}: use COLUMN=VALUE"))?;
        figure = figure.filter(column, value);
    }
    let stem = args.dir.join("figures").join(format!("{}-vs-{}", args.metric, args.x));
    let files = figure.draw(&summary, &stem)?;
    println!("drew {}", files.iter().map(|f| f.display().to_string()).collect::<Vec<_>>().join(", "));
    Ok(())
}

/// The experiment's name, from its `manifest.json`; the directory's name if
/// that cannot be read.
fn experiment_name(dir: &Path) -> String {
    std::fs::read_to_string(dir.join("manifest.json"))
        .ok()
        .and_then(|text| serde_json::from_str::<serde_json::Value>(&text).ok())
        .and_then(|manifest| manifest["name"].as_str().map(str::to_string))
        .unwrap_or_else(|| dir.file_name().map_or_else(String::new, |n| n.to_string_lossy().into_owned()))
}
