//! `[movers]` (the non-cooperative movers' own body and limits), walkers (there and back,
//! within their limits) and the `corridor` layout: the `pedestrians` and `intruders-fast`
//! scenarios, and the keys' errors.

use intervade::Vec3;
use intervade_sim::{AgentKind, AgentSpec, Scenario, Walk};

mod common;
use common::{ok, parse, BASE};

fn walkers(s: &Scenario) -> Vec<&AgentSpec> {
    s.agents.iter().filter(|a| matches!(a.kind, AgentKind::Walker(_))).collect()
}

fn robots(s: &Scenario) -> Vec<&AgentSpec> {
    s.agents.iter().filter(|a| matches!(a.kind, AgentKind::Cooperative)).collect()
}

#[test]
fn pedestrians_has_the_counts_bodies_and_places_asked() {
    let s = Scenario::load("pedestrians").unwrap();
    assert!(Scenario::BUILTIN.contains(&"pedestrians"));
    for (n, expected_walkers) in [(100, 10), (200, 20), (40, 4)] {
        let r = s.with_agents(n).unwrap();
        let (robots, walkers) = (robots(&r), walkers(&r));
        assert_eq!((robots.len(), walkers.len()), (n - expected_walkers, expected_walkers), "{n} agents");
        assert_eq!(r.agents.len(), n, "robots and walkers only");
        // Half each way along x, each bound for the other end of its lane.
        let eastbound = robots.iter().filter(|a| a.position.x < 0.0 && a.goal.unwrap().x > 0.0).count();
        let westbound = robots.iter().filter(|a| a.position.x > 0.0 && a.goal.unwrap().x < 0.0).count();
        assert_eq!((eastbound, westbound), (robots.len() / 2, robots.len() / 2));
        for a in &robots {
            let g = a.goal.unwrap();
            assert_eq!(g.y, a.position.y, "a robot keeps its lane");
            assert!(a.position.y.abs() < 5.0 && a.position.x.abs() >= 20.0, "{:?}", a.position);
            assert_eq!(a.radius, 0.4);
            let l = a.limits;
            assert_eq!((l.speed_min, l.speed_max, l.accel_max, l.yaw_rate_max), (0.0, 1.5, 1.5, 2.0));
        }
        let mut xs = Vec::new();
        for w in &walkers {
            let AgentKind::Walker(Walk { from, to }) = w.kind else { unreachable!() };
            assert_eq!(from, w.position);
            // From just outside one side of the corridor (10 m wide) to just outside the other.
            assert!(from.y.abs() > 5.0 && to.y == -from.y && to.x == from.x, "{from:?} → {to:?}");
            assert!(from.x.abs() < 20.0, "inside the corridor's length: {from:?}");
            assert_eq!(w.goal, None, "a walker has no goal to reach: it is no robot");
            assert_eq!(w.radius, 0.3);
            let l = w.limits;
            assert_eq!((l.speed_min, l.speed_max, l.accel_max, l.yaw_rate_max), (0.0, 1.4, 1.5, 3.0));
            xs.push(from.x);
        }
        // Spread along the corridor, from both sides.
        xs.sort_by(f64::total_cmp);
        assert!(xs.windows(2).all(|p| p[1] - p[0] > 1.0), "{xs:?}");
        assert!(walkers.iter().any(|w| w.position.y < 0.0) && walkers.iter().any(|w| w.position.y > 0.0));
        assert!(r.warnings().is_empty(), "{:?}", r.warnings());
    }
}

#[test]
fn intruders_fast_is_intruders_with_faster_intruders() {
    let slow = Scenario::load("intruders").unwrap();
    let fast = Scenario::load("intruders-fast").unwrap();
    assert!(Scenario::BUILTIN.contains(&"intruders-fast"));
    assert_eq!(fast.config, slow.config);
    assert_eq!(fast.agents.len(), slow.agents.len());
    let mut intruders = 0;
    for (f, s) in fast.agents.iter().zip(&slow.agents) {
        assert_eq!((&f.kind, f.position, f.radius), (&s.kind, s.position, s.radius), "the same places and kinds");
        match f.kind {
            AgentKind::Random => {
                intruders += 1;
                let l = f.limits;
                assert_eq!((l.speed_max, l.accel_max, l.yaw_rate_max), (4.0, 4.0, 2.0));
                assert_eq!((s.limits.speed_max, s.limits.accel_max), (2.0, 2.0));
            }
            _ => assert_eq!(f.limits, s.limits, "the robots are unchanged"),
        }
    }
    assert_eq!(intruders, 10);
}

/// One walker from the origin to (6, 0) and back, and a robot far away (the run needs one).
const ONE_WALKER: &str = r#"
name = "walker"
steps = 400
[config]
dt = 0.125
method = "straight"
goal_tolerance = 0.3
[agents]
radius = 0.4
speed_max = 1.5
accel_max = 1.5
yaw_rate_max = 2.0
planar = true
[movers]
radius = 0.3
speed_max = 1.4
accel_max = 1.0
yaw_rate_max = 3.0
[[agent]]
kind = "walker"
position = [0.0, 0.0, 0.0]
goal = [6.0, 0.0, 0.0]
[[agent]]
kind = "cooperative"
position = [0.0, 100.0, 0.0]
goal = [1.0, 100.0, 0.0]
"#;

