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
    /// The line being written (kept: a step line of a large swarm is tens of kilobytes).
    line: Vec<u8>,
}

impl ReplayWriter {
    /// Creates (or truncates) the file at `path`.
    pub(crate) fn create(path: &Path) -> Result<Self, SimError> {
        let file = File::create(path).map_err(|e| io_error(path, &e))?;
        // Level 4: within 2% of the default level's size (6) in well under half its time
        // (measured in docs/replay.md).
        let out = GzEncoder::new(BufWriter::new(file), Compression::new(4));
        Ok(Self { path: path.to_path_buf(), out, header_written: false, line: Vec::new() })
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

    /// Removes the file after a failed write (whatever the error, it lacks a line), if it is
    /// a regular file: never a device or a link the run was pointed at.
    pub(crate) fn abandon(self) {
        let path = self.path.clone();
        drop(self);
        if std::fs::symlink_metadata(&path).is_ok_and(|m| m.file_type().is_file()) {
            // Nothing more to report if it cannot go: the write error says what went wrong.
            let _ = std::fs::remove_file(path);
        }
    }

    /// The line is serialised whole first: the encoder costs per write, and serde_json
    /// writes each number and comma apart.
    fn write_line(&mut self, value: &impl serde::Serialize) -> Result<(), SimError> {
        self.line.clear();
        serde_json::to_writer(&mut self.line, value).map_err(|e| SimError::new("replay", e.to_string()))?;
        self.line.push(b'\n');
        self.out.write_all(&self.line).map_err(|e| io_error(&self.path, &e))
    }
}

fn io_error(path: &Path, e: &std::io::Error) -> SimError {
    SimError::new("replay", format!("{}: {e}", path.display()))
}
