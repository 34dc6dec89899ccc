//! Issue 10, bad input through scenario files and the swarm's entry points: every class gets
//! a clear error naming the field (and, for a bound, the bound and the value), never a panic,
//! an allocation of the asked-for size, or a silent acceptance.

use intervade::{AgentState, Limits, Vec3};
use intervade_sim::Scenario;
use intervade_swarm::{holonomic, Measured, MoverMotion, Swarm, SwarmConfig, Target};

mod common;
use common::{ok, parse, BASE};

/// `BASE` with `lines` added under `[config]`.
fn config(lines: &str) -> String {
    BASE.replace("dt = 0.125", &format!("dt = 0.125\n{lines}"))
}

// ---- item 3: lengths, speeds and times that reach ORCA (f32) ----

#[test]
fn a_buffer_beyond_f32_is_refused_naming_the_field() {
    for v in ["1e39", "3.5e38", "1e20", "1e7"] {
        let e = parse(&config(&format!("[config.interval]\nbuffer = {v}")));
        assert_eq!(e.field, "config.interval.buffer", "{v}: {e}");
        assert!(e.reason.contains("at most") && e.reason.contains("1000000"), "{v}: {e}");
    }
    // At the bound it loads.
    ok(&config("[config.interval]\nbuffer = 1e6"));
}

#[test]
fn every_length_time_and_speed_that_reaches_orca_is_bounded() {
    let cases: &[(&str, &str)] = &[
        ("margin = 1e39", "config.margin"),
        ("sensing_range = 1e39", "config.sensing_range"),
        ("[config.orca]\ntime_horizon = 1e39", "config.orca.time_horizon"),
        ("[config.orca]\ntime_horizon = 1e-40", "config.orca.time_horizon"),
        ("[config.orca]\nperturbation = 1e39", "config.orca.perturbation"),
        ("[config.potential]\nrange = 1e39", "config.potential.range"),
        ("[config.noise]\nposition = 1e39", "config.noise.position"),
        ("[config.noise]\nvelocity = 1e39", "config.noise.velocity"),
    ];
    for (lines, field) in cases {
        let e = parse(&config(lines));
        assert_eq!(&e.field, field, "{lines}: {e}");
        assert!(e.reason.contains("at most") || e.reason.contains("at least"), "{lines}: {e}");
    }
    // dt too small for f32 (ORCA's time step would round to 0 and panic).
    let e = parse(&BASE.replace("dt = 0.125", "dt = 1e-50\nhorizon = 1e-50"));
    assert_eq!(e.field, "config.dt", "{e}");
    let e = parse(&BASE.replace("radius = 0.5", "radius = 1e39"));
    assert_eq!(e.field, "agents.radius", "{e}");
    let e = parse(&BASE.replace("speed_max = 2.0", "speed_max = 1e39"));
    assert_eq!(e.field, "agents.speed_max", "{e}");
    let listed = format!(
        "{BASE}\n[[agent]]\nkind = \"constant_velocity\"\nposition = [0.0, 30.0, 0.0]\nvelocity = [1e39, 0.0, 0.0]\n"
    );
    assert_eq!(parse(&listed).field, "agent[0].velocity");
    let obstacle = format!("{BASE}\n[[obstacle]]\nkind = \"sphere\"\ncenter = [0.0, 1e8, 0.0]\nradius = 1e39\n");
    assert_eq!(parse(&obstacle).field, "obstacle[0].radius");
}

#[test]
fn the_swarm_refuses_values_beyond_f32_for_every_client() {
    let mut c = SwarmConfig::default();
    c.interval.buffer = 1e39;
    assert_eq!(Swarm::new(c).expect_err("buffer").field, "config.interval.buffer");
    let mut swarm = Swarm::new(SwarmConfig::default()).expect("default");
    let at = Measured::exact(0.0, &AgentState::new(Vec3::ZERO, 0.0, 0.0, 0.0).expect("state"));
    let goal = Target::Goal(Vec3::new(5.0, 0.0, 0.0));
    let e = swarm.add_agent(1e39, holonomic(2.0, 0.125), at, goal).expect_err("radius");
    assert_eq!(e.field, "agents[0].radius", "{e}");
    let e = swarm.add_agent(0.5, holonomic(1e39, 0.125), at, goal).expect_err("speed");
    assert_eq!(e.field, "agents[0].limits.speed_max", "{e}");
    let e = swarm.add_agent(0.5, holonomic(2.0, 0.125), at, Target::Velocity(Vec3::new(1e39, 0.0, 0.0)));
    assert_eq!(e.expect_err("velocity").field, "agents[0].preferred_velocity");
    let fast = Measured::exact(0.0, &AgentState::new(Vec3::ZERO, 1e39, 0.0, 0.0).expect("state"));
    let e = swarm.add_agent(0.5, holonomic(2.0, 0.125), fast, goal).expect_err("state speed");
    assert_eq!(e.field, "agents[0].state.speed", "{e}");
    let e = swarm.add_obstacle(intervade::secondary::Obstacle::Point(Vec3::ZERO), 1e39).expect_err("obstacle");
    assert_eq!(e.field, "agents[0].radius", "{e}");
}

