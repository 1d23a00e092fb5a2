//! The paper's two figures, redrawn from a `reproduce` results directory,
//! and the report that checks its claims.
//!
//! A reproduction directory holds `rec/` (the paper's experiment),
//! `fixed-<policy>/` (the same task under fixed parameters, beyond the paper),
//! and gets `figures/` and `report.md`. Everything here reads only those
//! files, so `rec-lambda plot DIR` redraws the same bytes at any time.

use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};

use rec_lambda::experiment::PolicyKind;
use rec_lambda::policy::ParameterScale;
use rec_lambda_sweep::schema::{END, MEAN, RUNS, SEM};

use crate::claims::{self, Claim, Point, Verdict, compare};
use crate::manifest::{Manifest, ManifestError, RunTiming};
use crate::plot::{Band, HeatMapLabels, LineFigure, PlotError, Runs, heatmap};
use crate::results::{ResultsError, ResultsTable, same_value};
use rec_lambda_sweep::output::{STATES_FILE, SUMMARY_FILE};

/// Which of the paper's figures.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Paper {
    /// Figure 2: the crawling robot, REC-local.
    Figure2,
    /// Figure 3: the two-goal mountain car, REC-global.
    Figure3,
}

impl Paper {
    /// The results subdirectory name: `fig2` or `fig3`.
    pub fn name(self) -> &'static str {
        match self {
            Paper::Figure2 => "fig2",
            Paper::Figure3 => "fig3",
        }
    }

    /// The experiment name in `rec/manifest.json`, by which `plot` recognises a directory.
    pub fn experiment_name(self) -> &'static str {
        match self {
            Paper::Figure2 => "crawler",
            Paper::Figure3 => "mountain-car-two-goals",
        }
    }

    /// The figure named `fig2` or `fig3`.
    pub fn from_name(name: &str) -> Option<Paper> {
        [Paper::Figure2, Paper::Figure3].into_iter().find(|p| p.name() == name)
    }

    fn title(self) -> &'static str {
        match self {
            Paper::Figure2 => "Crawling robot (Figure 2)",
            Paper::Figure3 => "Two-goal mountain car (Figure 3)",
        }
    }

    /// The task, at the start of a figure title.
    fn task(self) -> &'static str {
        match self {
            Paper::Figure2 => "Crawling robot",
            Paper::Figure3 => "Two-goal car",
        }
    }

    /// What `mean` is, as a y axis label.
    fn mean_label(self) -> &'static str {
        match self {
            Paper::Figure2 => "average reward per step",
            Paper::Figure3 => "mean return per episode",
        }
    }

    /// What a run's length and the curves' `end` count.
    fn unit(self) -> &'static str {
        match self {
            Paper::Figure2 => "step",
            Paper::Figure3 => "episode",
        }
    }
}

/// `n` `unit`s: `1 episode`, `500 episodes`.
fn count(n: f64, unit: &str) -> String {
    if n == 1.0 { format!("1 {unit}") } else { format!("{n} {unit}s") }
}

/// The line under a figure's title: the settings all its lines share (α
/// and γ where they have one value), `length` (the run length or the bin
/// width), the runs, and what the bands are.
fn setup_line(table: &ResultsTable, length: &str, runs: u64) -> Result<String, ResultsError> {
    let mut parts = Vec::new();
    for (column, symbol) in [("alpha", "α"), ("gamma", "γ")] {
        if let [value] = table.distinct(column)?.as_slice() {
            parts.push(format!("{symbol} = {value}"));
        }
    }
    parts.extend([length.to_string(), format!("{runs} runs")]);
    Ok(format!("{}; bands: 95% confidence intervals over runs", parts.join(", ")))
}

/// The run length, `5000 steps per run`, and the curves' bin width, `bins
/// of 100 steps`, from `curves.csv`.
fn lengths(curves: &ResultsTable, paper: Paper) -> Result<(String, String), ResultsError> {
    let (mut last, mut first) = (0.0_f64, f64::INFINITY);
    for row in 0..curves.len() {
        let end = curves.number(row, END)?;
        last = last.max(end);
        first = first.min(end);
    }
    Ok((format!("{} per run", count(last, paper.unit())), format!("bins of {}", count(first, paper.unit()))))
}

