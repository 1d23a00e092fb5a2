//! Per-state heat maps: a grid of values on a viridis scale, with a colour
//! bar.

use std::path::{Path, PathBuf};

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use rec_lambda_sweep::schema::{Notation, significant};

use super::axes::{padded, tidy};
use super::error::PlotError;
use super::output::{DrawResult, FONT_FAMILY, Render, write_both};

/// Size in pixels (width, height) of a [`heatmap()`]'s PNG.
pub const HEATMAP_SIZE: (u32, u32) = (760, 600);

/// The labels of a [`heatmap()`].
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct HeatMapLabels {
    /// Figure title.
    pub title: String,
    /// What the colours mean, with units: the colour bar's label.
    pub value: String,
    /// The row axis label (rows run top to bottom).
    pub rows: String,
    /// The column axis label (columns run left to right).
    pub cols: String,
}

/// Draws a `rows × cols` grid of `values` (row-major: `values[r · cols + c]`,
/// as the crawling robot numbers its states) as a heat map into
/// `<out_stem>.png` and `<out_stem>.svg`, [`HEATMAP_SIZE`] pixels, and returns
/// those two paths, PNG first. Each cell is coloured on a viridis scale from
/// the smallest to the largest finite value, shown by a colour bar, and
/// annotated with its value to three significant digits; non-finite cells are
/// grey and say `NaN`.
///
/// # Errors
///
/// `values.len() != rows · cols` or an empty grid ([`PlotError::Shape`]); a
/// file that cannot be written.
///
/// ```
/// use rec_lambda_report::plot::{heatmap, HeatMapLabels, PlotError};
///
/// let mu: Vec<f64> = (0..25).map(|s| s as f64 / 24.0).collect();
/// let labels = HeatMapLabels { title: "μ(s)".into(), value: "μ".into(), rows: "row".into(), cols: "column".into() };
/// let stem = std::env::temp_dir().join("rec-lambda-heatmap-doc");
/// let files = heatmap(&mu, 5, 5, &labels, &stem)?;
/// assert!(std::fs::read_to_string(&files[1])?.contains("0.500"));
/// assert!(matches!(heatmap(&mu, 4, 5, &labels, &stem), Err(PlotError::Shape { .. })));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn heatmap(
    values: &[f64],
    rows: usize,
    cols: usize,
    labels: &HeatMapLabels,
    out_stem: &Path,
) -> Result<Vec<PathBuf>, PlotError> {
    if rows == 0 || cols == 0 || values.len() != rows * cols {
        return Err(PlotError::Shape { len: values.len(), rows, cols });
    }
    write_both(out_stem, HEATMAP_SIZE, &Grid { values, rows, cols, labels })
}

