//! Find the line of a dotted key path (`operation.wob`, `string[3].od`) in TOML text, so
//! validation errors can point at the line to change.

/// 1-based line of `key_path` in `text` (a table's header when `key_path` names a table), or
/// of its table header when the key is absent.
pub fn line_of(text: &str, key_path: &str) -> Option<usize> {
    let (table, key) = match key_path.rfind('.') {
        Some(i) => (&key_path[..i], &key_path[i + 1..]),
        None => ("", key_path),
    };
    let mut current = String::new();
    let mut array_counts: std::collections::HashMap<String, usize> = Default::default();
    let mut table_line = if table.is_empty() { Some(1) } else { None };
    for (number, raw) in text.lines().enumerate() {
        let line = raw.trim();
        if let Some(name) = line.strip_prefix("[[").and_then(|l| l.split("]]").next()) {
            let name = name.trim().to_string();
            let index = array_counts.entry(name.clone()).or_insert(0);
            current = format!("{name}[{index}]");
            *index += 1;
        } else if let Some(name) = line.strip_prefix('[').and_then(|l| l.split(']').next()) {
            current = name.trim().to_string();
            // A key that is a whole table (`motor`) is at its header.
            if current == key_path {
                return Some(number + 1);
            }
        } else if current == table {
            let Some((lhs, _)) = line.split_once('=') else {
                continue;
            };
            if lhs.trim().trim_matches('"') == key {
                return Some(number + 1);
            }
            continue;
        } else {
            continue;
        }
        if current == table {
            table_line = Some(number + 1);
        }
    }
    table_line
}

/// An error at `key` of the scenario file `file` (its line found by reading the file again),
/// for a check made after loading, e.g. a flow rate outside the tools' ranges.
pub fn key_error(
    file: &std::path::Path,
    key: &str,
    message: impl Into<String>,
) -> super::ScenarioError {
    let text = std::fs::read_to_string(file).unwrap_or_default();
    super::ScenarioError::Invalid {
        location: super::Location {
            file: file.to_path_buf(),
            line: line_of(&text, key),
            column: None,
        },
        key: key.to_string(),
        message: message.into(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_keys_in_tables_and_arrays_of_tables() {
        let text = "name = \"x\"\n[operation]\nwob = 1\n[[string]]\nod = 1\n[[string]]\nkind = \"dp\"\nod = 2\n";
        assert_eq!(line_of(text, "name"), Some(1));
        assert_eq!(line_of(text, "operation.wob"), Some(3));
        assert_eq!(line_of(text, "string[1].od"), Some(8));
        assert_eq!(line_of(text, "string[0].id"), Some(4));
        assert_eq!(line_of(text, "hot.amplitude"), None);
    }
}