/// A problem reading results or drawing.
#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    /// Reading a results file.
    #[error(transparent)]
    Results(#[from] ResultsError),
    /// Drawing a figure.
    #[error(transparent)]
    Plot(#[from] PlotError),
    /// Reading `manifest.json` or `timing.json`.
    #[error(transparent)]
    Manifest(#[from] ManifestError),
    /// Reading a file other than a results table.
    #[error("cannot read {path}")]
    Read {
        /// The file.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// A reproduction directory without every result its report shows (a
    /// fixed-parameter sweep deleted, a summary missing settings): a
    /// report over part of the grid would read as the whole.
    #[error(
        "{dir} lacks results the report needs, so no report or figure was written (those there are left as they \
         were): {missing}. Make them with `{command} --out {parent}`, which runs what is missing and writes the \
         report again",
        dir = dir.display(),
        missing = missing.join("; "),
        parent = dir.parent().map_or_else(|| ".".into(), |p| p.display().to_string())
    )]
    Incomplete {
        /// The reproduction directory.
        dir: PathBuf,
        /// What is missing, one entry per results file.
        missing: Vec<String>,
        /// The command that made the directory (its `setup.json`).
        command: String,
    },
    /// Writing the report.
    #[error("cannot write {path}")]
    Io {
        /// The file.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
}

/// A drawn figure, for the report.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// The PNG, relative to the reproduction directory.
    pub png: String,
    /// What it shows.
    pub caption: String,
}

/// The fixed-parameter grid (value space: ε, τ or φ) of `policy`'s
/// beyond-the-paper sweep (our choice).
pub fn fixed_grid(policy: PolicyKind) -> &'static [f64] {
    match policy {
        PolicyKind::Egreedy | PolicyKind::Mbe => &[0.01, 0.05, 0.1, 0.2, 0.5],
        PolicyKind::Softmax => &[0.1, 1.0, 5.0, 10.0, 50.0],
        PolicyKind::VdbeSoftmax => &[0.01, 0.1, 1.0, 10.0, 100.0],
    }
}

/// The results directory of `policy`'s fixed-parameter sweep.
fn fixed_dir(dir: &Path, policy: PolicyKind) -> PathBuf {
    dir.join(format!("fixed-{}", policy.name()))
}

/// Figure 3's metrics against λ: the column, its axis label, and the name
/// in the figure's file.
const FIGURE3_METRICS: [(&str, &str, &str); 3] = [
    (MEAN, "mean return per episode", "return"),
    ("right_goal_rate", "fraction of episodes ending at the right goal", "right-goal"),
    ("left_goal_rate", "fraction of episodes ending at the left goal", "left-goal"),
];

/// The name in Figure 2's file of its one metric against λ.
const FIGURE2_METRIC: &str = "reward";

/// The names (in the figure files) of `paper`'s metrics drawn against λ.
fn metric_names(paper: Paper) -> Vec<&'static str> {
    match paper {
        Paper::Figure2 => vec![FIGURE2_METRIC],
        Paper::Figure3 => FIGURE3_METRICS.iter().map(|&(_, _, name)| name).collect(),
    }
}

/// The file stem of a metric against λ.
fn metric_stem(paper: Paper, name: &str) -> String {
    format!("{}-{name}-vs-lambda", paper.name())
}

/// The file stem of the learning curves at `lambda` (as the summary writes it).
fn curves_stem(paper: Paper, lambda: &str) -> String {
    format!("{}-curves-lambda-{lambda}", paper.name())
}

/// The file stem of `policy`'s fixed-parameter figure.
fn fixed_stem(paper: Paper, policy: PolicyKind) -> String {
    format!("{}-fixed-{}", paper.name(), policy.name())
}

/// The file stem of Figure 2's heat map of `metric` (`mu`, `epsilon`) for `policy`.
fn heat_map_stem(metric: &str, policy: PolicyKind) -> String {
    format!("fig2-{metric}-{}", policy.name())
}

/// The per-state maps drawn as heat maps.
const HEAT_MAP_METRICS: [&str; 2] = ["mu", "epsilon"];

/// Whether `file` (a name in `figures/`) is one that [`draw_figures`]
/// writes for `paper` under some results: a PNG or SVG under one of the
/// stems above. Only such files are removed as stale, so a file a user put
/// there is never touched.
fn is_figure_file(paper: Paper, file: &str) -> bool {
    let Some(stem) = file.strip_suffix(".png").or_else(|| file.strip_suffix(".svg")) else {
        return false;
    };
    let heat_maps = match paper {
        Paper::Figure2 => &HEAT_MAP_METRICS[..],
        Paper::Figure3 => &[],
    };
    metric_names(paper).iter().any(|name| stem == metric_stem(paper, name))
        || stem.strip_prefix(&curves_stem(paper, "")).is_some_and(|lambda| lambda.parse::<f64>().is_ok())
        || PolicyKind::ALL.into_iter().any(|policy| {
            stem == fixed_stem(paper, policy) || heat_maps.iter().any(|&m| stem == heat_map_stem(m, policy))
        })
}

