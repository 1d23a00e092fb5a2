//! The meta report's figures: learned against fixed (one line figure per
//! learnable parameter), μ over time, and the robot's per-state heat maps.

use std::fs;
use std::path::Path;

use rec_lambda::experiment::MetaParam;

use super::error::MetaError;
use super::goals::{grid, row_where};
use super::plan::{Compared, MetaTask, TaskSetup};
use crate::claims::Point;
use crate::plot::{Band, HeatMapLabels, LineFigure, heatmap};
use crate::results::ResultsTable;
use rec_lambda_sweep::output::STATES_FILE;

/// A figure of the report.
pub(super) struct Figure {
    /// The PNG, relative to the report.
    pub(super) png: String,
    /// What it shows.
    pub(super) caption: String,
}

/// Writes `rows` (header first) as CSV to `path`, and reads it back.
fn data_table(path: &Path, rows: &[Vec<String>]) -> Result<ResultsTable, MetaError> {
    let mut csv = csv::Writer::from_writer(Vec::new());
    for row in rows {
        csv.write_record(row).expect("writing to memory cannot fail");
    }
    let bytes = csv.into_inner().expect("writing to memory cannot fail");
    if let Some(parent) = path.parent() {
        fs::create_dir_all(parent).map_err(|source| MetaError::Write { path: parent.into(), source })?;
    }
    fs::write(path, bytes).map_err(|source| MetaError::Write { path: path.into(), source })?;
    Ok(ResultsTable::read(path)?)
}

fn num(x: f64) -> String {
    x.to_string()
}

/// REC against the fixed grid over the grid's values: the fixed line and
/// each variant's result as a flat line, with 95% bands, one panel per
/// (α, advantage).
pub(super) fn grid_figure(dir: &Path, task: &TaskSetup, learned: MetaParam) -> Result<Figure, MetaError> {
    let task_dir = dir.join(&task.name);
    let (rec_experiment, fixed_experiment) = learned.experiments();
    let rec = ResultsTable::summary(task_dir.join(rec_experiment.name()))?;
    let fixed = ResultsTable::summary(task_dir.join(fixed_experiment.name()))?;
    let (grid_column, control_column) = learned.columns();
    let x_name = if learned == MetaParam::Alpha { "log10_alpha" } else { "lambda" };
    let x_of = |v: f64| if learned == MetaParam::Alpha { v.log10() } else { v };
    let mut rows = vec![["panel", "series", x_name, "mean", "ci95_low", "ci95_high"].map(String::from).to_vec()];
    let alphas = if learned == MetaParam::Lambda { rec.distinct("alpha")? } else { vec![String::new()] };
    for alpha in &alphas {
        for advantage in rec.distinct("advantage")? {
            let panel = if alpha.is_empty() {
                format!("{advantage} advantage")
            } else {
                format!("α = {alpha}, {advantage} advantage")
            };
            let mut at = vec![("advantage", advantage.as_str())];
            if !alpha.is_empty() {
                at.push(("alpha", alpha.as_str()));
            }
            let grid = grid(&fixed, grid_column, &at)?;
            let band = |p: Point| [num(p.mean), num(p.mean - 1.96 * p.sem), num(p.mean + 1.96 * p.sem)];
            for g in &grid {
                let x: f64 = g.value.parse().unwrap_or(f64::NAN);
                let mut row = vec![panel.clone(), format!("fixed {}", learned.symbol()), num(x_of(x))];
                row.extend(band(g.point));
                rows.push(row);
            }
            for variant in rec.distinct(control_column)? {
                let mut here = at.clone();
                here.push((control_column, variant.as_str()));
                let p = row_where(&rec, &here)?;
                for g in &grid {
                    let x: f64 = g.value.parse().unwrap_or(f64::NAN);
                    let mut row = vec![panel.clone(), format!("{} by {variant}", learned.symbol()), num(x_of(x))];
                    row.extend(band(p));
                    rows.push(row);
                }
            }
        }
    }
    let stem = format!("meta-{}-{}", task.name, grid_column);
    let table = data_table(&dir.join("figures").join("data").join(format!("{stem}.csv")), &rows)?;
    let symbol = learned.symbol();
    let x_label =
        if learned == MetaParam::Alpha { "log₁₀ α (fixed grid)".to_string() } else { "λ (fixed grid)".into() };
    let y_label = if task.name == MetaTask::Crawler.name() { "average reward per step" } else { "return per episode" };
    LineFigure::new(x_name, "mean")
        .series("series")
        .series_label(&format!("{symbol} from"))
        .panels("panel")
        .band(Band::ci95())
        .title(&format!("{}: learned {symbol} against fixed {symbol}", task.title))
        .subtitle("learned: flat lines at their result; bands: 95% intervals over runs")
        .x_label(&x_label)
        .y_label(y_label)
        .draw(&table, &dir.join("figures").join(&stem))?;
    Ok(Figure {
        png: format!("figures/{stem}.png"),
        caption: format!(
            "{}: REC-learned {symbol} (flat lines) against the fixed {symbol} grid, with 95% bands.",
            task.title
        ),
    })
}

