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

/// Casing strings, the open hole below the deepest shoe, and Coulomb friction factors.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Wellbore {
    /// Casing strings in any order.
    pub casings: Vec<Casing>,
    /// Open-hole diameter below the deepest shoe (m).
    pub open_hole_diameter_m: f64,
    /// Coulomb friction factor inside casing (dimensionless): the scenario's
    /// `friction_factor_cased`, else `coulomb_mu`.
    pub friction_factor_cased: f64,
    /// Coulomb friction factor in open hole (dimensionless): the scenario's
    /// `friction_factor_open_hole`, else `coulomb_mu`.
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

    /// Coulomb friction factor at `md_m` (cased or open hole).
    pub fn coulomb_mu_at(&self, md_m: f64) -> f64 {
        if self.is_cased_at(md_m) {
            self.friction_factor_cased
        } else {
            self.friction_factor_open_hole
        }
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