#[test]
fn a_run_at_the_bounds_does_not_panic() {
    // Every bounded value at its bound at once, ORCA alone and as the interval methods'
    // proposal: the run may be useless, but it must not panic inside dodgy_3d.
    for method in ["orca", "bisect"] {
        let text = format!(
            r#"
name = "extremes"
steps = 3
[config]
dt = 1e-6
horizon = 1e-6
margin = 1e6
sensing_range = 1e6
method = "{method}"
[config.interval]
buffer = 1e6
[config.orca]
time_horizon = 1e-6
perturbation = 1e4
[agents]
radius = 1e6
speed_max = 1e4
holonomic = true
[[agent]]
kind = "cooperative"
position = [0.0, 0.0, 0.0]
goal = [1e9, 0.0, 0.0]
[[agent]]
kind = "cooperative"
position = [2.0000001e6, 0.0, 0.0]
goal = [-1e9, 0.0, 0.0]
[[agent]]
kind = "random"
position = [0.0, 5e6, 0.0]
[[agent]]
kind = "constant_velocity"
position = [0.0, -5e6, 0.0]
velocity = [0.0, 1e4, 0.0]
"#
        );
        let s = ok(&text);
        let mut sim = s.simulation().expect("simulation");
        sim.run(s.max_steps).unwrap_or_else(|e| panic!("{method}: {e}"));
    }
}

// ---- item 5: counts ----

#[test]
fn a_billion_agents_is_refused_without_allocating() {
    let e = parse(&BASE.replace("count = 4", "count = 1000000000"));
    assert_eq!(e.field, "layout.count", "{e}");
    assert!(e.reason.contains("1000000") && e.reason.contains("1000000000"), "{e}");
    // Just above the bound too (cheap enough to generate if the bound were missing).
    let e = parse(&BASE.replace("count = 4", "count = 1000001"));
    assert_eq!(e.field, "layout.count", "{e}");
    // Per flow × flows.
    let crossing = BASE
        .replace("kind = \"circle\"", "kind = \"crossing\"\nflows = 8\nspacing = 2.0")
        .replace("count = 4", "count = 200000");
    let e = parse(&crossing);
    assert_eq!(e.field, "layout.count", "{e}");
    assert!(e.reason.contains("1600000"), "{e}");
    // And through `--agents` (`with_agents`).
    let s = ok(BASE);
    let e = s.with_agents(1_000_000_000).expect_err("agents");
    assert_eq!(e.field, "agents", "{e}");
    assert!(e.reason.contains("1000000") && e.reason.contains("1000000000"), "{e}");
}

#[test]
fn every_count_of_a_scenario_file_is_bounded() {
    let e = parse(&BASE.replace("steps = 20", "steps = 1000000000"));
    assert_eq!(e.field, "steps", "{e}");
    assert!(e.reason.contains("1000000000"), "{e}");
    let field = r#"
name = "field"
[agents]
radius = 0.5
[layout]
kind = "obstacle_field"
count = 2
width = 10.0
length = 40.0
obstacles = 1000000000
obstacle_radius = 0.5
"#;
    let e = parse(field);
    assert_eq!(e.field, "layout.obstacles", "{e}");
    let e = parse(&config("[config.noise]\ndelay_steps = 18446744073709551615"));
    assert_eq!(e.field, "config.noise.delay_steps", "{e}");
}

// ---- item 7: silently accepted ----

