//! Oracle test of the `f32` core's interval arithmetic against `inari` (the `f32` twin of
//! `tests/interval_oracle.rs`; semantics and the argument:
//! `docs/intervals.md`, section "f32").
//!
//! The operands are `f32` intervals; inari computes in `f64` on the same numbers (every `f32`
//! is an `f64`). For a single operation inari's result is the tightest `f64` interval
//! `[A, B]` around the exact range `[L, U]`: `A` is `L` rounded down to `f64`, `B` is `U`
//! rounded up. Our bounds are `f32`, hence `f64`, numbers, so `ours.lo <= L` holds exactly
//! when `ours.lo <= A` (`A` is the largest `f64` not above `L`), and likewise for `hi`: the
//! check `ours ⊇ inari` is then equivalent to containment of the exact range, with no false
//! alarm and no miss. For a composed expression (the box bounds), or where inari counts a
//! critical point of sin/cos in conservatively, inari's interval may be wider than the exact
//! range by a few `f64` rounding steps: `ours ⊇ inari` still proves containment, and could
//! only raise a false alarm within 2^-29 of an `f32` ulp.
//!
//! Run: `cargo test --release --test interval_oracle_f32` in `crates/intervade-oracle`
//! (x86-64; inari needs AVX + FMA: that package alone is built with `-C target-cpu=haswell`,
//! see its Cargo.toml; and Debian's `libgmp-dev libmpfr-dev`).

use core::f32::consts::{FRAC_PI_2, PI, TAU};

use inari::Interval as Ix;
use intervade_f32::{IBox3, Interval, Vec3};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, RngSeed};

/// Cases per property (override for a deeper run: `INTERVADE_ORACLE_CASES=2000000`).
const CASES: u32 = 20_000;

/// Deterministic configuration: fixed seed, no persistence file; only the case count can be
/// raised, through `INTERVADE_ORACLE_CASES`.
fn config() -> Config {
    let cases = std::env::var("INTERVADE_ORACLE_CASES").ok().and_then(|s| s.parse().ok()).unwrap_or(CASES);
    Config {
        cases,
        rng_algorithm: RngAlgorithm::XorShift,
        rng_seed: RngSeed::Fixed(0x0F32_0C1E),
        failure_persistence: None,
        ..Config::default()
    }
}

// ---------------------------------------------------------------------------------------
// Conversions and the containment predicate.
// ---------------------------------------------------------------------------------------

fn ix(x: Interval) -> Ix {
    Ix::try_from((f64::from(x.lo), f64::from(x.hi))).expect("valid interval")
}

fn ixp(x: f32) -> Ix {
    Ix::try_from((f64::from(x), f64::from(x))).expect("finite point")
}

/// Whether `ours` is a well-formed interval containing the enclosure `tight`.
fn encloses(ours: Interval, tight: Ix) -> bool {
    if ours.lo.is_nan() || ours.hi.is_nan() || ours.lo > ours.hi {
        return false;
    }
    tight.is_empty() || (f64::from(ours.lo) <= tight.inf() && tight.sup() <= f64::from(ours.hi))
}

// ---------------------------------------------------------------------------------------
// Generators.
// ---------------------------------------------------------------------------------------

/// `2^e` exactly, for a normal `f32` exponent.
fn pow2(e: i32) -> f32 {
    assert!((-126..=127).contains(&e));
    f32::from_bits(((e + 127) as u32) << 23)
}

/// `m · 2^e` with a random mantissa `m` in `[1, 2)`.
fn scaled(e_lo: i32, e_hi: i32) -> impl Strategy<Value = f32> {
    (1.0f32..2.0, e_lo..=e_hi).prop_map(|(m, e)| m * pow2(e))
}

/// A non-negative finite value of mixed magnitude.
fn magnitude() -> BoxedStrategy<f32> {
    prop_oneof![
        1 => (1u32..(1u32 << 23)).prop_map(f32::from_bits), // subnormal
        3 => scaled(-126, -10),                             // tiny
        6 => scaled(-4, 4),                                 // ~1
        4 => scaled(16, 24),                                // ~1e6
        2 => scaled(30, 100),                               // large
        1 => scaled(110, 127),                              // near overflow
        2 => (0u16..=1000).prop_map(f32::from),             // exact small integers
        2 => prop::sample::select(vec![
            0.0,
            0.1,
            0.5,
            1.0,
            3.0,
            f32::EPSILON,
            f32::MIN_POSITIVE,
            1e-30,
            1e30,
            f32::MAX,
        ]),
    ]
    .boxed()
}

