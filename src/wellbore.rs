//! The wellbore: casing strings and open hole (hole size and friction factor along MD).

use serde::Serialize;

/// One casing string (SI).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Casing {
    /// Label, e.g. "9 5/8 in".
    pub name: String,
    /// Top of the casing (m MD).
    pub top_md_m: f64,
    /// Shoe depth (m MD).
    pub shoe_md_m: f64,
    /// Inner diameter (m).
    pub inner_diameter_m: f64,
}

/// Casing strings, the open hole below the deepest shoe, and the friction factors as given.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Wellbore {
    /// Casing strings in any order.
    pub casings: Vec<Casing>,
    /// Open-hole diameter below the deepest shoe (m).
    pub open_hole_diameter_m: f64,
    /// The scenario's `friction_factor_cased` as written, else `coulomb_mu` (what the
    /// scenario's JSON echoes). The factor the model uses is resolved with the scheme by
    /// `Scenario::field_factor` (MODEL.md Section 6 v5): read it there, never here.
    pub friction_factor_cased: f64,
    /// The scenario's `friction_factor_open_hole` as written, else `coulomb_mu`; the factor
    /// the model uses is `Scenario::field_factor(false)`.
    pub friction_factor_open_hole: f64,
    /// Whether the scenario gives `friction_factor_cased` (a field factor every scheme uses,
    /// MODEL.md Section 6 v5) or it is the default.
    #[serde(skip)]
    pub friction_factor_cased_given: bool,
    /// Whether the scenario gives `friction_factor_open_hole`.
    #[serde(skip)]
    pub friction_factor_open_hole_given: bool,
}

impl Wellbore {
    /// The innermost casing covering `md_m`, if any.
    pub fn casing_at(&self, md_m: f64) -> Option<&Casing> {
        self.casings
            .iter()
            .filter(|c| c.top_md_m <= md_m && md_m <= c.shoe_md_m)
            .min_by(|a, b| a.inner_diameter_m.total_cmp(&b.inner_diameter_m))
    }

    /// True when `md_m` is inside casing.
    pub fn is_cased_at(&self, md_m: f64) -> bool {
        self.casing_at(md_m).is_some()
    }

    /// Borehole diameter the string sees at `md_m` (m): casing ID or open hole.
    pub fn hole_diameter_at(&self, md_m: f64) -> f64 {
        self.casing_at(md_m)
            .map_or(self.open_hole_diameter_m, |c| c.inner_diameter_m)
    }

    /// Every casing shoe (m MD), where the mesh splits its elements (MODEL.md Section 6 v5).
    pub fn shoe_md_m(&self) -> Vec<f64> {
        self.casings.iter().map(|c| c.shoe_md_m).collect()
    }

    /// Depth of the deepest casing shoe (m MD), 0 when there is no casing.
    pub fn deepest_shoe_md_m(&self) -> f64 {
        self.casings.iter().map(|c| c.shoe_md_m).fold(0.0, f64::max)
    }
}
