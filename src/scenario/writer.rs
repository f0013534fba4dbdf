//! The one scenario writer: every scenario file the program writes (the WITSML importer's,
//! `init`'s starter file, [`super::defaults::expand_defaults`] of a template) is built here as
//! a `toml_edit` document, so a value is always valid TOML (a name with a quote is escaped,
//! never spliced into the text) and a file's comments, key order and formatting survive (the
//! `toml` crate's serializer would drop them, and an engineer's annotated scenario needs them).
//!
//! - Built files ([`ScenarioWriter::new`]): tables and keys in the order written, values from
//!   [`fixed`], [`quantity`], [`compact`], [`text`], [`rows`] and [`list`], comments above a
//!   key or table and after a value.
//! - Templates ([`ScenarioWriter::from_template`]): a TOML text whose values
//!   [`DEFAULT_MARKER`] are replaced by the key's default from [`super::defaults`] and whose
//!   comments' `{default KEY}`, `{range KEY}` … tokens are filled in; the rest is kept byte for
//!   byte.
//!
//! Every value written is kept with its dotted path ([`ScenarioWriter::written`]), so a test
//! can read the file back and compare it key by key with what was meant.

use super::defaults::{expand_tokens, key_default_text};
use toml_edit::visit_mut::{self, VisitMut};
use toml_edit::{ArrayOfTables, Decor, DocumentMut, Item, KeyMut, Table, Value};

/// The value of a template key that takes its default from [`super::defaults`].
pub const DEFAULT_MARKER: &str = "{default}";

/// Why a scenario could not be written.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum WriteError {
    /// The template is not TOML.
    #[error("the scenario template is not TOML: {0}")]
    Template(String),
    /// A key marked [`DEFAULT_MARKER`] has no default.
    #[error("`{0}` is marked \"{{default}}\" but scenario/defaults.rs gives it no default")]
    NoDefault(String),
    /// A table was asked for inside a key that is not a table.
    #[error("`{0}` is not a table of the scenario being written")]
    NotATable(String),
}

/// A scenario file being written (see the module documentation).
#[derive(Debug, Clone, Default)]
pub struct ScenarioWriter {
    doc: DocumentMut,
    written: Vec<(String, Value)>,
}

/// One table of a [`ScenarioWriter`] being filled, key after key.
pub struct TableWriter<'w> {
    table: &'w mut Table,
    path: String,
    written: &'w mut Vec<(String, Value)>,
}

/// `x` with exactly `decimals` decimals (`fixed(2053.0, 3)` is `2053.000`), a TOML float;
/// `decimals` ≥ 1 so it stays a float.
pub fn fixed(x: f64, decimals: usize) -> Value {
    number_text(&format!("{:.*}", decimals.max(1), x), x)
}

/// `x` in the shortest form that reads back to it (`0.25`, `16`, `2e6`), as the defaults
/// table writes it ([`crate::units::compact_number`]).
pub fn compact(x: f64) -> Value {
    number_text(&crate::units::compact_number(x), x)
}

/// A quantity with its unit as a string, `x` with `decimals` decimals: `"0.177800 m"`.
pub fn quantity(x: f64, decimals: usize, unit: &str) -> Value {
    Value::from(format!("{x:.decimals$} {unit}"))
}

/// A string value.
pub fn text(s: &str) -> Value {
    Value::from(s)
}

/// An inline array `[a, b]`.
pub fn list(items: impl IntoIterator<Item = Value>) -> Value {
    Value::Array(items.into_iter().collect())
}

/// An array written one element a line, four spaces in, with a trailing comma (a survey's
/// stations).
pub fn rows(items: impl IntoIterator<Item = Value>) -> Value {
    let mut array: toml_edit::Array = items.into_iter().collect();
    for item in array.iter_mut() {
        item.decor_mut().set_prefix("\n    ");
    }
    array.set_trailing_comma(true);
    array.set_trailing("\n");
    Value::Array(array)
}

/// The number `written` as TOML (it keeps that text); a non-finite `x` as TOML's `nan`/`inf`.
fn number_text(written: &str, x: f64) -> Value {
    written.parse().unwrap_or_else(|_| Value::from(x))
}

/// The comment lines `# …` of `lines`, one per line.
fn comment_lines(lines: &str) -> String {
    lines.lines().map(|l| format!("# {l}\n")).collect()
}

impl ScenarioWriter {
    /// An empty scenario to build.
    pub fn new() -> Self {
        Self::default()
    }

    /// A template (a TOML text) with its [`DEFAULT_MARKER`] values replaced by the defaults of
    /// their keys and the tokens of its comments filled in (see
    /// [`super::defaults::expand_defaults`]); everything else is kept as written.
    pub fn from_template(template: &str) -> Result<Self, WriteError> {
        let mut doc: DocumentMut = template
            .parse()
            .map_err(|e: toml_edit::TomlError| WriteError::Template(e.to_string()))?;
        let mut fill = FillDefaults {
            path: Vec::new(),
            written: Vec::new(),
            error: None,
        };
        fill.visit_document_mut(&mut doc);
        if let Some(expanded) = doc.trailing().as_str().map(expand_tokens) {
            doc.set_trailing(expanded);
        }
        match fill.error {
            Some(e) => Err(e),
            None => Ok(Self {
                doc,
                written: fill.written,
            }),
        }
    }

