//! The sound interval inclusion test (docs/design.md §3).
//!
//! Predicate: `∃ t ∈ [0, H], c ∈ [c], q ∈ Q(t): |p + t·v(c) − q| < R`, with
//! `R = rho + rho' + margin`. Time is cut into slices, bisected where undecided. On a slice
//! `[t0, t1]` the relative position is `X(t) = p + t·v − base − (t − t0)·w` with `v` in the
//! velocity box of `[c]` and `w` in the secondary's rate box. Two bounds decide a slice:
//! - box: `X` lies in an interval box; its mignitude norm is a lower bound of `|X|` and its
//!   magnitude norm an upper bound;
//! - projection: for a direction `n`, `n·X(t) >= n·p − max n·base + min(t0·m_v, t1·m_v − Δt·M_w)`
//!   (linear in `t`, so the minimum is at an end), `m_v = min n·v`, `M_w = max n·w`; if that
//!   bound exceeds `R·|n|` then `|X| >= R` on the whole slice.
//!
//! With a braking continuation (`PrimaryMotion::then`), slices past the step take the
//! primary's positions as an affine form too, `X(t) = (P − S) + (t − t0)·(V − W)`, and the
//! same two bounds.

use super::braking_memo::{BrakingSlices, Direct};
use crate::interval::{down, up, IBox3, Inclusion, Interval};
use crate::model::{BrakingPath, Vec3};
use crate::real::Real;
use crate::secondary::{Affine, Prepared};

/// Most slices one test evaluates (the time-bisection budget).
pub const MAX_SLICES: usize = 32;

/// Budget of the time bisection.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct TimeBisection {
    /// Slices evaluated at most per test (`<= MAX_SLICES`).
    pub max_slices: usize,
}

impl Default for TimeBisection {
    fn default() -> Self {
        Self { max_slices: 16 }
    }
}

/// The primary's motion for a box of commands: position `p` and velocity enclosure.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PrimaryMotion {
    /// Position now.
    pub position: Vec3,
    /// Enclosure of `v(c)` over the command box.
    pub velocity: IBox3,
    /// After its step the primary follows this path (`Continuation::Brake`); `None`: it
    /// holds `v(c)` over the whole horizon.
    pub then: Option<BrakingPath>,
    /// `Continuation::Stop`: a time from which every command of the box has the primary at
    /// rest. A test against a mover that may do anything ends there
    /// (`Prepared::watched_at_rest`): a contact after it finds the primary still, which passive
    /// safety allows (`docs/guarantee.md`, "Passive safety"). `None`: tests run over the whole
    /// horizon.
    pub rest_after: Option<Real>,
}

impl PrimaryMotion {
    /// Whether a test against `s` need not look at times from `t0` on: the primary is at rest
    /// there and `s` may do anything.
    #[inline]
    pub(crate) fn rests_from(&self, t0: Real, s: &Prepared) -> bool {
        self.rest_after.is_some_and(|r| t0 >= r) && !s.watched_at_rest()
    }

    /// The part of `[0, horizon]` a test against a secondary must look at: up to the rest
    /// time, unless the secondary is `watched` at rest.
    #[inline]
    pub(crate) fn test_horizon(&self, horizon: Real, watched: bool) -> Real {
        match self.rest_after {
            Some(r) if !watched => horizon.min(r),
            _ => horizon,
        }
    }
}

/// Outcome of one slice.
enum Slice {
    Free,
    Colliding,
    Undecided,
}

/// The three-valued test of a primary motion against one prepared secondary over `[0, horizon]`.
///
/// `reach` is `rho + rho' + margin`. Returns `Free` only if no command of the box can come
/// closer than `reach` to any position the secondary may occupy, at any time of the horizon.
pub fn test_motion_secondary(
    primary: &PrimaryMotion,
    secondary: &Prepared,
    reach: Real,
    horizon: Real,
    budget: TimeBisection,
) -> Inclusion {
    bisect_time(primary, secondary, reach, horizon, budget, false, &mut Direct).0
}

