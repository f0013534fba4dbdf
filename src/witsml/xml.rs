//! The XML layer: parse a file with roxmltree, check it is WITSML 1.4.1.x by its root element
//! (namespace and `version`), and read elements and `uom`-tagged values with errors that name
//! the file, element, line and column.

use super::error::WitsmlError;
use super::source::{ItemPlace, ObjectSource};
use super::uom::UomQuantity;
use roxmltree::{Document, Node};

/// The WITSML 1.x data-object namespace.
pub const NAMESPACE_1SERIES: &str = "http://www.witsml.org/schemas/1series";

/// The data-object types hotadvisor reads, from the root element (file names carry no
/// meaning).
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ObjectKind {
    /// `<trajectorys>`: survey stations.
    Trajectory,
    /// `<wbGeometrys>`: casing and hole sections.
    WbGeometry,
    /// `<tubulars>`: string components.
    Tubular,
    /// `<bhaRuns>`: which tubular was run when.
    BhaRun,
    /// `<logs>`: time- or depth-indexed curves.
    Log,
    /// Any other WITSML 1.4.1 object (well, wellbore, rig, message, …): its root name.
    Other(String),
}

/// Parses `text` (the contents of `file`) as XML.
pub fn parse<'a>(file: &str, text: &'a str) -> Result<Document<'a>, WitsmlError> {
    Document::parse(text).map_err(|e| {
        let pos = e.pos();
        WitsmlError::NotXml {
            file: file.to_string(),
            line: pos.row,
            column: pos.col,
            message: e.to_string(),
        }
    })
}

/// Element access with file-and-position errors.
#[derive(Clone, Copy)]
pub struct Ctx<'a, 'input> {
    /// The file, for messages.
    pub file: &'a str,
    /// The parsed document.
    pub doc: &'a Document<'input>,
}

impl<'a, 'input> Ctx<'a, 'input> {
    /// An error at `node`.
    pub fn err(&self, node: Node, message: impl Into<String>) -> WitsmlError {
        let pos = self.doc.text_pos_at(node.range().start);
        WitsmlError::At {
            file: self.file.to_string(),
            line: pos.row,
            column: pos.col,
            element: path_of(node),
            message: message.into(),
        }
    }

    /// The object type of the document, after checking namespace and version.
    pub fn object_kind(&self) -> Result<ObjectKind, WitsmlError> {
        let root = self.doc.root_element();
        let ns = root.tag_name().namespace().unwrap_or("");
        let name = root.tag_name().name();
        if ns != NAMESPACE_1SERIES {
            let what = if ns.contains("energistics") || ns.contains("witsmlv2") {
                "WITSML 2.x / Energistics (energyml) XML".to_string()
            } else if ns.is_empty() {
                "XML without a namespace".to_string()
            } else {
                format!("XML of namespace `{ns}`")
            };
            return Err(self.err(
                root,
                format!("{what} is not read; expected a WITSML 1.4.1.1 file (root element in namespace {NAMESPACE_1SERIES}, version=\"1.4.1.1\")"),
            ));
        }
        let version = root.attribute("version").unwrap_or("");
        if !version.starts_with("1.4.1") {
            return Err(self.err(
                root,
                format!("WITSML version `{version}` is not read; expected version=\"1.4.1.1\""),
            ));
        }
        Ok(match name {
            "trajectorys" => ObjectKind::Trajectory,
            "wbGeometrys" => ObjectKind::WbGeometry,
            "tubulars" => ObjectKind::Tubular,
            "bhaRuns" => ObjectKind::BhaRun,
            "logs" => ObjectKind::Log,
            other => ObjectKind::Other(other.to_string()),
        })
    }

    /// Every object `singular` under the plural root (`<trajectorys><trajectory>…`), in file
    /// order; a WITSML file may hold several. An error when there is none.
    pub fn objects(&self, singular: &'a str) -> Result<Vec<Node<'a, 'input>>, WitsmlError> {
        let root = self.doc.root_element();
        let objects: Vec<Node> = children(root, singular).collect();
        if objects.is_empty() {
            return Err(self.err(root, format!("no <{singular}> element in the file")));
        }
        Ok(objects)
    }

