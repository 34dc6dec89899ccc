//! A proof that every command of a box collides with a secondary: an inner bound, the dual
//! of the interval test's `Free`, cheap enough to run on every box the paving makes (no
//! time slices, one box of positions).
//!
//! It names, for every command `c` of the box, one moment at which the primary is inside
//! the contact ball of every position the secondary may occupy then:
//! - a secondary whose enclosure over `[0, H]` does not move (no rate: static obstacles) is
//!   met by path length, not by time. Every command travels at least `ℓ_max` along its
//!   heading by `H` (its speed is at least `speed.lo`, or its braking path at least the
//!   path's least length), continuously from 0, so for `0 <= ℓ <= ℓ_max` it is at
//!   `p + ℓ·d(c)`, in `p + ℓ·D` (`D` the direction enclosure of the box), at some time of
//!   `[0, H]`, whatever its speed: the speed spread of the box costs nothing;
//! - a moving one at one time `t` for every command: the primary in its enclosure at `t`
//!   (`p + t·V`, or the braking path's), the secondary in its enclosure at `t`.
//!
//! If the upper bound of `|x − q|²` over that position box minus the secondary's is below a
//! lower bound of `R²` (`R = rho + rho' + margin`), every command of the box comes closer
//! than `R` to every position the secondary may occupy at that moment: a certain collision
//! with every motion its model admits. `ℓ` and `t` are where the box's centre command comes
//! closest to the secondary's nominal position; any choice in range is sound.

use super::PrimaryMotion;
use crate::interval::{down, IBox3, Interval};
use crate::model::{direction_enclosure, CommandBox, Vec3};
use crate::real::{clamp, Real};
use crate::secondary::Prepared;

/// Whether every command of `commands` (whose motion is `primary`) is proved to collide
/// with every motion of `secondary` within `[0, horizon]`. `reach_lower` is a lower bound of
/// `rho + rho' + margin` (`model::contact_distance_lower`). `false` means only "not proved".
pub fn certain_collision(
    primary: &PrimaryMotion,
    commands: &CommandBox,
    secondary: &Prepared,
    reach_lower: Real,
    horizon: Real,
) -> bool {
    let whole = secondary.enclose_slice(0, 0.0, horizon);
    let (primary_at, secondary_at) = if whole.rate == IBox3::ZERO {
        // Still over the horizon: every position at every time lies in `whole.base`.
        let heading = Vec3::direction(commands.yaw.mid(), commands.pitch.mid());
        let longest = least_length(primary, commands, horizon);
        let length = clamp((whole.base.mid() - primary.position).dot(heading), 0.0, longest);
        let direction = direction_enclosure(commands.yaw, commands.pitch);
        (IBox3::point(primary.position) + direction.mul_interval(Interval::point(length)), whole.base)
    } else {
        let t = nominal_closest_time(primary, whole.base.mid(), whole.rate.mid(), horizon);
        (position_at(primary, t), secondary.enclose(t, t).base)
    };
    within(primary_at - secondary_at, reach_lower)
}

/// A lower bound of the path length every command of the motion has travelled by `horizon`:
/// `speed.lo·H` rounded down when it holds its command; the braking path's least length.
fn least_length(primary: &PrimaryMotion, commands: &CommandBox, horizon: Real) -> Real {
    match &primary.then {
        Some(path) => path.length_lower(horizon),
        // `s·H >= speed.lo·H >= down(speed.lo·H)`: the product is within half an ulp.
        None => down(commands.speed.lo * horizon).max(0.0),
    }
}

/// The primary's positions at time `t` for every command of the motion.
fn position_at(primary: &PrimaryMotion, t: Real) -> IBox3 {
    match &primary.then {
        Some(path) => path.enclose(t, t).base,
        None => IBox3::point(primary.position) + primary.velocity.mul_interval(Interval::point(t)),
    }
}

/// When the middle of the primary's velocities comes closest to `q + t·w`, within
/// `[0, horizon]` (plain floats: it only chooses the moment of the proof).
fn nominal_closest_time(primary: &PrimaryMotion, q: Vec3, w: Vec3, horizon: Real) -> Real {
    let (dp, dv) = (primary.position - q, primary.velocity.mid() - w);
    let a = dv.dot(dv);
    if a > 0.0 {
        clamp(-dp.dot(dv) / a, 0.0, horizon)
    } else {
        0.0
    }
}

/// Whether every vector of `x` is shorter than `reach_lower`: `|x|² <= norm2_upper(x)`
/// (rounded up) `< down(reach_lower²) <= reach_lower²`.
fn within(x: IBox3, reach_lower: Real) -> bool {
    reach_lower > 0.0 && x.norm2_upper() < down(reach_lower * reach_lower)
}