/// [`test_motion_secondary`] for a caller that asks only whether the box is free: `Free`
/// exactly when that test gives `Free`, but it stops at the first slice that stays undecided
/// (then no outcome but `Free` is excluded, and none but `Free` is asked for), so a box it
/// does not prove free may be `Undecided` where the whole bisection would find a colliding
/// slice.
pub(crate) fn test_free_or_not(
    primary: &PrimaryMotion,
    secondary: &Prepared,
    reach: Real,
    horizon: Real,
    budget: TimeBisection,
) -> Inclusion {
    bisect_time(primary, secondary, reach, horizon, budget, true, &mut Direct).0
}

/// [`test_motion_secondary`] (or, with `free_only`, [`test_free_or_not`]) reading the primary's
/// braking path from `memo` (a `BrakingMemo` only the tests of one decision share): the same
/// outcome.
pub(crate) fn test_remembering(
    primary: &PrimaryMotion,
    secondary: &Prepared,
    (reach, horizon, budget): (Real, Real, TimeBisection),
    free_only: bool,
    memo: &mut impl BrakingSlices,
) -> Inclusion {
    bisect_time(primary, secondary, reach, horizon, budget, free_only, memo).0
}

/// [`test_motion_secondary`] (or, with `free_only`, [`test_free_or_not`]), and the number of
/// slices it evaluated.
fn bisect_time(
    primary: &PrimaryMotion,
    secondary: &Prepared,
    reach: Real,
    horizon: Real,
    budget: TimeBisection,
    free_only: bool,
    memo: &mut impl BrakingSlices,
) -> (Inclusion, usize) {
    let max = budget.max_slices.clamp(1, MAX_SLICES);
    let run = (primary, secondary, reach, horizon, max, free_only);
    // The stack never holds more than `max` slices (see `bisect_time_within`): a stack sized to
    // the budget is not a kilobyte to clear per test.
    match max {
        ..=4 => bisect_time_within::<4>(run, memo),
        5..=8 => bisect_time_within::<8>(run, memo),
        9..=16 => bisect_time_within::<16>(run, memo),
        _ => bisect_time_within::<MAX_SLICES>(run, memo),
    }
}

/// The time bisection with a stack of `N >= max` slices. A split pops one slice and pushes
/// two only while `evaluations + pending + 2 <= max`, so the stack then holds at most
/// `max - evaluations <= max - 1` slices, and at first one.
fn bisect_time_within<const N: usize>(
    (primary, secondary, reach, horizon, max, free_only): (&PrimaryMotion, &Prepared, Real, Real, usize, bool),
    memo: &mut impl BrakingSlices,
) -> (Inclusion, usize) {
    let reach2_up = up(reach * reach);
    let reach2_down = down(reach * reach);
    // (t0, t1, node): node is the slice's index in the dyadic tree of [0, horizon].
    let mut stack = [(0.0, 0.0, 0usize); N];
    stack[0] = (0.0, horizon, 0);
    let mut len = 1;
    let mut evaluations = 0;
    let mut undecided = false;
    while len > 0 {
        len -= 1;
        let (t0, t1, node) = stack[len];
        if primary.rests_from(t0, secondary) {
            continue;
        }
        evaluations += 1;
        match slice(primary, secondary, reach2_up, reach2_down, (t0, t1, node), memo) {
            Slice::Free => {}
            Slice::Colliding => return (Inclusion::Colliding, evaluations),
            Slice::Undecided => {
                let m = 0.5 * (t0 + t1);
                // Split within the budget, unless the midpoint rounds to an end (a slice a
                // few ulps long): its halves would be copies of it.
                if evaluations + len + 2 <= max && t0 < m && m < t1 {
                    let (earlier, later) = ((t0, m, 2 * node + 1), (m, t1, 2 * node + 2));
                    // Each half may split only if `evaluations + len + 4 <= max`, whichever
                    // comes first (the second is tested one evaluation later, with one slice
                    // less pending), unless the first split. So if they cannot, the order
                    // changes no outcome: then the later half, which a mover's growing reach
                    // leaves undecided more often, goes first, and a test asking only whether
                    // the box is free may stop there. Otherwise the earlier half goes first.
                    let leaves = evaluations + len + 4 > max;
                    (stack[len], stack[len + 1]) = if leaves { (earlier, later) } else { (later, earlier) };
                    len += 2;
                } else if free_only {
                    // An undecided leaf: the outcome is not `Free`, whatever the rest gives.
                    return (Inclusion::Undecided, evaluations);
                } else {
                    undecided = true;
                }
            }
        }
    }
    (if undecided { Inclusion::Undecided } else { Inclusion::Free }, evaluations)
}

