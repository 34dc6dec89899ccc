//! The seed report's geometric inclusion test (report §3.2, Table 1; docs/design.md §3).
//!
//! # Sets
//! A sector `S(p, [r], [yaw], [pitch]) = { p + r·d(yaw, pitch) }`, with
//! `d(psi, gamma) = (cos gamma cos psi, cos gamma sin psi, sin gamma)`. Yaw intervals are
//! unwrapped (`[3, 3.5]` is valid) and compared modulo 2π.
//!
//! # Test
//! As in the report, the boundary of each sector is split into sub-intervals: the inner arc
//! (`r = r_lo`), the outer arc (`r = r_hi`) and the two bounding line segments (`yaw = yaw_lo`
//! and `yaw = yaw_hi`, `r` in `[r_lo, r_hi]`). The pairs interact as arc–arc (the 2D case of
//! the report's sphere–sphere circle, `x = (d² − r² + R²)/(2d)`, whose points must lie in both
//! arcs' angle ranges), segment–arc (segment–circle) and segment–segment. The result is
//! - `0` ([`Inclusion::Colliding`], complete overlap) if one sector lies inside the other;
//! - `[0,1]` ([`Inclusion::Undecided`], partial overlap) if two sub-intervals meet, or if
//!   they do not but the sets still overlap (a disk covering the hole of an annulus);
//! - `1` ([`Inclusion::Free`], no overlap) otherwise.
//!
//! With the boundaries apart, each connected piece of one boundary lies wholly inside or
//! wholly outside the other sector, so one sample point per piece decides containment and
//! overlap: `inner ⊂ outer` iff a sample of `inner`'s boundary is in `outer` and no sample of
//! `outer`'s boundary is in `inner`.
//!
//! Degenerate sectors are handled as the sets they are: `r_lo == r_hi` is an arc (a circle for
//! a full turn), `yaw_lo == yaw_hi` a segment, both (or `r_hi == 0`) a point; a yaw span of 2π
//! is a full annulus (or disk) without bounding lines.
//!
//! # Tolerances
//! Sub-intervals closer than 1e-9 (m, or rad for angles) count as meeting, so touching sets
//! are never `1`. Containment is tested on the inner sector shrunk by 1e-6 (m and rad), so a
//! sector touching the other's boundary from inside (Table 1, case 3) is `0`; so is one
//! poking out by less than that. The cut moves the apex by only 1e-6 m, so a sector with its
//! apex on the other's boundary and an edge along it stays touching and is `[0,1]`. In the
//! `f32` build (`intervade-f32`), where 1e-9 is below the resolution, the tolerances are
//! 2e-5 (touching), 1e-3 (containment cut) and 1e-6 (common plane).
//!
//! # Limits (not hidden)
//! - Only for sectors in a common plane: both pitch intervals at 0 and the same origin height
//!   (within 1e-12; 1e-6 in `f32`). Anything else is rejected with an error on
//!   `sector.pitch`: the report's "head-on" restriction. Use the interval test for 3D.
//! - End positions only, no radii, plain floating point: this test is **not** claimed sound.
//!   The sound test is [`test_motion_secondary`](crate::inclusion::test_motion_secondary).
//!   Its `0` is "one sector inside the other", not "every command collides" (docs/design.md §3).
//!
//! [`Inclusion::Colliding`]: crate::Inclusion::Colliding
//! [`Inclusion::Undecided`]: crate::Inclusion::Undecided
//! [`Inclusion::Free`]: crate::Inclusion::Free

mod classify;
mod pieces;
mod planar_sector;
mod plane;

pub use classify::test_sector_sector;