/// Removes from `figures_dir` every figure file of `paper` (see
/// [`is_figure_file`]) not among `drawn`: after a redraw, a figure the new
/// report does not show (a heat map whose states are gone, curves at a λ no
/// longer swept) must not sit beside it as if it did.
fn remove_stale_figures(figures_dir: &Path, paper: Paper, drawn: &[PathBuf]) -> Result<(), ReportError> {
    let read_error = |source| ReportError::Read { path: figures_dir.into(), source };
    for entry in fs::read_dir(figures_dir).map_err(read_error)? {
        let entry = entry.map_err(read_error)?;
        let path = entry.path();
        // `file_type` does not follow links: a link is not a file we wrote.
        let is_file = entry.file_type().map_err(read_error)?.is_file();
        let ours = entry.file_name().to_str().is_some_and(|name| is_figure_file(paper, name));
        if is_file && ours && !drawn.contains(&path) {
            fs::remove_file(&path).map_err(|source| ReportError::Io { path: path.clone(), source })?;
        }
    }
    Ok(())
}

/// What the reproduction directory `dir` lacks for a full report, one entry
/// per results file: a fixed-parameter sweep (`fixed-<policy>/summary.csv`)
/// that is absent, or a summary without a row for some setting of the grid
/// it is part of. REC's grid is every policy at every α and λ of
/// `rec/summary.csv`; a fixed sweep's is every value of [`fixed_grid`] at
/// every α of REC and every λ of the fixed sweeps together.
///
/// # Errors
///
/// A summary that is there cannot be read, has no rows, or lacks the
/// `policy`, `alpha`, `lambda` or `value` column.
pub fn missing_results(dir: &Path) -> Result<Vec<String>, ResultsError> {
    let rec = ResultsTable::summary(dir.join("rec"))?;
    let alphas = rec.distinct("alpha")?;
    let mut missing = Vec::new();
    let mut fixed = Vec::new();
    for (policy, fixed_dir) in fixed_dirs(dir) {
        if fixed_dir.join(SUMMARY_FILE).exists() {
            fixed.push((policy, ResultsTable::summary(&fixed_dir)?));
        } else {
            missing.push(format!(
                "{}: the fixed-parameter sweep of {} is not there",
                fixed_dir.join(SUMMARY_FILE).display(),
                policy.name()
            ));
        }
    }
    let names: Vec<String> = PolicyKind::ALL.iter().map(|p| p.name().to_string()).collect();
    let rec_grid = [("policy", names), ("alpha", alphas.clone()), ("lambda", rec.distinct("lambda")?)];
    missing.extend(missing_rows(&rec, &rec_grid)?);
    let mut fixed_lambdas: Vec<String> = Vec::new();
    for (_, table) in &fixed {
        for lambda in table.distinct("lambda")? {
            if !fixed_lambdas.iter().any(|l| same_value(l, &lambda)) {
                fixed_lambdas.push(lambda);
            }
        }
    }
    for (policy, table) in &fixed {
        let values = fixed_grid(*policy).iter().map(f64::to_string).collect();
        let grid = [("alpha", alphas.clone()), ("lambda", fixed_lambdas.clone()), ("value", values)];
        missing.extend(missing_rows(table, &grid)?);
    }
    Ok(missing)
}

/// The settings of the product of `grid` (columns and their values) that
/// `table` has no row for, as one entry naming the file, how many of how
/// many, and the first; `None` when it has them all.
fn missing_rows(table: &ResultsTable, grid: &[(&str, Vec<String>)]) -> Result<Option<String>, ResultsError> {
    let mut settings: Vec<Vec<(&str, &str)>> = vec![Vec::new()];
    for (column, values) in grid {
        settings = settings
            .iter()
            .flat_map(|s| values.iter().map(move |v| [s.as_slice(), &[(*column, v.as_str())]].concat()))
            .collect();
    }
    let mut absent = Vec::new();
    for setting in &settings {
        let mut rows = table.clone();
        for (column, value) in setting {
            rows = rows.filter(column, value)?;
        }
        if rows.is_empty() {
            absent.push(setting);
        }
    }
    Ok(absent.first().map(|first| {
        let first: Vec<String> = first.iter().map(|(c, v)| format!("{c} = {v}")).collect();
        format!(
            "{} has no row for {} of its {} settings (the first: {})",
            table.path().display(),
            absent.len(),
            settings.len(),
            first.join(", ")
        )
    }))
}

