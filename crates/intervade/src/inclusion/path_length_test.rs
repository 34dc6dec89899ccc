//! The interval test against a secondary that does not move, by path length instead of time.
//!
//! Every command of a box moves along its heading `d(c)`, in the direction enclosure `D` of
//! the box, and has travelled at most `ℓ_max` by `H` (`speed.hi·H` rounded up, or the braking
//! path's greatest length): all its positions over `[0, H]` lie in `{p + ℓ·D : ℓ in [0,
//! ℓ_max]}`. Against a secondary whose positions all lie in one box `Q` at every time of the
//! horizon, that set is what matters, not when it is visited: it is the motion of a unit
//! speed along `D` over a "horizon" `ℓ_max`, tested against the fixed obstacle `Q` by
//! [`test_motion_secondary`]. Slicing lengths rather than times, a slice no longer spans
//! `[t0·speed.lo, t1·speed.hi]`: the speed spread of the box costs nothing.
//!
//! Only `Free` is a proof here: a colliding length slice may lie beyond the lengths some
//! commands reach, so any other outcome is `Undecided`.

use super::{test_motion_secondary, PrimaryMotion, TimeBisection};
use crate::interval::{up, IBox3, Inclusion};
use crate::model::{CommandBox, Vec3};
use crate::real::Real;
use crate::secondary::{Motion, Obstacle, Prepared, Secondary};

/// The box holding every position of `secondary` over `[0, horizon]`, when it does not move:
/// its enclosure of the whole horizon has no rate and is its enclosure at time 0.
pub(crate) fn still_positions(secondary: &Prepared, horizon: Real) -> Option<IBox3> {
    let whole = secondary.enclose_slice(0, 0.0, horizon);
    (whole.rate == IBox3::ZERO && whole.base == secondary.enclose(0.0, 0.0).base).then_some(whole.base)
}

/// The test of every command of `b` (motion `primary`, heading enclosure `direction`) against
/// a secondary of radius `radius` whose positions stay in `still` (`still_positions`):
/// `Free` (a proof) or `Undecided`.
pub(crate) fn test_along_path(
    primary: &PrimaryMotion,
    b: &CommandBox,
    direction: IBox3,
    (still, radius): (IBox3, Real),
    reach: Real,
    horizon: Real,
    budget: TimeBisection,
) -> Inclusion {
    let longest = match &primary.then {
        Some(path) => path.length_upper(horizon),
        // `s·H <= speed.hi·H <= up(speed.hi·H)`: the product is within half an ulp.
        None => up(b.speed.hi * horizon),
    };
    let (lo, hi) = (Vec3::new(still.x.lo, still.y.lo, still.z.lo), Vec3::new(still.x.hi, still.y.hi, still.z.hi));
    let Ok(obstacle) = Secondary::new(Motion::Static(Obstacle::Aabb { min: lo, max: hi }), radius) else {
        return Inclusion::Undecided;
    };
    let Ok(obstacle) = obstacle.prepare(longest) else { return Inclusion::Undecided };
    let unit_speed = PrimaryMotion { position: primary.position, velocity: direction, then: None, rest_after: None };
    match test_motion_secondary(&unit_speed, &obstacle, reach, longest, budget) {
        Inclusion::Free => Inclusion::Free,
        _ => Inclusion::Undecided,
    }
}

#[cfg(test)]
mod tests {
    use super::{still_positions, test_along_path};
    use crate::inclusion::{test_motion_secondary, PrimaryMotion, TimeBisection};
    use crate::interval::{Inclusion, Interval};
    use crate::model::{direction_enclosure, CommandBox, Vec3};
    use crate::secondary::Secondary;

    /// Speeds from 0: every time slice holds the primary's start, so time slices cannot
    /// prove free a pillar beside its path (0.85 m from every heading, contact 0.8 m), and
    /// length slices can.
    #[test]
    fn length_slices_prove_what_time_slices_cannot() {
        let b = CommandBox {
            speed: Interval::new_unchecked(0.0, 2.0),
            yaw: Interval::new_unchecked(-0.3, 0.3),
            pitch: Interval::point(0.0),
        };
        let direction = direction_enclosure(b.yaw, b.pitch);
        let primary =
            PrimaryMotion { position: Vec3::ZERO, velocity: b.velocity_enclosure(), then: None, rest_after: None };
        let pillar = Secondary::sphere(Vec3::new(1.0, 1.2, 0.0), 0.3).unwrap().prepare(1.0).unwrap();
        let budget = TimeBisection::default();
        assert_eq!(test_motion_secondary(&primary, &pillar, 0.8, 1.0, budget), Inclusion::Undecided);
        let still = (still_positions(&pillar, 1.0).unwrap(), pillar.radius);
        assert_eq!(test_along_path(&primary, &b, direction, still, 0.8, 1.0, budget), Inclusion::Free);
        // Closer than contact, it is not proved (and a colliding length is never `Colliding`).
        let near = Secondary::sphere(Vec3::new(1.0, 0.9, 0.0), 0.3).unwrap().prepare(1.0).unwrap();
        let still = (still_positions(&near, 1.0).unwrap(), near.radius);
        assert_eq!(test_along_path(&primary, &b, direction, still, 0.8, 1.0, budget), Inclusion::Undecided);
        // A mover is not still.
        let mover = Secondary::constant_velocity(Vec3::new(1.0, 1.2, 0.0), Vec3::new(0.1, 0.0, 0.0), 0.3).unwrap();
        assert!(still_positions(&mover.prepare(1.0).unwrap(), 1.0).is_none());
    }
}
