//! `[[variant]]` tables (see [`super::file::VariantTable`]): each is the base file with its
//! string (and optionally `[hot]`) changed, validated with the same rules as the base, its
//! errors keyed and located in the variant (`variant[1].replace[0].od`).

use super::checks::from_raw;
use super::error::{Location, ScenarioError};
use super::file::{HotPatch, ScenarioFile, SectionPatch, VariantTable};
use super::model::Scenario;
use std::path::Path;

type Result<T> = std::result::Result<T, ScenarioError>;

/// Whether `name` can name a case and its report folder: letters, digits, `-`, `_`, `.`.
pub fn is_valid_name(name: &str) -> bool {
    !name.trim().is_empty()
        && name
            .chars()
            .all(|c| c.is_alphanumeric() || "-_.".contains(c))
}

/// The validated variants of a parsed file whose base case is named `base_name`.
pub(super) fn variants_of(
    raw: &ScenarioFile,
    base_name: &str,
    text: &str,
    path: &Path,
) -> Result<Vec<Scenario>> {
    let mut out = Vec::with_capacity(raw.variant.len());
    for (v, variant) in raw.variant.iter().enumerate() {
        let err = |sub: &str, message: String| invalid(text, path, v, sub, message);
        let name = &variant.name;
        if !is_valid_name(name) {
            return Err(err("name", format!("the variant name names its case: use letters, digits, `-`, `_` or `.`, found `{name}`")));
        }
        if name == base_name {
            return Err(err("name", format!("`{name}` is the scenario's own name (the base case): give the variant another name")));
        }
        if raw.variant[..v].iter().any(|o| &o.name == name) {
            return Err(err(
                "name",
                format!("a second variant is named `{name}`: variant names must be unique"),
            ));
        }
        if variant.replace.is_some() && variant.string.is_some() {
            return Err(err("string", "give either `replace` (changes to base sections) or `string` (a complete string), not both".into()));
        }
        if variant.replace.is_none() && variant.string.is_none() && variant.hot.is_none() {
            return Err(err(
                "name",
                format!("variant `{name}` changes nothing: give `replace`, `string` or `hot`"),
            ));
        }
        let merged = merge(raw, variant, v, text, path)?;
        let mut scenario =
            from_raw(&merged, text, path).map_err(|e| relocate(e, variant, v, text))?;
        scenario.name = name.clone();
        if let Some(d) = &variant.description {
            scenario.description = d.clone();
        }
        out.push(scenario);
    }
    Ok(out)
}

/// The base file with the variant's changes applied (and no variants of its own).
fn merge(
    raw: &ScenarioFile,
    variant: &VariantTable,
    v: usize,
    text: &str,
    path: &Path,
) -> Result<ScenarioFile> {
    let mut merged = raw.clone();
    merged.variant.clear();
    if let Some(string) = &variant.string {
        merged.string = string.clone();
    }
    let patches = variant.replace.as_deref().unwrap_or_default();
    for (j, p) in patches.iter().enumerate() {
        let n = raw.string.len();
        let sub = format!("replace[{j}].section");
        if patches[..j].iter().any(|q| q.section == p.section) {
            return Err(invalid(
                text,
                path,
                v,
                &sub,
                format!(
                    "section {} is changed twice: give all its changes in one entry",
                    p.section
                ),
            ));
        }
        let Some(s) = merged.string.get_mut(p.section) else {
            return Err(invalid(text, path, v, &sub, format!("there is no section {}: the base string has {n} sections, numbered 0 (the first [[string]] table) to {}", p.section, n.saturating_sub(1))));
        };
        set(&mut s.name, &p.name);
        if let Some(kind) = &p.kind {
            s.kind = kind.clone();
        }
        if let Some(length) = &p.length {
            s.length = length.clone();
        }
        if let Some(od) = &p.od {
            s.od = od.clone();
        }
        set(&mut s.id, &p.id);
        set(&mut s.linear_mass, &p.linear_mass);
        set(&mut s.youngs_modulus, &p.youngs_modulus);
        set(&mut s.steel_density, &p.steel_density);
        set(&mut s.joint_length, &p.joint_length);
    }
    if variant.string.is_some() || variant.replace.is_some() {
        merged.hot.placement = None;
    }
    // **Decision** (issue 32): the base's `[motor]` sheet belongs to the base's motor section
    // (the base is checked to have one); a variant whose string has none does not inherit it.
    let is_motor = |s: &super::file::SectionTable| {
        crate::string::SectionKind::parse(&s.kind) == Some(crate::string::SectionKind::Motor)
    };
    if !merged.string.iter().any(is_motor) {
        merged.motor = None;
    }
    if let Some(h) = &variant.hot {
        let hot = &mut merged.hot;
        if let Some(a) = &h.amplitude {
            hot.amplitude = a.clone();
        }
        if let Some(f) = &h.frequency {
            hot.frequency = f.clone();
        }
        if h.placement.is_some() {
            hot.placement = h.placement.clone();
        }
        if h.stiffness.is_some() {
            hot.stiffness = h.stiffness.clone();
        }
        if h.excitation.is_some() {
            hot.excitation = h.excitation.clone();
        }
    }
    Ok(merged)
}