/// Draws every figure of `paper` from `dir` into `dir/figures/` (a fixed
/// sweep that is not there is not drawn: [`write_report`] checks first that
/// all are), and removes the figure files of `paper` it did not draw this
/// time, so none from earlier results is left beside the new ones. Only
/// PNG and SVG files under the names this function writes are removed.
///
/// # Errors
///
/// A results file of `dir` is missing, unreadable or lacks a column or
/// number a figure needs ([`ReportError::Results`]); a figure cannot be drawn
/// or written ([`ReportError::Plot`]); `dir/figures/` cannot be listed
/// ([`ReportError::Read`]) or a stale figure removed ([`ReportError::Io`]).
pub fn draw_figures(dir: &Path, paper: Paper) -> Result<Vec<Figure>, ReportError> {
    let rec = dir.join("rec");
    let summary = ResultsTable::summary(&rec)?;
    let curves = ResultsTable::curves(&rec)?;
    let runs = summary.number(0, RUNS)? as u64;
    let lambdas = summary.distinct("lambda")?;
    let figures_dir = dir.join("figures");
    let mut figures = Vec::new();
    let mut drawn = Vec::new();
    let mut draw = |figure: LineFigure, table: &ResultsTable, stem: &str, caption: String| -> Result<(), ReportError> {
        drawn.extend(figure.draw(table, &figures_dir.join(stem))?);
        figures.push(Figure { png: format!("figures/{stem}.png"), caption });
        Ok(())
    };
    let (first_lambda, last_lambda) = (lambdas[0].clone(), lambdas[lambdas.len() - 1].clone());
    let (run_length, bin_width) = lengths(&curves, paper)?;
    let setup = setup_line(&summary, &run_length, runs)?;
    let curve_setup = setup_line(&summary, &bin_width, runs)?;
    match paper {
        Paper::Figure2 => {
            let figure = LineFigure::new("lambda", MEAN)
                .series("policy")
                .panels("alpha")
                .title("Crawling robot, REC-local: average reward per step against λ")
                .subtitle(&setup)
                .x_label("λ (trace decay)")
                .y_label("average reward per step (encoder ticks)");
            draw(
                figure,
                &summary,
                &metric_stem(paper, FIGURE2_METRIC),
                "Figure 2: average reward per step against λ, one panel per α.".into(),
            )?;
            for lambda in [&first_lambda, &last_lambda] {
                let title = format!("Crawling robot, REC-local, λ = {lambda}: learning curves");
                let figure = LineFigure::new(END, MEAN)
                    .series("policy")
                    .panels("alpha")
                    .filter("lambda", lambda)
                    .band(Band::sem_of(MEAN, Runs::Count(runs)))
                    .title(&title)
                    .subtitle(&curve_setup)
                    .x_label("step")
                    .y_label("reward per step, bins of 100 steps");
                draw(figure, &curves, &curves_stem(paper, lambda), format!("Learning curves at λ = {lambda}."))?;
            }
        }
        Paper::Figure3 => {
            for (metric, label, stem) in FIGURE3_METRICS {
                let title = format!("Two-goal car, REC-global: {stem} against λ");
                let figure = LineFigure::new("lambda", metric)
                    .series("policy")
                    .title(&title)
                    .subtitle(&setup)
                    .x_label("λ (trace decay)")
                    .y_label(label);
                let caption = format!("Figure 3: {label} against λ, with 95% confidence bands.");
                draw(figure, &summary, &metric_stem(paper, stem), caption)?;
            }
            for lambda in [&first_lambda, &last_lambda] {
                let title = format!("Two-goal car, REC-global, λ = {lambda}: learning curves");
                let figure = LineFigure::new(END, MEAN)
                    .series("policy")
                    .filter("lambda", lambda)
                    .band(Band::sem_of(MEAN, Runs::Count(runs)))
                    .title(&title)
                    .subtitle(&curve_setup)
                    .x_label("episode")
                    .y_label("return per episode");
                draw(figure, &curves, &curves_stem(paper, lambda), format!("Learning curves at λ = {lambda}."))?;
            }
        }
    }
    for policy in PolicyKind::ALL {
        let fixed_dir = fixed_dir(dir, policy);
        if !fixed_dir.join(SUMMARY_FILE).exists() {
            continue;
        }
        let fixed = ResultsTable::summary(&fixed_dir)?;
        let fixed_runs = fixed.number(0, RUNS)? as u64;
        let (fixed_length, _) = lengths(&ResultsTable::curves(&fixed_dir)?, paper)?;
        let (name, symbol) = (policy.name(), policy.parameter_symbol());
        let title = format!("{}, {name}, fixed {symbol}", paper.task());
        let figure = LineFigure::new("lambda", MEAN)
            .series("value")
            .series_label(symbol)
            .title(&title)
            .subtitle(&setup_line(&fixed, &fixed_length, fixed_runs)?)
            .x_label("λ (trace decay)")
            .y_label(paper.mean_label());
        let figure = match paper {
            Paper::Figure2 => figure.panels("alpha"),
            Paper::Figure3 => figure,
        };
        let caption = format!("Beyond the paper: {name} with a fixed {symbol}, one line per value.");
        draw(figure, &fixed, &fixed_stem(paper, policy), caption)?;
    }
    match paper {
        Paper::Figure2 => figures.extend(draw_heat_maps(dir, &summary, &last_lambda, &mut drawn)?),
        Paper::Figure3 => {}
    }
    remove_stale_figures(&figures_dir, paper, &drawn)?;
    Ok(figures)
}

