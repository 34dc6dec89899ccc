//! A straight path that holds its speed for one step, then brakes: what `Continuation::Brake`
//! assumes of the primary after the step, and of a braking cooperative neighbour
//! (`docs/guarantee.md`, "Braking continuation").
//!
//! Commands are held a step, so braking is step-wise: over `[0, hold]` the speed is `s`, in
//! the `k`-th step after it `max(s − k·a·dt, s_min)` (`dt = hold`). With `u = t − hold`,
//! that speed lies between continuous braking from `s − a·dt` and from `s`:
//! `σ(s − a·dt, u) <= s_k <= σ(s, u)`, `σ(v, u) = max(v − a·u, s_min)`, since `k·dt` lies in
//! `[u, u + dt]`. Path lengths are enclosed by integrating both bounds.

use crate::interval::{down, up, IBox3, Interval};
use crate::real::Real;
use crate::secondary::Affine;

/// `start + direction · L(t)`, `L` the path length of the held-then-braking speed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BrakingPath {
    /// Positions at `t = 0`.
    pub start: IBox3,
    /// Enclosure of the (unit) direction, held throughout.
    pub direction: IBox3,
    /// Speeds held over `[0, hold]`.
    pub speed: Interval,
    /// The step (s): how long the speed is held, and the length of each braking step.
    pub hold: Real,
    /// Deceleration (m/s², `>= 0`).
    pub accel: Real,
    /// Least speed (m/s): braking stops there.
    pub speed_min: Real,
    /// What every slice reads: the slowest braking's start speed, when the slowest and the
    /// fastest braking reach `speed_min`, and `a/2` enclosed (see [`braked_length`]).
    slowest: Real,
    stops: [Interval; 2],
    half_accel: Interval,
}

/// A braking path over one slice, along its direction: the path lengths at the slice start
/// and the speeds over the slice.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Along {
    pub(crate) length: Interval,
    pub(crate) speeds: Interval,
}

impl BrakingPath {
    /// The path from `start` along `direction` at `speed` for `hold`, then braking at `accel`
    /// down to `speed_min`.
    pub fn new(start: IBox3, direction: IBox3, speed: Interval, hold: Real, accel: Real, speed_min: Real) -> Self {
        let half_accel = Interval::point(accel).scale(0.5);
        let stops = [Interval::point(0.0); 2];
        let mut path = Self { start, direction, speed, hold, accel, speed_min, slowest: 0.0, stops, half_accel };
        // Speed of the slowest braking: continuous from one step of deceleration below
        // `speed.lo`.
        path.slowest = down(speed.lo - up(accel * hold)).max(speed_min).min(speed.lo);
        path.stops = [stop_time(path.slowest, accel, speed_min), stop_time(speed.hi, accel, speed_min)];
        path
    }

    /// An upper bound of the time from which every speed of the box is at `speed_min`:
    /// `hold + (s_hi − s_min)/a` rounded up, since step-wise braking is at or below continuous
    /// braking from `s_hi` (module comment); 0 when every speed of the box is `speed_min`
    /// already (held, then kept). Infinite when the path never brakes (`a <= 0`).
    pub fn rest_time(&self) -> Real {
        if self.speed.hi <= self.speed_min {
            return 0.0;
        }
        if self.accel <= 0.0 {
            return Real::INFINITY;
        }
        up(self.hold + self.stops[1].hi)
    }

    /// Positions over `[t0, t1]` (`0 <= t0 <= t1`).
    pub fn enclose(&self, t0: Real, t1: Real) -> Affine {
        self.enclose_along(&self.along(t0, t1))
    }

    /// What [`BrakingPath::enclose`] reads of the path over `[t0, t1]` besides its start and
    /// direction: a function of the speeds, the step, the deceleration and `speed_min` alone.
    pub(crate) fn along(&self, t0: Real, t1: Real) -> Along {
        Along {
            length: Interval::new_unchecked(self.length_lower(t0), self.length_upper(t0)),
            speeds: Interval::new_unchecked(self.speed_lower(t1), self.speed_upper(t0)),
        }
    }

