//! Writing a drawing to files: the embedded font, and the same drawing as
//! PNG and SVG.

use std::ffi::OsString;
use std::path::{Path, PathBuf};
use std::sync::Once;

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::FontStyle;

use super::error::PlotError;

/// The font family name under which the embedded DejaVu Sans is registered
/// with plotters, and which SVG files name.
pub const FONT_FAMILY: &str = "sans-serif";

static DEJAVU_SANS: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");

/// Registers the embedded font with plotters under [`FONT_FAMILY`], once per
/// process; every drawing of the crate calls it before setting text.
pub(crate) fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let registered = plotters::style::register_font(FONT_FAMILY, FontStyle::Normal, DEJAVU_SANS).is_ok();
        assert!(registered, "the embedded DejaVu Sans is a valid TrueType font");
    });
}

/// What drawing on a plotters backend returns.
pub(super) type DrawResult<DB> = Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

/// The output file `<stem>.<extension>`.
fn with_suffix(stem: &Path, extension: &str) -> PathBuf {
    let mut name = OsString::from(stem.as_os_str());
    name.push(".");
    name.push(extension);
    name.into()
}

/// Something drawn the same way on any backend.
pub(super) trait Render {
    /// Draws onto `root`, which covers the whole file.
    fn render<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB>;
}

/// Draws `figure` into `<stem>.png` and `<stem>.svg`, both `size` pixels.
pub(super) fn write_both(stem: &Path, size: (u32, u32), figure: &impl Render) -> Result<Vec<PathBuf>, PlotError> {
    register_font();
    if let Some(dir) = stem.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|source| PlotError::Io { path: dir.into(), source })?;
    }
    let (png, svg) = (with_suffix(stem, "png"), with_suffix(stem, "svg"));
    let failed = |path: &Path, message: String| PlotError::Draw { path: path.into(), message };
    {
        let root = BitMapBackend::new(&png, size).into_drawing_area();
        figure.render(&root).and_then(|()| root.present()).map_err(|e| failed(&png, e.to_string()))?;
    }
    {
        let root = SVGBackend::new(&svg, size).into_drawing_area();
        figure.render(&root).and_then(|()| root.present()).map_err(|e| failed(&svg, e.to_string()))?;
    }
    Ok(vec![png, svg])
}