    /// The child elements `item` of `object`, each read by `read` with its place (1-based
    /// number, uid, line), in document order; the first error stops.
    pub fn items<T>(
        &self,
        object: Node<'a, 'input>,
        item: &'static str,
        mut read: impl FnMut(Node<'a, 'input>, ItemPlace) -> Result<T, WitsmlError>,
    ) -> Result<Vec<T>, WitsmlError> {
        children(object, item)
            .enumerate()
            .map(|(k, node)| {
                let pos = self.doc.text_pos_at(node.range().start);
                let place = ItemPlace {
                    file: self.file.to_string(),
                    line: pos.row,
                    column: pos.col,
                    element: item,
                    number: k + 1,
                    uid: node.attribute("uid").unwrap_or("").to_string(),
                };
                read(node, place)
            })
            .collect()
    }

    /// The file and `uid` attribute of the object `node`.
    pub fn source(&self, node: Node) -> ObjectSource {
        ObjectSource {
            file: self.file.to_string(),
            uid: node.attribute("uid").unwrap_or("").to_string(),
        }
    }

    /// The `<name>` of the object `node` (empty if absent).
    pub fn object_name(&self, node: Node<'a, 'input>) -> String {
        self.text(node, "name").unwrap_or("").to_string()
    }

    /// The first child element called `name`, or an error at `node`.
    pub fn required(
        &self,
        node: Node<'a, 'input>,
        name: &str,
    ) -> Result<Node<'a, 'input>, WitsmlError> {
        child(node, name).ok_or_else(|| self.err(node, format!("missing <{name}>")))
    }

    /// The trimmed text of child `name`, if present and not empty.
    pub fn text(&self, node: Node<'a, 'input>, name: &str) -> Option<&'a str> {
        child(node, name)
            .and_then(|c| c.text())
            .map(str::trim)
            .filter(|t| !t.is_empty())
    }

    /// A value with a `uom` attribute in child `name`, converted to SI; `None` if absent.
    pub fn measure(
        &self,
        node: Node<'a, 'input>,
        name: &str,
        quantity: UomQuantity,
    ) -> Result<Option<f64>, WitsmlError> {
        let Some(c) = child(node, name) else {
            return Ok(None);
        };
        let text = c.text().map(str::trim).unwrap_or("");
        let value: f64 = text
            .parse()
            .map_err(|_| self.err(c, format!("expected a number, found `{text}`")))?;
        if !value.is_finite() {
            return Err(self.err(c, format!("expected a finite number, found `{text}`")));
        }
        let uom = c.attribute("uom").ok_or_else(|| {
            self.err(
                c,
                format!(
                    "no uom attribute; expected {} in one of {}",
                    quantity.name(),
                    quantity.accepted()
                ),
            )
        })?;
        let factor = super::uom::factor(quantity, uom).ok_or_else(|| {
            self.err(
                c,
                format!(
                    "unit `{uom}` is not known for {}; expected one of {}",
                    quantity.name(),
                    quantity.accepted()
                ),
            )
        })?;
        Ok(Some(value * factor))
    }

    /// Like [`Ctx::measure`], but the value must be there.
    pub fn required_measure(
        &self,
        node: Node<'a, 'input>,
        name: &str,
        quantity: UomQuantity,
    ) -> Result<f64, WitsmlError> {
        self.measure(node, name, quantity)?
            .ok_or_else(|| self.err(node, format!("missing <{name}> ({})", quantity.name())))
    }
}

/// Child elements called `name` (local name, any namespace).
pub fn children<'a, 'input: 'a>(
    node: Node<'a, 'input>,
    name: &'a str,
) -> impl Iterator<Item = Node<'a, 'input>> + 'a {
    node.children()
        .filter(move |c| c.is_element() && c.tag_name().name() == name)
}

/// The first child element called `name`.
pub fn child<'a, 'input>(node: Node<'a, 'input>, name: &str) -> Option<Node<'a, 'input>> {
    node.children()
        .find(|c| c.is_element() && c.tag_name().name() == name)
}

/// `parent/element` names for messages (the root alone for the root).
fn path_of(node: Node) -> String {
    let name = node.tag_name().name();
    match node.parent_element() {
        Some(p) if p.parent_element().is_some() => format!("{}/{name}", p.tag_name().name()),
        _ => name.to_string(),
    }
}
