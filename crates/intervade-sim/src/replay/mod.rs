//! The replay file of a run (docs/replay.md): gzip-compressed JSON lines, a header line
//! (format, version, the run, its movers and obstacles) then one line per step (every
//! mover's position, velocity, command, proof, fallback and closest neighbour, and the
//! step's contacts, violations and fallbacks). Recording is off unless asked for
//! ([`crate::Simulation::record_replay`]): a run that does not record pays nothing.

mod closest;
mod header;
mod line;

pub(crate) use closest::closest_neighbours;
pub(crate) use line::{StepLine, StepRecord, Verdict};

use crate::config::SimConfig;
use crate::error::SimError;
use crate::simulation::SimAgent;
use flate2::write::GzEncoder;
use flate2::Compression;
use header::Header;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

/// What a replay file's header names as its format.
pub const REPLAY_FORMAT: &str = "intervade-replay";
/// The version of the format this crate writes (docs/replay.md says what changes it).
pub const REPLAY_VERSION: u32 = 1;
/// The replay file's name in a run's directory.
pub const REPLAY_FILE: &str = "replay.jsonl.gz";

/// A replay file being written: lines go through the gzip encoder to the file as the run
/// steps, so memory holds one line at a time.
pub(crate) struct ReplayWriter {
    path: PathBuf,
    out: GzEncoder<BufWriter<File>>,
    header_written: bool,
}

impl ReplayWriter {
    /// Creates (or truncates) the file at `path`.
    pub(crate) fn create(path: &Path) -> Result<Self, SimError> {
        let file = File::create(path).map_err(|e| io_error(path, &e))?;
        // The default level: level 1 writes a third faster but a file a quarter larger
        // (docs/replay.md), and the file is read more often than written.
        let out = GzEncoder::new(BufWriter::new(file), Compression::default());
        Ok(Self { path: path.to_path_buf(), out, header_written: false })
    }

    /// The file being written.
    pub(crate) fn path(&self) -> &Path {
        &self.path
    }

    /// Writes the header once, before the first step moves anyone (agents cannot be added
    /// after it).
    pub(crate) fn start(&mut self, config: &SimConfig, scenario: &str, agents: &[SimAgent]) -> Result<(), SimError> {
        if !self.header_written {
            self.write_line(&Header::new(config, scenario, agents))?;
            self.header_written = true;
        }
        Ok(())
    }

    /// Writes the line of a step just taken.
    pub(crate) fn step(&mut self, record: &StepRecord<'_>) -> Result<(), SimError> {
        self.write_line(&StepLine::of(record))
    }

    /// Writes the header if no step was taken, then the gzip trailer; returns the path.
    pub(crate) fn finish(
        mut self,
        config: &SimConfig,
        scenario: &str,
        agents: &[SimAgent],
    ) -> Result<PathBuf, SimError> {
        self.start(config, scenario, agents)?;
        let file = self.out.finish().map_err(|e| io_error(&self.path, &e))?;
        file.into_inner().map_err(|e| io_error(&self.path, e.error()))?;
        Ok(self.path)
    }

    /// Removes the file (after a failed write: whatever the error, it lacks a line).
    pub(crate) fn abandon(self) {
        let path = self.path.clone();
        drop(self);
        // Nothing more to report if it cannot go: the write error says what went wrong.
        let _ = std::fs::remove_file(path);
    }

    fn write_line(&mut self, value: &impl serde::Serialize) -> Result<(), SimError> {
        serde_json::to_writer(&mut self.out, value)
            .map_err(std::io::Error::from)
            .and_then(|()| self.out.write_all(b"\n"))
            .map_err(|e| io_error(&self.path, &e))
    }
}

fn io_error(path: &Path, e: &std::io::Error) -> SimError {
    SimError::new("replay", format!("{}: {e}", path.display()))
}
