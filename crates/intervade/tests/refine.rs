//! Bisect's hull and its pieces: a collision box is a hull, so commands inside it may be
//! free. A sphere right behind a holonomic robot has a collision set split at yaw ±π, whose
//! hull spans every yaw at the speeds that reach it: the hull hides every fast sideways
//! command. Its pieces (`collision::pieces`) do not: with or without `refine` (which would
//! test the preferred command on its own), the preferred command, sideways at full speed,
//! is in no piece and taken. (A user cost, the distance to the preferred velocity, skips the
//! fast path that would prove the preferred command directly.) Python twin:
//! `test_split_collision_sets_free_the_commands_their_hull_hides` in `test_decide.py`.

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
fn split_collision_sets_free_the_commands_their_hull_hides() {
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
        let d = decide_with(&robot(), &sideways, &secondaries, &config, ws.buffers(), Some(&cost)).unwrap();
        (d, ws.results()[0])
    };
    let ((with, result), (without, _)) = (run(true), run(false));
    // The preferred command is free in truth (it moves away from the sphere)...
    assert!(least_distance(&sideways, behind, horizon) > 1.0 + 1e-9);
    // ...inside the hull, which spans every yaw, but in none of the pieces.
    let hull = result.collision_box.unwrap();
    assert_eq!(hull.yaw, with.admissible.yaw, "{hull:?}");
    assert!(hull.contains(&sideways));
    let pieces = result.pieces.as_slice();
    assert!(pieces.len() >= 2 && pieces.iter().all(|p| !p.contains(&sideways)), "{pieces:?}");
    assert!(with.proved_free && without.proved_free, "{with:?} {without:?}");
    assert_eq!(with.command, sideways, "{with:?}");
    assert_eq!(without.command, sideways, "{without:?}");
    assert!(with.tests >= without.tests);
    for d in [with, without] {
        assert!(least_distance(&d.command, behind, horizon) >= 1.0, "{d:?}");
    }
}
