//! Discretisation of the string into a lumped axial mesh (MODEL.md Section 3).
//!
//! Nodes run from the surface (node 0, the hook) to the bit (node N); element e joins nodes
//! e (upper) and e+1 (lower). Each section is split into `ceil(L/h)` equal elements so no
//! element straddles a section boundary. A section shorter than h/2 (the 0.3 m bit) is merged
//! into the nearest element above it (series compliance, summed mass); when the element above
//! is the HOT, into the nearest element below instead. Each HOT (one to three, MODEL.md
//! Section 15) is exactly one element, of its own stiffness κ.

use super::{PathGeometry, Section, SectionKind};
use crate::survey::Survey;
use std::sync::Arc;

/// Why a mesh cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MeshError {
    /// Element length h not positive and finite.
    #[error("element length must be a positive number of metres, found {0}")]
    ElementLength(f64),
    /// The string is empty.
    #[error("the string has no sections")]
    Empty,
    /// The string reaches deeper than the survey.
    #[error("the string reaches {bit_md_m:.1} m MD but the survey ends at {survey_end_m:.1} m: extend the survey or shorten the string")]
    BeyondSurvey {
        /// Bit depth (m MD).
        bit_md_m: f64,
        /// Last survey station (m MD).
        survey_end_m: f64,
    },
}

/// The lumped axial model of the string in the well (SI), MODEL.md Section 3.
#[derive(Debug, Clone)]
pub struct Mesh {
    /// Sections after HOT placement, bit first (as the scenario lists them).
    pub sections: Vec<Section>,
    /// Node measured depth (m), node 0 at the surface.
    pub node_md_m: Vec<f64>,
    /// Lumped node mass, half of each adjacent element (kg).
    pub node_mass_kg: Vec<f64>,
    /// Inclination at each node (rad), from the survey.
    pub node_inclination_rad: Vec<f64>,
    /// Azimuth at each node (rad), from the survey.
    pub node_azimuth_rad: Vec<f64>,
    /// True vertical depth at each node (m).
    pub node_tvd_m: Vec<f64>,
    /// Element length (m).
    pub element_length_m: Vec<f64>,
    /// Element axial stiffness `E·A/L` (κ for the HOT) (N/m).
    pub element_stiffness_n_per_m: Vec<f64>,
    /// Element mass (kg).
    pub element_mass_kg: Vec<f64>,
    /// Element buoyed weight `mlin·g·BF·L` (N).
    pub element_buoyed_weight_n: Vec<f64>,
    /// Index into `sections` of the section an element belongs to.
    pub element_section: Vec<usize>,
    /// Index of each HOT element, bit first (element e joins nodes e and e + 1); tool 1, the
    /// one nearest the bit, first.
    pub hot_elements: Vec<usize>,
    /// The arc pieces between survey stations of each element whose end tangents under-count
    /// its dogleg (a change of plane or sense at a station inside it), bottom first; empty for
    /// the others (see [`super::arc_pieces`], MODEL.md Section 4).
    pub element_arc_pieces: Vec<Vec<super::ArcPiece>>,
    /// The hole's path when the string is solved as a stiff string (MODEL.md Section 4.2);
    /// `None`: the soft string of Section 4 (what [`Mesh::build`] gives).
    pub stiff_path: Option<Arc<Survey>>,
    /// The nodes' geometry on `stiff_path`, computed with it by [`Mesh::with_stiff_path`] so
    /// that a stiff solve only runs the force recursion; `None` with the soft string.
    pub stiff_geometry: Option<Arc<PathGeometry>>,
}

/// One element while building, bottom-up.
#[derive(Debug, Clone)]
struct Piece {
    length_m: f64,
    compliance_m_per_n: f64,
    mass_kg: f64,
    buoyed_weight_n: f64,
    section: usize,
    is_hot: bool,
}

impl Piece {
    fn of(section: &Section, index: usize, length_m: f64, mud_density: f64) -> Piece {
        Piece {
            length_m,
            compliance_m_per_n: length_m / section.axial_rigidity_n(),
            mass_kg: section.linear_mass_kg_per_m * length_m,
            buoyed_weight_n: section.buoyed_weight_n_per_m(mud_density) * length_m,
            section: index,
            is_hot: false,
        }
    }

