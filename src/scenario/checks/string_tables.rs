//! The string and the operation of a scenario file checked: `[[string]]` sections bit first
//! (the `"rest"` section), `[operation]` (bit depth, WOB, ROP, block weight) and the string's
//! time window in the hole.

use super::*;

/// Sections bit first; the index of the `"rest"` section (length still 0) if any.
pub(super) fn sections_of(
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
        let (section, is_rest) = section_of(ctx, i, r, i + 1 == rows.len(), mud_density)?;
        if is_rest {
            rest = Some(i);
        }
        sections.push(section);
    }
    Ok((sections, rest))
}

/// The key `string[i].k` of section `i`'s value `k`.
fn section_key(i: usize, k: &str) -> String {
    format!("string[{i}].{k}")
}

/// `[[string]]` table `i` (`top`: the last one); whether its length is `"rest"` (then 0).
fn section_of(
    ctx: &Ctx,
    i: usize,
    r: &file::SectionTable,
    top: bool,
    mud_density: f64,
) -> Result<(Section, bool)> {
    let key = |k: &str| section_key(i, k);
    let kind = SectionKind::parse(&r.kind).ok_or_else(|| {
        ctx.err(
            &key("kind"),
            format!("expected one of {}, found `{}`", SectionKind::NAMES, r.kind),
        )
    })?;
    let (length_m, is_rest) = section_length(ctx, i, &r.length, top)?;
    let (od, id) = section_diameters(ctx, i, r)?;
    let (youngs, steel) = section_material(ctx, i, r)?;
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
    let (joint, tool_joint_od_m) = section_joints(ctx, i, r, kind, od)?;
    let section = Section {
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
    };
    Ok((section, is_rest))
}

/// `string[i].length` (m), or `"rest"` (0 and `true`), which only the `top` section may have.
fn section_length(ctx: &Ctx, i: usize, length: &Quantity, top: bool) -> Result<(f64, bool)> {
    let key = section_key(i, "length");
    match length {
        Quantity::Text(t) if t.trim().eq_ignore_ascii_case("rest") => {
            if !top {
                return Err(ctx.err(&key, "only the top (last) section may have length \"rest\""));
            }
            Ok((0.0, true))
        }
        q => {
            let v = ctx.signed(
                Sign::Positive,
                &key,
                q,
                Dimension::Length,
                "a section length",
            )?;
            let v = ctx.within(&key, v, q, (0.0, MAX_MD_M), "m", "a section length")?;
            Ok((v, false))
        }
    }
}

/// `string[i].od` and `.id` (m; no `id`: solid), the inner smaller than the outer.
fn section_diameters(ctx: &Ctx, i: usize, r: &file::SectionTable) -> Result<(f64, f64)> {
    let key = |k: &str| section_key(i, k);
    let od = ctx.signed(
        Sign::Positive,
        &key("od"),
        &r.od,
        Dimension::Diameter,
        "the outer diameter",
    )?;
    let id = match &r.id {
        Some(q) => ctx.signed(
            Sign::NonNegative,
            &key("id"),
            q,
            Dimension::Diameter,
            "the inner diameter",
        )?,
        None => 0.0,
    };
    if id >= od {
        return Err(ctx.err(
            &key("id"),
            format!(
                "the inner diameter ({:.4} m) must be smaller than the outer diameter ({od:.4} m)",
                id
            ),
        ));
    }
    Ok((od, id))
}

/// `string[i].youngs_modulus` (Pa) and `.steel_density` (kg/m³), the defaults unless given,
/// each within its range when given.
fn section_material(ctx: &Ctx, i: usize, r: &file::SectionTable) -> Result<(f64, f64)> {
    let key = |k: &str| section_key(i, k);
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
    Ok((youngs, steel))
}