    /// The top-level keys (`name`, `units`).
    pub fn root(&mut self) -> TableWriter<'_> {
        TableWriter {
            table: self.doc.as_table_mut(),
            path: String::new(),
            written: &mut self.written,
        }
    }

    /// A new top-level table `[name]`, after the ones written so far.
    pub fn table(&mut self, name: &str) -> TableWriter<'_> {
        self.doc.insert(name, Item::Table(Table::new()));
        let table = self.doc[name]
            .as_table_mut()
            .expect("the table just inserted");
        TableWriter {
            table,
            path: name.to_string(),
            written: &mut self.written,
        }
    }

    /// A new entry of the array of tables `[[parent.name]]` (`parent` empty for a top-level
    /// one, else a table already written), after the entries written so far.
    pub fn array_table(&mut self, parent: &str, name: &str) -> Result<TableWriter<'_>, WriteError> {
        let not_a_table = || WriteError::NotATable(format!("{parent}.{name}"));
        let owner = if parent.is_empty() {
            self.doc.as_table_mut()
        } else {
            self.doc
                .get_mut(parent)
                .and_then(Item::as_table_mut)
                .ok_or_else(not_a_table)?
        };
        let entries = owner
            .entry(name)
            .or_insert(Item::ArrayOfTables(ArrayOfTables::new()))
            .as_array_of_tables_mut()
            .ok_or_else(not_a_table)?;
        entries.push(Table::new());
        let index = entries.len() - 1;
        let table = entries
            .get_mut(index)
            .expect("the entry just pushed");
        let path = if parent.is_empty() {
            format!("{name}.{index}")
        } else {
            format!("{parent}.{name}.{index}")
        };
        Ok(TableWriter {
            table,
            path,
            written: &mut self.written,
        })
    }

    /// Comment lines at the very top of the file, above the first key, and a blank line.
    pub fn header(&mut self, lines: &str) {
        if let Some((mut key, _)) = self.doc.as_table_mut().iter_mut().next() {
            key.leaf_decor_mut()
                .set_prefix(format!("{}\n", comment_lines(lines)));
        }
    }

    /// Every value written or filled in, by its dotted path (`wellbore.casing.0.id`, an array
    /// of tables' entries numbered from 0), in the order written, without its comments.
    pub fn written(&self) -> &[(String, Value)] {
        &self.written
    }

    /// [`Self::written`] as `toml` values, to compare with the file read back.
    pub fn written_values(&self) -> Vec<(String, toml::Value)> {
        self.written
            .iter()
            .filter_map(|(path, v)| {
                let table: toml::Table = toml::from_str(&format!("v = {v}")).ok()?;
                Some((path.clone(), table.get("v")?.clone()))
            })
            .collect()
    }

    /// The file's text.
    pub fn finish(&self) -> String {
        self.doc.to_string()
    }
}

impl TableWriter<'_> {
    /// `key = value`.
    pub fn key(&mut self, key: &str, value: Value) -> &mut Self {
        self.written.push((self.dotted(key), value.clone()));
        self.table.insert(key, Item::Value(value));
        self
    }

    /// `key = value` under the comment `above` (one `# ` line per line).
    pub fn key_below(&mut self, above: &str, key: &str, value: Value) -> &mut Self {
        self.key(key, value);
        if let Some(mut k) = self.table.key_mut(key) {
            k.leaf_decor_mut().set_prefix(comment_lines(above));
        }
        self
    }

    /// `key = value   # note`, the `#` at `column` (counted from the start of the line) or
    /// three spaces after the value when that is further.
    pub fn key_noted(&mut self, key: &str, value: Value, note: &str, column: usize) -> &mut Self {
        let used = key.len() + 3 + value.to_string().len();
        let gap = column.saturating_sub(used).max(3);
        let mut noted = value.clone();
        noted
            .decor_mut()
            .set_suffix(format!("{:gap$}# {note}", ""));
        self.written.push((self.dotted(key), value));
        self.table.insert(key, Item::Value(noted));
        self
    }

    /// A comment line above the table's header, after a blank line, with a blank line below.
    pub fn comment_above(&mut self, line: &str) -> &mut Self {
        self.table
            .decor_mut()
            .set_prefix(format!("\n{}\n", comment_lines(line)));
        self
    }

    fn dotted(&self, key: &str) -> String {
        if self.path.is_empty() {
            key.to_string()
        } else {
            format!("{}.{key}", self.path)
        }
    }
}