/// `target = value` when a value is given.
fn set<T: Clone>(target: &mut Option<T>, value: &Option<T>) {
    if value.is_some() {
        target.clone_from(value);
    }
}

/// Whether a `replace` entry sets the `[[string]]` key `field`.
fn patch_sets(p: &SectionPatch, field: &str) -> bool {
    match field {
        "name" => p.name.is_some(),
        "kind" => p.kind.is_some(),
        "length" => p.length.is_some(),
        "od" => p.od.is_some(),
        "id" => p.id.is_some(),
        "linear_mass" => p.linear_mass.is_some(),
        "youngs_modulus" => p.youngs_modulus.is_some(),
        "steel_density" => p.steel_density.is_some(),
        "joint_length" => p.joint_length.is_some(),
        _ => false,
    }
}

/// Whether the variant's `hot` table sets the `[hot]` key `field`.
fn hot_sets(h: &HotPatch, field: &str) -> bool {
    match field {
        "amplitude" => h.amplitude.is_some(),
        "frequency" => h.frequency.is_some(),
        "placement" => h.placement.is_some(),
        "stiffness" => h.stiffness.is_some(),
        "excitation" => h.excitation.is_some(),
        _ => false,
    }
}

/// Where in the variant a base key's value came from (`string[3].od` → `replace[0].od`), if
/// the variant set it.
fn variant_sub_key(key: &str, variant: &VariantTable) -> Option<String> {
    if let Some(field) = key.strip_prefix("hot.") {
        return variant
            .hot
            .as_ref()
            .filter(|h| hot_sets(h, field))
            .map(|_| key.to_string());
    }
    if !(key == "string" || key.starts_with("string[")) {
        return None;
    }
    if variant.string.is_some() {
        return Some(key.to_string());
    }
    let (index, field) = key.strip_prefix("string[")?.split_once("].")?;
    let index: usize = index.parse().ok()?;
    let j = variant
        .replace
        .as_ref()?
        .iter()
        .position(|p| p.section == index && patch_sets(p, field))?;
    Some(format!("replace[{j}].{field}"))
}

/// A validation error of the merged file, re-keyed to the variant where it set the value.
fn relocate(e: ScenarioError, variant: &VariantTable, v: usize, text: &str) -> ScenarioError {
    let ScenarioError::Invalid {
        location,
        key,
        message,
    } = e
    else {
        return e;
    };
    match variant_sub_key(&key, variant) {
        Some(sub) => ScenarioError::Invalid {
            location: Location {
                line: line_in_variant(text, v, &sub),
                ..location
            },
            key: format!("variant[{v}].{sub}"),
            message,
        },
        None => ScenarioError::Invalid {
            location,
            key,
            message: format!("with variant `{}` (variant[{v}]): {message}", variant.name),
        },
    }
}

/// An error at `variant[v].<sub>`.
fn invalid(text: &str, path: &Path, v: usize, sub: &str, message: String) -> ScenarioError {
    ScenarioError::Invalid {
        location: Location {
            file: path.to_path_buf(),
            line: line_in_variant(text, v, sub),
            column: None,
        },
        key: format!("variant[{v}].{sub}"),
        message,
    }
}