/// μ(s) of every policy and VDBE's ε(s) on the robot's 5 × 5 grid, at α = 1
/// and the largest λ; the files written are added to `drawn`.
fn draw_heat_maps(
    dir: &Path,
    summary: &ResultsTable,
    lambda: &str,
    drawn: &mut Vec<PathBuf>,
) -> Result<Vec<Figure>, ReportError> {
    let states = ResultsTable::read(dir.join("rec").join(STATES_FILE))?;
    let alpha = summary.distinct("alpha")?.last().cloned().unwrap_or_default();
    let mut figures = Vec::new();
    for policy in PolicyKind::ALL {
        let name = policy.name();
        let rows = states.filter("policy", name)?.filter("alpha", &alpha)?.filter("lambda", lambda)?;
        if rows.len() != 25 {
            continue;
        }
        // REC-local's μ(s) is in θ space: the parameter or its log.
        let mu = match policy.scale() {
            ParameterScale::Linear => format!("μ(s) of {}", policy.parameter_symbol()),
            ParameterScale::Log => format!("μ(s) of log {}", policy.parameter_symbol()),
        };
        // VDBE-Softmax also learns ε(s).
        let maps = match policy {
            PolicyKind::VdbeSoftmax => vec![(HEAT_MAP_METRICS[0], mu.as_str()), (HEAT_MAP_METRICS[1], "VDBE's ε(s)")],
            PolicyKind::Egreedy | PolicyKind::Softmax | PolicyKind::Mbe => vec![(HEAT_MAP_METRICS[0], mu.as_str())],
        };
        for (metric, label) in maps {
            let values: Vec<f64> = (0..25).map(|r| rows.number(r, metric)).collect::<Result<_, _>>()?;
            let labels = HeatMapLabels {
                title: format!("{name}: {label} (α = {alpha}, λ = {lambda})"),
                value: format!("{label}, mean over runs at the end"),
                rows: "row (elbow joint; UP decreases)".into(),
                cols: "column (arm joint; LEFT decreases)".into(),
            };
            let stem = heat_map_stem(metric, policy);
            drawn.extend(heatmap(&values, 5, 5, &labels, &dir.join("figures").join(&stem))?);
            figures
                .push(Figure { png: format!("figures/{stem}.png"), caption: format!("Heat map: {label} of {name}.") });
        }
    }
    Ok(figures)
}

/// A fixed value of a policy's grid and its result at one (α, λ).
#[derive(Debug, Clone, PartialEq)]
pub struct FixedValue {
    /// The value, as written in the `value` column.
    pub value: String,
    /// Its mean and standard error over runs.
    pub point: Point,
}

/// REC against one policy's fixed grid at one (α, λ): the best, the median
/// and the worst fixed value by mean.
#[derive(Debug, Clone, PartialEq)]
pub struct FixedComparison {
    /// The policy.
    pub policy: PolicyKind,
    /// α, as written in the summaries.
    pub alpha: String,
    /// λ, as written in the summaries.
    pub lambda: String,
    /// REC's result there.
    pub rec: Point,
    /// The highest mean of the grid (the first of tied maxima): the best
    /// value chosen in hindsight.
    pub best: FixedValue,
    /// The middle value when the grid is ranked by mean (the lower of the
    /// two middle ones for an even grid; stable for ties).
    pub median: FixedValue,
    /// The lowest mean of the grid (the first of tied minima).
    pub worst: FixedValue,
}