fn render_heatmap<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    values: &[f64],
    rows: usize,
    cols: usize,
    labels: &HeatMapLabels,
) -> DrawResult<DB> {
    root.fill(&WHITE)?;
    let root = root.margin(8, 0, 0, 0);
    let body = if labels.title.is_empty() {
        root.clone()
    } else {
        root.titled(&labels.title, (FONT_FAMILY, 26).into_font().color(&BLACK))?
    };
    let (grid_area, bar_area) = body.split_horizontally(HEATMAP_SIZE.0 as i32 - 170);
    let range = padded(values.iter().copied(), 0.0);
    let (rows_f, cols_f) = (rows as f64, cols as f64);

    // Cell (r, c) is the unit square centred on (c, rows − 1 − r): row 0 at
    // the top, integer ticks at the cell centres.
    let mut grid = ChartBuilder::on(&grid_area)
        .margin(16)
        .x_label_area_size(56)
        .y_label_area_size(64)
        .build_cartesian_2d(-0.5..cols_f - 0.5, -0.5..rows_f - 0.5)?;
    let index = |v: f64, n: f64| {
        let i = v.round();
        if (v - i).abs() < 1e-6 && (0.0..n).contains(&i) { Some(i) } else { None }
    };
    let col_label = |v: &f64| index(*v, cols_f).map(|c| c.to_string()).unwrap_or_default();
    let row_label = |v: &f64| index(*v, rows_f).map(|y| (rows_f - 1.0 - y).to_string()).unwrap_or_default();
    grid.configure_mesh()
        .disable_mesh()
        .x_desc(&labels.cols)
        .y_desc(&labels.rows)
        .x_labels(cols)
        .y_labels(rows)
        .x_label_formatter(&col_label)
        .y_label_formatter(&row_label)
        .label_style((FONT_FAMILY, 16).into_font().color(&BLACK))
        .axis_desc_style((FONT_FAMILY, 18).into_font().color(&BLACK))
        .draw()?;
    for (cell, &value) in values.iter().enumerate() {
        let (x, y) = ((cell % cols) as f64, rows_f - 1.0 - (cell / cols) as f64);
        let fill = if value.is_finite() { viridis(fraction(value, &range)) } else { RGBColor(200, 200, 200) };
        let corners = [(x - 0.5, y - 0.5), (x + 0.5, y + 0.5)];
        grid.draw_series(std::iter::once(Rectangle::new(corners, fill.filled())))?;
        grid.draw_series(std::iter::once(Rectangle::new(corners, WHITE.stroke_width(1))))?;
        let ink = if luminance(fill) < 0.5 { WHITE } else { BLACK };
        let style =
            TextStyle::from((FONT_FAMILY, 18).into_font()).color(&ink).pos(Pos::new(HPos::Center, VPos::Center));
        grid.draw_series(std::iter::once(Text::new(significant(value, Notation::Compact), (x, y), style)))?;
    }

    // The colour bar: a column of thin strips from the smallest value up.
    let mut bar = ChartBuilder::on(&bar_area)
        .margin_top(16)
        .margin_bottom(16 + 56)
        .margin_left(10)
        .margin_right(20)
        .y_label_area_size(0)
        .right_y_label_area_size(90)
        .build_cartesian_2d(0.0..1.0, range.clone())?;
    bar.configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .y_desc(&labels.value)
        .y_labels(6)
        .y_label_formatter(&|v| tidy(*v, &range))
        .label_style((FONT_FAMILY, 15).into_font().color(&BLACK))
        .axis_desc_style((FONT_FAMILY, 18).into_font().color(&BLACK))
        .draw()?;
    const STRIPS: usize = 128;
    let step = (range.end - range.start) / STRIPS as f64;
    let strips = (0..STRIPS).map(|i| {
        let low = range.start + step * i as f64;
        let colour = viridis((i as f64 + 0.5) / STRIPS as f64);
        Rectangle::new([(0.0, low), (1.0, low + step)], colour.filled())
    });
    bar.draw_series(strips)?;
    Ok(())
}

/// Where `value` falls in `range`, from 0 to 1.
fn fraction(value: f64, range: &std::ops::Range<f64>) -> f64 {
    ((value - range.start) / (range.end - range.start)).clamp(0.0, 1.0)
}

/// The viridis colour map at `t` in [0, 1], interpolated between nine stops.
fn viridis(t: f64) -> RGBColor {
    const STOPS: [(u8, u8, u8); 9] = [
        (68, 1, 84),
        (71, 45, 123),
        (59, 82, 139),
        (44, 114, 142),
        (33, 145, 140),
        (40, 174, 128),
        (94, 201, 98),
        (173, 220, 48),
        (253, 231, 37),
    ];
    let scaled = t.clamp(0.0, 1.0) * (STOPS.len() - 1) as f64;
    let i = (scaled.floor() as usize).min(STOPS.len() - 2);
    let f = scaled - i as f64;
    let mix = |a: u8, b: u8| (a as f64 + (b as f64 - a as f64) * f).round() as u8;
    let (a, b) = (STOPS[i], STOPS[i + 1]);
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// Relative luminance in [0, 1] (Rec. 709 weights on the sRGB values).
fn luminance(colour: RGBColor) -> f64 {
    (0.2126 * colour.0 as f64 + 0.7152 * colour.1 as f64 + 0.0722 * colour.2 as f64) / 255.0
}

/// A heat map's grid and labels.
struct Grid<'a> {
    values: &'a [f64],
    rows: usize,
    cols: usize,
    labels: &'a HeatMapLabels,
}

impl Render for Grid<'_> {
    fn render<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        render_heatmap(root, self.values, self.rows, self.cols, self.labels)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn viridis_ends() {
        assert_eq!(viridis(0.0), RGBColor(68, 1, 84));
        assert_eq!(viridis(1.0), RGBColor(253, 231, 37));
    }
}