/// μ of the global and segment slots over time.
pub(super) fn mu_figure(dir: &Path, task: &TaskSetup, learned: MetaParam) -> Result<Option<Figure>, MetaError> {
    let task_dir = dir.join(&task.name);
    let curves = ResultsTable::curves(task_dir.join(learned.experiments().0.name()))?;
    let mu = learned.mu_column();
    let sem = format!("{mu}_sem");
    let (_, control_column) = learned.columns();
    let has_alpha = learned == MetaParam::Lambda && curves.distinct("alpha")?.len() > 1;
    let mut rows = vec![["panel", "series", "end", "mu", "mu_low", "mu_high"].map(String::from).to_vec()];
    for r in 0..curves.len() {
        let value = curves.text(r, mu)?;
        if value.is_empty() {
            continue; // rec-local: μ per state, in the heat maps
        }
        let (m, s) = (curves.number(r, mu)?, curves.number(r, &sem)?);
        let advantage = curves.text(r, "advantage")?;
        let panel = if has_alpha {
            format!("α = {}, {advantage} advantage", curves.text(r, "alpha")?)
        } else {
            format!("{advantage} advantage")
        };
        rows.push(vec![
            panel,
            curves.text(r, control_column)?.to_string(),
            curves.text(r, "end")?.to_string(),
            num(m),
            num(m - 1.96 * s),
            num(m + 1.96 * s),
        ]);
    }
    if rows.len() == 1 {
        return Ok(None);
    }
    let stem = format!("meta-{}-mu-{}", task.name, learned.columns().0);
    let table = data_table(&dir.join("figures").join("data").join(format!("{stem}.csv")), &rows)?;
    let symbol = learned.symbol();
    let (y_label, what) = match learned {
        MetaParam::Lambda => ("μ_λ (λ)".to_string(), "μ_λ"),
        MetaParam::Alpha => ("μ_α (ln α)".to_string(), "μ_α"),
    };
    let x_label = if task.name == MetaTask::Crawler.name() { "step" } else { "episode" };
    LineFigure::new("end", "mu")
        .series("series")
        .series_label(&format!("{symbol} by"))
        .panels("panel")
        .band(Band::Columns { low: "mu_low".into(), high: "mu_high".into() })
        .title(&format!("{}: {what} over time", task.title))
        .subtitle("mean over runs of the Gaussian's μ at the end of each bin; bands: ±1.96 s.e.")
        .x_label(x_label)
        .y_label(&y_label)
        .draw(&table, &dir.join("figures").join(&stem))?;
    Ok(Some(Figure {
        png: format!("figures/{stem}.png"),
        caption: format!("{}: {what} of the one-Gaussian variants (global, segment) over time.", task.title),
    }))
}

/// Heat maps of the learned λ(s) and α(s) under rec-local on the robot grid.
pub(super) fn heat_maps(dir: &Path, task: &TaskSetup) -> Result<Vec<Figure>, MetaError> {
    let task_dir = dir.join(&task.name);
    let mut figures = Vec::new();
    for learned in [MetaParam::Lambda, MetaParam::Alpha] {
        let states = ResultsTable::read(task_dir.join(learned.experiments().0.name()).join(STATES_FILE))?;
        let (_, control_column) = learned.columns();
        let mut local = states.filter(control_column, "rec-local")?;
        if local.is_empty() {
            continue;
        }
        if learned == MetaParam::Lambda {
            let alphas = local.distinct("alpha")?;
            local = local.filter("alpha", alphas.last().expect("non-empty"))?;
        }
        for advantage in local.distinct("advantage")? {
            let here = local.filter("advantage", &advantage)?;
            let mut values = vec![f64::NAN; 25];
            for r in 0..here.len() {
                let s: usize = here.number(r, "state")? as usize;
                let m = here.number(r, learned.mu_column())?;
                if s < values.len() {
                    values[s] = if learned == MetaParam::Alpha { m.exp() } else { m };
                }
            }
            let (name, value) = match learned {
                MetaParam::Lambda => ("lambda", "μ_λ(s)"),
                MetaParam::Alpha => ("alpha", "e^μ_α(s)"),
            };
            let alpha_note =
                if learned == MetaParam::Lambda { format!(", α = {}", here.text(0, "alpha")?) } else { String::new() };
            let labels = HeatMapLabels {
                title: format!("Robot: learned {} per state (rec-local, {advantage}{alpha_note})", learned.symbol()),
                value: value.into(),
                rows: "row (leg joint)".into(),
                cols: "column (arm joint)".into(),
            };
            let stem = format!("meta-{}-{name}-map-{advantage}", task.name);
            heatmap(&values, 5, 5, &labels, &dir.join("figures").join(&stem))?;
            figures.push(Figure {
                png: format!("figures/{stem}.png"),
                caption: format!(
                    "Heat map: the learned {} of each state at the end of the runs (mean over runs; rec-local, {advantage} advantage{alpha_note}).",
                    learned.symbol()
                ),
            });
        }
    }
    Ok(figures)
}