    /// The positions over a slice from what the path does along its direction there.
    #[inline]
    pub(crate) fn enclose_along(&self, a: &Along) -> Affine {
        Affine { base: self.start + self.direction.mul_interval(a.length), rate: self.direction.mul_interval(a.speeds) }
    }

    fn speed_lower(&self, t: Real) -> Real {
        if t <= self.hold {
            return self.speed.lo;
        }
        // σ decreases with u: round u up.
        braked_speed(self.slowest, up(t - self.hold), self.accel, self.speed_min).lo
    }

    fn speed_upper(&self, t: Real) -> Real {
        if t <= self.hold {
            return self.speed.hi;
        }
        braked_speed(self.speed.hi, down(t - self.hold).max(0.0), self.accel, self.speed_min).hi
    }

    /// A lower bound of the path length at time `t` of every speed of the box.
    pub(crate) fn length_lower(&self, t: Real) -> Real {
        let held = product(self.speed.lo, t.min(self.hold));
        if t <= self.hold {
            return held.lo;
        }
        // The braked length grows with u: round u down.
        let u = down(t - self.hold).max(0.0);
        (held + braked_length(self.slowest, self.stops[0], u, self.accel, self.half_accel, self.speed_min)).lo.max(0.0)
    }

    /// An upper bound of the path length at time `t` of every speed of the box.
    pub(crate) fn length_upper(&self, t: Real) -> Real {
        let held = product(self.speed.hi, t.min(self.hold));
        if t <= self.hold {
            return held.hi;
        }
        let u = up(t - self.hold);
        (held + braked_length(self.speed.hi, self.stops[1], u, self.accel, self.half_accel, self.speed_min)).hi
    }
}

/// `[x·y]` rounded outward: `Interval::point(x) * Interval::point(y)` bit for bit (its four
/// corner products are this one product), in one multiplication.
#[inline(always)]
fn product(x: Real, y: Real) -> Interval {
    let p = x * y;
    Interval::new_unchecked(down(p), up(p))
}

/// `σ(v, u) = max(v − a·u, s_min)`, enclosed. Inlined: each caller reads one end, and the
/// other is then not computed (so for `braked_length`).
#[inline(always)]
fn braked_speed(v: Real, u: Real, a: Real, s_min: Real) -> Interval {
    let s = Interval::point(v) - product(a, u);
    Interval::new_unchecked(s.lo.max(s_min), s.hi.max(s_min))
}

/// `u_stop = (v − s_min)/a`, enclosed: when braking from `v` reaches `s_min` (unused, a
/// point 0, when `a <= 0` or `v <= s_min`).
fn stop_time(v: Real, a: Real, s_min: Real) -> Interval {
    if a <= 0.0 || v <= s_min {
        return Interval::point(0.0);
    }
    (Interval::point(v) - Interval::point(s_min))
        .checked_div(Interval::point(a))
        .unwrap_or_else(|| unreachable!("a > 0 and finite operands"))
}

/// `∫₀ᵘ σ(v, w) dw`, enclosed: `v·u − a·u²/2 + a·e²/2` with `e = max(u − u_stop, 0)` and
/// `u_stop = (v − s_min)/a` from [`stop_time`] (the second term gives back what the parabola
/// loses after the stop). Exact in real arithmetic, so its interval evaluation encloses it.
/// `half_a` is `a/2` enclosed (`Interval::point(a).scale(0.5)`); both squares are `>= 0`, so
/// their products by it take `mul_nonnegative` (bit for bit `*`).
#[inline(always)]
fn braked_length(v: Real, stop: Interval, u: Real, a: Real, half_a: Interval, s_min: Real) -> Interval {
    if a <= 0.0 {
        return product(v, u);
    }
    if v <= s_min {
        return product(s_min, u);
    }
    let e = Interval::point(u) - stop;
    let e = Interval::new_unchecked(e.lo.max(0.0), e.hi.max(0.0));
    product(v, u) - half_a.mul_nonnegative(Interval::point(u).sqr()) + half_a.mul_nonnegative(e.sqr())
}