/// REC (`rec`, a REC summary) against each policy's fixed-parameter sweep
/// (`fixed`: the policy and its results directory; a directory without
/// `summary.csv` is skipped), at every (α, λ) both have, in the order of
/// `fixed`, then α, then λ as the fixed summary lists them.
///
/// # Errors
///
/// A fixed summary cannot be read, or a summary lacks the `policy`, `alpha`,
/// `lambda`, `value`, `mean` or `sem` column or a number there.
pub fn fixed_comparisons(
    rec: &ResultsTable,
    fixed: &[(PolicyKind, PathBuf)],
) -> Result<Vec<FixedComparison>, ResultsError> {
    let mut comparisons = Vec::new();
    for (policy, fixed_dir) in fixed {
        let policy = *policy;
        if !fixed_dir.join(SUMMARY_FILE).exists() {
            continue;
        }
        let fixed = ResultsTable::summary(fixed_dir)?;
        let name = policy.name();
        for alpha in fixed.distinct("alpha")? {
            for lambda in fixed.distinct("lambda")? {
                let here = fixed.filter("alpha", &alpha)?.filter("lambda", &lambda)?;
                let rec_row = rec.filter("policy", name)?.filter("alpha", &alpha)?.filter("lambda", &lambda)?;
                if here.is_empty() || rec_row.is_empty() {
                    continue;
                }
                let point = |t: &ResultsTable, r: usize| -> Result<Point, ResultsError> {
                    Ok(Point { mean: t.number(r, MEAN)?, sem: t.number(r, SEM)? })
                };
                let value = |r: usize| -> Result<FixedValue, ResultsError> {
                    Ok(FixedValue { value: here.text(r, "value")?.to_string(), point: point(&here, r)? })
                };
                let means: Vec<f64> = (0..here.len()).map(|r| here.number(r, MEAN)).collect::<Result<_, _>>()?;
                let (mut best, mut worst) = (0, 0);
                for r in 1..here.len() {
                    if means[r] > means[best] {
                        best = r;
                    }
                    if means[r] < means[worst] {
                        worst = r;
                    }
                }
                let mut ranked: Vec<usize> = (0..here.len()).collect();
                ranked.sort_by(|&a, &b| means[a].total_cmp(&means[b]));
                let median = ranked[(ranked.len() - 1) / 2];
                comparisons.push(FixedComparison {
                    policy,
                    alpha: alpha.clone(),
                    lambda: lambda.clone(),
                    rec: point(&rec_row, 0)?,
                    best: value(best)?,
                    median: value(median)?,
                    worst: value(worst)?,
                });
            }
        }
    }
    Ok(comparisons)
}

/// The fixed-parameter directories of a reproduction directory, one per policy.
fn fixed_dirs(dir: &Path) -> Vec<(PolicyKind, PathBuf)> {
    PolicyKind::ALL.into_iter().map(|p| (p, fixed_dir(dir, p))).collect()
}

/// REC against the best fixed value chosen in hindsight, and against the
/// median and the worst value of the grid, per policy, α and λ of the fixed
/// grid: table rows and a summary.
fn rec_versus_fixed(dir: &Path, rec: &ResultsTable) -> Result<(Vec<String>, String), ResultsError> {
    let mut rows = Vec::new();
    // Wins, losses and ties against the best, the median and the worst.
    let mut counts = [(0, 0, 0); 3];
    for c in fixed_comparisons(rec, &fixed_dirs(dir))? {
        let mut cells = Vec::new();
        for (pick, count) in [&c.best, &c.median, &c.worst].into_iter().zip(counts.iter_mut()) {
            let d = compare(c.rec, pick.point);
            match d.verdict() {
                Verdict::Agrees => count.0 += 1,
                Verdict::Disagrees => count.1 += 1,
                Verdict::NotResolved => count.2 += 1,
            }
            cells.push(format!("{} = {}: {} | {:.1}", c.policy.parameter_symbol(), pick.value, pick.point, d.z()));
        }
        let outcome = match compare(c.rec, c.best.point).verdict() {
            Verdict::Agrees => "REC better",
            Verdict::Disagrees => "fixed better",
            Verdict::NotResolved => "no significant difference",
        };
        rows.push(format!(
            "| {} | {} | {} | {} | {} | {outcome} |",
            c.policy.name(),
            c.alpha,
            c.lambda,
            c.rec,
            cells.join(" | ")
        ));
    }
    let [(wins, losses, ties), median, worst] = counts;
    let total = wins + losses + ties;
    let summary = format!(
        "Of {total} (policy, α, λ) settings, REC beats the best fixed value chosen in hindsight in {wins}, \
         loses in {losses}, and is within noise in {ties} (z-test, 5%). The best fixed value is picked \
         after seeing the results, which favours it; REC needs no tuning. The fair comparison for a method that \
         removes tuning is an untuned choice: REC beats the median value of the grid in {} of {total} settings \
         (loses to it in {}, within noise in {}) and the worst value in {} (loses in {}, within noise in {}).",
        median.0, median.1, median.2, worst.0, worst.1, worst.2
    );
    Ok((rows, summary))
}

