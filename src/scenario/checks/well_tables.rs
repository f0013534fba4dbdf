//! The well's tables of a scenario file checked into physics types: `[survey]` (inline or a
//! CSV), `[friction]` (the laws and their lab fits) and `[wellbore]` (hole, casings, field
//! friction factors).

use super::*;

pub(super) fn survey_of(ctx: &Ctx, table: &file::SurveyTable) -> Result<Survey> {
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

pub(super) fn friction_of(ctx: &Ctx, t: &file::FrictionTable) -> Result<FrictionParams> {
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

pub(super) fn wellbore_of(ctx: &Ctx, t: &file::WellboreTable, coulomb_mu: f64) -> Result<Wellbore> {
    let open_hole_diameter_m = ctx.signed(
        Sign::Positive,
        "wellbore.open_hole_diameter",
        &t.open_hole_diameter,
        Dimension::Diameter,
        "the open-hole diameter",
    )?;
    let mut casings = Vec::new();
    for (i, c) in t.casing.iter().enumerate() {
        let key = |k: &str| format!("wellbore.casing[{i}].{k}");
        let top = match &c.top_md {
            Some(q) => ctx.signed(
                Sign::NonNegative,
                &key("top_md"),
                q,
                Dimension::Length,
                "the casing top",
            )?,
            None => 0.0,
        };
        let shoe = ctx.signed(
            Sign::Positive,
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
        let id = ctx.signed(
            Sign::Positive,
            &key("id"),
            &c.id,
            Dimension::Diameter,
            "the casing ID",
        )?;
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
