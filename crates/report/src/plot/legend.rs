//! The legend below a line figure: one swatch and label per series, in
//! centred rows.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::data::Prepared;
use super::output::DrawResult;
use super::palette::{BAND_OPACITY, colour};

/// One legend entry: its text, where it starts (pixels from the legend's left
/// edge) and the series whose colour its swatch shows (`None`: the legend
/// title, no swatch).
#[derive(Debug)]
pub(super) struct LegendEntry {
    text: String,
    x: i32,
    swatch: Option<usize>,
}

const SWATCH: i32 = 34;
const SWATCH_GAP: i32 = 8;
const ENTRY_GAP: i32 = 28;

/// Lays the legend out in centred rows that fit the figure width.
pub(super) fn legend_rows<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    data: &Prepared,
    style: &TextStyle,
) -> Result<Vec<Vec<LegendEntry>>, DrawingAreaErrorKind<DB::ErrorType>> {
    if data.legend.is_empty() {
        return Ok(Vec::new());
    }
    let width = area.dim_in_pixel().0 as i32;
    let mut items = Vec::new();
    if let Some(title) = &data.legend_title {
        let text = format!("{title}:");
        items.push((area.estimate_text_size(&text, style)?.0 as i32, text, None));
    }
    for (index, text) in data.legend.iter().enumerate() {
        let w = SWATCH + SWATCH_GAP + area.estimate_text_size(text, style)?.0 as i32;
        items.push((w, text.clone(), Some(index)));
    }
    let mut rows: Vec<Vec<(i32, String, Option<usize>)>> = vec![Vec::new()];
    let mut used = 0;
    for item in items {
        let needed = if used == 0 { item.0 } else { used + ENTRY_GAP + item.0 };
        if used > 0 && needed > width - 40 {
            rows.push(Vec::new());
            used = item.0;
        } else {
            used = needed;
        }
        rows.last_mut().expect("one row at least").push(item);
    }
    Ok(rows
        .into_iter()
        .map(|row| {
            let total: i32 = row.iter().map(|i| i.0).sum::<i32>() + ENTRY_GAP * (row.len() as i32 - 1);
            let mut x = (width - total) / 2;
            row.into_iter()
                .map(|(w, text, swatch)| {
                    let entry = LegendEntry { text, x, swatch };
                    x += w + ENTRY_GAP;
                    entry
                })
                .collect()
        })
        .collect())
}

pub(super) fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    rows: &[Vec<LegendEntry>],
    style: &TextStyle,
) -> DrawResult<DB> {
    let style = style.pos(Pos::new(HPos::Left, VPos::Center));
    for (index, row) in rows.iter().enumerate() {
        let y = 4 + 28 * index as i32 + 14;
        for entry in row {
            let text_x = match entry.swatch {
                Some(series) => {
                    let colour = colour(series);
                    let (x0, x1) = (entry.x, entry.x + SWATCH);
                    area.draw(&Rectangle::new([(x0, y - 7), (x1, y + 7)], colour.mix(BAND_OPACITY).filled()))?;
                    area.draw(&PathElement::new(vec![(x0, y), (x1, y)], colour.stroke_width(2)))?;
                    area.draw(&Circle::new((x0 + SWATCH / 2, y), 4, colour.filled()))?;
                    x1 + SWATCH_GAP
                }
                None => entry.x,
            };
            area.draw(&Text::new(entry.text.as_str(), (text_x, y), style.clone()))?;
        }
    }
    Ok(())
}
