//! Bad and extreme inputs (issue 10, "Never a false proof, never a crash"): every loop that
//! halves stops when halving makes no progress, every budget has an upper bound, and
//! magnitudes far beyond any use are rejected by name or handled without overflow.

use intervade::collision::{bisect_collision_box, pave, seed_collision_box, Active, PavingTests, Pending};
use intervade::{
    decide, Agent, AgentState, Command, CommandBox, Config, Inclusion, Interval, Limits, Method, Secondary, Vec3,
    Workspace,
};

/// `[x, x + k ulps]`.
fn ulps(x: f64, k: usize) -> Interval {
    let mut hi = x;
    for _ in 0..k {
        hi = hi.next_up();
    }
    Interval::new_unchecked(x, hi)
}

fn point(x: f64) -> Interval {
    Interval::point(x)
}

// ---------------------------------------------------------------- item 4: halving

/// Every box undecided against its secondaries.
struct Undecided;

impl PavingTests for Undecided {
    fn test(&mut self, _: &CommandBox, active: Active) -> (Inclusion, Active) {
        (Inclusion::Undecided, active)
    }
    fn centre_collides(&mut self, _: &CommandBox, _: Active) -> bool {
        false
    }
}

/// U undecided against one secondary.
fn undecided_root() -> (Inclusion, Active) {
    let mut one = Active::NONE;
    one.insert(0);
    (Inclusion::Undecided, one)
}

/// A box whose only wide dimension is one ulp wide cannot be halved (its midpoint is an
/// end): paving must keep it as an undecided leaf, not split it into copies of itself
/// until the budget runs out.
#[test]
fn paving_does_not_split_a_box_that_cannot_be_halved() {
    let u = CommandBox { speed: ulps(1.0, 1), yaw: point(0.0), pitch: point(0.0) };
    let empty = CommandBox::point(Command::new(0.0, 0.0, 0.0));
    let (mut queue, mut free) = (vec![Pending::EMPTY; 64], vec![empty; 64]);
    let counts = pave(&u, 1e-300, 1 << 20, undecided_root(), &mut queue, &mut free, &mut Undecided);
    assert_eq!(counts.tested, 1, "{counts:?}");
    assert_eq!(counts.undecided, 1, "{counts:?}");
}

/// `eps` below the float resolution on a U a few ulps wide in every dimension: the paving
/// refines to the resolution and stops, far below its budget.
#[test]
fn paving_with_eps_below_the_resolution_terminates_at_the_resolution() {
    let u = CommandBox { speed: ulps(1.0, 4), yaw: ulps(0.5, 4), pitch: ulps(-0.25, 4) };
    let empty = CommandBox::point(Command::new(0.0, 0.0, 0.0));
    let (mut queue, mut free) = (vec![Pending::EMPTY; 4096], vec![empty; 4096]);
    let counts = pave(&u, f64::MIN_POSITIVE, 1 << 20, undecided_root(), &mut queue, &mut free, &mut Undecided);
    // At most 4 ulps a dimension: at most 2 halvings each, so a few hundred boxes in all.
    assert!(counts.tested < 1000, "{counts:?}");
    assert!(counts.undecided > 0 && counts.free == 0, "{counts:?}");
}

/// The per-dimension bisection of a dimension one ulp wide cannot make progress: it stops
/// instead of repeating the same test `steps` times, with the same box as the full run.
#[test]
fn bisect_stops_when_halving_makes_no_progress() {
    let u = CommandBox { speed: ulps(1.0, 1), yaw: ulps(0.0, 1), pitch: point(0.0) };
    let mut calls = 0;
    let j = bisect_collision_box(&u, [64, 64, 64], |_| {
        calls += 1;
        Inclusion::Undecided
    });
    assert_eq!(j, Some(u));
    // One test of U, then per dimension at most a couple of tests a side.
    assert!(calls <= 1 + 2 * 2 * 2, "{calls} tests");
}

/// The same for Algorithm 1 (seed): once its halves stop changing, it stops.
#[test]
fn seed_stops_when_halving_makes_no_progress() {
    let u = CommandBox { speed: ulps(1.0, 1), yaw: ulps(0.0, 1), pitch: point(0.0) };
    let mut calls = 0;
    let j = seed_collision_box(&u, [64, 64, 64], |_| {
        calls += 1;
        Inclusion::Undecided
    });
    assert!(j.is_some());
    assert!(calls <= 1 + 2 * 4 * 3, "{calls} tests");
}

// ---------------------------------------------------------------- item 5: budgets

fn paving(max_boxes: usize) -> Config {
    Config { method: Method::Paving { eps: 0.05, max_boxes }, ..Config::default() }
}

/// `max_boxes` has an upper bound (2^20), checked by `Config::validate` with the field
/// named; `2^64 − 1` is rejected rather than wrapping anywhere to 0 boxes.
#[test]
fn max_boxes_has_an_upper_bound() {
    for bad in [usize::MAX, (1 << 20) + 1, 1_000_000_000] {
        let e = paving(bad).validate().expect_err("beyond the bound");
        assert_eq!(e.field, "config.method.max_boxes", "{e}");
        assert!(e.reason.contains("1048576"), "{e}");
    }
    assert!(paving(1 << 20).validate().is_ok());
    assert_eq!(intervade::decide::MAX_BOXES, 1 << 20);
}

