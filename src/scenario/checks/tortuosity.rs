//! `[survey.tortuosity]` checked (MODEL.md 2.1 v6): the table's lengths in SI, then the one
//! set of defaults and checks ([`TortuosityRequest::resolve`]), each fault naming the
//! file, line and key.

use super::*;
use crate::scenario::TortuosityRequest;
use crate::survey::Tortuosity;

/// The scenario's tortuosity, `None` without a `[survey.tortuosity]` table (off by default).
pub(super) fn tortuosity_of(
    ctx: &Ctx,
    table: Option<&file::TortuosityTable>,
    survey: &Survey,
    measured: bool,
    element_length_m: f64,
) -> Result<Option<Tortuosity>> {
    let Some(t) = table else {
        return Ok(None);
    };
    let length = |key: &str, q: &Option<Quantity>| {
        q.as_ref()
            .map(|q| ctx.qty(key, q, Dimension::Length))
            .transpose()
    };
    let request = TortuosityRequest {
        amplitude_deg: t.amplitude_deg,
        azimuth_amplitude_deg: t.azimuth_amplitude_deg,
        period_m: length("survey.tortuosity.period", &t.period)?,
        from_md_m: length("survey.tortuosity.from", &t.from)?,
        to_md_m: length("survey.tortuosity.to", &t.to)?,
        phase_deg: t.phase_deg,
    };
    request
        .resolve(survey, measured, element_length_m)
        .map(Some)
        .map_err(|f| ctx.err(&format!("survey.tortuosity.{}", f.field), f.message))
}
