//! A secondary agent: how it may move, and its radius.

use super::random::step_count;
use super::{Affine, ConstantVelocity, Cooperative, Obstacle, RandomMover, Reach, ReachBall, SensedState, Waypoints};
use crate::error::{non_negative, Error};
use crate::interval::{IBox3, Interval};
use crate::model::{AgentState, BrakingPath, Limits, Vec3};
use crate::real::Real;

/// How a secondary may move (docs/design.md §4).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Motion<'a> {
    /// Does not move.
    Static(Obstacle),
    /// Known constant velocity, up to sensing bounds.
    ConstantVelocity(ConstantVelocity),
    /// Known timed waypoints, up to a tolerance.
    Waypoints(Waypoints<'a>),
    /// Anything its limits allow.
    Random(RandomMover),
    /// Runs intervade too; may have shared this step's command.
    Cooperative(Cooperative),
}

/// Another agent or obstacle that the primary must avoid.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Secondary<'a> {
    /// How it may move.
    pub motion: Motion<'a>,
    /// Its radius `rho'` (m), added to the primary's.
    pub radius: Real,
}

/// A secondary made ready for one decision: reachable sets computed once, reused by every
/// test of every command box.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Prepared<'a> {
    motion: PreparedMotion<'a>,
    /// Enclosures of the first dyadic time slices of `[0, horizon]` (heap order: node `i`
    /// has children `2i + 1`, `2i + 2`), which every test of this decision asks for again;
    /// filled by [`Prepared::cache_slices`] once many tests are coming.
    slices: Option<[Affine; CACHED_SLICES]>,
    /// The secondary's radius.
    pub radius: Real,
}

/// Dyadic time slices cached per prepared secondary: depths 0, 1 and 2.
pub const CACHED_SLICES: usize = 7;

// No heap: a random mover's reach is stored inline, hence the large variant.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Copy, Debug, PartialEq)]
enum PreparedMotion<'a> {
    Fixed(Affine),
    ConstantVelocity(ConstantVelocity),
    Waypoints(Waypoints<'a>),
    Reach(Reach),
    Braking(BrakingPath),
}

impl<'a> Secondary<'a> {
    /// A static sphere (a point with radius).
    pub fn sphere(center: Vec3, radius: Real) -> Result<Self, Error> {
        Self::new(Motion::Static(Obstacle::Point(center)), radius)
    }

    /// A static axis-aligned box.
    pub fn aabb(min: Vec3, max: Vec3) -> Result<Self, Error> {
        Self::new(Motion::Static(Obstacle::Aabb { min, max }), 0.0)
    }

    /// A mover at `position` with constant `velocity`, both known exactly.
    pub fn constant_velocity(position: Vec3, velocity: Vec3, radius: Real) -> Result<Self, Error> {
        let cv = ConstantVelocity { position: IBox3::point(position), velocity: IBox3::point(velocity) };
        Self::new(Motion::ConstantVelocity(cv), radius)
    }

    /// A random mover whose state is known exactly.
    pub fn random(state: AgentState, limits: Limits, dt: Real, radius: Real) -> Result<Self, Error> {
        Self::new(Motion::Random(RandomMover { state: SensedState::exact(&state), limits, dt }), radius)
    }

    /// A validated secondary.
    pub fn new(motion: Motion<'a>, radius: Real) -> Result<Self, Error> {
        non_negative("secondary.radius", radius)?;
        match &motion {
            Motion::Static(o) => o.validate()?,
            Motion::ConstantVelocity(cv) => cv.validate()?,
            Motion::Waypoints(w) => {
                Waypoints::new(w.points, w.tolerance)?;
            }
            Motion::Random(r) => r.validate()?,
            Motion::Cooperative(c) => c.validate()?,
        }
        Ok(Self { motion, radius })
    }

    /// A box holding every position over `[0, horizon]`, from bounds alone (no trigonometry):
    /// the broad phase of one decision (docs/design.md §6). `None` when no cheap bound is known.
    pub fn coarse_bounds(&self, horizon: Real) -> Option<IBox3> {
        let h = Interval::new_unchecked(0.0, horizon);
        match &self.motion {
            Motion::Static(o) => Some(o.bounds()),
            Motion::ConstantVelocity(cv) => Some(cv.position + cv.velocity.mul_interval(h)),
            Motion::Waypoints(_) => None,
            Motion::Random(_) | Motion::Cooperative(_) => self.reach_ball().map(|b| b.bounds(horizon)),
        }
    }

    /// [`Prepared::watched_at_rest`] before preparing: all but a random mover and a
    /// cooperative one that is not a braking path.
    pub fn watched_at_rest(&self) -> bool {
        match &self.motion {
            Motion::Random(_) => false,
            Motion::Cooperative(c) => c.brakes_after && c.shared.is_some(),
            _ => true,
        }
    }

    /// For a random or cooperative mover, where its speed limit alone keeps it: what the
    /// broad phase and the fast path's first test use before (or instead of) preparing it.
    pub(crate) fn reach_ball(&self) -> Option<ReachBall> {
        match &self.motion {
            Motion::Random(r) => Some(ReachBall { position: r.state.position, speed: r.limits.speed_max }),
            Motion::Cooperative(c) => Some(c.reach_ball()),
            _ => None,
        }
    }

