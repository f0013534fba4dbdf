//! From the file as written ([`super::file`]) to the validated, SI [`Scenario`]: every value
//! converted to SI and checked, every error naming the file, line and key.

use super::defaults::*;
use super::error::{Location, ScenarioError};
use super::file::{self, Quantity, ScenarioFile};
use super::locate::line_of;
use super::model::*;
use super::Origin;
use crate::dynamics::{
    BitMode, DynamicsSettings, ExcitationMode, FrictionParams, FrictionScheme, TimeStep,
};
use crate::friction::{Dahl, DieterichRuina, Empirical, EmpiricalReading};
use crate::limits::{
    ValueLimit, AVERAGING_S, BLOCK_WEIGHT_N, DAHL_DELTA0_MM, DURATION_S, ELEMENT_LENGTH_M,
    OPTIMIZER_BUDGET, RECOMMENDATIONS, SETTLE_S, TIME_STEP_S,
};
use crate::statics::StaticsModel;
use crate::string::{Section, SectionKind};
use crate::survey::{self, LengthUnit, Station, Survey};
use crate::units::number_text as number;
use crate::units::{self, Dimension, UnitSystem};
use crate::wellbore::{Casing, Wellbore};
use sha2::{Digest, Sha256};
use std::path::Path;

pub(super) type Result<T> = std::result::Result<T, ScenarioError>;

/// Validation context: the file, its text (for line numbers) and its unit system.
pub(super) struct Ctx<'a> {
    file: &'a Path,
    text: &'a str,
    units: UnitSystem,
}

impl Ctx<'_> {
    pub(super) fn err(&self, key: &str, message: impl Into<String>) -> ScenarioError {
        ScenarioError::Invalid {
            location: Location {
                file: self.file.to_path_buf(),
                line: line_of(self.text, key),
                column: None,
            },
            key: key.to_string(),
            message: message.into(),
        }
    }

    /// A quantity in SI, finite.
    pub(super) fn qty(&self, key: &str, q: &Quantity, dim: Dimension) -> Result<f64> {
        let value = match q {
            Quantity::Number(x) => units::number_to_si(*x, dim, self.units),
            Quantity::Text(t) => units::parse_quantity(t, dim, self.units)
                .map_err(|e| self.err(key, e.to_string()))?,
        };
        if value.is_finite() {
            Ok(value)
        } else {
            Err(self.err(key, format!("expected a finite value, found {value}")))
        }
    }

    pub(super) fn positive(
        &self,
        key: &str,
        q: &Quantity,
        dim: Dimension,
        what: &str,
    ) -> Result<f64> {
        let v = self.qty(key, q, dim)?;
        if v > 0.0 {
            Ok(v)
        } else {
            Err(self.err(
                key,
                format!("{what} must be greater than zero, found {}", shown(q)),
            ))
        }
    }

    pub(super) fn non_negative(
        &self,
        key: &str,
        q: &Quantity,
        dim: Dimension,
        what: &str,
    ) -> Result<f64> {
        let v = self.qty(key, q, dim)?;
        if v >= 0.0 {
            Ok(v)
        } else {
            Err(self.err(
                key,
                format!("{what} must not be negative, found {}", shown(q)),
            ))
        }
    }

    /// `v` (SI, already checked finite) within `range`, else an error quoting `q` and the range in `unit`.
    pub(super) fn within(
        &self,
        key: &str,
        v: f64,
        q: &Quantity,
        range: (f64, f64),
        unit: &str,
        what: &str,
    ) -> Result<f64> {
        if v >= range.0 && v <= range.1 {
            Ok(v)
        } else {
            Err(self.err(
                key,
                format!(
                    "{what} must be within {} to {} {unit}, found {}",
                    number(range.0),
                    number(range.1),
                    shown(q)
                ),
            ))
        }
    }

    fn opt_positive(
        &self,
        key: &str,
        q: &Option<Quantity>,
        dim: Dimension,
        what: &str,
        default: f64,
    ) -> Result<f64> {
        q.as_ref()
            .map_or(Ok(default), |q| self.positive(key, q, dim, what))
    }

    /// A bare number checked against `limit`, its default where the key is left out.
    pub(super) fn limited(&self, key: &str, value: Option<f64>, limit: &ValueLimit) -> Result<f64> {
        let v = value.or(limit.default).unwrap_or(f64::NAN);
        limit.check(v).map_err(|m| self.err(key, m))
    }

    /// A quantity (SI, with its unit) checked against `limit`, its default where the key is
    /// left out; the error quotes the value as written.
    pub(super) fn quantity_limited(
        &self,
        key: &str,
        q: &Option<Quantity>,
        dim: Dimension,
        limit: &ValueLimit,
    ) -> Result<f64> {
        let v = self.optional_limited(key, q, dim, limit)?;
        Ok(v.or(limit.default).unwrap_or(f64::NAN))
    }

    /// A quantity (SI) checked against `limit` where the key is given; `None` where it is not.
    pub(super) fn optional_limited(
        &self,
        key: &str,
        q: &Option<Quantity>,
        dim: Dimension,
        limit: &ValueLimit,
    ) -> Result<Option<f64>> {
        q.as_ref()
            .map(|q| {
                let v = self.qty(key, q, dim)?;
                limit
                    .check_shown(v, &shown(q))
                    .map_err(|m| self.err(key, m))
            })
            .transpose()
    }

    /// One of a key's words (`"rock"`, `"force"`; case and surrounding blanks ignored), its
    /// default where the key is left out, else an error listing the words.
    pub(super) fn choice<T: Copy>(
        &self,
        key: &str,
        text: Option<&str>,
        words: &[(&str, T)],
        default: T,
    ) -> Result<T> {
        let Some(text) = text else { return Ok(default) };
        words
            .iter()
            .find(|(w, _)| text.trim().eq_ignore_ascii_case(w))
            .map(|&(_, v)| v)
            .ok_or_else(|| {
                let listed: Vec<String> = words.iter().map(|(w, _)| format!("\"{w}\"")).collect();
                self.err(
                    key,
                    format!("expected {}, found `{text}`", listed.join(" or ")),
                )
            })
    }

    /// A list of a key's words ([`Ctx::choice`] each), `default` where the key is left out.
    fn choices<T: Copy>(
        &self,
        key: &str,
        list: &Option<Vec<String>>,
        words: &[(&str, T)],
        default: &[T],
    ) -> Result<Vec<T>> {
        match list {
            None => Ok(default.to_vec()),
            Some(list) => list
                .iter()
                .map(|s| self.choice(key, Some(s), words, words[0].1))
                .collect(),
        }
    }

    /// A bare number within `range`, `default` where the key is left out.
    pub(super) fn number_in(
        &self,
        key: &str,
        value: Option<f64>,
        default: f64,
        range: (f64, f64),
        what: &str,
    ) -> Result<f64> {
        let v = value.unwrap_or(default);
        if v.is_finite() && v >= range.0 && v <= range.1 {
            Ok(v)
        } else {
            Err(self.err(
                key,
                format!(
                    "{what} must be within {} to {}, found {v}",
                    range.0, range.1
                ),
            ))
        }
    }

    fn range(
        &self,
        key: &str,
        q: &Option<Vec<Quantity>>,
        dim: Dimension,
        default: (f64, f64),
    ) -> Result<(f64, f64)> {
        let Some(values) = q else { return Ok(default) };
        let [lo, hi] = values.as_slice() else {
            return Err(self.err(
                key,
                format!(
                    "expected a two-element range [min, max], found {} values",
                    values.len()
                ),
            ));
        };
        let (lo, hi) = (
            self.non_negative(key, lo, dim, "range bound")?,
            self.non_negative(key, hi, dim, "range bound")?,
        );
        if lo > hi {
            return Err(self.err(key, format!("range minimum {lo} is above its maximum {hi}")));
        }
        Ok((lo, hi))
    }
}

