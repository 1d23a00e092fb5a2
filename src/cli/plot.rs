//! `rec-lambda plot`: redraws the figures (and report) of a results
//! directory, one written by `reproduce` or by `run`.

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use clap::Args;

use rec_lambda_report::labels::column_label;
use rec_lambda_report::manifest::Manifest;
use rec_lambda_report::paper::{self, Paper, Setup};
use rec_lambda_report::plot::LineFigure;
use rec_lambda_report::results::ResultsTable;
use rec_lambda_sweep::output::SUMMARY_FILE;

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
    // The figures are written into the directory.
    rec_lambda_sweep::driver::check_out(&args.dir)?;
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
    if !args.dir.join(SUMMARY_FILE).exists() {
        bail!(
            "{dir} is not a results directory: it has neither summary.csv (written by `rec-lambda run`; a shard's \
             directory has none until `rec-lambda merge`) nor setup.json (written by `rec-lambda reproduce`)"
        );
    }
    let summary = ResultsTable::summary(&args.dir)?;
    let name = Manifest::read(&args.dir)?.name;
    let runs = summary.number(0, "runs")?;
    let (metric, x) = (column_label(&args.metric, &summary), column_label(&args.x, &summary));
    let mut figure = LineFigure::new(&args.x, &args.metric)
        .series(&args.series)
        .title(&format!("{name}: {metric}"))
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
