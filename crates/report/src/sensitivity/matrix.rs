//! The verdict matrix: claims (rows) × variants (columns), each cell
//! coloured and marked by its verdict, with "holds in k of n" per claim and
//! a legend; PNG and SVG, byte-identical for the same input.

use std::path::{Path, PathBuf};

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::FontTransform;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::claims::Verdict;
use crate::plot::{FONT_FAMILY, PlotError, register_font};

/// The file stem of the verdict matrix under the figures directory.
pub const MATRIX_STEM: &str = "sensitivity-verdicts";

/// What the verdict matrix shows.
#[derive(Debug, Clone, PartialEq)]
pub struct VerdictMatrix {
    /// Figure title.
    pub title: String,
    /// The line under the title.
    pub subtitle: String,
    /// One label per row (claim), wrapped onto lines of at most
    /// 50 characters (`ROW_LABEL_CHARS`) at spaces.
    pub rows: Vec<String>,
    /// One label per column (variant).
    pub columns: Vec<String>,
    /// `cells[row][column]`: the verdict, `None` where the variant does not
    /// apply to the claim's figure.
    pub cells: Vec<Vec<Option<Verdict>>>,
    /// One text per row at the right end, e.g. `12 of 12`.
    pub totals: Vec<String>,
    /// The heading of the totals column.
    pub totals_heading: String,
}

// Geometry, in pixels.
const MARGIN: i32 = 20;
const TITLE_HEIGHT: i32 = 70;
const ROW_LABEL_WIDTH: i32 = 430;
const HEADER_HEIGHT: i32 = 200;
const CELL_WIDTH: i32 = 58;
/// The smallest row height; a row is taller when its label needs more lines.
const CELL_HEIGHT: i32 = 44;
const LINE_HEIGHT: i32 = 18;
const ROW_FONT: u32 = 15;

/// The longest line of a row label, in characters (at 15 px, about 400 px).
pub const ROW_LABEL_CHARS: usize = 50;

/// `text` broken at spaces into lines of at most `width` characters (a
/// longer word gets a line of its own).
fn wrap(text: &str, width: usize) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    for word in text.split_whitespace() {
        match lines.last_mut() {
            Some(line) if line.chars().count() + 1 + word.chars().count() <= width => {
                line.push(' ');
                line.push_str(word);
            }
            _ => lines.push(word.to_string()),
        }
    }
    lines
}
const TOTALS_WIDTH: i32 = 120;
const LEGEND_HEIGHT: i32 = 70;

/// Colours: agrees, disagrees, not resolved, does not apply (Okabe-Ito
/// bluish green, vermillion, yellow; light grey).
const AGREES: RGBColor = RGBColor(0, 158, 115);
const DISAGREES: RGBColor = RGBColor(213, 94, 0);
const NOT_RESOLVED: RGBColor = RGBColor(240, 228, 66);
const NOT_APPLICABLE: RGBColor = RGBColor(232, 232, 232);

/// A verdict's fill, mark and legend text.
fn style(verdict: Option<Verdict>) -> (RGBColor, &'static str, &'static str, RGBColor) {
    match verdict {
        Some(Verdict::Agrees) => (AGREES, "✓", "agrees with the paper", WHITE),
        Some(Verdict::Disagrees) => (DISAGREES, "✗", "disagrees", WHITE),
        Some(Verdict::NotResolved) => (NOT_RESOLVED, "?", "not resolved at this sample size", BLACK),
        None => (NOT_APPLICABLE, "", "does not apply to the claim's task", BLACK),
    }
}

impl VerdictMatrix {
    /// The height of every row: enough for the longest label's lines.
    fn row_height(&self) -> i32 {
        let lines = self.rows.iter().map(|r| wrap(r, ROW_LABEL_CHARS).len()).max().unwrap_or(1) as i32;
        CELL_HEIGHT.max(lines * LINE_HEIGHT + 10)
    }

    /// The figure's size in pixels.
    pub fn size(&self) -> (u32, u32) {
        let width = 2 * MARGIN + ROW_LABEL_WIDTH + CELL_WIDTH * self.columns.len() as i32 + TOTALS_WIDTH;
        let height =
            2 * MARGIN + TITLE_HEIGHT + HEADER_HEIGHT + self.row_height() * self.rows.len() as i32 + LEGEND_HEIGHT;
        (width as u32, height as u32)
    }

