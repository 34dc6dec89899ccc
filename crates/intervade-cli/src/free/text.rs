//! The human-readable output of `intervade free`.

use super::report::{BoxOut, CommandOut, FreeReport};
use core::fmt::Write;
use intervade_sim::TextTable;

/// `[lo, hi]` with 3 decimals.
fn range(r: [f64; 2], scale: f64) -> String {
    format!("[{:.3}, {:.3}]", r[0] * scale, r[1] * scale)
}

/// `speed × yaw (deg) × pitch (deg)`.
pub fn box_text(b: &BoxOut) -> String {
    let deg = 1f64.to_degrees();
    format!("{} × {} × {}", range(b.speed, 1.0), range(b.yaw, deg), range(b.pitch, deg))
}

fn command_text(c: &CommandOut) -> String {
    format!("speed {:.3} m/s, yaw {:.2}° ({:.4} rad), pitch {:.2}°", c.speed, c.yaw_deg, c.yaw, c.pitch_deg)
}

/// The report as text for a terminal.
pub fn render(r: &FreeReport) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "problem: {}   method: {}   tests: {}", r.problem, r.method, r.tests);
    let _ = writeln!(out, "admissible U (speed m/s × yaw deg × pitch deg): {}", box_text(&r.admissible));
    let _ = writeln!(out, "preferred: {}", command_text(&r.preferred));
    let mut t = TextTable::new(["#", "name", "type", "radius", "test of U", "collision box J", "pieces", "check"]);
    for s in &r.secondaries {
        let j = s.collision_box.as_ref().map(box_text).unwrap_or_else(|| "-".to_string());
        t.push([
            s.index.to_string(),
            s.name.clone(),
            s.kind.to_string(),
            format!("{}", s.radius),
            s.test.into(),
            j,
            s.pieces.len().to_string(),
            s.check.into(),
        ]);
    }
    out.push('\n');
    out.push_str(&t.render());
    out.push_str(&split_pieces(r));
    out.push('\n');
    match r.free_set.paving {
        Some(p) => {
            let _ = writeln!(
                out,
                "free set: {} proved-free boxes ({} colliding, {} undecided, {} tested, {} dropped)",
                p.free, p.colliding, p.undecided, p.tested, p.free_dropped
            );
        }
        None if r.free_set.refined => {
            let _ = writeln!(
                out,
                "free set: U minus the pieces of the collision boxes above, plus the commands in them proved free alone \
                 (refine)"
            );
        }
        None => {
            let _ = writeln!(out, "free set: U minus the pieces of the collision boxes above");
        }
    }
    let fallback = match r.fallback {
        Some(f) => format!(
            "yes ({})",
            serde_json::to_value(f).map(|v| v.as_str().unwrap_or("").to_string()).unwrap_or_default()
        ),
        None => "no".into(),
    };
    let _ = writeln!(out, "chosen command: {}", command_text(&r.command));
    let _ = writeln!(
        out,
        "proved free: {}   preferred proved free: {}   fallback: {}   check (chosen command alone): {}",
        yes(r.proved_free),
        yes(r.preferred_free),
        fallback,
        if r.check_all_free { "1 for every secondary" } else { "not 1 for every secondary" }
    );
    out
}

/// The pieces of each J split in more than one (a J in one piece is its own piece), one
/// per line: a J is their hull, so it alone overstates the collision set.
fn split_pieces(r: &FreeReport) -> String {
    let mut out = String::new();
    for s in r.secondaries.iter().filter(|s| s.pieces.len() > 1) {
        let _ = writeln!(out, "pieces of {} {}:", s.index, s.name);
        for p in &s.pieces {
            let _ = writeln!(out, "  {}", box_text(p));
        }
    }
    if !out.is_empty() {
        out.insert(0, '\n');
    }
    out
}

fn yes(b: bool) -> &'static str {
    if b {
        "yes"
    } else {
        "no"
    }
}
