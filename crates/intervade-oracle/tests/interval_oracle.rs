//! Oracle test of the core's interval arithmetic against `inari` (IEEE 1788, tight
//! enclosures; trigonometry through MPFR).
//!
//! For every operation the core's result must CONTAIN inari's tight enclosure of the exact
//! range: `ours.lo <= inari.inf` and `inari.sup <= ours.hi`. Since inari's enclosure itself
//! contains the exact range, this proves containment for every sampled case. The cases come
//! from a fixed seed, so a run is reproducible. Semantics and how to run: `docs/intervals.md`.
//!
//! Run: `cargo test --release --test interval_oracle` in `crates/intervade-oracle` (x86-64;
//! inari needs AVX + FMA: that package alone is built with `-C target-cpu=haswell`, see its
//! Cargo.toml; and Debian's `libgmp-dev libmpfr-dev`).

use core::f64::consts::{FRAC_PI_2, PI, TAU};

use inari::Interval as Ix;
use intervade::{IBox3, Interval, Vec3};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, RngSeed};

/// Cases per property (override for a deeper run: `INTERVADE_ORACLE_CASES=2000000`).
const CASES: u32 = 20_000;

/// Deterministic configuration: fixed seed, no persistence file; only the case count can be
/// raised, through `INTERVADE_ORACLE_CASES` (the cases of a run stay a function of it).
fn config() -> Config {
    let cases = std::env::var("INTERVADE_ORACLE_CASES").ok().and_then(|s| s.parse().ok()).unwrap_or(CASES);
    Config {
        cases,
        rng_algorithm: RngAlgorithm::XorShift,
        rng_seed: RngSeed::Fixed(0x1D7E_5ADE),
        failure_persistence: None,
        ..Config::default()
    }
}

// ---------------------------------------------------------------------------------------
// Conversions and the containment predicate.
// ---------------------------------------------------------------------------------------

fn ix(x: Interval) -> Ix {
    Ix::try_from((x.lo, x.hi)).expect("valid interval")
}

fn ixp(x: f64) -> Ix {
    Ix::try_from((x, x)).expect("finite point")
}

/// Whether `ours` is a well-formed interval containing the (tight) enclosure `tight`.
fn encloses(ours: Interval, tight: Ix) -> bool {
    if ours.lo.is_nan() || ours.hi.is_nan() || ours.lo > ours.hi {
        return false;
    }
    tight.is_empty() || (ours.lo <= tight.inf() && tight.sup() <= ours.hi)
}

// ---------------------------------------------------------------------------------------
// Generators.
// ---------------------------------------------------------------------------------------

/// `2^e` exactly, for a normal exponent.
fn pow2(e: i32) -> f64 {
    assert!((-1022..=1023).contains(&e));
    f64::from_bits(((e + 1023) as u64) << 52)
}

/// `m · 2^e` with a random mantissa `m` in `[1, 2)`.
fn scaled(e_lo: i32, e_hi: i32) -> impl Strategy<Value = f64> {
    (1.0f64..2.0, e_lo..=e_hi).prop_map(|(m, e)| m * pow2(e))
}

/// A non-negative finite value of mixed magnitude.
fn magnitude() -> BoxedStrategy<f64> {
    prop_oneof![
        1 => (1u64..(1u64 << 52)).prop_map(f64::from_bits), // subnormal
        3 => scaled(-1022, -20),                            // tiny
        6 => scaled(-4, 4),                                 // ~1
        4 => scaled(16, 24),                                // ~1e6
        2 => scaled(30, 200),                               // large
        1 => scaled(900, 1023),                             // near overflow
        2 => (0i32..=1000).prop_map(f64::from),             // exact small integers
        2 => prop::sample::select(vec![
            0.0,
            0.1,
            0.5,
            1.0,
            3.0,
            f64::EPSILON,
            f64::MIN_POSITIVE,
            1e-300,
            1e300,
            f64::MAX,
        ]),
    ]
    .boxed()
}

/// A finite value of mixed magnitude and sign.
fn mixed() -> BoxedStrategy<f64> {
    (magnitude(), any::<bool>()).prop_map(|(m, neg)| if neg { -m } else { m }).boxed()
}

/// A value of moderate magnitude (no overflow when multiplied by a box of moderate values).
fn moderate() -> BoxedStrategy<f64> {
    prop_oneof![
        2 => Just(0.0),
        4 => -1.0f64..1.0,
        2 => -1e6f64..1e6,
        1 => scaled(-1022, -20),
        1 => (-1000i32..=1000).prop_map(f64::from),
    ]
    .boxed()
}

