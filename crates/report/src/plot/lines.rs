//! Drawing a line figure: panels, bands, lines and markers.

use std::path::{Path, PathBuf};

use plotters::coord::Shift;
use plotters::prelude::*;

use super::axes::tidy;
use super::data::{Prepared, band_segments};
use super::error::PlotError;
use super::figure::{FIGURE_HEIGHT, LineFigure, PANEL_WIDTH};
use super::legend::{draw_legend, legend_rows};
use super::output::{DrawResult, FONT_FAMILY, Render, write_both};
use super::palette::{BAND_OPACITY, colour};
use crate::results::ResultsTable;

/// Series with at most this many points get a marker at each point.
const MARKER_LIMIT: usize = 25;

impl LineFigure {
    /// Draws the figure from `table` into `<out_stem>.png` and
    /// `<out_stem>.svg` (creating the directory if needed) and returns those
    /// two paths, PNG first.
    ///
    /// Lines are sorted by x; points whose y is not finite are left out, and
    /// so is the band where its edges are not finite.
    ///
    /// # Errors
    ///
    /// A column (x, y, series, panels, a filter's or the band's) missing from
    /// the table or a non-numeric x or y cell ([`PlotError::Results`], naming
    /// the file and column); no rows left after the filters; two rows of one
    /// line with the same x ([`PlotError::Ambiguous`], naming the columns that
    /// tell them apart); a file that cannot be written.
    ///
    /// ```
    /// use rec_lambda_report::plot::{LineFigure, PlotError};
    /// use rec_lambda_report::results::ResultsTable;
    ///
    /// let summary = ResultsTable::parse(
    ///     "summary.csv",
    ///     "policy,lambda,runs,mean,sem,ci95_low,ci95_high\n\
    ///      mbe,0,5,0.1,0.01,0.08,0.12\nmbe,0.5,5,0.2,0.01,0.18,0.22\nmbe,1,5,0.3,0.02,0.26,0.34\n",
    /// )?;
    /// let stem = std::env::temp_dir().join("rec-lambda-draw-doc");
    /// let files = LineFigure::new("lambda", "mean").series("policy").draw(&summary, &stem)?;
    /// assert!(std::fs::read_to_string(&files[1])?.contains("mbe"));
    ///
    /// let error = LineFigure::new("lambda", "right_goal_rate").draw(&summary, &stem).unwrap_err();
    /// assert!(matches!(error, PlotError::Results(_)));
    /// assert!(error.to_string().contains("right_goal_rate") && error.to_string().contains("summary.csv"));
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn draw(&self, table: &ResultsTable, out_stem: &Path) -> Result<Vec<PathBuf>, PlotError> {
        let data = Prepared::of(self, table)?;
        let size = (u32::try_from(data.panels.len()).unwrap_or(u32::MAX).saturating_mul(PANEL_WIDTH), FIGURE_HEIGHT);
        write_both(out_stem, size, &Lines(self, &data))
    }
}

/// A line figure with its data.
struct Lines<'a>(&'a LineFigure, &'a Prepared);

impl Render for Lines<'_> {
    fn render<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        let Lines(figure, data) = *self;
        root.fill(&WHITE)?;
        let root = root.margin(8, 0, 0, 0);
        let mut body = root.clone();
        if !figure.title.is_empty() {
            body = body.titled(&figure.title, (FONT_FAMILY, 28).into_font().color(&BLACK))?;
        }
        if !figure.subtitle.is_empty() {
            body = body.titled(&figure.subtitle, (FONT_FAMILY, 18).into_font().color(&RGBColor(64, 64, 64)))?;
        }
        let legend_style = || TextStyle::from((FONT_FAMILY, 17).into_font()).color(&BLACK);
        let rows = legend_rows(&body, data, &legend_style())?;
        let legend_height = if rows.is_empty() { 0 } else { 14 + 28 * rows.len() as i32 };
        let (plots, legend) = body.split_vertically(body.dim_in_pixel().1 as i32 - legend_height);

        let (x_range, y_range) = data.ranges();
        for (panel, area) in data.panels.iter().zip(plots.split_evenly((1, data.panels.len()))) {
            let mut builder = ChartBuilder::on(&area);
            builder.margin(12).margin_right(24).x_label_area_size(56).y_label_area_size(80);
            if !panel.title.is_empty() {
                builder.caption(&panel.title, (FONT_FAMILY, 22).into_font().color(&BLACK));
            }
            let mut chart = builder.build_cartesian_2d(x_range.clone(), y_range.clone())?;
            chart
                .configure_mesh()
                .x_desc(&figure.x_label)
                .y_desc(&figure.y_label)
                .x_labels(8)
                .y_labels(8)
                .x_label_formatter(&|v| tidy(*v, &x_range))
                .y_label_formatter(&|v| tidy(*v, &y_range))
                .label_style((FONT_FAMILY, 15).into_font().color(&BLACK))
                .axis_desc_style((FONT_FAMILY, 18).into_font().color(&BLACK))
                .light_line_style(WHITE.mix(0.0))
                .bold_line_style(BLACK.mix(0.12))
                .axis_style(BLACK.mix(0.6))
                .draw()?;
            for (index, line) in panel.lines.iter().enumerate() {
                let colour = colour(index);
                for segment in band_segments(line) {
                    if let [p] = segment {
                        let edge = [(p.x, p.low), (p.x, p.high)];
                        chart.draw_series(std::iter::once(PathElement::new(edge, colour.mix(0.5).stroke_width(2))))?;
                    } else {
                        let outline =
                            segment.iter().map(|p| (p.x, p.high)).chain(segment.iter().rev().map(|p| (p.x, p.low)));
                        let band = Polygon::new(outline.collect::<Vec<_>>(), colour.mix(BAND_OPACITY).filled());
                        chart.draw_series(std::iter::once(band))?;
                    }
                }
            }
            // Lines over all bands, so no band hides another series' line.
            for (index, line) in panel.lines.iter().enumerate() {
                let colour = colour(index);
                for segment in line.split(|p| !p.y.is_finite()).filter(|s| !s.is_empty()) {
                    chart.draw_series(LineSeries::new(segment.iter().map(|p| (p.x, p.y)), colour.stroke_width(2)))?;
                }
                if line.len() <= MARKER_LIMIT {
                    let markers =
                        line.iter().filter(|p| p.y.is_finite()).map(|p| Circle::new((p.x, p.y), 4, colour.filled()));
                    chart.draw_series(markers)?;
                }
            }
        }
        draw_legend(&legend, &rows, &legend_style())
    }
}