/// Fills a parsed template in: [`DEFAULT_MARKER`] values by their key's default, the tokens of
/// every comment (a key's, a value's, a table header's).
struct FillDefaults {
    path: Vec<String>,
    written: Vec<(String, Value)>,
    error: Option<WriteError>,
}

/// `decor` with the tokens of its comments filled in.
fn fill_decor(decor: &mut Decor) {
    if let Some(p) = decor.prefix().and_then(|r| r.as_str()).map(expand_tokens) {
        decor.set_prefix(p);
    }
    if let Some(s) = decor.suffix().and_then(|r| r.as_str()).map(expand_tokens) {
        decor.set_suffix(s);
    }
}

impl VisitMut for FillDefaults {
    fn visit_table_mut(&mut self, node: &mut Table) {
        fill_decor(node.decor_mut());
        visit_mut::visit_table_mut(self, node);
    }

    fn visit_table_like_kv_mut(&mut self, mut key: KeyMut<'_>, node: &mut Item) {
        fill_decor(key.leaf_decor_mut());
        self.path.push(key.get().to_string());
        if let Item::Value(value) = node {
            if value.as_str() == Some(DEFAULT_MARKER) {
                let dotted = self.path.join(".");
                match key_default_text(&dotted).and_then(|t| t.parse::<Value>().ok()) {
                    Some(default) => {
                        let decor = value.decor().clone();
                        self.written.push((dotted, default.clone()));
                        *value = default;
                        *value.decor_mut() = decor;
                    }
                    None => self.error = Some(WriteError::NoDefault(dotted)),
                }
            }
        }
        visit_mut::visit_table_like_kv_mut(self, key, node);
        self.path.pop();
    }

    fn visit_value_mut(&mut self, node: &mut Value) {
        fill_decor(node.decor_mut());
        visit_mut::visit_value_mut(self, node);
    }

    fn visit_array_mut(&mut self, node: &mut toml_edit::Array) {
        if let Some(t) = node.trailing().as_str().map(expand_tokens) {
            node.set_trailing(t);
        }
        visit_mut::visit_array_mut(self, node);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn built_file_keeps_the_layout_and_lists_what_it_wrote() {
        let mut w = ScenarioWriter::new();
        w.root().key("name", text("a \"quoted\" well"));
        w.table("survey").key_below(
            "[MD m, inclination deg]",
            "stations",
            rows([list([fixed(0.0, 4), fixed(1.5, 6)]), list([fixed(10.0, 4), fixed(2.0, 6)])]),
        );
        w.table("wellbore")
            .key_noted("friction_factor_cased", compact(0.25), "to calibrate", 35);
        w.array_table("wellbore", "casing")
            .unwrap()
            .key("id", quantity(0.2, 6, "m"));
        w.array_table("", "string")
            .unwrap()
            .comment_above("From the bit up.")
            .key("length", fixed(1.0, 1));
        w.header("made here");
        let text = w.finish();
        assert_eq!(
            text,
            "# made here\n\nname = 'a \"quoted\" well'\n\n[survey]\n# [MD m, inclination deg]\nstations = [\n    [0.0000, 1.500000],\n    [10.0000, 2.000000],\n]\n\n[wellbore]\nfriction_factor_cased = 0.25       # to calibrate\n\n[[wellbore.casing]]\nid = \"0.200000 m\"\n\n# From the bit up.\n\n[[string]]\nlength = 1.0\n"
        );
        let parsed: toml::Table = toml::from_str(&text).unwrap();
        let paths: Vec<&str> = w.written().iter().map(|(p, _)| p.as_str()).collect();
        assert_eq!(
            paths,
            ["name", "survey.stations", "wellbore.friction_factor_cased", "wellbore.casing.0.id", "string.0.length"]
        );
        assert_eq!(parsed["name"].as_str(), Some("a \"quoted\" well"));
        assert_eq!(w.written_values()[3].1.as_str(), Some("0.200000 m"));
    }

    #[test]
    fn a_template_gets_its_defaults_and_keeps_the_rest() {
        let w = ScenarioWriter::from_template(
            "# range {range dynamics.courant}\n[dynamics]\ncourant = \"{default}\"   # [default {default dynamics.courant}]\ndt = \"auto\"  # {x = 1}\n",
        )
        .unwrap();
        assert_eq!(
            w.finish(),
            "# range within 0.001 to 1\n[dynamics]\ncourant = 0.9   # [default 0.9]\ndt = \"auto\"  # {x = 1}\n"
        );
        assert_eq!(w.written_values(), [("dynamics.courant".to_string(), toml::Value::Float(0.9))]);
        assert_eq!(
            ScenarioWriter::from_template("[hot]\namplitude = \"{default}\"\n").unwrap_err(),
            WriteError::NoDefault("hot.amplitude".into())
        );
        assert!(matches!(
            ScenarioWriter::from_template("a = "),
            Err(WriteError::Template(_))
        ));
    }
}
