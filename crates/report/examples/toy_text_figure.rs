//! The toy-text figure of docs/REPRODUCING.md: REC-local against the fixed-ε grid on
//! FrozenLake, CliffWalking and Taxi, one panel per task, each with its own
//! return scale.
//!
//!     cargo run --release -p rec-lambda-report --example toy_text_figure -- RESULTS OUT_STEM
//!
//! reads `RESULTS/<task>/summary.csv` (the task's experiment file, REC-local)
//! and `RESULTS/<task>-fixed/summary.csv` (the same with the fixed grid, as
//! each file's header says; `scripts/toy-text.sh` runs both) and writes
//! `OUT_STEM.png`. Per λ: the fixed-ε returns as a line over ε (log scale)
//! and REC-local's as a dashed level line, each with its 95% interval.

use std::error::Error;
use std::path::Path;

use plotters::prelude::*;
use plotters::style::FontStyle;
use rec_lambda_report::plot::FONT_FAMILY;
use rec_lambda_report::results::ResultsTable;

const TASKS: [(&str, &str); 3] =
    [("frozen-lake", "FrozenLake 4×4, slippery"), ("cliff-walking", "CliffWalking"), ("taxi", "Taxi")];
const COLOURS: [RGBColor; 2] = [RGBColor(31, 119, 180), RGBColor(214, 39, 40)];
const FONT: &[u8] = include_bytes!("../assets/fonts/DejaVuSans.ttf");

/// One summary row: x (ε, or none for REC-local), λ, mean and its interval.
struct Row {
    value: Option<f64>,
    lambda: String,
    mean: f64,
    low: f64,
    high: f64,
}

fn rows(path: &Path) -> Result<Vec<Row>, Box<dyn Error>> {
    let table = ResultsTable::read(path)?;
    let fixed = table.has_column("value");
    (0..table.len())
        .map(|i| {
            Ok(Row {
                value: if fixed { Some(table.number(i, "value")?) } else { None },
                lambda: table.text(i, "lambda")?.to_string(),
                mean: table.number(i, "mean")?,
                low: table.number(i, "ci95_low")?,
                high: table.number(i, "ci95_high")?,
            })
        })
        .collect()
}

/// A tick label: `v` to 10 significant digits, shortest form (`-20`, `0.15`).
fn tidy(v: f64) -> String {
    format!("{v:.9e}").parse::<f64>().map_or_else(|_| v.to_string(), |x| x.to_string())
}

fn main() -> Result<(), Box<dyn Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [results, stem] = &args[..] else {
        return Err("usage: toy_text_figure RESULTS OUT_STEM".into());
    };
    plotters::style::register_font(FONT_FAMILY, FontStyle::Normal, FONT).map_err(|_| "the embedded font")?;
    let png = format!("{stem}.png");
    let root = BitMapBackend::new(&png, (1260, 430)).into_drawing_area();
    root.fill(&WHITE)?;
    let body = root.titled(
        "ε-Greedy Q(λ): REC-local against fixed ε, mean return per episode (95% intervals)",
        (FONT_FAMILY, 19).into_font().color(&BLACK),
    )?;
    let (plots, legend) = body.split_vertically(body.dim_in_pixel().1 as i32 - 34);
    let mut lambdas: Vec<String> = Vec::new();
    for ((task, title), area) in TASKS.iter().zip(plots.split_evenly((1, 3))) {
        let rec = rows(&Path::new(results).join(task).join("summary.csv"))?;
        let fixed = rows(&Path::new(results).join(format!("{task}-fixed")).join("summary.csv"))?;
        let (mut low, mut high) = (f64::INFINITY, f64::NEG_INFINITY);
        for r in rec.iter().chain(&fixed) {
            (low, high) = (low.min(r.low), high.max(r.high));
        }
        let pad = 0.06 * (high - low);
        let (x_low, x_high) = (0.008, 0.6);
        let mut chart = ChartBuilder::on(&area)
            .caption(title, (FONT_FAMILY, 18).into_font().color(&BLACK))
            .margin(10)
            .margin_right(18)
            .x_label_area_size(44)
            .y_label_area_size(58)
            .build_cartesian_2d((x_low..x_high).log_scale(), (low - pad)..(high + pad))?;
        chart
            .configure_mesh()
            .x_desc("fixed ε")
            .y_desc("mean return")
            .x_labels(6)
            .y_labels(7)
            .x_label_formatter(&|v| tidy(*v))
            .y_label_formatter(&|v| tidy(*v))
            .label_style((FONT_FAMILY, 13).into_font().color(&BLACK))
            .axis_desc_style((FONT_FAMILY, 15).into_font().color(&BLACK))
            .light_line_style(WHITE.mix(0.0))
            .bold_line_style(BLACK.mix(0.1))
            .draw()?;
        lambdas = rec.iter().map(|r| r.lambda.clone()).collect();
        lambdas.dedup();
        for (k, lambda) in lambdas.iter().enumerate() {
            let colour = COLOURS[k % COLOURS.len()];
            let line: Vec<&Row> = fixed.iter().filter(|r| r.lambda == *lambda).collect();
            let band = line
                .iter()
                .map(|r| (r.value.unwrap(), r.high))
                .chain(line.iter().rev().map(|r| (r.value.unwrap(), r.low)));
            chart.draw_series(std::iter::once(Polygon::new(band.collect::<Vec<_>>(), colour.mix(0.15).filled())))?;
            chart.draw_series(LineSeries::new(
                line.iter().map(|r| (r.value.unwrap(), r.mean)),
                colour.stroke_width(2),
            ))?;
            chart.draw_series(line.iter().map(|r| Circle::new((r.value.unwrap(), r.mean), 3, colour.filled())))?;
            for r in rec.iter().filter(|r| r.lambda == *lambda) {
                let level = [(x_low, r.high), (x_high, r.high), (x_high, r.low), (x_low, r.low)];
                chart.draw_series(std::iter::once(Polygon::new(level.to_vec(), colour.mix(0.12).filled())))?;
                chart.draw_series(DashedLineSeries::new(
                    [(x_low, r.mean), (x_high, r.mean)],
                    8,
                    5,
                    colour.stroke_width(2),
                ))?;
            }
        }
    }
    // One legend for the three panels: the colours are λ, the dashes REC-local.
    let style = (FONT_FAMILY, 15).into_font().color(&BLACK);
    let mut x = 300;
    for (k, lambda) in lambdas.iter().enumerate() {
        let colour = COLOURS[k % COLOURS.len()];
        legend.draw(&PathElement::new([(x, 12), (x + 28, 12)], colour.stroke_width(2)))?;
        legend.draw(&Text::new(format!("fixed ε, λ = {lambda}"), (x + 34, 4), style.clone()))?;
        x += 190;
        legend.draw(&PathElement::new([(x, 12), (x + 8, 12)], colour.stroke_width(2)))?;
        legend.draw(&PathElement::new([(x + 14, 12), (x + 22, 12)], colour.stroke_width(2)))?;
        legend.draw(&Text::new(format!("REC-local, λ = {lambda}"), (x + 34, 4), style.clone()))?;
        x += 200;
    }
    root.present()?;
    println!("drew {png}");
    Ok(())
}