/// Lower bound of the distance `|X(t)|` over `[0, horizon]` minus `reach` (negative when a
/// collision cannot be excluded), from `slices` uniform slices.
pub fn clearance_motion_secondary(
    primary: &PrimaryMotion,
    secondary: &Prepared,
    reach: Real,
    horizon: Real,
    slices: usize,
) -> Real {
    let n = slices.max(1);
    let mut best = Real::INFINITY;
    for i in 0..n {
        let t0 = horizon * i as Real / n as Real;
        let t1 = horizon * (i + 1) as Real / n as Real;
        if primary.rests_from(t0, secondary) {
            break;
        }
        best = best.min(slice_distance_lower(primary, secondary, t0, t1));
    }
    best - reach
}

/// The primary's braking path over the slice, if the slice reaches past its step.
#[inline]
fn braking_slice(p: &PrimaryMotion, t0: Real, t1: Real) -> Option<Affine> {
    p.then.as_ref().filter(|path| t1 > path.hold).map(|path| path.enclose(t0, t1))
}

/// [`braking_slice`] of dyadic node `node`, read through `memo`.
#[inline]
fn braking_node(
    p: &PrimaryMotion,
    (t0, t1, node): (Real, Real, usize),
    memo: &mut impl BrakingSlices,
) -> Option<Affine> {
    let path = p.then.as_ref().filter(|path| t1 > path.hold)?;
    Some(path.enclose_along(&memo.along(path, node, t0, t1)))
}

/// `X = (P − S) + τ·(V − W)`, `τ ∈ [0, t1 − t0]`, both positions affine (primary `q`).
fn relative_box_affine(q: &Affine, a: &Affine, t0: Real, t1: Real) -> IBox3 {
    let tau = Interval::new_unchecked(0.0, up(t1 - t0));
    (q.base - a.base) + (q.rate - a.rate).mul_interval(tau)
}

/// Lower bound of `n · X` for two affine forms: `min n·P − max n·S + min(0, τ·(min n·V −
/// max n·W))`, linear in `τ`.
fn projection_lower_affine(q: &Affine, a: &Affine, n: Vec3, t0: Real, t1: Real) -> Real {
    let base = down(q.base.support_min(n) - a.base.support_max(n));
    let slope = down(q.rate.support_min(n) - a.rate.support_max(n));
    down(base + down(slope * up(t1 - t0)).min(0.0))
}

fn relative_box(p: &PrimaryMotion, a: &Affine, t0: Real, t1: Real) -> IBox3 {
    let tau = up(t1 - t0);
    IBox3::new(
        relative_interval(p.position.x, p.velocity.x, a.base.x, a.rate.x, t0, t1, tau),
        relative_interval(p.position.y, p.velocity.y, a.base.y, a.rate.y, t0, t1, tau),
        relative_interval(p.position.z, p.velocity.z, a.base.z, a.rate.z, t0, t1, tau),
    )
}

/// `{p + t·v − b − τ·w : t ∈ [t0, t1], τ ∈ [0, tau], v, b, w in their intervals}` on one axis.
///
/// Each end is a sum of four terms evaluated in floats and widened once: two products and
/// three additions err by at most `4u·Σ|terms|` (`u = ε/2`, first order), the widening
/// subtraction by `u·Σ` more; `4ε·Σ|terms| = 8u·Σ`, plus `MIN_POSITIVE` for underflow,
/// bounds both with room to spare.
#[inline]
fn relative_interval(p: Real, v: Interval, b: Interval, w: Interval, t0: Real, t1: Real, tau: Real) -> Interval {
    // t·v over t ∈ [t0, t1] (t0 >= 0) is spanned by its end products; τ·w by 0 and tau·w.
    let (tv_lo, tv_hi) = ((v.lo * t0).min(v.lo * t1), (v.hi * t0).max(v.hi * t1));
    let (tw_lo, tw_hi) = ((w.lo * tau).min(0.0), (w.hi * tau).max(0.0));
    let lo = p + tv_lo - b.hi - tw_hi;
    let hi = p + tv_hi - b.lo - tw_lo;
    let err = |a: Real, c: Real, d: Real, e: Real| {
        (a.abs() + c.abs() + d.abs() + e.abs()) * (4.0 * Real::EPSILON) + 4.0 * Real::MIN_POSITIVE
    };
    Interval::new_unchecked(lo - err(p, tv_lo, b.hi, tw_hi), hi + err(p, tv_hi, b.lo, tw_lo))
}