#[test]
fn fields_of_another_kind_are_refused() {
    let cases: &[(&str, &str)] = &[
        ("kind = \"random\"\nposition = [0.0, 30.0, 0.0]\ngoal = [1.0, 30.0, 0.0]", "agent[0].goal"),
        ("kind = \"random\"\nposition = [0.0, 30.0, 0.0]\nvelocity = [1.0, 0.0, 0.0]", "agent[0].velocity"),
        (
            "kind = \"cooperative\"\nposition = [0.0, 30.0, 0.0]\ngoal = [1.0, 30.0, 0.0]\nvelocity = [1.0, 0.0, 0.0]",
            "agent[0].velocity",
        ),
        (
            "kind = \"constant_velocity\"\nposition = [0.0, 30.0, 0.0]\nvelocity = [1.0, 0.0, 0.0]\nyaw = 1.0",
            "agent[0].yaw",
        ),
        (
            "kind = \"constant_velocity\"\nposition = [0.0, 30.0, 0.0]\nvelocity = [1.0, 0.0, 0.0]\nspeed = 1.0",
            "agent[0].speed",
        ),
        (
            "kind = \"waypoints\"\nposition = [0.0, 30.0, 0.0]\nwaypoints = [{ t = 0.0, position = [0.0, 30.0, 0.0] }]",
            "agent[0].position",
        ),
    ];
    for (body, field) in cases {
        let e = parse(&format!("{BASE}\n[[agent]]\n{body}\n"));
        assert_eq!(&e.field, field, "{body}: {e}");
        assert!(e.reason.contains("kind"), "{body}: {e}");
    }
    let obstacles: &[(&str, &str)] = &[
        ("kind = \"sphere\"\ncenter = [0.0, 30.0, 0.0]\nradius = 1.0\nmax = [1.0, 1.0, 1.0]", "obstacle[0].max"),
        ("kind = \"aabb\"\nmin = [0.0, 30.0, 0.0]\nmax = [1.0, 31.0, 1.0]\nradius = 1.0", "obstacle[0].radius"),
        (
            "kind = \"aabb\"\nmin = [0.0, 30.0, 0.0]\nmax = [1.0, 31.0, 1.0]\ncenter = [0.0, 0.0, 0.0]",
            "obstacle[0].center",
        ),
    ];
    for (body, field) in obstacles {
        let e = parse(&format!("{BASE}\n[[obstacle]]\n{body}\n"));
        assert_eq!(&e.field, field, "{body}: {e}");
    }
}

#[test]
fn an_array_where_a_table_is_expected_is_refused() {
    let e = parse(&config("noise = [0.01, 0.0, 0]"));
    assert_eq!(e.field, "config.noise", "{e}");
    let e =
        parse("name = \"x\"\nagents = [0.5, 0.0, 2.0, true]\n[layout]\nkind = \"circle\"\ncount = 4\nradius = 5.0\n");
    assert_eq!(e.field, "agents", "{e}");
    let e = parse(&config("interval = [[8, 8, 8], 0.05]"));
    assert_eq!(e.field, "config.interval", "{e}");
    let e = parse(&config("orca = [10.0, 10, 0.001]"));
    assert_eq!(e.field, "config.orca", "{e}");
    let e = parse("name = \"x\"\nagent = [[\"cooperative\", [0.0, 0.0, 0.0], [5.0, 0.0, 0.0]]]\n");
    assert_eq!(e.field, "agent", "{e}");
    assert!(e.reason.contains("table"), "{e}");
    let e = parse(&format!(
        "{BASE}\n[[agent]]\nkind = \"waypoints\"\nwaypoints = [[0.0, [0.0, 30.0, 0.0]], [1.0, [1.0, 30.0, 0.0]]]\n"
    ));
    assert_eq!(e.field, "agent[0].waypoints", "{e}");
}

#[test]
fn agents_that_start_in_contact_are_reported() {
    // Two listed agents 0.8 m apart with radii 0.5: in contact from the start. Reported as a
    // warning (the run is well defined, e.g. coincident starts; it shows the frozen pair).
    let text = format!(
        "{BASE}\n[[agent]]\nkind = \"cooperative\"\nposition = [0.0, 30.0, 0.0]\ngoal = [0.0, 40.0, 0.0]\n[[agent]]\nkind = \"cooperative\"\nposition = [0.8, 30.0, 0.0]\ngoal = [0.8, 20.0, 0.0]\n"
    );
    let s = ok(&text);
    let w = s.warnings();
    assert_eq!(w.len(), 1, "{w:?}");
    assert_eq!(w[0].field, "agents[4].position", "{}", w[0]);
    assert!(w[0].reason.contains("agents[5]") && w[0].reason.contains("contact"), "{}", w[0]);
    // The standard scenarios start clear.
    for name in Scenario::BUILTIN {
        let s = Scenario::load(name).unwrap_or_else(|e| panic!("{e}"));
        assert!(s.warnings().is_empty(), "{name}: {:?}", s.warnings());
    }
    // Many coincident agents: the report is one line and the check stays fast.
    let mut many = String::from("name = \"pile\"\n");
    for k in 0..3000 {
        many.push_str(&format!(
            "[[agent]]\nkind = \"cooperative\"\nposition = [0.0, 0.0, 0.0]\ngoal = [{k}.0, 9.0, 0.0]\n"
        ));
    }
    let started = std::time::Instant::now();
    let s = ok(&many);
    assert!(started.elapsed().as_secs_f64() < 5.0, "{:?}", started.elapsed());
    assert_eq!(s.warnings().len(), 1, "{:?}", s.warnings());
    assert!(s.warnings()[0].reason.contains("more"), "{}", s.warnings()[0]);
}