// ---------------------------------------------------------------- item 7: magnitudes

fn limits() -> Limits {
    Limits::new(0.0, 2.0, 4.0, 1.0, 0.0, 0.0).unwrap()
}

/// A yaw far beyond any use (1e300) would collapse U's yaw range to a point (`yaw ± turn`
/// rounds to `yaw`): rejected by name, with the bound.
#[test]
fn a_yaw_beyond_the_bound_is_rejected() {
    let e = AgentState::new(Vec3::ZERO, 1.0, 1e300, 0.0).expect_err("yaw 1e300");
    assert_eq!(e.field, "state.yaw", "{e}");
    assert!(e.reason.contains("2^20"), "{e}");
    let e = Command::checked(1.0, -1e300, 0.0).expect_err("yaw -1e300");
    assert_eq!(e.field, "command.yaw", "{e}");
    // The preferred command's yaw, in a decision.
    let agent = Agent::new(AgentState::new(Vec3::ZERO, 1.0, 0.0, 0.0).unwrap(), limits(), 0.3).unwrap();
    let mut ws = Workspace::<1, 0>::new();
    let e = decide(&agent, &Command::new(1.0, 1e300, 0.0), &[], &Config::default(), ws.buffers()).expect_err("yaw");
    assert_eq!(e.field, "preferred.yaw", "{e}");
}

/// Up to the bound, U's yaw range keeps its width for an ordinary turn per step.
#[test]
fn a_yaw_at_the_bound_keeps_the_yaw_range() {
    let max = intervade::model::MAX_YAW;
    assert_eq!(max, (1u64 << 20) as f64);
    for yaw in [max, -max] {
        let state = AgentState::new(Vec3::ZERO, 1.0, yaw, 0.0).unwrap();
        let u = CommandBox::admissible(&state, &limits(), 0.01).unwrap();
        let width = u.yaw.hi - u.yaw.lo;
        assert!((width - 0.02).abs() < 1e-8, "yaw range {:?}", u.yaw);
    }
}

/// A goal beyond ~1e154 m overflows `|goal − from|²`: the preferred speed must still be the
/// speed limit, toward the goal.
#[test]
fn toward_a_far_goal_keeps_the_speed() {
    for goal in [
        Vec3::new(1e200, 0.0, 0.0),
        Vec3::new(0.0, 1e300, 0.0),
        Vec3::new(1.7e308, 1.7e308, 1.7e308),
        Vec3::new(-f64::MAX, 0.0, 0.0),
    ] {
        let c = Command::toward(Vec3::ZERO, goal, 2.0, 0.125);
        assert_eq!(c.speed, 2.0, "goal {goal:?}: {c:?}");
        // Heading toward the goal: the velocity's cosine with it is 1 (up to rounding).
        let g = goal * (1.0 / goal.x.abs().max(goal.y.abs()).max(goal.z.abs()));
        let cosine = c.velocity().dot(g) / (2.0 * g.norm());
        assert!((cosine - 1.0).abs() < 1e-12, "goal {goal:?}: {c:?}");
    }
    // |goal − from| itself overflows.
    let c = Command::toward(Vec3::new(-1e308, 0.0, 0.0), Vec3::new(1e308, 0.0, 0.0), 2.0, 0.125);
    assert_eq!((c.speed, c.yaw, c.pitch), (2.0, 0.0, 0.0), "{c:?}");
    // The diagonal keeps its pitch.
    let c = Command::toward(Vec3::ZERO, Vec3::new(1e300, 1e300, 1e300), 2.0, 0.125);
    assert!((c.pitch - (1.0 / 2f64.sqrt()).atan()).abs() < 1e-12, "{c:?}");
    assert!((c.yaw - core::f64::consts::FRAC_PI_4).abs() < 1e-12, "{c:?}");
    // A goal so near that its squared distance underflows still gives its direction.
    let c = Command::toward(Vec3::ZERO, Vec3::new(0.0, 1e-200, 0.0), 2.0, 0.125);
    assert!(c.speed > 0.0 && (c.yaw - core::f64::consts::FRAC_PI_2).abs() < 1e-12, "{c:?}");
}