fn shown(q: &Quantity) -> String {
    match q {
        Quantity::Number(x) => number(*x),
        Quantity::Text(t) => format!("`{t}`"),
    }
}

/// Deepest bit and longest section accepted (m): beyond any well drilled (about 15 km), and it
/// bounds the mesh size (a hostile 1e300 m would never finish).
const MAX_MD_M: f64 = 25_000.0;

/// Young's moduli accepted (Pa): from soft composites to tungsten carbide.
const YOUNGS_MODULUS_RANGE_PA: (f64, f64) = (1e9, 1e12);

/// Pipe material densities accepted (kg/m³): from composites to tungsten.
const STEEL_DENSITY_RANGE_KG_PER_M3: (f64, f64) = (1000.0, 25_000.0);

/// The words of an excitation mode.
pub(super) const EXCITATIONS: [(&str, ExcitationMode); 2] = [
    ("external", ExcitationMode::External),
    ("pair", ExcitationMode::Pair),
];

/// The words of a reading of the empirical law's lab velocities (MODEL.md Section 12).
const READINGS: [(&str, EmpiricalReading); 2] = [
    ("as-printed", EmpiricalReading::AsPrinted),
    ("scaled", EmpiricalReading::Scaled),
];

/// Parse and validate scenario text.
pub(super) fn from_text(text: &str, path: &Path) -> Result<Scenario> {
    let raw: ScenarioFile = toml::from_str(text).map_err(|e| syntax_error(e, text, path))?;
    let mut scenario = from_raw(&raw, text, path)?;
    scenario.variants = super::variant::variants_of(&raw, &scenario.name, text, path)?;
    Ok(scenario)
}