fn slice(
    p: &PrimaryMotion,
    s: &Prepared,
    reach2_up: Real,
    reach2_down: Real,
    (t0, t1, node): (Real, Real, usize),
    memo: &mut impl BrakingSlices,
) -> Slice {
    if let Some(q) = braking_node(p, (t0, t1, node), memo) {
        let a = s.enclose_slice(node, t0, t1);
        let x = relative_box_affine(&q, &a, t0, t1);
        return classify(x, reach2_up, reach2_down, |n| projection_lower_affine(&q, &a, n, t0, t1));
    }
    // Read in place when cached: an enclosure is twelve numbers.
    let computed;
    let a = match s.cached_slice(node) {
        Some(a) => a,
        None => {
            computed = s.enclose(t0, t1);
            &computed
        }
    };
    let x = relative_box(p, a, t0, t1);
    classify(x, reach2_up, reach2_down, |n| projection_lower(p, a, n, t0, t1))
}

/// The slice's outcome from the relative box `x` and a lower bound of `n · X`.
#[inline(always)]
fn classify(x: IBox3, reach2_up: Real, reach2_down: Real, lower_along: impl FnOnce(Vec3) -> Real) -> Slice {
    if x.norm2_lower() >= reach2_up {
        return Slice::Free;
    }
    if x.norm2_upper() < reach2_down {
        return Slice::Colliding;
    }
    let n = x.mid();
    let n2_up = IBox3::point(n).norm2_upper();
    if n2_up == 0.0 {
        return Slice::Undecided;
    }
    let lower = lower_along(n);
    // |X| >= n·X / |n| >= R  ⇐  n·X >= 0 and (n·X)² >= R²·|n|², all rounded the safe way.
    if lower > 0.0 && down(lower * lower) >= up(reach2_up * n2_up) {
        Slice::Free
    } else {
        Slice::Undecided
    }
}

/// Lower bound of `n · X(t)` over the slice (see the module comment).
fn projection_lower(p: &PrimaryMotion, a: &Affine, n: Vec3, t0: Real, t1: Real) -> Real {
    let np = IBox3::point(p.position).support_min(n);
    let base = down(np - a.base.support_max(n));
    let m_v = p.velocity.support_min(n);
    let m_w = a.rate.support_max(n);
    // t0·m_v and t1·m_v − (t1 − t0)·m_w, rounded down: t1 − t0 lies in [down, up] of its
    // rounding, and its product with m_w is largest at the upper end when m_w >= 0, else at
    // the lower one (rounding is monotone).
    let f0 = down(t0 * m_v);
    let span = if m_w >= 0.0 { up(t1 - t0) } else { down(t1 - t0) };
    let f1 = down(down(t1 * m_v) - up(span * m_w));
    down(base + f0.min(f1))
}

/// Lower bound of `|X(t)|` over the slice: the better of the box and projection bounds.
fn slice_distance_lower(p: &PrimaryMotion, s: &Prepared, t0: Real, t1: Real) -> Real {
    if let Some(q) = braking_slice(p, t0, t1) {
        let a = s.enclose(t0, t1);
        let x = relative_box_affine(&q, &a, t0, t1);
        return distance_lower(x, |n| projection_lower_affine(&q, &a, n, t0, t1));
    }
    let a = s.enclose(t0, t1);
    let x = relative_box(p, &a, t0, t1);
    distance_lower(x, |n| projection_lower(p, &a, n, t0, t1))
}

