//! A proof of `Free` over the whole horizon from a mover's speed limit alone (no reachable
//! sets, no slices): the fast path's first test of a random or cooperative neighbour, which
//! then need not be prepared at all.
//!
//! The mover is within `s·t` of a point of the box `Q` at time `t` ([`ReachBall`]), so for a
//! point direction `n`, `n·q(t) <= max n·Q + s·t·|n|` (Cauchy–Schwarz). The primary is at
//! `p + t·v`, `v` in the velocity box `V`, so `n·(x(t) − q(t)) >= A + t·B` with
//! `A = n·p − max n·Q` and `B = min n·V − s·|n|`: linear in `t`, least at an end of
//! `[0, H]`. If that least value is at least `R·|n| > 0`, then `|x(t) − q(t)| >= R` for every
//! time, command and mover position: no collision.
//!
//! With a braking continuation (`PrimaryMotion::then`) the primary is, past its step, at
//! `start + ℓ·d` with `d` in the path's direction box and `0 <= ℓ <= speed.hi·t` (its speed
//! stays within `[speed_min, speed.hi]`, `speed_min >= 0`), so `n·(ℓ·d) >= t·min(0,
//! speed.hi·min n·d)` and `n·start >= min n·start`: both enter `A` and `B` as minima.

use super::PrimaryMotion;
use crate::interval::{down, up, IBox3};
use crate::real::{sqrt, Real};
use crate::secondary::ReachBall;

/// Whether the primary's motion is proved free of the mover over `[0, horizon]`, `reach`
/// being `rho + rho' + margin`. `false` means only "not proved this way".
pub(crate) fn free_of_reach_ball(primary: &PrimaryMotion, ball: &ReachBall, reach: Real, horizon: Real) -> bool {
    // Any direction is sound; this one, from the mover's box to the primary at mid-horizon,
    // is the one a straight-line encounter makes tightest.
    let n = primary.position + primary.velocity.mid() * (0.5 * horizon) - ball.position.mid();
    let n2_up = IBox3::point(n).norm2_upper();
    if !(n2_up > 0.0 && n2_up.is_finite()) {
        return false;
    }
    // |n| <= √(n2_up), and the rounded root is within half an ulp of the exact one.
    let norm_up = up(sqrt(n2_up));
    let np = IBox3::point(primary.position).support_min(n);
    let nv = primary.velocity.support_min(n);
    let (np, nv) = match &primary.then {
        None => (np, nv),
        // The braking path's positions (module comment): the least of both motions.
        Some(path) => {
            let braked = down(path.speed.hi * path.direction.support_min(n)).min(0.0);
            (np.min(path.start.support_min(n)), nv.min(braked))
        }
    };
    let a = down(np - ball.position.support_max(n));
    let b = down(nv - up(ball.speed * norm_up));
    // min(A, A + H·B) >= a + min(0, H·b): H >= 0 is exact and b <= B.
    let lower = down(a + down(b * horizon).min(0.0));
    // |x − q| >= n·(x − q)/|n| >= R  ⇐  lower > 0 and lower² >= R²·|n|², rounded the safe way.
    lower > 0.0 && down(lower * lower) >= up(up(reach * reach) * n2_up)
}

#[cfg(test)]
mod tests {
    use super::{free_of_reach_ball, PrimaryMotion};
    use crate::interval::{IBox3, Interval};
    use crate::model::{BrakingPath, Vec3};
    use crate::real::Real;
    use crate::secondary::ReachBall;

    /// A primary at the origin at 1 m/s along +x, for `horizon` 1 s, reach 1 m, against a mover
    /// of speed limit 1 m/s at `(x, 0, 0)`.
    fn free(x: Real, braking: bool) -> bool {
        let v = Vec3::new(1.0, 0.0, 0.0);
        let then = braking.then(|| {
            let d = IBox3::point(v);
            BrakingPath::new(IBox3::point(Vec3::ZERO), d, Interval::point(1.0), 0.5, 1.0, 0.0)
        });
        let primary = PrimaryMotion { position: Vec3::ZERO, velocity: IBox3::point(v), then, rest_after: None };
        let ball = ReachBall { position: IBox3::point(Vec3::new(x, 0.0, 0.0)), speed: 1.0 };
        free_of_reach_ball(&primary, &ball, 1.0, 1.0)
    }

    /// Head on, they close at up to 2 m/s: 2.9 m apart they may come within 0.9 m in the second
    /// (not proved), 3.1 m apart they cannot. Behind the primary, 1.5 m, the mover cannot
    /// close in while the primary holds its speed away from it; within reach now, nothing is.
    #[test]
    fn proves_only_what_the_speeds_allow() {
        assert!(!free(2.9, false));
        assert!(free(3.1, false));
        assert!(free(-1.5, false));
        assert!(!free(-0.9, false));
        // Braking: toward the mover it only shortens the path; away from it the bound takes
        // the primary as possibly stopped, so only a wider gap is proved.
        assert!(!free(2.9, true));
        assert!(free(3.1, true));
        assert!(free(-3.1, true));
    }
}