/// Validate a parsed file (the base case, or a `[[variant]]` merged into it); its variants
/// are left empty.
pub(super) fn from_raw(raw: &ScenarioFile, text: &str, path: &Path) -> Result<Scenario> {
    let ctx = Ctx {
        file: path,
        text,
        units: raw.units,
    };
    let name = match &raw.name {
        Some(n) if !n.trim().is_empty() && n.chars().all(|c| c.is_alphanumeric() || "-_.".contains(c)) => n.clone(),
        Some(n) => return Err(ctx.err("name", format!("the name names the report folder: use letters, digits, `-`, `_` or `.`, found `{n}`"))),
        None => path.file_stem().map_or("scenario".into(), |s| s.to_string_lossy().into_owned()),
    };
    let survey = survey_of(&ctx, &raw.survey)?;
    let friction = friction_of(&ctx, &raw.friction)?;
    let wellbore = wellbore_of(&ctx, &raw.wellbore, friction.coulomb_mu)?;
    let rotating_friction_factor = match raw.friction.rotating_friction_factor {
        Some(mu) => Some(ctx.limited(
            "friction.rotating_friction_factor",
            Some(mu),
            &FRICTION_FACTOR,
        )?),
        None => None,
    };
    let fluid = Fluid {
        mud_density_kg_per_m3: ctx.non_negative(
            "fluid.mud_density",
            &raw.fluid.mud_density,
            Dimension::Density,
            "mud density",
        )?,
    };
    let (mut sections, rest_index) = sections_of(&ctx, &raw.string, fluid.mud_density_kg_per_m3)?;
    let operation = operation_of(
        &ctx,
        &raw.operation,
        &mut sections,
        rest_index,
        &survey,
        friction.scheme,
    )?;
    let hot = super::hot_table::hot_of(&ctx, &raw.hot, &mut sections)?;
    let dynamics = dynamics_of(&ctx, &raw.dynamics)?;
    let string_length: f64 = sections.iter().map(|s| s.length_m).sum();
    let hot_length: f64 = sections
        .iter()
        .filter(|s| s.kind == SectionKind::Hot)
        .map(|s| s.length_m)
        .sum();
    let optimize = optimize_of(&ctx, &raw.optimize, string_length - hot_length)?;
    let buckling = ctx.choice(
        "buckling",
        raw.buckling.as_deref(),
        &[
            ("check", BucklingMode::Check),
            ("contact", BucklingMode::Contact),
        ],
        BucklingMode::Check,
    )?;
    let statics_model = ctx.choice(
        "statics.model",
        raw.statics.model.as_deref(),
        &StaticsModel::CHOICES,
        StaticsModel::Soft,
    )?;
    let vertical_section_azimuth_rad = match raw.survey.vertical_section_azimuth_deg {
        Some(a) if a.is_finite() => Some(a.to_radians()),
        Some(a) => {
            return Err(ctx.err(
                "survey.vertical_section_azimuth_deg",
                format!("expected degrees, found {a}"),
            ))
        }
        None => None,
    };
    Ok(Scenario {
        name,
        description: raw.description.clone().unwrap_or_default(),
        file: Some(path.to_path_buf()),
        survey_file: raw
            .survey
            .csv
            .as_ref()
            .map(|csv| path.parent().unwrap_or_else(|| Path::new(".")).join(csv)),
        sha256: format!("{:x}", Sha256::digest(text.as_bytes())),
        units: raw.units,
        survey,
        vertical_section_azimuth_rad,
        wellbore,
        sections,
        fluid,
        operation,
        hot,
        friction,
        dynamics,
        time_step_origin: match dynamics.time_step {
            TimeStep::Auto => Origin::Default,
            TimeStep::Fixed(_) => Origin::File {
                location: Location {
                    file: path.to_path_buf(),
                    line: line_of(text, "dynamics.dt"),
                    column: None,
                },
                key: "dynamics.dt",
            },
        },
        optimize,
        buckling,
        statics_model,
        rotating_friction_factor,
        plan: super::plan_table::plan_of(&ctx, &raw.plan)?,
        hydraulics: super::hydraulics_table::hydraulics_of(&ctx, raw, fluid.mud_density_kg_per_m3)?,
        variants: Vec::new(),
    })
}

/// A TOML syntax, unknown-key or type error with its line and column.
fn syntax_error(e: toml::de::Error, text: &str, path: &Path) -> ScenarioError {
    let (line, column) = match e.span() {
        Some(span) => {
            let before = &text[..span.start.min(text.len())];
            let line = before.matches('\n').count() + 1;
            let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
            (Some(line), Some(column))
        }
        None => (None, None),
    };
    let mut message = e.message().trim().to_string();
    if message.starts_with("unknown field") {
        message.push_str(" (check the spelling; see docs/scenario-format.md)");
    }
    if message.contains("untagged enum Quantity") {
        message = "expected a number or a string with a unit, e.g. 80000 or \"80 kN\"".to_string();
    }
    let value_error = [
        "invalid type",
        "expected a number",
        "invalid floating-point",
        "number too large",
        "invalid integer",
    ];
    if let (Some(line), true) = (line, value_error.iter().any(|m| message.starts_with(m))) {
        if let Some(key) = text
            .lines()
            .nth(line - 1)
            .and_then(|l| l.split_once('='))
            .map(|(k, _)| k.trim())
            .filter(|k| !k.is_empty())
        {
            message = format!("key `{key}`: {message}");
        }
    }
    ScenarioError::Syntax {
        location: Location {
            file: path.to_path_buf(),
            line,
            column,
        },
        message,
    }
}

