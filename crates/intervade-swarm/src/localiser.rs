//! Set-membership localisation (`docs/guarantee.md`, "Localisation"): what a robot knows of
//! its position is its new measurement intersected with where its last estimate and the
//! command it executed since put it. Both sets hold the truth when the measurement's bound
//! and the declared execution error do, so their intersection does: the estimate shrinks
//! towards the truth while the robot waits, and a pair kept apart by a proof stays apart in
//! the robots' estimates too (their measurements alone may overlap again, and then no command
//! of either can be proved).

use crate::config::SwarmConfig;
use crate::config_check::time;
use crate::error::SwarmError;
use crate::measured::{is_same_time, Measured};
use intervade::{Command, CommandBox, ExecutionError};

/// A robot's own position estimate from step to step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Localiser {
    dt: f64,
    execution: ExecutionError,
    estimate: Option<Measured>,
    executing: Option<Command>,
}

impl Localiser {
    /// A localiser for a robot that holds each command `dt` seconds and executes it within
    /// `execution`; it knows nothing yet (its first estimate is the first measurement).
    pub fn new(dt: f64, execution: ExecutionError) -> Result<Self, SwarmError> {
        time("dt", dt)?;
        crate::config_check::execution(&execution)?;
        Ok(Self { dt, execution, estimate: None, executing: None })
    }

    /// A localiser for a robot of this swarm (its `dt` and declared execution error).
    pub fn of(config: &SwarmConfig) -> Result<Self, SwarmError> {
        Self::new(config.dt, config.interval.execution).map_err(|e| e.under("config"))
    }

    /// Records that from the last estimate on the robot executes `command` for one step.
    pub fn executes(&mut self, command: Command) -> Result<(), SwarmError> {
        Command::checked(command.speed, command.yaw, command.pitch).map_err(|e| SwarmError::core("", e))?;
        self.executing = Some(command);
        Ok(())
    }

    /// The estimate at the time of `measured` (checked, as `Swarm::set_state` does): its
    /// position box intersected with the prediction of the last estimate under the executed
    /// command, when that command covers the time since (at most `dt`); the measurement
    /// itself otherwise, and when the two are disjoint (then the model was broken: the
    /// measurement is kept, not the prediction).
    pub fn localise(&mut self, measured: Measured) -> Result<Measured, SwarmError> {
        measured.validate("measured")?;
        let mut out = measured;
        if let (Some(last), Some(command)) = (self.estimate, self.executing) {
            let tau = measured.time - last.time;
            if tau >= 0.0 && (tau <= self.dt || is_same_time(tau, self.dt)) {
                let predicted =
                    last.state.predicted_position(&CommandBox::point(command), tau.min(self.dt), &self.execution);
                if let Some(p) = measured.state.position.intersect(predicted) {
                    out.state.position = p;
                }
            }
        }
        self.estimate = Some(out);
        self.executing = None;
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::Localiser;
    use crate::measured::Measured;
    use intervade::secondary::SensedState;
    use intervade::{AgentState, Command, ExecutionError, IBox3, Vec3};

    fn measured(time: f64, centre: Vec3, noise: f64) -> Measured {
        let mut m = Measured::exact(time, &AgentState::new(centre, 0.0, 0.0, 0.0).unwrap());
        m.state.position = IBox3::centered(centre, noise);
        m
    }

    #[test]
    fn a_robot_at_rest_narrows_its_box_to_the_truth() {
        let mut l = Localiser::new(0.125, ExecutionError::ZERO).unwrap();
        let offsets = [0.04, -0.03, 0.05, -0.05, 0.01];
        for (k, o) in offsets.iter().enumerate() {
            let m = measured(k as f64 * 0.125, Vec3::new(*o, -o, 0.0), 0.05);
            let e = l.localise(m).unwrap();
            assert!(e.state.position.contains(Vec3::ZERO), "{e:?}");
            l.executes(Command::new(0.0, 0.0, 0.0)).unwrap();
        }
        let last = measured(5.0 * 0.125, Vec3::ZERO, 0.05);
        let e = l.localise(last).unwrap();
        // [-0.05 + 0.05, 0.05 - 0.05] on x, up to rounding.
        assert!(e.state.position.x.width() < 1e-6 && e.state.position.y.width() < 1e-6, "{e:?}");
    }

    #[test]
    fn without_an_executed_command_or_past_one_step_it_keeps_the_measurement() {
        let mut l = Localiser::new(0.125, ExecutionError::ZERO).unwrap();
        l.localise(measured(0.0, Vec3::ZERO, 0.05)).unwrap();
        let m = measured(0.125, Vec3::new(0.04, 0.0, 0.0), 0.05);
        assert_eq!(l.localise(m).unwrap(), m);
        l.executes(Command::new(0.0, 0.0, 0.0)).unwrap();
        let late = measured(0.5, Vec3::new(0.04, 0.0, 0.0), 0.05);
        assert_eq!(l.localise(late).unwrap(), late);
    }

    #[test]
    fn a_measurement_the_model_cannot_explain_is_kept_whole() {
        let mut l = Localiser::new(0.125, ExecutionError::ZERO).unwrap();
        l.localise(measured(0.0, Vec3::ZERO, 0.05)).unwrap();
        l.executes(Command::new(0.0, 0.0, 0.0)).unwrap();
        // A metre away after a step at rest: disjoint from the prediction.
        let m = measured(0.125, Vec3::new(1.0, 0.0, 0.0), 0.05);
        assert_eq!(l.localise(m).unwrap(), m);
    }

    #[test]
    fn a_moving_robot_is_predicted_along_its_command() {
        let mut l = Localiser::new(0.125, ExecutionError::ZERO).unwrap();
        let c = Command::new(2.0, 0.0, 0.0);
        let mut m = measured(0.0, Vec3::new(0.03, 0.0, 0.0), 0.05);
        m.state = SensedState { speed: intervade::Interval::point(2.0), ..m.state };
        l.localise(m).unwrap();
        l.executes(c).unwrap();
        // The truth went from 0 to 0.25; measured at 0.25 - 0.04.
        let e = l.localise(measured(0.125, Vec3::new(0.21, 0.0, 0.0), 0.05)).unwrap();
        assert!(e.state.position.contains(Vec3::new(0.25, 0.0, 0.0)), "{e:?}");
        // [0.23, 0.33] ∩ [0.16, 0.26] = [0.23, 0.26].
        assert!((e.state.position.x.width() - 0.03).abs() < 1e-9, "{e:?}");
    }

    #[test]
    fn bad_settings_and_measurements_are_errors_naming_the_field() {
        assert_eq!(Localiser::new(f64::NAN, ExecutionError::ZERO).unwrap_err().field, "dt");
        let e = ExecutionError { speed: -1.0, ..ExecutionError::ZERO };
        assert_eq!(Localiser::new(0.125, e).unwrap_err().field, "execution.speed");
        let mut l = Localiser::new(0.125, ExecutionError::ZERO).unwrap();
        let mut m = measured(0.0, Vec3::ZERO, 0.05);
        m.state.position.x.hi = f64::INFINITY;
        assert!(l.localise(m).unwrap_err().field.starts_with("measured"));
        assert_eq!(l.executes(Command { speed: f64::NAN, yaw: 0.0, pitch: 0.0 }).unwrap_err().field, "command.speed");
    }
}
