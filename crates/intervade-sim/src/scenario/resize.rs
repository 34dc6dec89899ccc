//! The same scenario with another number of moving agents (`intervade ... --agents N`).

use super::validate;
use super::Scenario;
use crate::{AgentKind, ScenarioError};

impl Scenario {
    /// This scenario with `n` moving agents. A generated one (a `[layout]` with a `count`) is
    /// generated anew under the current settings with `count` = `n` divided among the
    /// layout's `flows` (rounded up; a `circle` grown by `count` over the file's, keeping the
    /// spacing of its agents), `[mix]`, listed agents and obstacles applied as on load;
    /// then, as for a listed one, the first `n` moving agents are kept. Obstacles are always
    /// kept. Agents changed by hand since the load are not seen by a generated scenario.
    /// `n` is at most [`Scenario::MAX_AGENTS`].
    pub fn with_agents(&self, n: usize) -> Result<Scenario, ScenarioError> {
        if n == 0 {
            return Err(ScenarioError::new(&self.file, "agents", "must be at least 1"));
        }
        validate::bounded_count("agents", n).map_err(|(f, r)| ScenarioError::new(&self.file, f, r))?;
        let mut out = self.clone();
        let generated = self.source.as_ref().filter(|s| s.layout.as_ref().is_some_and(|l| l.count.is_some()));
        if let Some(source) = generated {
            let mut source = source.clone();
            if let Some(layout) = source.layout.as_mut() {
                let flows = layout.flows.filter(|&f| f > 0).unwrap_or(1);
                let count = n.div_ceil(flows);
                // More agents on a circle than it was drawn for: the circle grows with them,
                // keeping their spacing (at the file's radius they would start in contact).
                if let (true, Some(r), Some(was)) = (layout.kind == "circle", layout.radius, layout.count) {
                    if count > was && was > 0 {
                        layout.radius = Some(r * count as f64 / was as f64);
                    }
                }
                layout.count = Some(count);
            }
            // The file's layout stays the source: resizing again starts from it.
            out.agents = validate::agents(&self.file, &source, &self.config)?.0;
        }
        let mut moving = 0;
        out.agents.retain(|a| {
            if matches!(a.kind, AgentKind::Static(_)) {
                return true;
            }
            moving += 1;
            moving <= n
        });
        out.warnings = validate::start_warnings(&out.file, &out.agents, &out.config);
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use crate::{AgentKind, Scenario};
    use intervade::Vec3;

    fn moving(s: &Scenario) -> usize {
        s.agents.iter().filter(|a| !matches!(a.kind, AgentKind::Static(_))).count()
    }

    fn obstacles(s: &Scenario) -> usize {
        s.agents.len() - moving(s)
    }

    fn close(a: Vec3, b: [f64; 3]) -> bool {
        (a - Vec3::new(b[0], b[1], b[2])).norm() < 1e-9
    }

    #[test]
    fn a_generated_layout_is_generated_anew() {
        let s = Scenario::load("circle-2d").unwrap();
        let r = s.with_agents(6).unwrap();
        assert_eq!((moving(&r), obstacles(&r)), (6, 0));
        // Six points on the circle: the first at angle 0, the last at 300°.
        let radius = s.agents[0].position.norm();
        assert!(close(r.agents[0].position, [radius, 0.0, 0.0]));
        let a = 300f64.to_radians();
        assert!(close(r.agents[5].position, [radius * a.cos(), radius * a.sin(), 0.0]));
        assert!(close(r.agents[5].goal.unwrap_or(Vec3::ZERO), [-radius * a.cos(), -radius * a.sin(), 0.0]));
        // Everything but the agents is the scenario's.
        assert_eq!((&r.name, &r.config, r.max_steps), (&s.name, &s.config, s.max_steps));
        // Resizing again starts from the file's layout, not from the last count.
        assert_eq!(r.with_agents(s.agents.len()).unwrap().agents, s.agents);
    }

    #[test]
    fn a_circle_grows_with_more_agents_and_keeps_its_spacing() {
        let s = Scenario::load("intruders").unwrap();
        let radius = s.agents[0].position.norm();
        let r = s.with_agents(200).unwrap();
        assert_eq!(moving(&r), 200);
        assert!((r.agents[0].position.norm() - 2.0 * radius).abs() < 1e-9, "the radius doubles with the count");
        let gap = |s: &Scenario| (s.agents[1].position - s.agents[0].position).norm();
        assert!((gap(&r) - gap(&s)).abs() < 1e-3 * gap(&s), "{} against {}", gap(&r), gap(&s));
        assert!(r.warnings().is_empty(), "{:?}", r.warnings());
    }

    #[test]
    fn flows_share_the_count_and_the_last_flow_is_cut() {
        let s = Scenario::load("crossing").unwrap();
        let r = s.with_agents(7).unwrap();
        assert_eq!(moving(&r), 7);
        let four = s.with_agents(8).unwrap();
        // 8 agents in 2 flows: 4 a flow; 7 keeps the first 7 of those 8.
        assert_eq!(r.agents[..], four.agents[..7]);
        assert!(four.agents[3].goal.is_some() && four.agents[4].goal.is_some());
        let towards = |k: usize| four.agents[k].goal.unwrap_or(Vec3::ZERO) - four.agents[k].position;
        assert!(towards(0).x.abs() > 1.0 && towards(0).y.abs() < 1e-9, "flow 0 along x");
        assert!(towards(4).y.abs() > 1.0 && towards(4).x.abs() < 1e-9, "flow 1 along y");
    }

    #[test]
    fn obstacles_are_kept_and_listed_agents_cut() {
        let s = Scenario::load("obstacles").unwrap();
        let r = s.with_agents(2).unwrap();
        assert_eq!((moving(&r), obstacles(&r)), (2, obstacles(&s)));
        assert!(obstacles(&r) > 0);
        let t = Scenario::load("table1").unwrap();
        let one = t.with_agents(1).unwrap();
        assert_eq!(one.agents[..], t.agents[..1]);
        assert_eq!(t.with_agents(1000).unwrap().agents, t.agents);
        let e = t.with_agents(0).unwrap_err();
        assert_eq!((e.field.as_str(), e.reason.as_str()), ("agents", "must be at least 1"));
    }
}