    /// The error [`Secondary::prepare_into`] would return for `horizon`, without preparing:
    /// for a secondary whose preparation a proof made unnecessary.
    pub(crate) fn check_horizon(&self, horizon: Real) -> Result<(), Error> {
        let dt = match &self.motion {
            Motion::Random(r) => r.dt,
            // A braking cooperative neighbour is prepared as its path, for any horizon.
            Motion::Cooperative(c) if !(c.brakes_after && c.shared.is_some()) => c.mover.dt,
            _ => return Ok(()),
        };
        step_count(horizon, dt).map(drop)
    }

    /// Precomputes what every test over `[0, horizon]` needs.
    pub fn prepare(&self, horizon: Real) -> Result<Prepared<'a>, Error> {
        let mut slot = None;
        self.prepare_into(horizon, &mut slot)?;
        Ok(slot.unwrap_or_else(|| unreachable!("prepare_into fills the slot on success")))
    }

    /// As [`Secondary::prepare`], building in place: a prepared random mover is large and
    /// a decision prepares one per neighbour, so the copies would cost more than the work.
    pub fn prepare_into(&self, horizon: Real, slot: &mut Option<Prepared<'a>>) -> Result<(), Error> {
        let motion = match self.motion {
            Motion::Static(o) => PreparedMotion::Fixed(o.enclose()),
            Motion::ConstantVelocity(cv) => PreparedMotion::ConstantVelocity(cv),
            Motion::Waypoints(w) => PreparedMotion::Waypoints(w),
            Motion::Cooperative(c) => {
                c.braking_path(horizon).map_or(PreparedMotion::Reach(Reach::EMPTY), PreparedMotion::Braking)
            }
            Motion::Random(_) => PreparedMotion::Reach(Reach::EMPTY),
        };
        let p = slot.insert(Prepared { motion, slices: None, radius: self.radius });
        if let PreparedMotion::Reach(reach) = &mut p.motion {
            match &self.motion {
                Motion::Random(r) => r.reach_into(horizon, reach)?,
                Motion::Cooperative(c) => c.reach_into(horizon, reach)?,
                _ => {}
            }
        }
        Ok(())
    }
}

impl Prepared<'_> {
    /// Whether a test under `Continuation::Stop` keeps looking at it once the primary is at
    /// rest: a cooperative neighbour that brakes after its step (`brakes_after`), whose own
    /// proof assumed the primary's stop, and a mover on a known path or an obstacle, which a
    /// robot able to keep out of its way should not wait for at rest. Only the movers that
    /// may do anything (random, and cooperative ones modelled so) are let go at rest.
    pub fn watched_at_rest(&self) -> bool {
        !matches!(self.motion, PreparedMotion::Reach(_))
    }

    /// Positions over the slice `[t0, t1]`.
    #[inline]
    pub fn enclose(&self, t0: Real, t1: Real) -> Affine {
        match &self.motion {
            PreparedMotion::Fixed(a) => *a,
            PreparedMotion::ConstantVelocity(cv) => cv.enclose(t0),
            PreparedMotion::Waypoints(w) => w.enclose(t0, t1),
            PreparedMotion::Reach(r) => r.enclose(t0, t1),
            PreparedMotion::Braking(b) => b.enclose(t0, t1),
        }
    }

    /// Computes the cached slices for tests over `[0, horizon]` (the horizon of `prepare`).
    pub fn cache_slices(&mut self, horizon: Real) {
        let mut slices = [Affine::fixed(IBox3::ZERO); CACHED_SLICES];
        let mut bounds = [(0.0, horizon); CACHED_SLICES];
        for i in 0..CACHED_SLICES {
            let (t0, t1) = bounds[i];
            slices[i] = self.enclose(t0, t1);
            // The same midpoint as the time bisection, so cached and computed slices agree.
            let m = 0.5 * (t0 + t1);
            if 2 * i + 2 < CACHED_SLICES {
                bounds[2 * i + 1] = (t0, m);
                bounds[2 * i + 2] = (m, t1);
            }
        }
        self.slices = Some(slices);
    }

    /// Positions over dyadic slice `node` of the horizon (heap order), which spans
    /// `[t0, t1]`: cached for the first depths.
    #[inline]
    pub fn enclose_slice(&self, node: usize, t0: Real, t1: Real) -> Affine {
        self.cached_slice(node).copied().unwrap_or_else(|| self.enclose(t0, t1))
    }

    /// The cached enclosure of dyadic slice `node`, if it is cached.
    #[inline]
    pub(crate) fn cached_slice(&self, node: usize) -> Option<&Affine> {
        self.slices.as_ref().and_then(|cached| cached.get(node))
    }

    /// Box of every position over `[0, horizon]`: the secondary's space-time bound.
    pub fn bounds(&self, horizon: Real) -> IBox3 {
        let a = self.enclose(0.0, horizon);
        a.hull_over(horizon)
    }
}

impl SensedState {
    /// The state known exactly (degenerate intervals).
    pub fn exact(s: &AgentState) -> Self {
        Self {
            position: IBox3::point(s.position),
            speed: Interval::point(s.speed),
            yaw: Interval::point(s.yaw),
            pitch: Interval::point(s.pitch),
        }
    }
}

impl ConstantVelocity {
    /// Checks that both boxes are finite and non-empty.
    pub fn validate(&self) -> Result<(), Error> {
        for (f, i) in [
            ("constant_velocity.position.x", self.position.x),
            ("constant_velocity.position.y", self.position.y),
            ("constant_velocity.position.z", self.position.z),
            ("constant_velocity.velocity.x", self.velocity.x),
            ("constant_velocity.velocity.y", self.velocity.y),
            ("constant_velocity.velocity.z", self.velocity.z),
        ] {
            crate::model::validate_interval(f, i)?;
        }
        Ok(())
    }
}