/// The norm neither overflows nor underflows where the norm itself is representable.
#[test]
fn norm_and_from_velocity_do_not_overflow() {
    assert_eq!(Vec3::new(1e200, 0.0, 0.0).norm(), 1e200);
    assert_eq!(Vec3::new(3e300, 4e300, 0.0).norm(), 5e300);
    assert_eq!(Vec3::new(3e-300, 0.0, 4e-300).norm(), 5e-300);
    assert_eq!(Vec3::new(0.0, 0.0, 0.0).norm(), 0.0);
    assert_eq!(Vec3::new(f64::MAX, f64::MAX, 0.0).norm(), f64::INFINITY);
    assert!(Vec3::new(f64::NAN, 1.0, 0.0).norm().is_nan());
    // Ordinary vectors: exactly `sqrt(v·v)`, as before.
    let v = Vec3::new(0.3, -1.7, 2.9);
    assert_eq!(v.norm(), v.dot(v).sqrt());
    let c = Command::from_velocity(Vec3::new(1e200, 1e200, 1e200));
    assert_eq!(c.speed, 1e200 * 3f64.sqrt());
    assert!((c.pitch - (1.0 / 2f64.sqrt()).atan()).abs() < 1e-12, "{c:?}");
    let c = Command::from_velocity(Vec3::new(0.0, 0.0, -1e-300));
    assert!(c.speed > 0.0 && (c.pitch + core::f64::consts::FRAC_PI_2).abs() < 1e-12, "{c:?}");
}

/// A paving decision with `eps` below the resolution and a U a few ulps wide in yaw (a
/// turn rate of almost nothing) returns, its tests within the budget.
#[test]
fn paving_decision_with_a_sub_resolution_eps_returns() {
    let limits = Limits::new(0.0, 2.0, 4.0, 1e-15, 0.0, 0.0).unwrap();
    let agent = Agent::new(AgentState::new(Vec3::ZERO, 1.0, 0.0, 0.0).unwrap(), limits, 0.3).unwrap();
    let secondaries = [Secondary::sphere(Vec3::new(0.55, 0.0, 0.0), 0.2).unwrap()];
    let config = Config { method: Method::Paving { eps: 1e-300, max_boxes: 4096 }, ..Config::default() };
    let mut ws = Workspace::<1, 4097>::new();
    let d = decide(&agent, &Command::new(2.0, 0.0, 0.0), &secondaries, &config, ws.buffers()).unwrap();
    let counts = d.paving.expect("paving counts");
    assert!(counts.tested <= 4096, "{counts:?}");
}

// ---------------------------------------------------------------- item 7: a mover beyond its limits

/// A random mover sensed far above its own `speed_max` (or pitched far past `pitch_max`)
/// breaks its declared limits: its reach, clipped to them, would not hold it. Refused by
/// name, as the primary is for the same; within one step of change it is accepted.
#[test]
fn a_random_mover_sensed_beyond_its_limits_is_refused() {
    use intervade::secondary::{RandomMover, SensedState};
    let l = Limits::new(0.0, 2.0, 1.0, 1.0, 0.5, 0.3).unwrap();
    let at = AgentState::new(Vec3::new(3.0, 0.0, 0.0), 1.0, 0.0, 0.0).unwrap();
    let mover = |speed: Interval, pitch: Interval| {
        let state = SensedState { speed, pitch, ..SensedState::exact(&at) };
        RandomMover { state, limits: l, dt: 0.5 }
    };
    // One step of accel_max is 0.5 m/s; of pitch_rate_max, 0.25 rad.
    assert!(mover(point(2.5), point(0.0)).validate().is_ok(), "speed_max + one step");
    assert!(mover(point(0.0), point(0.55)).validate().is_ok(), "pitch_max + one step");
    let e = mover(point(50.0), point(0.0)).validate().expect_err("speed 50");
    assert_eq!(e.field, "sensed.speed", "{e}");
    let e = mover(Interval::new_unchecked(2.6, 3.0), point(0.0)).validate().expect_err("speed [2.6, 3]");
    assert_eq!(e.field, "sensed.speed", "{e}");
    let e = mover(point(1.0), point(-0.6)).validate().expect_err("pitch -0.6");
    assert_eq!(e.field, "sensed.pitch", "{e}");
    // And as a secondary of a decision, built from an exactly known state.
    let fast = AgentState::new(Vec3::new(3.0, 0.0, 0.0), 50.0, 0.0, 0.0).unwrap();
    let e = Secondary::random(fast, l, 0.5, 0.3).expect_err("secondary at 50 m/s");
    assert_eq!(e.field, "sensed.speed", "{e}");
}

/// A goal a subnormal distance away (below 1e-308 m): the direction is taken from the
/// difference scaled up exactly, so the speed is `speed_max` up to rounding, not above it
/// by the lost bits (the C ABI fuzz target found 8e-9 relative too fast).
#[test]
fn toward_a_subnormal_distance_keeps_the_speed_limit() {
    let from = Vec3::new(2.068214e-317, 2.0641667e-317, 0.0);
    let (goal, speed_max, dt) = (Vec3::new(0.0, 0.0, 2.4867138e-316), 4.8571168403438346e-33, 2.0665966e-317);
    let c = Command::toward(from, goal, speed_max, dt);
    assert!(c.speed <= speed_max * (1.0 + 4.0 * f64::EPSILON), "{c:?} above {speed_max}");
    assert!(c.speed >= speed_max * (1.0 - 4.0 * f64::EPSILON), "{c:?}");
    // Toward +z mostly: the pitch is that of the difference.
    let d = (goal - from) * 1e300;
    let pitch = (d.z / (d.x * d.x + d.y * d.y).sqrt()).atan();
    assert!((c.pitch - pitch).abs() < 1e-9, "{c:?}, pitch {pitch}");
}
