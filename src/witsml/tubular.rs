//! `tubular` objects (the string's components, bit end first by `sequence`) and `bhaRun`
//! objects (which tubular was in the hole from when), SI.

use super::error::WitsmlError;
use super::source::{ItemPlace, ObjectSource};
use super::uom::UomQuantity;
use super::xml::{child, Ctx};
use crate::time::parse_iso8601_s;
use crate::units::compact_number;
use roxmltree::Node;

/// Steel density (kg/m³) of the reader's bound on `wtPerLen`: the string's default steel
/// density (`string::Section::DEFAULT_STEEL_DENSITY_KG_PER_M3`), which a reader may not import
/// (it sits in the physics layer above).
const STEEL_DENSITY_KG_PER_M3: f64 = 7850.0;

/// One `tubularComponent` (SI).
#[derive(Debug, Clone, PartialEq)]
pub struct TubularComponent {
    /// `typeTubularComp`: "drill pipe", "tubing", "heavy weight drill pipe", "bit", …
    pub kind: String,
    /// `sequence`: 1 at the bottom (the bit end).
    pub sequence: u32,
    /// Outer diameter (m).
    pub od_m: f64,
    /// Inner diameter (m), if given.
    pub id_m: Option<f64>,
    /// Length (m).
    pub len_m: f64,
    /// Mass per length incl. connections (`wtPerLen`, kg/m), if given.
    pub wt_per_len_kg_per_m: Option<f64>,
    /// Average joint length (m), if given.
    pub joint_length_m: Option<f64>,
    /// Where the component is in its file.
    pub place: ItemPlace,
}

/// A `tubular` object: components sorted by `sequence` (bit end first).
#[derive(Debug, Clone, PartialEq)]
pub struct Tubular {
    /// The file it came from and its `uid`.
    pub source: ObjectSource,
    /// `<name>`.
    pub name: String,
    /// Components, bit end first.
    pub components: Vec<TubularComponent>,
}

impl Tubular {
    /// Total length of the components (m).
    pub fn length_m(&self) -> f64 {
        self.components.iter().map(|c| c.len_m).sum()
    }
}

/// A `bhaRun` object: the tubular it ran and its start and stop times.
#[derive(Debug, Clone, PartialEq)]
pub struct BhaRun {
    /// The file it came from and its `uid`.
    pub source: ObjectSource,
    /// `<name>`.
    pub name: String,
    /// `uidRef` of `<tubular>`.
    pub tubular_uid: String,
    /// `dTimStart` (s since the Unix epoch), if given.
    pub start_s: Option<f64>,
    /// `dTimStop` (s since the Unix epoch), if given.
    pub stop_s: Option<f64>,
    /// `numStringRun`, if given.
    pub string_run: Option<u32>,
}

/// The shortest string component accepted (m): 1 cm (a sub or crossover is 0.1 m and more);
/// below it the scenario written would round the component away.
pub const MIN_COMPONENT_LENGTH_M: f64 = 0.01;
/// The thinnest wall accepted, as od − id (m): 1 mm (two 0.5 mm walls); below it the scenario
/// written (diameters to the micrometre) may round the ID up to the OD.
pub const MIN_WALL_M: f64 = 1e-3;
/// The widest diameter of a pipe or hole accepted (m): 2 m (a 42 in conductor is 1.07 m).
pub const MAX_DIAMETER_M: f64 = 2.0;

/// `value_m` of the element at `place`'s `key` within [`MAX_DIAMETER_M`].
pub fn check_diameter(place: &ItemPlace, key: &str, value_m: f64) -> Result<(), WitsmlError> {
    if value_m > MAX_DIAMETER_M {
        return Err(place.err(format!(
            "{key} {} m is wider than {MAX_DIAMETER_M} m, which no pipe or hole is: a diameter in another unit?",
            compact_number(value_m)
        )));
    }
    Ok(())
}