fn survey_of(ctx: &Ctx, table: &file::SurveyTable) -> Result<Survey> {
    let stations = match (&table.csv, &table.stations) {
        (Some(_), Some(_)) => return Err(ctx.err("survey", "give either `csv` or `stations`, not both")),
        (None, None) => return Err(ctx.err("survey", "give the survey as `csv = \"file.csv\"` or inline `stations = [[md, inc_deg, azi_deg], ...]`")),
        (Some(csv), None) => {
            let base = ctx.file.parent().unwrap_or_else(|| Path::new("."));
            let csv_path = base.join(csv);
            let unit = match ctx.units {
                UnitSystem::Si => LengthUnit::Metre,
                UnitSystem::Oilfield => LengthUnit::Foot,
            };
            let stations = survey::read_csv(&csv_path, unit).map_err(|e| ctx.err("survey.csv", e.to_string()))?;
            return Survey::with_source(stations, &csv_path.display().to_string()).map_err(|e| ctx.err("survey.csv", e.to_string()));
        }
        (None, Some(rows)) => rows
            .iter()
            .enumerate()
            .map(|(i, row)| match row.as_slice() {
                [md, inc, azi] => Ok(Station {
                    md_m: units::number_to_si(*md, Dimension::Length, ctx.units),
                    inclination_rad: inc.to_radians(),
                    azimuth_rad: azi.to_radians(),
                }),
                _ => Err(ctx.err("survey.stations", format!("station {} has {} values: expected [md, inclination_deg, azimuth_deg]", i + 1, row.len()))),
            })
            .collect::<Result<Vec<_>>>()?,
    };
    Survey::new(stations).map_err(|e| ctx.err("survey.stations", e.to_string()))
}

fn friction_of(ctx: &Ctx, t: &file::FrictionTable) -> Result<FrictionParams> {
    let scheme = match &t.scheme {
        None => FrictionScheme::DrDahl,
        Some(s) => FrictionScheme::parse(s).ok_or_else(|| {
            ctx.err(
                "friction.scheme",
                format!("expected one of {}, found `{s}`", FrictionScheme::NAMES),
            )
        })?,
    };
    let coulomb_mu = ctx.limited("friction.coulomb_mu", t.coulomb_mu, &COULOMB_MU)?;
    let p = DieterichRuina::PAPER;
    let dieterich_ruina = match &t.dr {
        None => p,
        Some(d) => DieterichRuina {
            mu_star: ctx.number_in(
                "friction.dr.mu_star",
                d.mu_star,
                p.mu_star,
                (0.0, 2.0),
                "μ*",
            )?,
            v_star_mm_s: ctx.number_in(
                "friction.dr.v_star_mm_s",
                d.v_star_mm_s,
                p.v_star_mm_s,
                (1e-9, 1e6),
                "V* (mm/s)",
            )?,
            a: ctx.number_in("friction.dr.a", d.a, p.a, (-10.0, 10.0), "a")?,
            b: ctx.number_in("friction.dr.b", d.b, p.b, (-10.0, 10.0), "b")?,
            c: ctx.number_in("friction.dr.c", d.c, p.c, (0.0, 1e6), "c")?,
            eps_mm_s: ctx.number_in(
                "friction.dr.eps_mm_s",
                d.eps_mm_s,
                p.eps_mm_s,
                (0.0, 1e6),
                "ε (mm/s)",
            )?,
        },
    };
    if dieterich_ruina.c == 0.0 && dieterich_ruina.eps_mm_s == 0.0 {
        return Err(ctx.err(
            "friction.dr.eps_mm_s",
            "with c = 0 the D-R law needs ε > 0 to stay finite at zero velocity",
        ));
    }
    let dahl = match &t.dahl {
        None => Dahl::default(),
        Some(d) => Dahl {
            presliding_distance_m: ctx.limited(
                "friction.dahl.delta0_mm",
                d.delta0_mm,
                &DAHL_DELTA0_MM,
            )? * 1e-3,
            mu0: match d.mu0 {
                None => None,
                Some(m) => {
                    Some(ctx.number_in("friction.dahl.mu0", Some(m), m, (1e-6, 2.0), "μ0")?)
                }
            },
        },
    };
    let (empirical_reading, empirical) = match &t.empirical {
        None => (EmpiricalReading::AsPrinted, Empirical::AS_PRINTED),
        Some(e) => {
            let reading = ctx.choice(
                "friction.empirical.reading",
                e.reading.as_deref(),
                &READINGS,
                EmpiricalReading::AsPrinted,
            )?;
            let base = Empirical::for_reading(reading);
            let k = ctx.number_in("friction.empirical.k", e.k, base.k, (1e-9, 10.0), "k")?;
            let c = ctx.number_in("friction.empirical.c", e.c, base.c, (-10.0, 10.0), "c")?;
            (reading, Empirical { k, c })
        }
    };
    Ok(FrictionParams {
        scheme,
        coulomb_mu,
        dieterich_ruina,
        dahl,
        empirical,
        empirical_reading,
    })
}

