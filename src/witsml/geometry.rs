//! `wbGeometry` objects: the casing programme and hole sections, SI.

use super::error::WitsmlError;
use super::source::ObjectSource;
use super::uom::UomQuantity;
use super::xml::Ctx;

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

/// Reads the `wbGeometry` of a document.
pub fn read_geometry(ctx: &Ctx) -> Result<WbGeometry, WitsmlError> {
    let (node, mut sections) = ctx.object_items("wbGeometry", "wbGeometrySection", |s| {
        let md_top_m = ctx.required_measure(s, "mdTop", UomQuantity::Length)?;
        let md_bottom_m = ctx.required_measure(s, "mdBottom", UomQuantity::Length)?;
        if md_bottom_m <= md_top_m {
            return Err(ctx.err(
                s,
                format!("mdBottom {md_bottom_m} m is not below mdTop {md_top_m} m"),
            ));
        }
        let id_m = ctx.required_measure(s, "idSection", UomQuantity::Length)?;
        if id_m <= 0.0 {
            return Err(ctx.err(s, "idSection must be positive"));
        }
        Ok(GeometrySection {
            type_hole_casing: ctx
                .text(s, "typeHoleCasing")
                .unwrap_or("casing")
                .to_string(),
            md_top_m,
            md_bottom_m,
            id_m,
            od_m: ctx.measure(s, "odSection", UomQuantity::Length)?,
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