#[test]
fn a_walker_walks_there_and_back_within_its_limits() {
    let s = ok(ONE_WALKER);
    let mut sim = s.simulation().unwrap();
    let (dt, start, end) = (0.125, Vec3::ZERO, Vec3::new(6.0, 0.0, 0.0));
    let mut previous = sim.agents()[0].state;
    let (mut turns, mut top_speed, mut reached_end) = (0, 0.0f64, false);
    let mut back_at_start_after_end = false;
    for _ in 0..400 {
        sim.step().unwrap();
        let w = &sim.agents()[0];
        let l = w.limits;
        let s = w.state;
        assert!(s.speed >= 0.0 && s.speed <= l.speed_max + 1e-12, "speed {}", s.speed);
        assert!((s.speed - previous.speed).abs() <= l.accel_max * dt + 1e-9, "acceleration");
        let turn =
            (s.yaw - previous.yaw + core::f64::consts::PI).rem_euclid(core::f64::consts::TAU) - core::f64::consts::PI;
        assert!(turn.abs() <= l.yaw_rate_max * dt + 1e-9, "turn {turn}");
        assert_eq!(s.pitch, 0.0, "planar");
        top_speed = top_speed.max(s.speed);
        reached_end |= (s.position - end).norm() <= 0.3;
        back_at_start_after_end |= reached_end && (s.position - start).norm() <= 0.3;
        let AgentKind::Walker(walk) = &w.kind else { unreachable!() };
        if walk.to == start && turns % 2 == 0 || walk.to == end && turns % 2 == 1 {
            turns += 1;
        }
        previous = s;
    }
    assert!(reached_end && back_at_start_after_end, "there and back");
    assert!(turns >= 3, "it keeps walking there and back: {turns} turns in 50 s");
    assert!(top_speed > 1.3, "it walks at about its top speed: {top_speed}");
}

#[test]
fn bad_movers_and_corridor_keys_are_named() {
    let e = parse(&format!("{BASE}\n[movers]\nturbo = 1.0\n"));
    assert_eq!(e.field, "movers.turbo", "{e}");
    assert!(e.reason.contains("unknown field"), "{e}");
    let e = parse(&format!("{BASE}\n[movers]\nspeed_max = nan\n"));
    assert_eq!(e.field, "movers.speed_max", "{e}");
    let e = parse(&format!("{BASE}\n[movers]\nradius = -1.0\n"));
    assert_eq!(e.to_string(), "scenarios/foo.toml: movers.radius: must be non-negative");
    // `BASE`'s agents are holonomic: a mover limit it does not have is refused.
    let e = parse(&format!("{BASE}\n[movers]\naccel_max = 1.0\n"));
    assert_eq!(e.field, "movers.accel_max", "{e}");
    let e = parse(&BASE.replace("count = 4", "count = 4\nwalker_fraction = 0.5"));
    assert_eq!(e.field, "layout.walker_fraction", "{e}");
    assert!(e.reason.contains("not a parameter of layout kind `circle`"), "{e}");

    let corridor = Scenario::builtin_text("pedestrians").unwrap();
    let e = parse(&corridor.replace("walker_fraction = 0.1", "walker_fractoin = 0.1"));
    assert_eq!(e.field, "layout.walker_fractoin", "{e}");
    let e = parse(&corridor.replace("walker_fraction = 0.1", "walker_fraction = 1.5"));
    assert_eq!((e.field.as_str(), e.reason.as_str()), ("layout.walker_fraction", "must be within [0, 1]"));
    let e = parse(&corridor.replace("width = 10.0", "width = 1.0"));
    assert_eq!(e.field, "layout.width", "{e}");
    let e = parse(&corridor.replace("length = 40.0", "length = -40.0"));
    assert_eq!(e.field, "layout.length", "{e}");
    let e = parse(&corridor.replace("length = 40.0", "length = 1.0"));
    assert_eq!(e.field, "layout.length", "{e}");
    let e = parse(&corridor.replace("\nlength = 40.0", ""));
    assert_eq!((e.field.as_str(), e.reason.as_str()), ("layout.length", "is required by this layout kind"));
    let e = parse(&ONE_WALKER.replace("goal = [6.0, 0.0, 0.0]", ""));
    assert_eq!((e.field.as_str(), e.reason.as_str()), ("agent[0].goal", "is required for kind `walker`"));
    let e = parse(&ONE_WALKER.replace("goal = [6.0, 0.0, 0.0]", "goal = [6.0, 0.0, 0.0]\nvelocity = [1.0, 0.0, 0.0]"));
    assert_eq!(e.field, "agent[0].velocity", "{e}");
}

#[test]
fn pedestrians_runs_under_an_interval_method_holding_and_stopping() {
    // Passive safety is the scenario's default; holding is the former one.
    let stop = Scenario::load("pedestrians").unwrap().with_agents(20).unwrap();
    let c = &stop.config;
    assert_eq!((c.interval.continuation, c.horizon), (intervade::Continuation::Stop, 2.0 * c.dt + 1.5 / 1.5));
    let mut hold = stop.clone();
    let c = &mut hold.config;
    c.interval.continuation = intervade::Continuation::Hold;
    c.interval.fallback = intervade::Fallback::MaxClearance;
    c.horizon = 0.5;
    for s in [hold, stop] {
        let mut sim = s.simulation().unwrap();
        let m = sim.run(40).unwrap();
        assert_eq!(m.guarantee_violations, 0);
        // The walkers moved (they are not held by the robots' method).
        let walked = |a: &&intervade_sim::SimAgent| matches!(a.kind, AgentKind::Walker(_)) && a.path_length > 3.0;
        assert_eq!(sim.agents().iter().filter(walked).count(), 2);
    }
}
