//! The figures' colours.

use plotters::style::RGBColor;

/// Proved free (command space).
pub const FREE: RGBColor = RGBColor(120, 200, 120);
/// May collide (command space), secondaries' positions (space).
pub const COLLISION: RGBColor = RGBColor(220, 60, 50);
/// Not proved free, not known to collide.
pub const UNKNOWN: RGBColor = RGBColor(205, 205, 205);
/// The chosen command.
pub const CHOSEN: RGBColor = RGBColor(0, 0, 0);
/// The preferred command.
pub const PREFERRED: RGBColor = RGBColor(30, 90, 200);
/// The primary's sector.
pub const PRIMARY: RGBColor = RGBColor(30, 90, 200);
/// Reachable boxes of secondaries.
pub const REACH: RGBColor = RGBColor(240, 150, 40);

/// A colour per agent or method, cycling through a qualitative palette (Tableau 10).
pub fn series(i: usize) -> RGBColor {
    const P: [RGBColor; 10] = [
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
    P[i % P.len()]
}
