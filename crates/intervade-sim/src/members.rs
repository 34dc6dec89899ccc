//! The simulation's agents as the swarm knows them: cooperative agents as agents, random
//! movers, walkers (as random movers: nobody is told where they walk) and predictable movers
//! as movers, static obstacles as obstacles; and each step, what the
//! swarm is told of them (through the simulator's sensing).

use crate::config::{Localisation, SimConfig};
use crate::error::SimError;
use crate::sensing::{localise, sense_mover, History};
use crate::simulation::SimAgent;
use crate::spec::{AgentKind, Path, Shape};
use intervade::secondary::Obstacle;
use intervade::IBox3;
use intervade_swarm::{Id, Localiser, Measured, MoverMotion, Swarm, Target};

/// Tolerance of a waypoint mover's path (m): it follows it exactly, up to rounding.
const PATH_TOLERANCE: f64 = 1e-9;

/// Adds `a` to the swarm; returns its id there.
pub(crate) fn join(swarm: &mut Swarm, a: &SimAgent) -> Result<Id, SimError> {
    let exact = Measured::exact(0.0, &a.state);
    match &a.kind {
        AgentKind::Cooperative => {
            let goal = a.goal.unwrap_or(a.state.position);
            swarm.add_agent(a.radius, a.limits, exact, Target::Goal(goal))
        }
        AgentKind::Random | AgentKind::Walker(_) => {
            swarm.add_mover(a.radius, MoverMotion::Random { state: exact, limits: a.limits })
        }
        AgentKind::Predictable(Path::ConstantVelocity(v)) => swarm.add_mover(
            a.radius,
            MoverMotion::ConstantVelocity {
                time: 0.0,
                position: IBox3::point(a.state.position),
                velocity: IBox3::point(*v),
            },
        ),
        AgentKind::Predictable(Path::Waypoints(points)) => {
            swarm.add_mover(a.radius, MoverMotion::Waypoints { points: points.clone(), tolerance: PATH_TOLERANCE })
        }
        AgentKind::Static(Shape::Sphere) => swarm.add_obstacle(Obstacle::Point(a.state.position), a.radius),
        AgentKind::Static(Shape::Aabb { min, max }) => swarm.add_obstacle(Obstacle::Aabb { min: *min, max: *max }, 0.0),
    }
}

/// Tells the swarm what is measured of every agent at `step` (time `now`), a cooperative
/// agent's position through its localiser (`c.noise.localisation`).
pub(crate) fn measure(
    swarm: &mut Swarm,
    c: &SimConfig,
    agents: &[SimAgent],
    localisers: &mut [Localiser],
    history: &History,
    step: usize,
    now: f64,
) -> Result<(), SimError> {
    for a in agents {
        let id = a.id as Id;
        match &a.kind {
            AgentKind::Cooperative => {
                let measured = localise(&c.noise, c.seed, step, a, now);
                let known = match c.noise.localisation {
                    Localisation::Contracted => localisers[a.id].localise(measured)?,
                    Localisation::Measured => measured,
                };
                swarm.set_state(id, known)?
            }
            AgentKind::Random | AgentKind::Walker(_) => {
                let r = sense_mover(history, &c.noise, c.seed, step, a.id, &a.limits, c.dt);
                swarm.set_mover_motion(
                    id,
                    MoverMotion::Random { state: Measured { time: r.time, state: r.state }, limits: a.limits },
                )?;
            }
            AgentKind::Predictable(Path::ConstantVelocity(_)) => {
                let r = sense_mover(history, &c.noise, c.seed, step, a.id, &a.limits, c.dt);
                swarm.set_mover_motion(
                    id,
                    MoverMotion::ConstantVelocity { time: r.time, position: r.position, velocity: r.velocity },
                )?;
            }
            AgentKind::Predictable(Path::Waypoints(_)) | AgentKind::Static(_) => {}
        }
    }
    Ok(())
}
