//! The process's peak resident memory, reset before each run (Linux: `/proc/self/clear_refs`
//! with `5` resets the peak; `VmHWM` in `/proc/self/status` reads it). Elsewhere: not
//! measured.

/// Resets the peak to the current resident size; whether it could.
pub fn reset_peak() -> bool {
    std::fs::write("/proc/self/clear_refs", "5").is_ok()
}

/// The peak resident memory since the last reset (MB), if measured.
pub fn peak_mb() -> Option<f64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kb: f64 = line.trim_start_matches("VmHWM:").trim().trim_end_matches("kB").trim().parse().ok()?;
    Some(kb / 1024.0)
}