/// 1-based line of `sub` (`name`, `hot.placement`, `replace[0].od`, `string[2].kind`) in the
/// `v`-th `[[variant]]`, written inline or as `[[variant.string]]` / `[variant.hot]` tables;
/// the nearest enclosing line found otherwise.
fn line_in_variant(text: &str, v: usize, sub: &str) -> Option<usize> {
    let clean = blank_strings_and_comments(text);
    let headers = header_lines(&clean);
    let &(start, _) = headers
        .iter()
        .filter(|(_, name)| name == "variant")
        .nth(v)?;
    let end = headers
        .iter()
        .map(|&(at, ref name)| (at, name))
        .find(|&(at, name)| at > start && !name.starts_with("variant."))
        .map_or(clean.len(), |(at, _)| at);
    let mut best = start;
    let mut scope = (line_end(&clean, start), end);
    for segment in sub.split('.') {
        let (name, index) = match segment.split_once('[') {
            Some((n, rest)) => (n, rest.trim_end_matches(']').parse::<usize>().ok()),
            None => (segment, None),
        };
        match find_segment(&clean, &headers, scope, name, index) {
            Some((at, inner)) => {
                best = at;
                scope = inner;
            }
            None => break,
        }
    }
    Some(clean[..best].iter().filter(|&&b| b == b'\n').count() + 1)
}

/// Offset of the end of the line containing `at`.
fn line_end(clean: &[u8], at: usize) -> usize {
    clean[at..]
        .iter()
        .position(|&b| b == b'\n')
        .map_or(clean.len(), |k| at + k)
}

/// Table headers: (byte offset of the line, table name without brackets).
fn header_lines(clean: &[u8]) -> Vec<(usize, String)> {
    let mut out = Vec::new();
    let mut at = 0;
    for line in clean.split(|&b| b == b'\n') {
        let text = String::from_utf8_lossy(line);
        let t = text.trim();
        if t.starts_with('[')
            && t[1..]
                .trim_start_matches('[')
                .trim_start()
                .starts_with(|c: char| c.is_alphabetic() || c == '_')
        {
            out.push((
                at,
                t.trim_matches(|c| c == '[' || c == ']').trim().to_string(),
            ));
        }
        at += line.len() + 1;
    }
    out
}

/// Find `name` (`name[index]`) in `scope`: as a `[variant.name]` / `[[variant.name]]` table or
/// a `name = ...` key at the scope's own nesting level. Returns where it is and its contents.
fn find_segment(
    clean: &[u8],
    headers: &[(usize, String)],
    (from, to): (usize, usize),
    name: &str,
    index: Option<usize>,
) -> Option<(usize, (usize, usize))> {
    let table = format!("variant.{name}");
    let next_header = |after: usize| {
        headers
            .iter()
            .map(|h| h.0)
            .find(|&at| at > after)
            .unwrap_or(clean.len())
            .min(to)
    };
    let tables: Vec<usize> = headers
        .iter()
        .filter(|(at, n)| *at >= from && *at < to && *n == table)
        .map(|h| h.0)
        .collect();
    if let Some(&at) = tables.get(index.unwrap_or(0)) {
        return Some((at, (line_end(clean, at), next_header(at))));
    }
    let region_end = next_header(from.saturating_sub(1)).max(from);
    let mut depth = 0i32;
    let mut i = from;
    while i < region_end {
        match clean[i] {
            b'[' | b'{' => depth += 1,
            b']' | b'}' => depth -= 1,
            _ if depth == 0
                && clean[i..].starts_with(name.as_bytes())
                && is_key_at(clean, i, name.len()) =>
            {
                let eq = i + clean[i..].iter().position(|&b| b == b'=')? + 1;
                return Some(value_scope(clean, i, eq, index));
            }
            _ => {}
        }
        i += 1;
    }
    None
}

/// Whether `clean[at..at + len]` is a key: preceded by a line start, `{` or `,` and followed
/// by `=`.
fn is_key_at(clean: &[u8], at: usize, len: usize) -> bool {
    let before = clean[..at]
        .iter()
        .rev()
        .find(|b| !matches!(b, b' ' | b'\t'));
    let after = clean[at + len..]
        .iter()
        .find(|b| !matches!(b, b' ' | b'\t'));
    matches!(before, None | Some(b'\n' | b'{' | b',')) && after == Some(&b'=')
}

