//! The paving's questions to the problem (`collision::PavingTests`): a box's test against
//! the secondaries still active for it, the proof that drops a box without a test, and the
//! nominal guess that orders its queue.

use super::problem::Problem;
use crate::collision::{Active, PavingTests};
use crate::inclusion::certain_collision;
use crate::interval::Inclusion;
use crate::model::{direction_enclosure, min_distance_linear, CommandBox};

impl PavingTests for Problem<'_, '_> {
    fn test(&mut self, b: &CommandBox, active: Active) -> (Inclusion, Active) {
        let motion = self.motion(b);
        let (mut all, mut left) = (Inclusion::Free, Active::NONE);
        for j in (0..self.secondaries.len()).filter(|&j| active.contains(j)) {
            // The paving drops colliding boxes: a `Colliding` must be proved (the exact test;
            // the path-length test of a still secondary never says it).
            let t = self.test_paving(b, &motion, j);
            if !t.is_free() {
                left.insert(j);
            }
            all = all.and(t);
            if all == Inclusion::Colliding {
                break;
            }
        }
        (all, left)
    }

    /// Whether every command of `b` certainly meets a secondary of `active`
    /// (`inclusion::certain_collision`: one position box per secondary, no test counted).
    fn all_collide(&mut self, b: &CommandBox, active: Active) -> bool {
        let motion = self.commanded_motion(b);
        (0..self.secondaries.len()).filter(|&j| active.contains(j)).any(|j| {
            let Some(s) = &self.secondaries[j] else { return false };
            // Under `Continuation::Stop` a contact once at rest does not count against a box.
            let horizon = motion.test_horizon(self.horizon, s.watched_at_rest());
            certain_collision(&motion, b, s, self.reach_lower(s), horizon)
        })
    }

    /// The centre command's path against each active secondary's nominal motion (the
    /// middle of its enclosure over the horizon, at the middle of its rate), by their exact
    /// closest approach: for a braking primary, the step, then the braking path as the
    /// middle of its enclosure. Plain floats, no test counted: it only has to tell a box
    /// lying mostly inside a collision set from one on its boundary, cheaply.
    fn centre_collides(&mut self, b: &CommandBox, active: Active) -> bool {
        let c = b.center();
        let point = CommandBox::point(c);
        let (v, horizon) = (c.velocity(), self.horizon);
        let then = self.then(&point, direction_enclosure(point.yaw, point.pitch));
        let hold = then.map_or(horizon, |path| path.hold.min(horizon));
        let after = then.filter(|_| hold < horizon).map(|path| path.enclose(hold, horizon));
        (0..self.secondaries.len()).filter(|&j| active.contains(j)).any(|j| {
            let Some(s) = &self.secondaries[j] else { return false };
            let nominal = s.enclose_slice(0, 0.0, horizon);
            let (q, w) = (nominal.base.mid(), nominal.rate.mid());
            let mut closest = min_distance_linear(self.position - q, v - w, hold);
            if let Some(a) = after {
                let start = a.base.mid() - (q + w * hold);
                closest = closest.min(min_distance_linear(start, a.rate.mid() - w, horizon - hold));
            }
            closest < self.reach(s)
        })
    }
}