/// Reads the `tubular` object `node`: at least one component, each with a positive od and
/// len and an id (where given) from 0 up to below the od, no `sequence` twice; sorted by
/// `sequence`.
pub fn read_tubular(ctx: &Ctx, node: Node) -> Result<Tubular, WitsmlError> {
    let mut components = ctx.items(node, "tubularComponent", |c, place| {
        let seq_node = ctx.required(c, "sequence")?;
        let sequence: u32 = seq_node
            .text()
            .unwrap_or("")
            .trim()
            .parse()
            .map_err(|_| ctx.err(seq_node, "expected a whole number ≥ 1 (1 = the bit end)"))?;
        let od_m = ctx.required_measure(c, "od", UomQuantity::Length)?;
        let len_m = ctx.required_measure(c, "len", UomQuantity::Length)?;
        if od_m <= 0.0 || len_m <= 0.0 {
            return Err(place.err("od and len must be positive"));
        }
        check_diameter(&place, "od", od_m)?;
        if len_m < MIN_COMPONENT_LENGTH_M {
            return Err(place.err(format!(
                "len {} m is shorter than {} cm, which no string component is: a length in another unit?",
                compact_number(len_m),
                MIN_COMPONENT_LENGTH_M * 100.0
            )));
        }
        let id_m = ctx.measure(c, "id", UomQuantity::Length)?;
        if let Some(id) = id_m.filter(|id| *id < 0.0 || *id > od_m - MIN_WALL_M) {
            return Err(place.err(format!(
                "id {id} m is not from 0 up to od {od_m} m less {} mm: a pipe's inner diameter is smaller than its outer by two walls",
                MIN_WALL_M * 1e3
            )));
        }
        let wt_per_len_kg_per_m = ctx.measure(c, "wtPerLen", UomQuantity::LinearMass)?;
        // Twice a solid steel bar of the od: tool joints and heavy collars stay far below.
        let heaviest = 2.0 * STEEL_DENSITY_KG_PER_M3 * std::f64::consts::PI / 4.0 * od_m * od_m;
        if let Some(w) = wt_per_len_kg_per_m.filter(|w| *w <= 0.0 || *w > heaviest) {
            return Err(place.err(format!(
                "wtPerLen {} kg/m is not above 0 and at most {heaviest:.1} kg/m (twice a solid steel bar of od {od_m} m): a mass in another unit?",
                compact_number(w)
            )));
        }
        let joint_length_m = match ctx.measure(c, "lenJointAv", UomQuantity::Length)? {
            Some(l) if l > 0.0 => Some(l),
            _ => None,
        };
        Ok(TubularComponent {
            kind: ctx
                .text(c, "typeTubularComp")
                .unwrap_or("unknown")
                .to_string(),
            sequence,
            od_m,
            id_m,
            len_m,
            wt_per_len_kg_per_m,
            joint_length_m,
            place,
        })
    })?;
    if components.is_empty() {
        return Err(ctx.err(
            node,
            "no tubularComponent element: a string needs at least one component",
        ));
    }
    components.sort_by_key(|c| c.sequence);
    if let Some(pair) = components
        .windows(2)
        .find(|w| w[0].sequence == w[1].sequence)
    {
        return Err(pair[1].place.err(format!(
            "sequence {} is also the sequence of {}: the order of the string is ambiguous",
            pair[1].sequence,
            pair[0].place.describe()
        )));
    }
    Ok(Tubular {
        source: ctx.source(node),
        name: ctx.object_name(node),
        components,
    })
}

/// Reads the `bhaRun` object `node`.
pub fn read_bha_run(ctx: &Ctx, node: Node) -> Result<BhaRun, WitsmlError> {
    let tubular = ctx.required(node, "tubular")?;
    let tubular_uid = tubular
        .attribute("uidRef")
        .ok_or_else(|| ctx.err(tubular, "no uidRef attribute naming the tubular"))?
        .to_string();
    let time = |name: &str| -> Result<Option<f64>, WitsmlError> {
        match child(node, name) {
            None => Ok(None),
            Some(c) => {
                let text = c.text().unwrap_or("").trim();
                parse_iso8601_s(text).map(Some).ok_or_else(|| {
                    ctx.err(c, format!("expected an ISO 8601 date-time, found `{text}`"))
                })
            }
        }
    };
    Ok(BhaRun {
        source: ctx.source(node),
        name: ctx.object_name(node),
        tubular_uid,
        start_s: time("dTimStart")?,
        stop_s: time("dTimStop")?,
        string_run: ctx.text(node, "numStringRun").and_then(|t| t.parse().ok()),
    })
}