    fn absorb(&mut self, other: &Piece) {
        self.length_m += other.length_m;
        self.compliance_m_per_n += other.compliance_m_per_n;
        self.mass_kg += other.mass_kg;
        self.buoyed_weight_n += other.buoyed_weight_n;
    }
}

impl Mesh {
    /// Build the mesh for `sections` (bit first) with the bit at `bit_md_m`, target element
    /// length `element_length_m` (h) and HOT stiffnesses `hot_stiffness_n_per_m` (κ, N/m):
    /// one per HOT section bit first, the last value serving every tool beyond the list (so
    /// one value is every tool's).
    pub fn build(
        sections: &[Section],
        bit_md_m: f64,
        survey: &Survey,
        element_length_m: f64,
        hot_stiffness_n_per_m: &[f64],
        mud_density_kg_per_m3: f64,
    ) -> Result<Mesh, MeshError> {
        Self::build_split_at(
            sections,
            bit_md_m,
            survey,
            element_length_m,
            hot_stiffness_n_per_m,
            mud_density_kg_per_m3,
            &[],
        )
    }

    /// [`Mesh::build`], with the sections also split at the depths `split_md_m` (m MD, the
    /// casing shoes: MODEL.md Section 6 v5, elements never straddle a shoe) as at section
    /// boundaries. **Decision**: a split closer than h/2 to a section end (or to a kept split)
    /// is not made, as a section shorter than h/2 is not an element of its own (Section 3):
    /// a short element would cut the stable time step. The shoe then lies within h/2 of a node
    /// and the elements are told cased or open by their mid-depth.
    pub fn build_split_at(
        sections: &[Section],
        bit_md_m: f64,
        survey: &Survey,
        element_length_m: f64,
        hot_stiffness_n_per_m: &[f64],
        mud_density_kg_per_m3: f64,
        split_md_m: &[f64],
    ) -> Result<Mesh, MeshError> {
        if !(element_length_m.is_finite() && element_length_m > 0.0) {
            return Err(MeshError::ElementLength(element_length_m));
        }
        if sections.is_empty() {
            return Err(MeshError::Empty);
        }
        if bit_md_m > survey.final_md_m() + 1e-6 {
            return Err(MeshError::BeyondSurvey {
                bit_md_m,
                survey_end_m: survey.final_md_m(),
            });
        }
        let mut splits_from_bit_m: Vec<f64> = split_md_m.iter().map(|md| bit_md_m - md).collect();
        splits_from_bit_m.sort_by(f64::total_cmp);
        let pieces = Self::pieces(
            sections,
            element_length_m,
            hot_stiffness_n_per_m,
            mud_density_kg_per_m3,
            &splits_from_bit_m,
        );
        let n_elements = pieces.len();
        let mut mesh = Mesh {
            sections: sections.to_vec(),
            node_md_m: Vec::with_capacity(n_elements + 1),
            node_mass_kg: vec![0.0; n_elements + 1],
            node_inclination_rad: Vec::with_capacity(n_elements + 1),
            node_azimuth_rad: Vec::with_capacity(n_elements + 1),
            node_tvd_m: Vec::with_capacity(n_elements + 1),
            element_length_m: Vec::with_capacity(n_elements),
            element_stiffness_n_per_m: Vec::with_capacity(n_elements),
            element_mass_kg: Vec::with_capacity(n_elements),
            element_buoyed_weight_n: Vec::with_capacity(n_elements),
            element_section: Vec::with_capacity(n_elements),
            hot_elements: Vec::new(),
            element_arc_pieces: Vec::new(),
            stiff_path: None,
            stiff_geometry: None,
        };
        let total_length: f64 = pieces.iter().map(|p| p.length_m).sum();
        let mut md = bit_md_m - total_length;
        mesh.node_md_m.push(md);
        for (e, piece) in pieces.iter().rev().enumerate() {
            md += piece.length_m;
            mesh.node_md_m.push(md);
            mesh.element_length_m.push(piece.length_m);
            mesh.element_stiffness_n_per_m
                .push(1.0 / piece.compliance_m_per_n);
            mesh.element_mass_kg.push(piece.mass_kg);
            mesh.element_buoyed_weight_n.push(piece.buoyed_weight_n);
            mesh.element_section.push(piece.section);
            mesh.node_mass_kg[e] += 0.5 * piece.mass_kg;
            mesh.node_mass_kg[e + 1] += 0.5 * piece.mass_kg;
            if piece.is_hot {
                mesh.hot_elements.push(e);
            }
        }
        // Found from the surface down: bit first as the sections list them.
        mesh.hot_elements.reverse();
        // Guard the accumulated round-off so the bit sits exactly at bit_md_m.
        if let Some(last) = mesh.node_md_m.last_mut() {
            *last = bit_md_m;
        }
        for &md in &mesh.node_md_m {
            let point = survey.at(md.max(0.0));
            mesh.node_inclination_rad.push(point.inclination_rad);
            mesh.node_azimuth_rad.push(point.azimuth_rad);
            mesh.node_tvd_m.push(point.tvd_m);
        }
        let directions: Vec<(f64, f64)> = mesh
            .node_inclination_rad
            .iter()
            .zip(&mesh.node_azimuth_rad)
            .map(|(&i, &a)| (i, a))
            .collect();
        mesh.element_arc_pieces =
            super::arc_pieces::element_arc_pieces(survey, &mesh.node_md_m, &directions);
        Ok(mesh)
    }