fn wellbore_of(ctx: &Ctx, t: &file::WellboreTable, coulomb_mu: f64) -> Result<Wellbore> {
    let open_hole_diameter_m = ctx.positive(
        "wellbore.open_hole_diameter",
        &t.open_hole_diameter,
        Dimension::Diameter,
        "the open-hole diameter",
    )?;
    let mut casings = Vec::new();
    for (i, c) in t.casing.iter().enumerate() {
        let key = |k: &str| format!("wellbore.casing[{i}].{k}");
        let top = match &c.top_md {
            Some(q) => ctx.non_negative(&key("top_md"), q, Dimension::Length, "the casing top")?,
            None => 0.0,
        };
        let shoe = ctx.positive(
            &key("shoe_md"),
            &c.shoe_md,
            Dimension::Length,
            "the shoe depth",
        )?;
        if shoe <= top {
            return Err(ctx.err(
                &key("shoe_md"),
                format!("the shoe ({shoe:.1} m) must be deeper than the casing top ({top:.1} m)"),
            ));
        }
        let id = ctx.positive(&key("id"), &c.id, Dimension::Diameter, "the casing ID")?;
        casings.push(Casing {
            name: c
                .name
                .clone()
                .unwrap_or_else(|| format!("casing {}", i + 1)),
            top_md_m: top,
            shoe_md_m: shoe,
            inner_diameter_m: id,
        });
    }
    Ok(Wellbore {
        casings,
        open_hole_diameter_m,
        friction_factor_cased: ctx.limited(
            "wellbore.friction_factor_cased",
            t.friction_factor_cased.or(Some(coulomb_mu)),
            &FRICTION_FACTOR,
        )?,
        friction_factor_open_hole: ctx.limited(
            "wellbore.friction_factor_open_hole",
            t.friction_factor_open_hole.or(Some(coulomb_mu)),
            &FRICTION_FACTOR,
        )?,
        friction_factor_cased_given: t.friction_factor_cased.is_some(),
        friction_factor_open_hole_given: t.friction_factor_open_hole.is_some(),
    })
}

/// Sections bit first; the index of the `"rest"` section (length still 0) if any.
fn sections_of(
    ctx: &Ctx,
    rows: &[file::SectionTable],
    mud_density: f64,
) -> Result<(Vec<Section>, Option<usize>)> {
    if rows.is_empty() {
        return Err(ctx.err(
            "string",
            "the string has no sections: list them from the bit upward as [[string]] tables",
        ));
    }
    let mut sections = Vec::with_capacity(rows.len());
    let mut rest = None;
    for (i, r) in rows.iter().enumerate() {
        let key = |k: &str| format!("string[{i}].{k}");
        let kind = SectionKind::parse(&r.kind).ok_or_else(|| {
            ctx.err(
                &key("kind"),
                format!("expected one of {}, found `{}`", SectionKind::NAMES, r.kind),
            )
        })?;
        let length_m = match &r.length {
            Quantity::Text(t) if t.trim().eq_ignore_ascii_case("rest") => {
                if i + 1 != rows.len() {
                    return Err(ctx.err(
                        &key("length"),
                        "only the top (last) section may have length \"rest\"",
                    ));
                }
                rest = Some(i);
                0.0
            }
            q => {
                let v = ctx.positive(&key("length"), q, Dimension::Length, "a section length")?;
                ctx.within(
                    &key("length"),
                    v,
                    q,
                    (0.0, MAX_MD_M),
                    "m",
                    "a section length",
                )?
            }
        };
        let od = ctx.positive(&key("od"), &r.od, Dimension::Diameter, "the outer diameter")?;
        let id = match &r.id {
            Some(q) => {
                ctx.non_negative(&key("id"), q, Dimension::Diameter, "the inner diameter")?
            }
            None => 0.0,
        };
        if id >= od {
            return Err(ctx.err(&key("id"), format!("the inner diameter ({:.4} m) must be smaller than the outer diameter ({od:.4} m)", id)));
        }
        let youngs = ctx.opt_positive(
            &key("youngs_modulus"),
            &r.youngs_modulus,
            Dimension::Pressure,
            "Young's modulus",
            Section::DEFAULT_YOUNGS_MODULUS_PA,
        )?;
        if let Some(q) = &r.youngs_modulus {
            ctx.within(
                &key("youngs_modulus"),
                youngs,
                q,
                YOUNGS_MODULUS_RANGE_PA,
                "Pa (steel: 206 GPa)",
                "Young's modulus",
            )?;
        }
        let steel = ctx.opt_positive(
            &key("steel_density"),
            &r.steel_density,
            Dimension::Density,
            "the steel density",
            Section::DEFAULT_STEEL_DENSITY_KG_PER_M3,
        )?;
        if let Some(q) = &r.steel_density {
            ctx.within(
                &key("steel_density"),
                steel,
                q,
                STEEL_DENSITY_RANGE_KG_PER_M3,
                "kg/m³ (steel: 7850)",
                "the steel density",
            )?;
        }
        if mud_density >= steel {
            return Err(ctx.err("fluid.mud_density", format!("mud density {mud_density:.0} kg/m³ is not below the steel density of section {} ({steel:.0} kg/m³): the pipe would float", i + 1)));
        }
        let area = std::f64::consts::PI / 4.0 * (od * od - id * id);
        let linear_mass = ctx.opt_positive(
            &key("linear_mass"),
            &r.linear_mass,
            Dimension::LinearMass,
            "the linear mass",
            steel * area,
        )?;
        let joint = match &r.joint_length {
            Some(q) => Some(ctx.positive(
                &key("joint_length"),
                q,
                Dimension::Length,
                "the joint length",
            )?),
            None if matches!(kind, SectionKind::Dp | SectionKind::Hwdp) => Some(9.144),
            None => None,
        };
        let tool_joint_od_m = match &r.tool_joint_od {
            Some(q) => {
                let tj = ctx.positive(
                    &key("tool_joint_od"),
                    q,
                    Dimension::Diameter,
                    "the tool-joint OD",
                )?;
                if tj < od {
                    return Err(ctx.err(&key("tool_joint_od"), format!("the tool-joint OD ({tj:.4} m) must not be smaller than the body OD ({od:.4} m)")));
                }
                Some(tj)
            }
            None => None,
        };
        sections.push(Section {
            name: r.name.clone().unwrap_or_else(|| r.kind.clone()),
            kind,
            length_m,
            outer_diameter_m: od,
            inner_diameter_m: id,
            linear_mass_kg_per_m: linear_mass,
            youngs_modulus_pa: youngs,
            steel_density_kg_per_m3: steel,
            joint_length_m: joint,
            tool_joint_od_m,
        });
    }
    Ok((sections, rest))
}