    fn render<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        root.fill(&WHITE)?;
        let font = |size: u32| (FONT_FAMILY, size).into_font();
        let text = |size: u32, colour: RGBColor, h: HPos, v: VPos| -> TextStyle<'static> {
            TextStyle { font: font(size), color: colour.to_backend_color(), pos: Pos::new(h, v) }
        };
        let (width, _) = self.size();
        root.draw(&Text::new(
            self.title.clone(),
            (width as i32 / 2, MARGIN),
            text(24, BLACK, HPos::Center, VPos::Top),
        ))?;
        root.draw(&Text::new(
            self.subtitle.clone(),
            (width as i32 / 2, MARGIN + 36),
            text(16, RGBColor(60, 60, 60), HPos::Center, VPos::Top),
        ))?;
        let grid_left = MARGIN + ROW_LABEL_WIDTH;
        let grid_top = MARGIN + TITLE_HEIGHT + HEADER_HEIGHT;
        // Column labels, rotated to read upwards, bottom-aligned on the grid.
        for (c, label) in self.columns.iter().enumerate() {
            let x = grid_left + CELL_WIDTH * c as i32 + CELL_WIDTH / 2;
            let style = TextStyle {
                font: font(16).transform(FontTransform::Rotate270),
                color: BLACK.to_backend_color(),
                pos: Pos::new(HPos::Left, VPos::Center),
            };
            root.draw(&Text::new(label.clone(), (x, grid_top - 8), style))?;
        }
        let totals_x = grid_left + CELL_WIDTH * self.columns.len() as i32 + TOTALS_WIDTH / 2;
        root.draw(&Text::new(
            self.totals_heading.clone(),
            (totals_x, grid_top - 10),
            text(16, BLACK, HPos::Center, VPos::Bottom),
        ))?;
        let row_height = self.row_height();
        for (r, label) in self.rows.iter().enumerate() {
            let top = grid_top + row_height * r as i32;
            let middle = top + row_height / 2;
            let lines = wrap(label, ROW_LABEL_CHARS);
            let first = middle - (lines.len() as i32 - 1) * LINE_HEIGHT / 2;
            for (i, line) in lines.into_iter().enumerate() {
                root.draw(&Text::new(
                    line,
                    (grid_left - 10, first + LINE_HEIGHT * i as i32),
                    text(ROW_FONT, BLACK, HPos::Right, VPos::Center),
                ))?;
            }
            for (c, verdict) in self.cells[r].iter().enumerate() {
                let left = grid_left + CELL_WIDTH * c as i32;
                let (fill, mark, _, ink) = style(*verdict);
                root.draw(&Rectangle::new([(left, top), (left + CELL_WIDTH, top + row_height)], fill.filled()))?;
                root.draw(&Rectangle::new(
                    [(left, top), (left + CELL_WIDTH, top + row_height)],
                    WHITE.stroke_width(2),
                ))?;
                if !mark.is_empty() {
                    root.draw(&Text::new(
                        mark,
                        (left + CELL_WIDTH / 2, middle),
                        text(22, ink, HPos::Center, VPos::Center),
                    ))?;
                }
            }
            let total = self.totals.get(r).cloned().unwrap_or_default();
            root.draw(&Text::new(total, (totals_x, middle), text(16, BLACK, HPos::Center, VPos::Center)))?;
        }
        // The legend, one swatch per kind of cell.
        let legend_y = grid_top + row_height * self.rows.len() as i32 + LEGEND_HEIGHT / 2;
        let mut x = grid_left;
        for verdict in [Some(Verdict::Agrees), Some(Verdict::Disagrees), Some(Verdict::NotResolved), None] {
            let (fill, mark, words, ink) = style(verdict);
            let (top, bottom) = (legend_y - 14, legend_y + 14);
            root.draw(&Rectangle::new([(x, top), (x + 28, bottom)], fill.filled()))?;
            root.draw(&Rectangle::new([(x, top), (x + 28, bottom)], RGBColor(150, 150, 150).stroke_width(1)))?;
            if !mark.is_empty() {
                root.draw(&Text::new(mark, (x + 14, legend_y), text(18, ink, HPos::Center, VPos::Center)))?;
            }
            let label_style = text(16, BLACK, HPos::Left, VPos::Center);
            let (label_width, _) = root.estimate_text_size(words, &label_style)?;
            root.draw(&Text::new(words, (x + 36, legend_y), label_style))?;
            x += 36 + label_width as i32 + 30;
        }
        Ok(())
    }
}

/// Draws `matrix` into `<stem>.png` and `<stem>.svg` and returns the two
/// paths, PNG first.
///
/// # Errors
///
/// The directory cannot be created or a file cannot be drawn.
pub fn draw_matrix(matrix: &VerdictMatrix, stem: &Path) -> Result<Vec<PathBuf>, PlotError> {
    register_font();
    if let Some(dir) = stem.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|source| PlotError::Io { path: dir.into(), source })?;
    }
    let with = |extension: &str| {
        let mut name = stem.as_os_str().to_owned();
        name.push(".");
        name.push(extension);
        PathBuf::from(name)
    };
    let (png, svg) = (with("png"), with("svg"));
    let failed = |path: &Path, message: String| PlotError::Draw { path: path.into(), message };
    let size = matrix.size();
    {
        let root = BitMapBackend::new(&png, size).into_drawing_area();
        matrix.render(&root).and_then(|()| root.present()).map_err(|e| failed(&png, e.to_string()))?;
    }
    {
        let root = SVGBackend::new(&svg, size).into_drawing_area();
        matrix.render(&root).and_then(|()| root.present()).map_err(|e| failed(&svg, e.to_string()))?;
    }
    Ok(vec![png, svg])
}

#[cfg(test)]
mod tests {
    use super::wrap;

    #[test]
    fn wrap_breaks_at_spaces_within_the_width() {
        assert_eq!(wrap("one two three", 7), ["one two", "three"]);
        assert_eq!(wrap("one two three", 6), ["one", "two", "three"]);
        // Characters, not bytes: α, β and γ are two bytes each.
        assert_eq!(wrap("α β γ", 3), ["α β", "γ"]);
        assert_eq!(wrap("a averyverylongword b", 5), ["a", "averyverylongword", "b"]);
        assert!(wrap("", 10).is_empty());
    }
}
