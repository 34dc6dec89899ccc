//! True time of a fleet of processes on one machine: seconds since the fleet's epoch on the
//! system clock, which every process shares (each node adds its injected offset to it).

use std::time::{SystemTime, UNIX_EPOCH};

/// Seconds since the Unix epoch, now.
pub fn unix_seconds() -> f64 {
    SystemTime::now().duration_since(UNIX_EPOCH).map_or(0.0, |d| d.as_secs_f64())
}

/// Sleeps until true time `t` (seconds since `epoch`), or for at most `cap` seconds.
pub fn sleep_until(epoch: f64, t: f64, cap: f64) {
    let wait = (t - (unix_seconds() - epoch)).clamp(0.0, cap);
    if wait > 0.0 {
        std::thread::sleep(std::time::Duration::from_secs_f64(wait));
    }
}