fn operation_of(
    ctx: &Ctx,
    t: &file::OperationTable,
    sections: &mut [Section],
    rest: Option<usize>,
    survey: &Survey,
    scheme: FrictionScheme,
) -> Result<Operation> {
    let listed: f64 = sections.iter().map(|s| s.length_m).sum();
    let bit_md_m = match (&t.bit_md, rest) {
        (Some(q), _) => {
            let v = ctx.positive("operation.bit_md", q, Dimension::Length, "the bit depth")?;
            ctx.within(
                "operation.bit_md",
                v,
                q,
                (0.0, MAX_MD_M),
                "m",
                "the bit depth",
            )?
        }
        (None, None) if listed > MAX_MD_M => {
            return Err(ctx.err(
                "string",
                format!(
                    "the sections add up to {} m, beyond the deepest bit accepted ({MAX_MD_M} m)",
                    number(listed)
                ),
            ))
        }
        (None, None) => listed,
        (None, Some(_)) => {
            return Err(ctx.err(
                "operation.bit_md",
                "the top section's length is \"rest\", so give the bit depth `bit_md`",
            ))
        }
    };
    match rest {
        Some(i) => {
            let fill = bit_md_m - listed;
            if fill <= 0.0 {
                return Err(ctx.err("operation.bit_md", format!("bit depth {bit_md_m:.1} m leaves no room for the \"rest\" section: the sections below it already add up to {listed:.1} m")));
            }
            sections[i].length_m = fill;
        }
        None if (listed - bit_md_m).abs() > 0.01 => {
            return Err(ctx.err("operation.bit_md", format!("bit depth {bit_md_m:.2} m differs from the string length {listed:.2} m: fix a section length or set the top section's length to \"rest\"")));
        }
        None => {}
    }
    if bit_md_m > survey.final_md_m() + 1e-6 {
        return Err(ctx.err("operation.bit_md", format!("the string reaches {bit_md_m:.1} m MD but the survey ends at {:.1} m: extend the survey or shorten the string", survey.final_md_m())));
    }
    let rop = ctx.positive(
        "operation.rop",
        &t.rop,
        Dimension::Speed,
        if scheme == FrictionScheme::DrEmpirical {
            "ROP (the sliding velocity; under dr+empirical the vibrating zone's mean force opposes the commanded sliding direction, MODEL.md Section 6 v5, so without a slide the scheme has no direction)"
        } else {
            "ROP (the sliding velocity)"
        },
    )?;
    if rop > 1.0 {
        return Err(ctx.err("operation.rop", format!("ROP {rop:.3} m/s ({:.0} m/h) is not a drilling rate; a bare number is in m/s, so write e.g. \"12 m/h\"", rop * 3600.0)));
    }
    Ok(Operation {
        bit_torque_n_m: ctx.limited(
            "operation.bit_torque_n_m",
            t.bit_torque_n_m,
            &BIT_TORQUE_N_M,
        )?,
        bit_md_m,
        wob_n: ctx.non_negative("operation.wob", &t.wob, Dimension::Force, "WOB")?,
        rop_m_per_s: rop,
        flow_rate_m3_per_s: match &t.flow_rate {
            Some(q) => Some(ctx.non_negative(
                "operation.flow_rate",
                q,
                Dimension::FlowRate,
                "the flow rate",
            )?),
            None => None,
        },
        block_weight_n: match &t.block_weight {
            Some(q) => {
                let key = "operation.block_weight";
                let v = ctx.non_negative(key, q, Dimension::Force, "the block weight")?;
                BLOCK_WEIGHT_N
                    .check_shown(v, &shown(q))
                    .map_err(|m| ctx.err(key, m))?
            }
            None => 0.0,
        },
        string_in_hole_s: match &t.string_in_hole {
            Some(window) => Some(string_window(ctx, window)?),
            None => None,
        },
    })
}

