//! The clearance kept from a neighbour on top of the radii (`docs/swarm.md`, margins). From
//! afar, the buffer. A pair already within it may close to half its gap, down to a floor of
//! a tenth of the buffer, and a pair within the floor (after a fallback) may not close at
//! all: gaps never shrink to nothing, where not even holding still could be proved for the
//! next step.

/// The margin (m) for a pair whose surfaces are `gap` apart (lower bound), at distance
/// `scale` from the origin (for the rounding slack), with `buffer` kept from afar.
pub(crate) fn pair_margin(gap: f64, scale: f64, buffer: f64) -> f64 {
    if buffer <= 0.0 {
        return 0.0;
    }
    let floor = 0.1 * buffer;
    // The slack keeps the margin below the gap despite the rounding of the distance.
    let kept = (0.5 * gap).max(gap.min(floor)) - 1e-9 * (1.0 + scale);
    kept.clamp(0.0, buffer)
}
