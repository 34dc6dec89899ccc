//! The decision figure's data from a problem and its solution.

use super::solve::Solved;
use crate::plot::{DecisionFigure, SecondaryShape};
use crate::problem::{Preference, Problem};
use intervade::Method;

/// What `--figure` draws.
pub fn decision_figure(title: &str, p: &Problem, s: &Solved) -> DecisionFigure {
    let secondaries = p
        .secondaries
        .iter()
        .enumerate()
        .map(|(i, sec)| {
            let now = sec
                .secondary()
                .prepare(p.config.horizon)
                .map(|pr| pr.enclose(0.0, 0.0).base)
                .unwrap_or(s.reach_bounds[i]);
            SecondaryShape {
                name: sec.name.clone(),
                now,
                reach: s.reach_bounds[i],
                radius: sec.radius,
                collision_box: s.results[i].collision_box,
                pieces: s.results[i].pieces.as_slice().to_vec(),
            }
        })
        .collect();
    DecisionFigure {
        title: title.to_string(),
        admissible: s.decision.admissible,
        paving: matches!(p.config.method, Method::Paving { .. }),
        sound: !matches!(p.config.method, Method::Seed { .. }),
        free_boxes: s.free_boxes.clone(),
        chosen: s.decision.command,
        chosen_free: s.decision.proved_free,
        preferred: p.preferred,
        position: p.agent.state.position,
        radius: p.agent.radius,
        dt: p.config.dt,
        horizon: p.config.horizon,
        goal: match p.preference {
            Preference::Goal(g) => Some(g),
            Preference::Command => None,
        },
        secondaries,
    }
}