#[test]
fn an_agent_that_starts_inside_an_obstacle_is_reported() {
    let text = format!(
        "{BASE}\n[[agent]]\nkind = \"cooperative\"\nposition = [0.0, 30.0, 0.0]\ngoal = [0.0, 40.0, 0.0]\n[[obstacle]]\nkind = \"aabb\"\nmin = [-1.0, 29.0, -1.0]\nmax = [1.0, 31.0, 1.0]\n"
    );
    let s = ok(&text);
    let w = s.warnings();
    assert_eq!(w.len(), 1, "{w:?}");
    assert_eq!(w[0].field, "agents[4].position", "{}", w[0]);
    assert!(w[0].reason.contains("agents[5]") && w[0].reason.contains("obstacle"), "{}", w[0]);
}

#[test]
fn a_goal_inside_an_obstacle_is_refused() {
    // The circle's agent 2 starts at (-5, 0, 0) and heads to (5, 0, 0), agent 0's start.
    let sphere = format!("{BASE}\n[[obstacle]]\nkind = \"sphere\"\ncenter = [5.5, 0.0, 0.0]\nradius = 2.0\n");
    let e = parse(&sphere);
    assert_eq!(e.field, "agents[2].goal", "{e}");
    assert!(e.reason.contains("obstacle") && e.reason.contains("agents[4]"), "{e}");
    let aabb = format!("{BASE}\n[[obstacle]]\nkind = \"aabb\"\nmin = [-7.0, -2.0, -2.0]\nmax = [-3.0, 2.0, 2.0]\n");
    let e = parse(&aabb);
    assert_eq!(e.field, "agents[0].goal", "{e}");
    // A goal within contact distance of an obstacle but reachable within goal_tolerance
    // (0.5 m) is fine: 1.5 m from the centre, contact at 0.5 + 1.2 = 1.7 m.
    let near = format!(
        "{BASE}\n[[agent]]\nkind = \"cooperative\"\nposition = [0.0, 30.0, 0.0]\ngoal = [0.0, 40.0, 0.0]\n[[obstacle]]\nkind = \"sphere\"\ncenter = [0.0, 41.5, 0.0]\nradius = 1.2\n"
    );
    assert!(ok(&near).warnings().is_empty());
    // Just inside: 1.1 m from the centre (1.1 + 0.5 <= 1.7).
    let inside = near.replace("41.5", "41.1");
    assert_eq!(parse(&inside).field, "agents[4].goal");
}

#[test]
fn a_horizon_beyond_the_cores_steps_is_bad_input_on_load() {
    // 2^21 steps of dt: the core's reach of a mover refuses it at the first decision (a
    // run-time error, exit 1); it is an invalid setting, known on load (exit 2).
    let text = format!(
        "{}\n[[agent]]\nkind = \"random\"\nposition = [0.0, 30.0, 0.0]\n",
        BASE.replace("dt = 0.125", "dt = 0.125\nhorizon = 262144.0")
    );
    let e = parse(&text);
    assert_eq!(e.field, "config.horizon", "{e}");
    assert!(e.reason.contains("1048576"), "{e}");
}

#[test]
fn a_random_mover_sensed_far_above_its_speed_max_is_refused() {
    let mut swarm = Swarm::new(SwarmConfig::default()).expect("default");
    let limits = Limits {
        speed_min: 0.0,
        speed_max: 2.0,
        accel_max: 1.0,
        yaw_rate_max: 1.0,
        pitch_rate_max: 0.5,
        pitch_max: 0.5,
    };
    let sensed = |speed: f64| Measured::exact(0.0, &AgentState::new(Vec3::ZERO, speed, 0.0, 0.0).expect("state"));
    let e = swarm.add_mover(0.5, MoverMotion::Random { state: sensed(50.0), limits }).expect_err("too fast");
    assert_eq!(e.field, "agents[0].state.speed", "{e}");
    // Within one step of accel_max of the range: accepted, as for a controlled agent.
    let id = swarm.add_mover(0.5, MoverMotion::Random { state: sensed(2.1), limits }).expect("one step away");
    let e = swarm.set_mover_motion(id, MoverMotion::Random { state: sensed(50.0), limits }).expect_err("update");
    assert_eq!(e.field, format!("agents[{id}].state.speed"), "{e}");
}
