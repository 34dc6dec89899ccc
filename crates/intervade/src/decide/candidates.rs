//! Candidate commands of the free set, streamed without allocation.

use super::SecondaryResult;
use crate::interval::Interval;
use crate::model::{Command, CommandBox, DIMS};
use crate::real::Real;

/// Braking: the least speed of `U` on the current heading (the command a cooperative
/// protocol keeps open, and `Fallback::Brake`).
#[inline]
pub(crate) fn braking(u: &CommandBox, current: &Command) -> Command {
    Command::new(u.speed.lo, current.yaw, current.pitch)
}

/// Whether `c` lies strictly outside the closed box `j` (then it is in a free slab).
#[inline]
pub(crate) fn outside(j: &CommandBox, c: &Command) -> bool {
    let v = [c.speed, c.yaw, c.pitch];
    (0..DIMS).any(|d| !j.get(d).contains(v[d]))
}

/// Whether `c` is outside every piece of every collision set.
pub(crate) fn free_of_boxes(results: &[SecondaryResult], c: &Command) -> bool {
    results.iter().all(|r| r.pieces.as_slice().iter().all(|j| outside(j, c)))
}

/// Calls `f` on candidates for the seed and bisect methods: `target` (the preferred
/// command in `U`), `current`, braking (the least speed of `U` on the current heading: the
/// command a cooperative protocol keeps open), the faces of each piece of a collision set
/// around `target`, and a `grid`-point lattice over `U`.
pub(crate) fn for_each_box_candidate(
    u: &CommandBox,
    target: &Command,
    current: &Command,
    results: &[SecondaryResult],
    grid: usize,
    mut f: impl FnMut(Command),
) {
    f(*target);
    f(*current);
    f(braking(u, current));
    for j in results.iter().flat_map(|r| r.pieces.as_slice()) {
        if outside(j, target) {
            continue;
        }
        for d in 0..DIMS {
            let side = j.get(d);
            // Just outside each face, kept inside U.
            for x in [side.lo.next_down(), side.hi.next_up()] {
                let x = crate::real::clamp(x, u.get(d).lo, u.get(d).hi);
                f(with_dim(target, d, x));
            }
        }
    }
    let axes = [lattice(u.speed, grid), lattice(u.yaw, grid), lattice(u.pitch, grid)];
    for i in 0..axes[0].1 {
        for k in 0..axes[1].1 {
            for m in 0..axes[2].1 {
                f(Command::new(axes[0].0[i], axes[1].0[k], axes[2].0[m]));
            }
        }
    }
}

/// Calls `f` on candidates of a paving: in each free box, the point nearest `target` and
/// the centre.
pub(crate) fn for_each_paving_candidate(free: &[CommandBox], target: &Command, mut f: impl FnMut(Command)) {
    for b in free {
        f(b.clamp(target));
        f(b.center());
    }
}

/// Up to 16 evenly spaced points of `i` (one, the midpoint, if degenerate or `n == 1`).
fn lattice(i: Interval, n: usize) -> ([Real; 16], usize) {
    let mut pts = [i.mid(); 16];
    if i.is_point() || n <= 1 {
        return (pts, 1);
    }
    let n = n.min(16);
    for (k, p) in pts.iter_mut().enumerate().take(n) {
        *p = crate::real::clamp(i.lo + (i.hi - i.lo) * (k as Real / (n - 1) as Real), i.lo, i.hi);
    }
    (pts, n)
}

fn with_dim(c: &Command, d: usize, x: Real) -> Command {
    match d {
        0 => Command::new(x, c.yaw, c.pitch),
        1 => Command::new(c.speed, x, c.pitch),
        _ => Command::new(c.speed, c.yaw, x),
    }
}