/// `x` moved `n` ulps up (stays at `x` if that would leave the finite range).
fn ulps_up(x: f64, n: u32) -> f64 {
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

fn iv(a: f64, b: f64) -> Interval {
    Interval::new(a.min(b), a.max(b)).expect("finite bounds")
}

/// Intervals of mixed magnitudes: points, arbitrary, straddling 0, a few ulps wide, narrow.
fn interval() -> BoxedStrategy<Interval> {
    prop_oneof![
        2 => mixed().prop_map(Interval::point),
        4 => (mixed(), mixed()).prop_map(|(a, b)| iv(a, b)),
        2 => (magnitude(), magnitude()).prop_map(|(a, b)| iv(-a, b)),
        2 => (mixed(), 0u32..4).prop_map(|(a, n)| iv(a, ulps_up(a, n))),
        2 => (mixed(), 0.0f64..1e-3).prop_map(|(a, r)| iv(a, (a + a.abs() * r).min(f64::MAX))),
    ]
    .boxed()
}

/// Intervals of one strict sign (valid divisors).
fn nonzero_interval() -> BoxedStrategy<Interval> {
    let pos = prop_oneof![
        (magnitude(), magnitude()).prop_map(|(a, b)| (a.max(f64::from_bits(1)), b.max(5e-324))),
        (magnitude(), 0u32..4).prop_map(|(a, n)| {
            let a = a.max(5e-324);
            (a, ulps_up(a, n))
        }),
    ];
    (pos, any::<bool>()).prop_map(|((a, b), neg)| if neg { iv(-a, -b) } else { iv(a, b) }).boxed()
}

/// Angles up to ±1e3, many within a few ulps or 1e-9 of a float multiple of π/2.
fn angle() -> BoxedStrategy<f64> {
    prop_oneof![
        3 => -1e3f64..1e3,
        2 => -10.0f64..10.0,
        2 => (-636i32..=636, 0u32..5, any::<bool>()).prop_map(|(k, n, down)| {
            let base = f64::from(k) * FRAC_PI_2;
            let mut y = base;
            for _ in 0..n {
                y = if down { y.next_down() } else { y.next_up() };
            }
            y
        }),
        2 => (-636i32..=636, -1e-9f64..1e-9).prop_map(|(k, d)| f64::from(k) * FRAC_PI_2 + d),
        1 => (scaled(20, 40), any::<bool>()).prop_map(|(a, neg)| if neg { -a } else { a }), // 1e6..1e12
        1 => mixed(),
    ]
    .boxed()
}

/// Angle intervals: points, ulp-wide, widths up to > 2π, widths near π and 2π.
fn angle_interval() -> BoxedStrategy<Interval> {
    let width = prop_oneof![
        1 => 0.0f64..1e-9,
        3 => 0.0f64..7.0,
        1 => (PI - 1e-9)..(PI + 1e-9),
        1 => (TAU - 1e-9)..(TAU + 1e-9),
        1 => (FRAC_PI_2 - 1e-9)..(FRAC_PI_2 + 1e-9),
    ];
    prop_oneof![
        1 => angle().prop_map(Interval::point),
        2 => (angle(), 0u32..8).prop_map(|(a, n)| iv(a, ulps_up(a, n))),
        4 => (angle(), width).prop_map(|(a, w)| iv(a, (a + w).min(f64::MAX))),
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
        // inari's sqrt is the range over x ∩ [0, ∞) (empty when x < 0): the same clipping.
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
        // Exact range of |v|² over the box is [Σ mig², Σ mag²]; inari's sum of squares
        // encloses it, so its lower end is <= the exact minimum and its upper end >= the
        // exact maximum. Ours must lie outside: lower <= inari.inf, upper >= inari.sup.
        let tight = ix(b.x).sqr() + ix(b.y).sqr() + ix(b.z).sqr();
        let (lo, hi) = (b.norm2_lower(), b.norm2_upper());
        prop_assert!(lo <= tight.inf(), "norm2_lower {b:?} = {lo:e}, inari {tight:?}");
        prop_assert!(tight.sup() <= hi, "norm2_upper {b:?} = {hi:e}, inari {tight:?}");
        prop_assert!(lo >= 0.0, "norm2_lower {b:?} = {lo:e} below 0");
    }

    #[test]
    fn support_bounds_enclose_exact(b in ibox(), n in direction()) {
        // n · v over the box, n a point: inari's enclosure of n_x x + n_y y + n_z z.
        let tight = ixp(n.x) * ix(b.x) + ixp(n.y) * ix(b.y) + ixp(n.z) * ix(b.z);
        let (lo, hi) = (b.support_min(n), b.support_max(n));
        prop_assert!(lo <= tight.inf(), "support_min {b:?} {n:?} = {lo:e}, inari {tight:?}");
        prop_assert!(tight.sup() <= hi, "support_max {b:?} {n:?} = {hi:e}, inari {tight:?}");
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
        // Negation is exact.
        prop_assert_eq!(ix(-x), -tx);
        // Scaling by an exact non-negative scalar.
        let (ours, tight) = (x.scale(k), tx * ixp(k));
        prop_assert!(encloses(ours, tight), "{x:?} scale {k:e} = {ours:?}, inari {tight:?}");
        // centered(c, r) contains [c - r, c + r].
        let (c, r) = (x.lo, k);
        let ours = Interval::centered(c, r);
        let tight = (ixp(c) - ixp(r)).convex_hull(ixp(c) + ixp(r));
        prop_assert!(encloses(ours, tight), "centered({c:e}, {r:e}) = {ours:?}, inari {tight:?}");
        // width >= exact hi - lo.
        let w = (ixp(x.hi) - ixp(x.lo)).sup();
        prop_assert!(x.width() >= w, "width {x:?} = {:e} < {w:e}", x.width());
        // Hull and intersection are exact.
        prop_assert_eq!(ix(x.hull(y)), tx.convex_hull(ty));
        match x.intersect(y) {
            Some(i) => prop_assert_eq!(ix(i), tx.intersection(ty)),
            None => prop_assert!(tx.intersection(ty).is_empty(), "{x:?} ∩ {y:?} lost"),
        }
        // Mignitude and magnitude are exact.
        prop_assert_eq!(x.mig(), tx.mig());
        prop_assert_eq!(x.mag(), tx.mag());
        // mid lies inside; bisect covers the interval with two halves meeting at mid.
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
    for k in -700i32..=700 {
        let base = f64::from(k) * FRAC_PI_2;
        let mut points = vec![base];
        let (mut d, mut u) = (base, base);
        for _ in 0..3 {
            d = d.next_down();
            u = u.next_up();
            points.push(d);
            points.push(u);
        }
        for &p in &points {
            for w in [0.0, 1e-300, 1e-15, 1e-9, 1.0, PI, TAU - 1e-12] {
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