/// `operation.string_in_hole`: two ISO 8601 date-times, the first before the second.
fn string_window(ctx: &Ctx, window: &[String]) -> Result<(f64, f64)> {
    let key = "operation.string_in_hole";
    let times: Vec<Option<f64>> = window
        .iter()
        .map(|t| crate::witsml::parse_iso8601_s(t))
        .collect();
    match times.as_slice() {
        [Some(a), Some(b)] if a < b => Ok((*a, *b)),
        _ => Err(ctx.err(
            key,
            format!(
                "expected [START, END], two ISO 8601 date-times with START before END (e.g. [\"2016-10-05T00:15:00Z\", \"2016-10-06T01:07:00Z\"]), found {window:?}"
            ),
        )),
    }
}

fn dynamics_of(ctx: &Ctx, t: &file::DynamicsTable) -> Result<DynamicsSettings> {
    let time_step = match &t.dt {
        None => TimeStep::Auto,
        Some(Quantity::Text(s)) if s.trim().eq_ignore_ascii_case("auto") => TimeStep::Auto,
        Some(q) => {
            let v = ctx.positive("dynamics.dt", q, Dimension::Time, "the time step")?;
            TimeStep::Fixed(
                TIME_STEP_S
                    .check_shown(v, &shown(q))
                    .map_err(|m| ctx.err("dynamics.dt", format!("{m} (or \"auto\")")))?,
            )
        }
    };
    let duration_s = ctx.quantity_limited(
        "dynamics.duration",
        &t.duration,
        Dimension::Time,
        &DURATION_S,
    )?;
    let averaging_s = ctx.opt_positive(
        "dynamics.averaging",
        &t.averaging,
        Dimension::Time,
        "the averaging window",
        20.0_f64.min(duration_s / 2.0),
    )?;
    let averaging_s = match &t.settle {
        Some(q) => {
            let settle =
                ctx.non_negative("dynamics.settle", q, Dimension::Time, "the settle time")?;
            if settle >= duration_s {
                return Err(ctx.err(
                    "dynamics.settle",
                    format!(
                        "settle time {settle} s must be shorter than the duration {duration_s} s"
                    ),
                ));
            }
            duration_s - settle
        }
        None => averaging_s,
    };
    if averaging_s > duration_s {
        return Err(ctx.err(
            "dynamics.averaging",
            format!("averaging window {averaging_s} s is longer than the duration {duration_s} s"),
        ));
    }
    let reduced = t.reduced.clone().unwrap_or_default();
    Ok(DynamicsSettings {
        element_length_m: ctx.quantity_limited(
            "dynamics.element_length",
            &t.element_length,
            Dimension::Length,
            &ELEMENT_LENGTH_M,
        )?,
        time_step,
        courant: ctx.limited("dynamics.courant", t.courant, &COURANT)?,
        duration_s,
        averaging_s,
        damping_alpha_per_s: ctx.limited(
            "dynamics.damping_alpha",
            t.damping_alpha,
            &DAMPING_ALPHA_PER_S,
        )?,
        bit: ctx.choice(
            "dynamics.bit",
            t.bit.as_deref(),
            &[("rock", BitMode::Rock), ("force", BitMode::Force)],
            BitMode::Rock,
        )?,
        bit_stiffness_n_per_m: ctx.quantity_limited(
            "dynamics.bit_stiffness",
            &t.bit_stiffness,
            Dimension::Stiffness,
            &BIT_STIFFNESS_N_PER_M,
        )?,
        bit_damping_n_s_per_m: ctx.limited(
            "dynamics.bit_damping",
            t.bit_damping,
            &BIT_DAMPING_N_S_PER_M,
        )?,
        reduced_settle_s: ctx.optional_limited(
            "dynamics.reduced.settle",
            &reduced.settle,
            Dimension::Time,
            &SETTLE_S,
        )?,
        reduced_averaging_s: ctx.optional_limited(
            "dynamics.reduced.averaging",
            &reduced.averaging,
            Dimension::Time,
            &AVERAGING_S,
        )?,
    })
}

