//! The colours of a line figure's series, shared by its lines and its legend.

use plotters::style::RGBColor;

/// Line colours, one per series in order (Tableau 10); the band is the same
/// colour, mostly transparent.
const PALETTE: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// Opacity of a confidence band.
pub(super) const BAND_OPACITY: f64 = 0.2;

/// The colour of the series at `index` (the palette repeats after ten).
pub(super) fn colour(index: usize) -> RGBColor {
    PALETTE[index % PALETTE.len()]
}
