//! `--json PATH` support.

use std::io::Write;
use std::path::Path;

use super::{write_atomic, OutputError};

/// Write `value` as pretty JSON (with a trailing newline) to `target`: `"-"` means stdout,
/// anything else is a path written atomically.
pub fn write_json_to(target: &str, value: &serde_json::Value) -> Result<(), OutputError> {
    if target.is_empty() {
        return Err(OutputError::InvalidFileName {
            name: String::new(),
            reason: "the JSON output path is empty (use - for stdout)",
        });
    }
    let text = json_text(target, value)?;
    if target == "-" {
        let mut out = std::io::stdout().lock();
        out.write_all(text.as_bytes())
            .and_then(|_| out.flush())
            .map_err(|cause| OutputError::Stdout {
                what: "JSON",
                cause,
            })
    } else {
        write_atomic(Path::new(target), text.as_bytes())
    }
}

/// `value` as the text [`write_json_to`] writes to `target`: pretty JSON and a newline.
pub fn json_text(target: &str, value: &serde_json::Value) -> Result<String, OutputError> {
    let mut text = serde_json::to_string_pretty(value).map_err(|cause| OutputError::Json {
        target: target.to_string(),
        cause,
    })?;
    text.push('\n');
    Ok(text)
}
