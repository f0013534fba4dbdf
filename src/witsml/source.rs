//! Which object, from which file: the identity every WITSML object carries, and the place of
//! each of its items (a station, a section, a component), for messages.

/// The file an object was read from and its `uid` attribute.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ObjectSource {
    /// The file it came from.
    pub file: String,
    /// `uid` attribute (empty if the file gives none).
    pub uid: String,
}

/// Where one item of an object (`trajectoryStation`, `wbGeometrySection`,
/// `tubularComponent`) sits in its file: every check of imported data names it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ItemPlace {
    /// The file.
    pub file: String,
    /// 1-based line of the item's element.
    pub line: u32,
    /// 1-based column of the item's element.
    pub column: u32,
    /// The element's name, e.g. `trajectoryStation`.
    pub element: &'static str,
    /// 1-based position among the object's items of this element, in file order.
    pub number: usize,
    /// The item's `uid` attribute (empty if none).
    pub uid: String,
}

impl ItemPlace {
    /// `trajectoryStation 41 (uid "st-41")`: the element, its 1-based number and its uid.
    pub fn describe(&self) -> String {
        if self.uid.is_empty() {
            format!("{} {}", self.element, self.number)
        } else {
            format!("{} {} (uid {})", self.element, self.number, self.uid)
        }
    }

    /// An error at this item: `file:line:column: <element>: message`.
    pub fn err(&self, message: impl Into<String>) -> super::WitsmlError {
        super::WitsmlError::At {
            file: self.file.clone(),
            line: self.line,
            column: self.column,
            element: self.describe(),
            message: message.into(),
        }
    }
}