/// A finite value of mixed magnitude and sign.
fn mixed() -> BoxedStrategy<f32> {
    (magnitude(), any::<bool>()).prop_map(|(m, neg)| if neg { -m } else { m }).boxed()
}

/// A value of moderate magnitude (no overflow when multiplied by a box of moderate values).
fn moderate() -> BoxedStrategy<f32> {
    prop_oneof![
        2 => Just(0.0),
        4 => -1.0f32..1.0,
        2 => -1e4f32..1e4,
        1 => scaled(-126, -10),
        1 => (-1000i16..=1000).prop_map(f32::from),
    ]
    .boxed()
}

/// `x` moved `n` ulps up (stays at `x` if that would leave the finite range).
fn ulps_up(x: f32, n: u32) -> f32 {
    let mut y = x;
    for _ in 0..n {
        y = y.next_up();
    }
    if y.is_finite() {
        y
    } else {
        x
    }
}

fn iv(a: f32, b: f32) -> Interval {
    Interval::new(a.min(b), a.max(b)).expect("finite bounds")
}

/// Intervals of mixed magnitudes: points, arbitrary, straddling 0, a few ulps wide, narrow.
fn interval() -> BoxedStrategy<Interval> {
    prop_oneof![
        2 => mixed().prop_map(Interval::point),
        4 => (mixed(), mixed()).prop_map(|(a, b)| iv(a, b)),
        2 => (magnitude(), magnitude()).prop_map(|(a, b)| iv(-a, b)),
        2 => (mixed(), 0u32..4).prop_map(|(a, n)| iv(a, ulps_up(a, n))),
        2 => (mixed(), 0.0f32..1e-2).prop_map(|(a, r)| iv(a, (a + a.abs() * r).min(f32::MAX))),
    ]
    .boxed()
}

/// Intervals of one strict sign (valid divisors).
fn nonzero_interval() -> BoxedStrategy<Interval> {
    let smallest = f32::from_bits(1);
    let pos = prop_oneof![
        (magnitude(), magnitude()).prop_map(move |(a, b)| (a.max(smallest), b.max(smallest))),
        (magnitude(), 0u32..4).prop_map(move |(a, n)| {
            let a = a.max(smallest);
            (a, ulps_up(a, n))
        }),
    ];
    (pos, any::<bool>()).prop_map(|((a, b), neg)| if neg { iv(-a, -b) } else { iv(a, b) }).boxed()
}

/// Angles up to ±1e3, many within a few ulps or 1e-5 of a float multiple of π/2.
fn angle() -> BoxedStrategy<f32> {
    prop_oneof![
        3 => -1e3f32..1e3,
        2 => -10.0f32..10.0,
        2 => (-636i16..=636, 0u32..5, any::<bool>()).prop_map(|(k, n, down)| {
            let base = f32::from(k) * FRAC_PI_2;
            let mut y = base;
            for _ in 0..n {
                y = if down { y.next_down() } else { y.next_up() };
            }
            y
        }),
        2 => (-636i16..=636, -1e-5f32..1e-5).prop_map(|(k, d)| f32::from(k) * FRAC_PI_2 + d),
        1 => (scaled(13, 23), any::<bool>()).prop_map(|(a, neg)| if neg { -a } else { a }), // 1e4..1e7
        1 => mixed(),
    ]
    .boxed()
}

/// Angle intervals: points, ulp-wide, widths up to > 2π, widths near π/2, π and 2π.
fn angle_interval() -> BoxedStrategy<Interval> {
    let width = prop_oneof![
        1 => 0.0f32..1e-5,
        3 => 0.0f32..7.0,
        1 => (PI - 1e-5)..(PI + 1e-5),
        1 => (TAU - 1e-5)..(TAU + 1e-5),
        1 => (FRAC_PI_2 - 1e-5)..(FRAC_PI_2 + 1e-5),
    ];
    prop_oneof![
        1 => angle().prop_map(Interval::point),
        2 => (angle(), 0u32..8).prop_map(|(a, n)| iv(a, ulps_up(a, n))),
        4 => (angle(), width).prop_map(|(a, w)| iv(a, (a + w).min(f32::MAX))),
        1 => (angle(), angle()).prop_map(|(a, b)| iv(a, b)),
    ]
    .boxed()
}

fn ibox() -> BoxedStrategy<IBox3> {
    (interval(), interval(), interval()).prop_map(|(x, y, z)| IBox3::new(x, y, z)).boxed()
}

fn direction() -> BoxedStrategy<Vec3> {
    (moderate(), moderate(), moderate()).prop_map(|(x, y, z)| Vec3::new(x, y, z)).boxed()
}