    /// The lengths a regular section of `length_m` starting `from_bit_m` above the bit is cut
    /// into at the splits (distances from the bit, sorted), none shorter than h/2.
    fn split_lengths(
        from_bit_m: f64,
        length_m: f64,
        h: f64,
        splits_from_bit_m: &[f64],
    ) -> Vec<f64> {
        let mut parts = Vec::new();
        let mut done_m = 0.0;
        for &z in splits_from_bit_m {
            let at_m = z - from_bit_m;
            if at_m - done_m >= 0.5 * h && length_m - at_m >= 0.5 * h {
                parts.push(at_m - done_m);
                done_m = at_m;
            }
        }
        // Without a split the section keeps its exact length.
        parts.push(if parts.is_empty() {
            length_m
        } else {
            length_m - done_m
        });
        parts
    }

    /// Elements from the bit upward, with short sections merged (MODEL.md Section 3 Decision)
    /// and regular sections split at `splits_from_bit_m` (see [`Mesh::build_split_at`]).
    fn pieces(
        sections: &[Section],
        h: f64,
        kappa: &[f64],
        mud_density: f64,
        splits_from_bit_m: &[f64],
    ) -> Vec<Piece> {
        let mut from_bit_m = 0.0;
        let mut pieces: Vec<Piece> = Vec::new();
        let mut pending: Vec<Piece> = Vec::new();
        let mut tools = 0usize;
        // Merge pending short pieces into the nearest regular element below, or make them one.
        fn flush_down(pieces: &mut Vec<Piece>, pending: &mut Vec<Piece>) {
            if pending.is_empty() {
                return;
            }
            match pieces.iter_mut().rev().find(|p| !p.is_hot) {
                Some(host) => pending.iter().for_each(|p| host.absorb(p)),
                None => {
                    let mut own = pending[0].clone();
                    pending[1..].iter().for_each(|p| own.absorb(p));
                    pieces.push(own);
                }
            }
            pending.clear();
        }
        for (index, section) in sections.iter().enumerate() {
            let start_m = from_bit_m;
            from_bit_m += section.length_m;
            if section.kind == SectionKind::Hot {
                flush_down(&mut pieces, &mut pending);
                let mut hot = Piece::of(section, index, section.length_m, mud_density);
                let k = kappa
                    .get(tools)
                    .or(kappa.last())
                    .copied()
                    .unwrap_or(f64::NAN);
                hot.compliance_m_per_n = 1.0 / k;
                tools += 1;
                hot.is_hot = true;
                pieces.push(hot);
                continue;
            }
            if section.length_m < 0.5 * h {
                pending.push(Piece::of(section, index, section.length_m, mud_density));
                continue;
            }
            for part_m in Self::split_lengths(start_m, section.length_m, h, splits_from_bit_m) {
                let count = ((part_m / h) - 1e-9).ceil().max(1.0) as usize;
                let length = part_m / count as f64;
                for _ in 0..count {
                    let mut piece = Piece::of(section, index, length, mud_density);
                    pending.drain(..).for_each(|p| piece.absorb(&p));
                    pieces.push(piece);
                }
            }
        }
        flush_down(&mut pieces, &mut pending);
        pieces
    }

