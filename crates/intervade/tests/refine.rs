//! Bisect's refinement: a collision box is a hull, so commands inside it may be free. A
//! sphere right behind a holonomic robot has a collision set split at yaw ±π, whose hull
//! spans every yaw at the speeds that reach it: the boxes hide every fast sideways command.
//! With `refine`, the preferred command (sideways, at full speed) is tested on its own and
//! taken; without, only slow commands outside the hull are left. (A user cost, the distance
//! to the preferred velocity, skips the fast path that would prove the preferred command
//! directly.)

use intervade::{decide_with, Agent, AgentState, Command, Config, Limits, Secondary, Vec3, Workspace};

const DT: f64 = 0.125;

fn robot() -> Agent {
    // Holonomic: one step reaches any heading and any speed up to 2 m/s.
    let limits = Limits::new(0.0, 2.0, 2.0 / DT, 1.01 * core::f64::consts::PI / DT, 0.0, 0.0).unwrap();
    Agent::new(AgentState::new(Vec3::ZERO, 0.0, 0.0, 0.0).unwrap(), limits, 0.5).unwrap()
}

/// Least distance over `[0, horizon]` of the straight path under `c` to `centre`.
fn least_distance(c: &Command, centre: Vec3, horizon: f64) -> f64 {
    intervade::model::min_distance_linear(Vec3::ZERO - centre, c.velocity(), horizon)
}

#[test]
fn refinement_finds_the_free_commands_a_split_hull_hides() {
    let behind = Vec3::new(-1.3, 0.0, 0.0);
    let secondaries = [Secondary::sphere(behind, 0.5).unwrap()];
    let sideways = Command::new(2.0, core::f64::consts::FRAC_PI_2, 0.0);
    let horizon = 4.0 * DT;
    let run = |refine: bool| {
        let config = Config { horizon, refine, ..Config::default() };
        let mut ws = Workspace::<1, 0>::new();
        let cost = |c: &Command| {
            let d = c.velocity() - sideways.velocity();
            d.dot(d)
        };
        decide_with(&robot(), &sideways, &secondaries, &config, ws.buffers(), Some(&cost)).unwrap()
    };
    let (with, without) = (run(true), run(false));
    // The preferred command is free in truth (it moves away from the sphere)...
    assert!(least_distance(&sideways, behind, horizon) > 1.0 + 1e-9);
    // ...but inside the hull: without refinement the choice is slower.
    assert!(with.proved_free && without.proved_free, "{with:?} {without:?}");
    assert_eq!(with.command, sideways, "{with:?}");
    assert!(without.command.speed < 1.0, "{without:?}");
    assert!(with.tests > without.tests);
    for d in [with, without] {
        assert!(least_distance(&d.command, behind, horizon) >= 1.0, "{d:?}");
    }
}
