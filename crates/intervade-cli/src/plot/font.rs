//! The embedded font: figures have text on machines without system fonts.
//!
//! plotters' `ab_glyph` backend draws text only with fonts registered by name; DejaVu Sans
//! (Bitstream Vera license, `assets/DejaVuSans-LICENSE.txt`) is registered once as
//! `sans-serif`, the family every figure uses.

use std::sync::Once;

/// The font every figure's text uses.
pub const FAMILY: &str = "sans-serif";

static FONT: &[u8] = include_bytes!("../../assets/DejaVuSans.ttf");
static REGISTER: Once = Once::new();

/// Registers the embedded font (idempotent; call before drawing).
pub fn ensure_font() {
    REGISTER.call_once(|| {
        for style in [plotters::style::FontStyle::Normal, plotters::style::FontStyle::Bold] {
            // The font is a fixed, known-good file: a failure here is a build defect.
            if plotters::style::register_font(FAMILY, style, FONT).is_err() {
                panic!("embedded font assets/DejaVuSans.ttf is not a valid font");
            }
        }
    });
}