fn optimize_of(
    ctx: &Ctx,
    t: &file::OptimizeTable,
    max_placement_m: f64,
) -> Result<OptimizeSettings> {
    let amplitude_n = ctx.range(
        "optimize.amplitude",
        &t.amplitude,
        Dimension::Force,
        AMPLITUDE_RANGE_N,
    )?;
    let frequency_hz = ctx.range(
        "optimize.frequency",
        &t.frequency,
        Dimension::Frequency,
        FREQUENCY_RANGE_HZ,
    )?;
    if frequency_hz.0 <= 0.0 {
        return Err(ctx.err(
            "optimize.frequency",
            "the frequency range must start above 0 Hz",
        ));
    }
    let placement_m = ctx.range(
        "optimize.placement",
        &t.placement,
        Dimension::Length,
        (
            PLACEMENT_RANGE_M.0,
            PLACEMENT_RANGE_M.1.min(max_placement_m),
        ),
    )?;
    if placement_m.1 > max_placement_m {
        return Err(ctx.err("optimize.placement", format!("the placement range reaches {:.1} m from the bit, beyond the string ({max_placement_m:.1} m without the tool)", placement_m.1)));
    }
    let u = t.uncertainty.clone().unwrap_or_default();
    let presliding_distance_m = u
        .delta0_mm
        .clone()
        .unwrap_or_else(|| UNCERTAINTY_DELTA0_MM.to_vec());
    if presliding_distance_m.is_empty()
        || presliding_distance_m
            .iter()
            .any(|d| !(d.is_finite() && *d > 0.0))
    {
        return Err(ctx.err(
            "optimize.uncertainty.delta0_mm",
            "expected a non-empty list of positive δ0 values in mm",
        ));
    }
    let excitation = ctx.choices(
        "optimize.uncertainty.excitation",
        &u.excitation,
        &EXCITATIONS,
        &[ExcitationMode::External, ExcitationMode::Pair],
    )?;
    let empirical_reading = ctx.choices(
        "optimize.uncertainty.empirical_reading",
        &u.empirical_reading,
        &READINGS,
        &[EmpiricalReading::AsPrinted, EmpiricalReading::Scaled],
    )?;
    let mut tool_curve = Vec::new();
    for (i, p) in t.tool_curve.iter().flatten().enumerate() {
        let key = |k: &str| format!("optimize.tool_curve[{i}].{k}");
        tool_curve.push(ToolCurvePoint {
            flow_rate_m3_per_s: ctx.positive(
                &key("flow_rate"),
                &p.flow_rate,
                Dimension::FlowRate,
                "the flow rate",
            )?,
            frequency_hz: ctx.positive(
                &key("frequency"),
                &p.frequency,
                Dimension::Frequency,
                "the frequency",
            )?,
            amplitude_n: ctx.positive(
                &key("amplitude"),
                &p.amplitude,
                Dimension::Force,
                "the amplitude",
            )?,
        });
    }
    if tool_curve.len() == 1 {
        return Err(ctx.err(
            "optimize.tool_curve",
            "a tool curve needs at least two points",
        ));
    }
    if tool_curve
        .windows(2)
        .any(|w| w[1].flow_rate_m3_per_s <= w[0].flow_rate_m3_per_s)
    {
        return Err(ctx.err(
            "optimize.tool_curve",
            "tool-curve flow rates must be strictly increasing",
        ));
    }
    let phase_objective = match t.phase.as_deref() {
        None => PhaseObjective::Mean,
        Some(word) => PhaseObjective::parse(word).ok_or_else(|| {
            ctx.err(
                "optimize.phase",
                format!("expected \"mean\" or \"worst\" (the objective over the tools' relative phase, MODEL.md Section 15), found \"{word}\""),
            )
        })?,
    };
    Ok(OptimizeSettings {
        phase_objective,
        amplitude_n,
        frequency_hz,
        placement_m,
        snap: ctx.choice(
            "optimize.snap",
            t.snap.as_deref(),
            &[
                ("element", PlacementSnap::Element),
                ("joint", PlacementSnap::Joint),
            ],
            PlacementSnap::Element,
        )?,
        wob_fluctuation_limit: ctx.limited(
            "optimize.wob_fluctuation_limit",
            t.wob_fluctuation_limit,
            &WOB_FLUCTUATION_LIMIT,
        )?,
        resonance_margin: ctx.limited(
            "optimize.resonance_margin",
            t.resonance_margin,
            &RESONANCE_MARGIN,
        )?,
        resonance_coupling: t
            .resonance_coupling
            .map(|c| ctx.limited("optimize.resonance_coupling", Some(c), &RESONANCE_COUPLING))
            .transpose()?,
        seed: t.seed.unwrap_or(SEED),
        budget: t
            .budget
            .map(|b| OPTIMIZER_BUDGET.check(b))
            .transpose()
            .map_err(|m| ctx.err("optimize.budget", m))?,
        top: RECOMMENDATIONS
            .check(t.top.unwrap_or(DEFAULT_RECOMMENDATIONS))
            .map_err(|m| ctx.err("optimize.top", m))?,
        uncertainty: Uncertainty {
            presliding_distance_m: presliding_distance_m.iter().map(|d| d * 1e-3).collect(),
            excitation,
            empirical_reading,
            recommendations: RECOMMENDATIONS
                .check(u.recommendations.unwrap_or(DEFAULT_RECOMMENDATIONS))
                .map_err(|m| ctx.err("optimize.uncertainty.recommendations", m))?,
        },
        tool_curve,
    })
}