// ---------------------------------------------------------------------------------------
// Properties.
// ---------------------------------------------------------------------------------------

proptest! {
    #![proptest_config(config())]

    #[test]
    fn add_contains_exact(x in interval(), y in interval()) {
        let (ours, tight) = (x + y, ix(x) + ix(y));
        prop_assert!(encloses(ours, tight), "{x:?} + {y:?} = {ours:?}, inari {tight:?}");
    }

    #[test]
    fn sub_contains_exact(x in interval(), y in interval()) {
        let (ours, tight) = (x - y, ix(x) - ix(y));
        prop_assert!(encloses(ours, tight), "{x:?} - {y:?} = {ours:?}, inari {tight:?}");
    }

    #[test]
    fn mul_contains_exact(x in interval(), y in interval()) {
        let (ours, tight) = (x * y, ix(x) * ix(y));
        prop_assert!(encloses(ours, tight), "{x:?} * {y:?} = {ours:?}, inari {tight:?}");
    }

    #[test]
    fn div_contains_exact(x in interval(), y in nonzero_interval(), z in interval()) {
        let ours = x.checked_div(y);
        prop_assert!(ours.is_some(), "{x:?} / {y:?} refused a divisor without 0");
        let (ours, tight) = (ours.unwrap(), ix(x) / ix(y));
        prop_assert!(encloses(ours, tight), "{x:?} / {y:?} = {ours:?}, inari {tight:?}");
        // A general divisor: refused exactly when it contains 0.
        match x.checked_div(z) {
            None => prop_assert!(ix(z).contains(0.0), "{x:?} / {z:?} refused"),
            Some(q) => {
                prop_assert!(!ix(z).contains(0.0), "{x:?} / {z:?} accepted a divisor with 0");
                let tight = ix(x) / ix(z);
                prop_assert!(encloses(q, tight), "{x:?} / {z:?} = {q:?}, inari {tight:?}");
            }
        }
    }

    #[test]
    fn sqr_contains_exact(x in interval()) {
        let (ours, tight) = (x.sqr(), ix(x).sqr());
        prop_assert!(encloses(ours, tight), "sqr {x:?} = {ours:?}, inari {tight:?}");
        prop_assert!(ours.lo >= 0.0, "sqr {x:?} = {ours:?} below 0");
    }

    #[test]
    fn sqrt_contains_exact(x in interval()) {
        let (ours, tight) = (x.sqrt(), ix(x).sqrt());
        prop_assert!(encloses(ours, tight), "sqrt {x:?} = {ours:?}, inari {tight:?}");
        prop_assert!(ours.lo >= 0.0, "sqrt {x:?} = {ours:?} below 0");
    }

    #[test]
    fn sin_contains_exact(x in angle_interval()) {
        let (ours, tight) = (x.sin(), ix(x).sin());
        prop_assert!(encloses(ours, tight), "sin {x:?} = {ours:?}, inari {tight:?}");
        prop_assert!(-1.0 <= ours.lo && ours.hi <= 1.0, "sin {x:?} = {ours:?}");
    }

    #[test]
    fn cos_contains_exact(x in angle_interval()) {
        let (ours, tight) = (x.cos(), ix(x).cos());
        prop_assert!(encloses(ours, tight), "cos {x:?} = {ours:?}, inari {tight:?}");
        prop_assert!(-1.0 <= ours.lo && ours.hi <= 1.0, "cos {x:?} = {ours:?}");
    }

    #[test]
    fn sin_cos_of_mixed_magnitudes_contain_exact(x in interval()) {
        let (s, ts) = (x.sin(), ix(x).sin());
        prop_assert!(encloses(s, ts), "sin {x:?} = {s:?}, inari {ts:?}");
        let (c, tc) = (x.cos(), ix(x).cos());
        prop_assert!(encloses(c, tc), "cos {x:?} = {c:?}, inari {tc:?}");
    }

    #[test]
    fn norm2_bounds_enclose_exact(b in ibox()) {
        let tight = ix(b.x).sqr() + ix(b.y).sqr() + ix(b.z).sqr();
        let (lo, hi) = (b.norm2_lower(), b.norm2_upper());
        prop_assert!(f64::from(lo) <= tight.inf(), "norm2_lower {b:?} = {lo:e}, inari {tight:?}");
        prop_assert!(tight.sup() <= f64::from(hi), "norm2_upper {b:?} = {hi:e}, inari {tight:?}");
        prop_assert!(lo >= 0.0, "norm2_lower {b:?} = {lo:e} below 0");
    }

    #[test]
    fn support_bounds_enclose_exact(b in ibox(), n in direction()) {
        let tight = ixp(n.x) * ix(b.x) + ixp(n.y) * ix(b.y) + ixp(n.z) * ix(b.z);
        let (lo, hi) = (b.support_min(n), b.support_max(n));
        prop_assert!(f64::from(lo) <= tight.inf(), "support_min {b:?} {n:?} = {lo:e}, inari {tight:?}");
        prop_assert!(tight.sup() <= f64::from(hi), "support_max {b:?} {n:?} = {hi:e}, inari {tight:?}");
    }

    #[test]
    fn box_ops_contain_exact(a in ibox(), b in ibox(), k in interval()) {
        let m = a.mul_interval(k);
        for (ours, x) in [(m.x, a.x), (m.y, a.y), (m.z, a.z)] {
            let tight = ix(x) * ix(k);
            prop_assert!(encloses(ours, tight), "{x:?} * {k:?} = {ours:?}, inari {tight:?}");
        }
        let (s, d) = (a + b, a - b);
        for (ours, tight) in [
            (s.x, ix(a.x) + ix(b.x)),
            (s.y, ix(a.y) + ix(b.y)),
            (s.z, ix(a.z) + ix(b.z)),
            (d.x, ix(a.x) - ix(b.x)),
            (d.y, ix(a.y) - ix(b.y)),
            (d.z, ix(a.z) - ix(b.z)),
        ] {
            prop_assert!(encloses(ours, tight), "{a:?} ± {b:?}: {ours:?}, inari {tight:?}");
        }
    }

    #[test]
    fn structural_ops_are_exact_or_enclose(x in interval(), y in interval(), k in magnitude()) {
        let (tx, ty) = (ix(x), ix(y));
        prop_assert_eq!(ix(-x), -tx);
        let (ours, tight) = (x.scale(k), tx * ixp(k));
        prop_assert!(encloses(ours, tight), "{x:?} scale {k:e} = {ours:?}, inari {tight:?}");
        let (c, r) = (x.lo, k);
        let ours = Interval::centered(c, r);
        let tight = (ixp(c) - ixp(r)).convex_hull(ixp(c) + ixp(r));
        prop_assert!(encloses(ours, tight), "centered({c:e}, {r:e}) = {ours:?}, inari {tight:?}");
        let w = (ixp(x.hi) - ixp(x.lo)).sup();
        prop_assert!(f64::from(x.width()) >= w, "width {x:?} = {:e} < {w:e}", x.width());
        prop_assert_eq!(ix(x.hull(y)), tx.convex_hull(ty));
        match x.intersect(y) {
            Some(i) => prop_assert_eq!(ix(i), tx.intersection(ty)),
            None => prop_assert!(tx.intersection(ty).is_empty(), "{x:?} ∩ {y:?} lost"),
        }
        prop_assert_eq!(f64::from(x.mig()), tx.mig());
        prop_assert_eq!(f64::from(x.mag()), tx.mag());
        let m = x.mid();
        prop_assert!(x.contains(m), "mid {x:?} = {m:e}");
        let (l, h) = x.bisect();
        prop_assert!(l.lo == x.lo && l.hi == m && h.lo == m && h.hi == x.hi, "bisect {x:?}");
    }
}

