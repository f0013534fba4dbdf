//! `wbGeometry` objects: the casing programme and hole sections, SI.

use super::error::WitsmlError;
use super::source::{ItemPlace, ObjectSource};
use super::tubular::{check_diameter, MIN_WALL_M};
use super::uom::UomQuantity;
use super::xml::Ctx;
use roxmltree::Node;

/// One `wbGeometrySection` (SI).
#[derive(Debug, Clone, PartialEq)]
pub struct GeometrySection {
    /// `typeHoleCasing`: "casing", "riser", "open hole", "liner", …
    pub type_hole_casing: String,
    /// Top MD (m).
    pub md_top_m: f64,
    /// Bottom MD (m).
    pub md_bottom_m: f64,
    /// Inner diameter (m): the casing ID, or the hole size of an open-hole section.
    pub id_m: f64,
    /// Outer diameter (m), if given.
    pub od_m: Option<f64>,
    /// Where the section is in its file.
    pub place: ItemPlace,
}

impl GeometrySection {
    /// Pipe the string slides against (casing, liner, riser, conductor…), not open hole.
    pub fn is_cased(&self) -> bool {
        !self.type_hole_casing.to_ascii_lowercase().contains("open")
    }
}

/// A `wbGeometry` object: sections sorted by top MD.
#[derive(Debug, Clone, PartialEq)]
pub struct WbGeometry {
    /// The file it came from and its `uid`.
    pub source: ObjectSource,
    /// `<mdBottom>` of the wellbore (m), if given.
    pub md_bottom_m: Option<f64>,
    /// Sections in increasing top MD.
    pub sections: Vec<GeometrySection>,
}

/// Reads the `wbGeometry` object `node`: sections sorted by top MD, each with mdBottom below
/// mdTop, a positive idSection and an odSection (where given) above it.
pub fn read_geometry(ctx: &Ctx, node: Node) -> Result<WbGeometry, WitsmlError> {
    let mut sections = ctx.items(node, "wbGeometrySection", |s, place| {
        let md_top_m = ctx.required_measure(s, "mdTop", UomQuantity::Length)?;
        let md_bottom_m = ctx.required_measure(s, "mdBottom", UomQuantity::Length)?;
        if md_bottom_m <= md_top_m {
            return Err(place.err(format!(
                "mdBottom {md_bottom_m} m is not below mdTop {md_top_m} m"
            )));
        }
        let id_m = ctx.required_measure(s, "idSection", UomQuantity::Length)?;
        if id_m <= 0.0 {
            return Err(place.err("idSection must be positive"));
        }
        check_diameter(&place, "idSection", id_m)?;
        let od_m = ctx.measure(s, "odSection", UomQuantity::Length)?;
        if let Some(od) = od_m {
            check_diameter(&place, "odSection", od)?;
        }
        if let Some(od) = od_m.filter(|od| *od < id_m + MIN_WALL_M) {
            return Err(place.err(format!(
                "idSection {id_m} m is not below odSection {od} m by {} mm: a pipe's inner diameter is smaller than its outer by two walls",
                MIN_WALL_M * 1e3
            )));
        }
        Ok(GeometrySection {
            type_hole_casing: ctx
                .text(s, "typeHoleCasing")
                .unwrap_or("casing")
                .to_string(),
            md_top_m,
            md_bottom_m,
            id_m,
            od_m,
            place,
        })
    })?;
    if sections.is_empty() {
        return Err(ctx.err(node, "no wbGeometrySection element"));
    }
    sections.sort_by(|a, b| a.md_top_m.total_cmp(&b.md_top_m));
    Ok(WbGeometry {
        source: ctx.source(node),
        md_bottom_m: ctx.measure(node, "mdBottom", UomQuantity::Length)?,
        sections,
    })
}
