//! Which object, from which file: the identity every WITSML object carries.

/// The file an object was read from and its `uid` attribute.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ObjectSource {
    /// The file it came from.
    pub file: String,
    /// `uid` attribute (empty if the file gives none).
    pub uid: String,
}