    /// The same mesh solved as a stiff string on `path` (MODEL.md Section 4.2), its nodes'
    /// geometry on the path computed once here, or as the soft string with `None`.
    pub fn with_stiff_path(self, path: Option<Arc<Survey>>) -> Mesh {
        let stiff_geometry = path
            .as_deref()
            .map(|p| Arc::new(PathGeometry::new(&self, p)));
        Mesh {
            stiff_path: path,
            stiff_geometry,
            ..self
        }
    }

    /// The nodes' geometry on `path`: the one kept with the mesh's own stiff path when `path`
    /// is it, else computed now.
    pub fn path_geometry(&self, path: &Survey) -> Arc<PathGeometry> {
        match (&self.stiff_path, &self.stiff_geometry) {
            (Some(own), Some(geometry)) if std::ptr::eq(&**own, path) => Arc::clone(geometry),
            _ => Arc::new(PathGeometry::new(self, path)),
        }
    }

    /// Number of elements.
    pub fn elements(&self) -> usize {
        self.element_length_m.len()
    }

    /// Index of the bit node (N).
    pub fn bit_node(&self) -> usize {
        self.element_length_m.len()
    }

    /// Node at the upper end of tool 1, the HOT nearest the bit (where the `external`
    /// excitation acts); node 0 for a string without a HOT.
    pub fn hot_upper_node(&self) -> usize {
        self.hot_elements.first().copied().unwrap_or(0)
    }

    /// Node at the lower end of tool 1.
    pub fn hot_lower_node(&self) -> usize {
        self.hot_upper_node() + 1
    }

    /// Upper and lower node of each HOT, bit first.
    pub fn hot_nodes(&self) -> Vec<(usize, usize)> {
        self.hot_elements.iter().map(|&e| (e, e + 1)).collect()
    }

    /// Distance from the bit to each HOT's lower end (m), bit first.
    pub fn hot_placements_m(&self) -> Vec<f64> {
        self.hot_elements
            .iter()
            .map(|&e| self.bit_md_m() - self.node_md_m[e + 1])
            .collect()
    }

    /// Bit depth (m MD).
    pub fn bit_md_m(&self) -> f64 {
        self.node_md_m[self.bit_node()]
    }

    /// Distance from the bit to the HOT's lower end (m).
    pub fn hot_placement_m(&self) -> f64 {
        self.bit_md_m() - self.node_md_m[self.hot_lower_node()]
    }

    /// Mean inclination of element e (rad), `θ̄ = (θ_upper + θ_lower)/2` (MODEL.md Section 4).
    pub fn element_mean_inclination_rad(&self, e: usize) -> f64 {
        0.5 * (self.node_inclination_rad[e] + self.node_inclination_rad[e + 1])
    }

    /// Mid-element measured depth (m).
    pub fn element_mid_md_m(&self, e: usize) -> f64 {
        0.5 * (self.node_md_m[e] + self.node_md_m[e + 1])
    }

    /// Axial buoyed weight share at each node, `Σ we·cos θ̄e / 2` (N), MODEL.md Section 5.
    pub fn node_axial_weight_n(&self) -> Vec<f64> {
        let mut g = vec![0.0; self.node_md_m.len()];
        for e in 0..self.elements() {
            let share =
                0.5 * self.element_buoyed_weight_n[e] * self.element_mean_inclination_rad(e).cos();
            g[e] += share;
            g[e + 1] += share;
        }
        g
    }

    /// Total buoyed weight of the string (N).
    pub fn buoyed_weight_n(&self) -> f64 {
        self.element_buoyed_weight_n.iter().sum()
    }

    /// Node index nearest to a distance from the bit (m).
    pub fn node_at_distance_from_bit(&self, distance_m: f64) -> usize {
        let md = self.bit_md_m() - distance_m;
        match self.node_md_m.binary_search_by(|x| x.total_cmp(&md)) {
            Ok(i) => i,
            Err(0) => 0,
            Err(i) if i >= self.node_md_m.len() => self.node_md_m.len() - 1,
            Err(i) => {
                if md - self.node_md_m[i - 1] < self.node_md_m[i] - md {
                    i - 1
                } else {
                    i
                }
            }
        }
    }
}