/// The better of the box bound of `|X|` and the projection bound `lower_along(n) / |n|`.
#[inline(always)]
fn distance_lower(x: IBox3, lower_along: impl FnOnce(Vec3) -> Real) -> Real {
    let by_box = crate::real::sqrt(x.norm2_lower()).next_down().max(0.0);
    let n = x.mid();
    let norm = crate::real::sqrt(IBox3::point(n).norm2_upper()).next_up();
    if norm == 0.0 || !norm.is_finite() {
        return by_box;
    }
    let by_projection = (lower_along(n) / norm).next_down();
    by_box.max(by_projection)
}

#[cfg(test)]
mod tests {
    use super::relative_interval;
    use crate::interval::Interval;
    use crate::real::Real;
    use inari::{interval as exact, Interval as Oracle};
    use proptest::prelude::*;

    /// Ranges of positions, velocities and times.
    const P: Real = 1e4;
    const V: Real = 50.0;
    const T: Real = 10.0;

    fn ordered(a: Real, b: Real) -> Interval {
        Interval::new_unchecked(a.min(b), a.max(b))
    }

    /// A [`Real`] as the oracle's `f64`: exact (the identity in the `f64` build).
    #[allow(clippy::useless_conversion)]
    fn wide(x: Real) -> f64 {
        x.into()
    }

    fn oracle(i: Interval) -> Oracle {
        exact!(wide(i.lo), wide(i.hi)).unwrap()
    }

    /// A primary at the origin against a static point at `(1, 0, 0)`, reach 1: every slice
    /// touches, so every slice is undecided and the bisection runs to its budget.
    fn touching(horizon: Real) -> (usize, super::Inclusion) {
        use crate::interval::IBox3;
        use crate::model::Vec3;
        use crate::secondary::Secondary;
        let primary =
            super::PrimaryMotion { position: Vec3::ZERO, velocity: IBox3::ZERO, then: None, rest_after: None };
        let s = Secondary::sphere(Vec3::new(1.0, 0.0, 0.0), 0.0).unwrap().prepare(horizon).unwrap();
        let budget = super::TimeBisection { max_slices: super::MAX_SLICES };
        let (inclusion, evaluations) =
            super::bisect_time(&primary, &s, 1.0, horizon, budget, false, &mut super::Direct);
        (evaluations, inclusion)
    }

    /// A slice whose midpoint rounds to an end (here the whole horizon, the least positive
    /// subnormal) is not split into a copy of itself: it is an undecided leaf.
    #[test]
    fn time_bisection_stops_when_halving_makes_no_progress() {
        let (evaluations, inclusion) = touching(Real::from_bits(1));
        assert_eq!(inclusion, super::Inclusion::Undecided);
        assert_eq!(evaluations, 1);
        // Two ulps: one useful split, then leaves.
        let (evaluations, _) = touching(Real::from_bits(2));
        assert_eq!(evaluations, 3);
        // An ordinary horizon still uses its budget.
        let (evaluations, inclusion) = touching(1.0);
        assert_eq!(inclusion, super::Inclusion::Undecided);
        assert!(evaluations > 16, "{evaluations}");
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 20_000, failure_persistence: None, ..ProptestConfig::default() })]

        /// The single-widening sum encloses inari's enclosure of the same expression (in
        /// `f64` from the same inputs, so it holds the exact set in both builds).
        #[test]
        fn relative_interval_encloses_the_exact_set(
            p in -P..P, v in (-V..V, -V..V), b in (-P..P, -P..P), w in (-V..V, -V..V), t0 in 0.0..T, dt in 0.0..T,
        ) {
            let (v, b, w) = (ordered(v.0, v.1), ordered(b.0, b.1), ordered(w.0, w.1));
            let t1 = t0 + dt;
            let tau = crate::interval::up(t1 - t0);
            let ours = relative_interval(p, v, b, w, t0, t1, tau);
            let t = exact!(wide(t0), wide(t1)).unwrap();
            let taus = exact!(0.0, wide(tau)).unwrap();
            let truth = Oracle::try_from((wide(p), wide(p))).unwrap() + t * oracle(v) - oracle(b) - taus * oracle(w);
            prop_assert!(wide(ours.lo) <= truth.inf() && truth.sup() <= wide(ours.hi), "{ours:?} misses {truth:?}");
        }
    }
}
