//! The tool's error: what went wrong, where (file and field), and the exit code it maps to.

use core::fmt;
use std::path::Path;

/// Exit code of bad input: unknown field, wrong type, out-of-range value, missing file,
/// unknown method or scenario (the same code clap uses for a bad command line).
pub const EXIT_BAD_INPUT: u8 = 2;
/// Exit code of a failure that is not the input's fault (e.g. an output file not writable).
pub const EXIT_FAILURE: u8 = 1;

/// An error the tool reports on stderr before exiting with [`CliError::exit_code`].
#[derive(Debug)]
pub struct CliError {
    /// The file the error is about, if any.
    pub file: Option<String>,
    /// Dotted path of the offending field (`secondaries[1].radius`), if any.
    pub field: Option<String>,
    /// Why.
    pub reason: String,
    /// Process exit code.
    pub code: u8,
}

impl CliError {
    /// Bad input in `file` at `field`.
    pub fn input(file: &Path, field: impl Into<String>, reason: impl Into<String>) -> Self {
        Self {
            file: Some(file.display().to_string()),
            field: Some(field.into()).filter(|f: &String| !f.is_empty()),
            reason: reason.into(),
            code: EXIT_BAD_INPUT,
        }
    }

    /// Bad input at `field`; the file is added by [`CliError::in_file`] where known.
    pub fn field(field: impl Into<String>, reason: impl Into<String>) -> Self {
        Self { file: None, field: Some(field.into()), reason: reason.into(), code: EXIT_BAD_INPUT }
    }

    /// Bad input that is about no file (a command-line value).
    pub fn usage(field: impl Into<String>, reason: impl Into<String>) -> Self {
        Self { file: None, field: Some(field.into()), reason: reason.into(), code: EXIT_BAD_INPUT }
    }

    /// A failure that is not the input's fault.
    pub fn failure(reason: impl Into<String>) -> Self {
        Self { file: None, field: None, reason: reason.into(), code: EXIT_FAILURE }
    }

    /// A failure writing or reading `file`.
    pub fn io(file: &Path, err: &std::io::Error) -> Self {
        Self { file: Some(file.display().to_string()), field: None, reason: err.to_string(), code: EXIT_FAILURE }
    }

    /// The same error, now known to concern `file` (kept if already set).
    pub fn in_file(mut self, file: &Path) -> Self {
        self.file.get_or_insert_with(|| file.display().to_string());
        self
    }

    /// Process exit code.
    pub fn exit_code(&self) -> u8 {
        self.code
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(file) = &self.file {
            write!(f, "{file}: ")?;
        }
        match &self.field {
            Some(option) if option.starts_with("--") => write!(f, "option `{option}`: ")?,
            Some(field) => write!(f, "field `{field}`: ")?,
            None => {}
        }
        f.write_str(&self.reason)
    }
}

impl core::error::Error for CliError {}

/// A number short enough for a message: `1e300`, not 301 digits.
pub fn number(x: f64) -> String {
    if x != 0.0 && x.is_finite() && !(1e-6..1e16).contains(&x.abs()) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// Shorthand for results of the tool.
pub type CliResult<T> = Result<T, CliError>;