/// `string[i].joint_length` (m; 9.144 for drill pipe and HWDP unless given) and
/// `.tool_joint_od` (m, not below the body OD `od`), where they apply.
fn section_joints(
    ctx: &Ctx,
    i: usize,
    r: &file::SectionTable,
    kind: SectionKind,
    od: f64,
) -> Result<(Option<f64>, Option<f64>)> {
    let key = |k: &str| section_key(i, k);
    let joint = match &r.joint_length {
        Some(q) => Some(ctx.signed(
            Sign::Positive,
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
            let tj = ctx.signed(
                Sign::Positive,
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
    Ok((joint, tool_joint_od_m))
}

/// `[operation]`: the bit depth (filling the `"rest"` section `rest` of `sections`), WOB,
/// ROP, bit torque, flow rate, block weight and the string's time window.
pub(super) fn operation_of(
    ctx: &Ctx,
    t: &file::OperationTable,
    sections: &mut [Section],
    rest: Option<usize>,
    survey: &Survey,
    scheme: FrictionScheme,
) -> Result<Operation> {
    let bit_md_m = bit_depth_of(ctx, t, sections, rest)?;
    if bit_md_m > survey.final_md_m() + 1e-6 {
        return Err(ctx.err("operation.bit_md", format!("the string reaches {bit_md_m:.1} m MD but the survey ends at {:.1} m: extend the survey or shorten the string", survey.final_md_m())));
    }
    let rop = rop_of(ctx, &t.rop, scheme)?;
    Ok(Operation {
        bit_torque_n_m: ctx.limited(
            "operation.bit_torque_n_m",
            t.bit_torque_n_m,
            &BIT_TORQUE_N_M,
        )?,
        bit_md_m,
        wob_n: ctx.signed(
            Sign::NonNegative,
            "operation.wob",
            &t.wob,
            Dimension::Force,
            "WOB",
        )?,
        rop_m_per_s: rop,
        flow_rate_m3_per_s: ctx.optional_limited(
            "operation.flow_rate",
            &t.flow_rate,
            Dimension::FlowRate,
            &crate::limits::hydraulics::FLOW_RATE_M3_S,
        )?,
        block_weight_n: block_weight_of(ctx, t.block_weight.as_ref())?,
        string_in_hole_s: match &t.string_in_hole {
            Some(window) => Some(string_window(ctx, window)?),
            None => None,
        },
    })
}

/// `operation.bit_md` (m; the sections' sum unless given, required with a `"rest"` section):
/// fills the `"rest"` section `rest` up to it, else it must match the string length.
fn bit_depth_of(
    ctx: &Ctx,
    t: &file::OperationTable,
    sections: &mut [Section],
    rest: Option<usize>,
) -> Result<f64> {
    let listed: f64 = sections.iter().map(|s| s.length_m).sum();
    let bit_md_m = match (&t.bit_md, rest) {
        (Some(q), _) => {
            let v = ctx.signed(
                Sign::Positive,
                "operation.bit_md",
                q,
                Dimension::Length,
                "the bit depth",
            )?;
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
    Ok(bit_md_m)
}

/// `operation.rop` (m/s): positive (the sliding direction under `scheme`) and at most 1 m/s.
fn rop_of(ctx: &Ctx, q: &Quantity, scheme: FrictionScheme) -> Result<f64> {
    let rop = ctx.signed(Sign::Positive,
        "operation.rop",
        q,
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
    Ok(rop)
}

/// `operation.block_weight` (N, 0 unless given), within its limit.
fn block_weight_of(ctx: &Ctx, q: Option<&Quantity>) -> Result<f64> {
    match q {
        Some(q) => {
            let key = "operation.block_weight";
            let v = ctx.signed(
                Sign::NonNegative,
                key,
                q,
                Dimension::Force,
                "the block weight",
            )?;
            BLOCK_WEIGHT_N
                .check_shown(v, &shown(q))
                .map_err(|m| ctx.err(key, m))
        }
        None => Ok(0.0),
    }
}

/// `operation.string_in_hole`: two ISO 8601 date-times, the first before the second.
pub(super) fn string_window(ctx: &Ctx, window: &[String]) -> Result<(f64, f64)> {
    let key = "operation.string_in_hole";
    let times: Vec<Option<f64>> = window
        .iter()
        .map(|t| crate::time::parse_iso8601_s(t))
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
