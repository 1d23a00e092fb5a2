//! Drawing a line figure: panels, bands, lines and markers.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::data::{Prepared, band_segments};
use super::figure::LineFigure;
use super::legend::{draw_legend, legend_rows};
use super::{BAND_OPACITY, DrawResult, FONT_FAMILY, PALETTE, Render, tidy};

/// Series with at most this many points get a marker at each point.
const MARKER_LIMIT: usize = 25;

/// A line figure with its data.
pub(super) struct Lines<'a>(pub(super) &'a LineFigure, pub(super) &'a Prepared);

impl Render for Lines<'_> {
    fn render<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        self.0.render(root, self.1)
    }
}

impl LineFigure {
    fn render<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>, data: &Prepared) -> DrawResult<DB> {
        root.fill(&WHITE)?;
        let root = root.margin(8, 0, 0, 0);
        let mut body = root.clone();
        if !self.title.is_empty() {
            body = body.titled(&self.title, (FONT_FAMILY, 28).into_font().color(&BLACK))?;
        }
        if !self.subtitle.is_empty() {
            body = body.titled(&self.subtitle, (FONT_FAMILY, 18).into_font().color(&RGBColor(64, 64, 64)))?;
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
                .x_desc(&self.x_label)
                .y_desc(&self.y_label)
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
                let colour = PALETTE[index % PALETTE.len()];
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
                let colour = PALETTE[index % PALETTE.len()];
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