/// Hand-picked cases at the critical points of sin and cos, independent of the generators.
#[test]
fn trig_at_critical_points_contains_exact() {
    let mut checked = 0;
    for k in -700i16..=700 {
        let base = f32::from(k) * FRAC_PI_2;
        let mut points = vec![base];
        let (mut d, mut u) = (base, base);
        for _ in 0..3 {
            d = d.next_down();
            u = u.next_up();
            points.push(d);
            points.push(u);
        }
        for &p in &points {
            for w in [0.0, 1e-30, 1e-6, 1e-3, 1.0, PI, TAU - 1e-5] {
                let x = iv(p, p + w);
                let (s, ts) = (x.sin(), ix(x).sin());
                assert!(encloses(s, ts), "sin {x:?} = {s:?}, inari {ts:?}");
                let (c, tc) = (x.cos(), ix(x).cos());
                assert!(encloses(c, tc), "cos {x:?} = {c:?}, inari {tc:?}");
                checked += 1;
            }
        }
    }
    assert_eq!(checked, 1401 * 7 * 7);
}

/// The build under test is the `f32` one.
#[test]
fn the_core_under_test_is_single_precision() {
    assert_eq!(core::mem::size_of::<intervade_f32::Real>(), 4);
    assert_eq!(intervade_f32::real::PI, PI);
}
