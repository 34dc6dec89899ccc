//! JSON files deserialised with the path of the failing field (`serde_path_to_error`).

use crate::cli_error::{CliError, CliResult};
use serde::de::DeserializeOwned;
use std::path::Path;

/// Reads and parses `file`; a missing file, bad JSON, an unknown field or a wrong type is
/// bad input (exit 2) naming the file and the field path.
pub fn read_json_file<T: DeserializeOwned>(file: &Path) -> CliResult<T> {
    let text = std::fs::read_to_string(file).map_err(|e| CliError::input(file, "", format!("cannot read: {e}")))?;
    parse_json(&text).map_err(|e| e.in_file(file))
}

/// Parses `text`, which must hold one JSON value and nothing else but white space; errors
/// carry the field path but no file.
pub fn parse_json<T: DeserializeOwned>(text: &str) -> CliResult<T> {
    let de = &mut serde_json::Deserializer::from_str(text);
    let value = serde_path_to_error::deserialize(&mut *de).map_err(|e| {
        let field = e.path().to_string();
        let inner = e.into_inner();
        // A syntax error has no meaningful field (the path ends in `?`).
        let field = if inner.is_syntax() || inner.is_eof() { ".".to_string() } else { field };
        let reason = describe(&inner);
        CliError { file: None, field: Some(field).filter(|f| f != "."), reason, code: crate::cli_error::EXIT_BAD_INPUT }
    })?;
    // serde_json stops after the value: whatever follows (a second value, garbage) is an
    // error, not silently ignored.
    de.end().map_err(|e| CliError {
        file: None,
        field: None,
        reason: describe(&e),
        code: crate::cli_error::EXIT_BAD_INPUT,
    })?;
    Ok(value)
}

/// serde_json's message, with its position made explicit.
fn describe(e: &serde_json::Error) -> String {
    let text = e.to_string();
    // serde_json appends " at line L column C"; keep it, it helps find the field.
    match e.classify() {
        serde_json::error::Category::Syntax | serde_json::error::Category::Eof => format!("invalid JSON: {text}"),
        _ => text,
    }
}
