//! Turning a TOML/serde error into `file: field: reason`, the field read from the error's
//! position in the text (the key on that line, under the last table header above it).

use crate::error::ScenarioError;

/// The error located in `file`.
pub(crate) fn locate(file: &str, text: &str, e: &toml::de::Error) -> ScenarioError {
    let reason = e.message().lines().next().unwrap_or("invalid TOML").trim().to_string();
    let field = e.span().map(|s| field_at(text, s.start)).unwrap_or_default();
    ScenarioError::new(file, field, reason)
}

/// Dotted path of the key on the line holding byte `pos`: `config.noise.position`, or
/// `agent[2].radius` under the third `[[agent]]`.
fn field_at(text: &str, pos: usize) -> String {
    let pos = pos.min(text.len());
    let line_start = text[..pos].rfind('\n').map_or(0, |i| i + 1);
    let line_end = text[pos..].find('\n').map_or(text.len(), |i| pos + i);
    let line = text[line_start..line_end].trim();
    let mut header = String::new();
    let mut counts: Vec<(String, usize)> = Vec::new();
    for l in text[..line_start].lines().map(str::trim) {
        if let Some(name) = l.strip_prefix("[[").and_then(|l| l.split("]]").next()) {
            let name = name.trim().to_string();
            let k = match counts.iter_mut().find(|(n, _)| *n == name) {
                Some((_, c)) => {
                    *c += 1;
                    *c
                }
                None => {
                    counts.push((name.clone(), 0));
                    0
                }
            };
            header = format!("{name}[{k}]");
        } else if let Some(name) = l.strip_prefix('[').and_then(|l| l.split(']').next()) {
            header = name.trim().to_string();
        }
    }
    if line.starts_with('[') {
        // The error is about a table header itself.
        return line.trim_matches(|c| c == '[' || c == ']').trim().to_string();
    }
    let key = line.split('=').next().unwrap_or("").trim().trim_matches('"');
    match (header.is_empty(), key.is_empty()) {
        (_, true) => header,
        (true, false) => key.to_string(),
        (false, false) => format!("{header}.{key}"),
    }
}
