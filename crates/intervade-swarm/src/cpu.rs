//! What a step costs: the process's CPU time (every thread's, rayon's workers included), so
//! a parallel phase counts what it burns on all cores, not its wall time.

/// CPU seconds of each phase of one [`crate::Swarm::decide`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PhaseCpu {
    /// Seeing every message and mover, the grid, and each robot's neighbourhood.
    pub broad_phase_s: f64,
    /// The priority rounds' bookkeeping: who waits for whom, publishing, collecting.
    pub protocol_s: f64,
    /// The decisions themselves (proofs, ORCA, the other methods).
    pub decisions_s: f64,
}

/// A point on the process's CPU clock (s since an arbitrary start).
pub fn process_cpu_seconds() -> f64 {
    // ProcessTime reads CLOCK_PROCESS_CPUTIME_ID (GetProcessTimes on Windows).
    cpu_time::ProcessTime::now().as_duration().as_secs_f64()
}