/// Checks the claims of `paper` on the results in `dir`.
///
/// # Errors
///
/// A summary of `dir` is missing or unreadable, or lacks a column or number
/// a claim needs (see [`claims`]).
pub fn check_claims(dir: &Path, paper: Paper) -> Result<Vec<Claim>, ResultsError> {
    let fixed: Vec<PathBuf> = fixed_dirs(dir).into_iter().map(|(_, d)| d).collect();
    check_claims_in(&dir.join("rec"), &fixed, paper)
}

/// Checks the claims of `paper` on the REC results in `rec` and the
/// fixed-parameter results in `fixed` (directories without `summary.csv`
/// are skipped; only Figure 2's robustness claim reads them): the checks of
/// [`check_claims`], on results anywhere.
///
/// # Errors
///
/// As [`check_claims`].
pub fn check_claims_in(rec: &Path, fixed: &[PathBuf], paper: Paper) -> Result<Vec<Claim>, ResultsError> {
    let rec = ResultsTable::summary(rec)?;
    match paper {
        Paper::Figure2 => {
            let mut all = claims::figure2(&rec)?;
            let fixed: Vec<ResultsTable> = fixed
                .iter()
                .filter(|d| d.join(SUMMARY_FILE).exists())
                .map(ResultsTable::summary)
                .collect::<Result<_, _>>()?;
            all.push(claims::robustness(&rec, &fixed)?);
            Ok(all)
        }
        Paper::Figure3 => claims::figure3(&rec),
    }
}

/// What `report.md` says about how the results were made; kept in
/// `setup.json` so that `plot` can write the same report again.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Setup {
    /// Which figure.
    pub figure: String,
    /// The command that made the directory.
    pub command: String,
    /// The REC experiment file as run, with its comments (which mark the
    /// paper's settings and ours).
    pub experiment_toml: String,
    /// Settings changed from the file (e.g. the quick profile), as `key = value`.
    pub overrides: Vec<String>,
    /// How the fixed-parameter sweeps differ from the REC experiment.
    pub fixed_note: String,
}