/// The contents of the value after `=` at `eq`: the `index`-th inline table of an array, an
/// inline table, or just the key's position for a plain value.
fn value_scope(
    clean: &[u8],
    key_at: usize,
    eq: usize,
    index: Option<usize>,
) -> (usize, (usize, usize)) {
    let start = eq
        + clean[eq..]
            .iter()
            .position(|b| !b.is_ascii_whitespace())
            .unwrap_or(0);
    let closing = |open: usize| {
        let mut depth = 0i32;
        for (k, &b) in clean[open..].iter().enumerate() {
            match b {
                b'[' | b'{' => depth += 1,
                b']' | b'}' => {
                    depth -= 1;
                    if depth == 0 {
                        return open + k;
                    }
                }
                _ => {}
            }
        }
        clean.len()
    };
    match (clean.get(start), index) {
        (Some(b'['), Some(n)) => {
            let end = closing(start);
            let mut depth = 0i32;
            let mut seen = 0;
            for (k, &b) in clean.iter().enumerate().take(end).skip(start) {
                match b {
                    b'{' if depth == 1 => {
                        if seen == n {
                            return (k, (k + 1, closing(k)));
                        }
                        seen += 1;
                        depth += 1;
                    }
                    b'[' | b'{' => depth += 1,
                    b']' | b'}' => depth -= 1,
                    _ => {}
                }
            }
            (key_at, (key_at, key_at))
        }
        (Some(b'{'), None) => (key_at, (start + 1, closing(start))),
        _ => (key_at, (key_at, key_at)),
    }
}

/// The text with string contents and comments replaced by spaces (newlines kept), so
/// brackets and `#` inside them do not count.
fn blank_strings_and_comments(text: &str) -> Vec<u8> {
    let mut out = text.as_bytes().to_vec();
    let mut i = 0;
    while i < out.len() {
        let rest = &text.as_bytes()[i..];
        let (close, skip): (&[u8], usize) = if rest.starts_with(b"\"\"\"") {
            (b"\"\"\"", 3)
        } else if rest.starts_with(b"'''") {
            (b"'''", 3)
        } else if rest[0] == b'"' {
            (b"\"", 1)
        } else if rest[0] == b'\'' {
            (b"'", 1)
        } else if rest[0] == b'#' {
            (b"\n", 0)
        } else {
            i += 1;
            continue;
        };
        let mut k = i + skip;
        while k < out.len() && !text.as_bytes()[k..].starts_with(close) {
            if text.as_bytes()[k] == b'\\' && close[0] == b'"' && k + 1 < out.len() {
                blank(&mut out[k..k + 2]);
                k += 2;
                continue;
            }
            blank(&mut out[k..k + 1]);
            k += 1;
        }
        if skip == 0 {
            blank(&mut out[i..i + 1]);
        }
        i = k + close.len().max(1);
    }
    out
}

fn blank(bytes: &mut [u8]) {
    for b in bytes.iter_mut().filter(|b| **b != b'\n') {
        *b = b' ';
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_keys_inline_and_in_sub_tables() {
        let text = "name = \"x\" # [[variant]]\n[hot]\nplacement = 1\n[[variant]]\nname = \"a\"\nreplace = [\n  { section = 1, od = 2 },\n  { section = 2, name = \"o{d\",\n    od = 3 },\n]\nhot = { placement = 5 }\n[[variant]]\nname = \"b\"\n[[variant.string]]\nkind = \"bit\"\n[[variant.string]]\nkind = \"hot\"\nod = 1\n[variant.hot]\nplacement = 7\n[fluid]\nod = 9\n";
        assert_eq!(line_in_variant(text, 0, "name"), Some(5));
        assert_eq!(line_in_variant(text, 0, "replace[0].od"), Some(7));
        assert_eq!(line_in_variant(text, 0, "replace[1].od"), Some(9));
        assert_eq!(line_in_variant(text, 0, "replace[1].section"), Some(8));
        assert_eq!(line_in_variant(text, 0, "hot.placement"), Some(11));
        assert_eq!(line_in_variant(text, 1, "string[1].od"), Some(18));
        assert_eq!(line_in_variant(text, 1, "string[1].id"), Some(16));
        assert_eq!(line_in_variant(text, 1, "hot.placement"), Some(20));
        assert_eq!(line_in_variant(text, 1, "replace[0].od"), Some(12));
        assert_eq!(line_in_variant(text, 2, "name"), None);
    }
}