/// Draws the figures, checks the claims and writes `dir/report.md`, once
/// [`missing_results`] finds every result the report shows.
///
/// # Errors
///
/// [`ReportError::Incomplete`]: some results are missing (nothing is
/// written then); as [`draw_figures`] and [`check_claims`]; `dir/rec/manifest.json`, or
/// the run's timing (`timing.json`, in older directories the manifest),
/// cannot be read or lacks a field the report states
/// ([`ReportError::Manifest`]); `dir/report.md` cannot be written
/// ([`ReportError::Io`]).
pub fn write_report(dir: &Path, paper: Paper, setup: &Setup) -> Result<PathBuf, ReportError> {
    // Refused rather than written with the gap flagged: a partial report
    // would replace the last complete one (and its figures) with less,
    // and be read, once copied elsewhere, as covering the whole grid;
    // refusing leaves the last report and its figures as they were.
    let missing = missing_results(dir)?;
    if !missing.is_empty() {
        return Err(ReportError::Incomplete { dir: dir.into(), missing, command: setup.command.clone() });
    }
    let figures = draw_figures(dir, paper)?;
    let claims = check_claims(dir, paper)?;
    let rec = ResultsTable::summary(dir.join("rec"))?;
    let manifest = Manifest::read(&dir.join("rec"))?;
    let timing = RunTiming::read(&dir.join("rec"))?;

    let mut md = String::new();
    let _ = writeln!(md, "# Reproduction report: {}\n", paper.title());
    let _ = writeln!(
        md,
        "Tokic, Schwenker & Palm, *Meta-Learning of Exploration and Exploitation Parameters with Replacing \
         Eligibility Traces*. Made by `{}` (rec-lambda {}), seed {}, {} runs per cell; the REC experiment \
         took {:.1} s on {} threads ({:.1} M agent steps/s).\n",
        setup.command,
        manifest.crate_version,
        manifest.seed,
        manifest.runs,
        timing.wall_time_seconds,
        timing.threads,
        timing.agent_steps_per_second / 1e6,
    );
    let _ = writeln!(md, "## Verdicts\n");
    let _ = writeln!(md, "| claim (MODEL.md §6) | verdict |\n|---|---|");
    for c in &claims {
        let _ = writeln!(md, "| {} | **{}** |", c.statement, c.verdict);
    }
    let _ = writeln!(md, "\n## Setup\n");
    let _ = writeln!(
        md,
        "The experiment file as run; its comments mark the paper's settings and ours (docs/MODEL.md). \
         Settings not in the file take the defaults of `rec-lambda keys`, also marked paper or ours.\n"
    );
    let _ = writeln!(md, "```toml\n{}```\n", setup.experiment_toml);
    if !setup.overrides.is_empty() {
        let _ = writeln!(md, "Changed for this run: `{}`.\n", setup.overrides.join("`, `"));
    }
    let _ = writeln!(md, "{}\n", setup.fixed_note);
    let _ = writeln!(md, "## Figures\n");
    for f in &figures {
        let _ = writeln!(md, "![{}]({})\n\n*{}*\n", f.caption, f.png, f.caption);
    }
    let _ = writeln!(md, "## Numbers\n");
    let _ = writeln!(md, "{}", numbers_table(&rec, paper)?);
    let _ = writeln!(md, "## Claims\n");
    for c in &claims {
        let _ = writeln!(md, "### {}\n\n*Test:* {}\n", c.statement, c.criterion);
        for e in &c.evidence {
            let _ = writeln!(md, "- {e}");
        }
        let _ = writeln!(md, "\n**Verdict: {}.**\n", c.verdict);
    }
    let (rows, summary) = rec_versus_fixed(dir, &rec)?;
    if !rows.is_empty() {
        let _ = writeln!(md, "## Beyond the paper: REC against the best fixed parameter\n\n{summary}\n");
        let _ = writeln!(
            md,
            "| policy | α | λ | REC | best fixed: its result | z | median fixed | z | worst fixed | z | outcome against the best |\n\
             |---|---|---|---|---|---|---|---|---|---|---|"
        );
        for r in rows {
            let _ = writeln!(md, "{r}");
        }
        md.push('\n');
    }
    let path = dir.join("report.md");
    fs::write(&path, md).map_err(|source| ReportError::Io { path: path.clone(), source })?;
    Ok(path)
}

/// Mean ± standard error per policy (rows) and λ (columns), one table per α.
fn numbers_table(rec: &ResultsTable, paper: Paper) -> Result<String, ResultsError> {
    let metrics: &[(&str, &str)] = match paper {
        Paper::Figure2 => &[(MEAN, "average reward per step")],
        Paper::Figure3 => &[
            (MEAN, "mean return per episode"),
            ("right_goal_rate", "right-goal rate"),
            ("left_goal_rate", "left-goal rate"),
            ("timeout_rate", "step-limit rate"),
        ],
    };
    let lambdas = rec.distinct("lambda")?;
    let mut md = String::new();
    for (metric, label) in metrics {
        let sweep = claims::Sweep::from_summary(rec, metric)?;
        for alpha in rec.distinct("alpha")? {
            let _ = writeln!(md, "**{label}, α = {alpha}** (mean ± standard error over runs)\n");
            let _ = writeln!(
                md,
                "| policy | {} |",
                lambdas.iter().map(|l| format!("λ = {l}")).collect::<Vec<_>>().join(" | ")
            );
            let _ = writeln!(md, "|---|{}", "---|".repeat(lambdas.len()));
            for &policy in &sweep.policies {
                let cells: Vec<String> = lambdas
                    .iter()
                    .map(|l| {
                        l.parse::<f64>()
                            .ok()
                            .and_then(|l| sweep.at(policy, &alpha, l))
                            .map_or("–".into(), |p| p.to_string())
                    })
                    .collect();
                let _ = writeln!(md, "| {} | {} |", policy.name(), cells.join(" | "));
            }
            md.push('\n');
        }
    }
    Ok(md)
}
