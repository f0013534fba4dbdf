//! `--tortuosity AMP[,PERIOD][,from=MD][,to=MD][,phase=DEG][,azimuth=DEG]` or
//! `--tortuosity off` on `static`, `simulate`, `optimize`, `plan` and `bench` (MODEL.md 2.1 v6): the
//! tortuosity added to the scenario's survey as given, replacing `[survey.tortuosity]`.

use super::common::usage;
use anyhow::Result;
use clap::Args;
use hotadvisor::scenario::{Scenario, TortuosityRequest};
use hotadvisor::units::{parse_quantity, Dimension, UnitSystem};

const FLAG: &str = "--tortuosity";

/// `--tortuosity`: replaces the scenario's `[survey.tortuosity]`.
#[derive(Debug, Clone, Args)]
pub struct TortuosityFlag {
    /// Tortuosity (MODEL.md 2.1): amplitude in degrees, then optionally the period and
    /// named parts, e.g. `0.5deg,100m` or `3deg,200m,from=2880m,phase=90`; `off` for none.
    /// What is not given takes MODEL.md 2.1's default (azimuth amplitude = amplitude, period
    /// 30 m, from the kick-off of a plan or the last station of a survey file, to the last
    /// station, phase 0) [default: the scenario's `[survey.tortuosity]`, else off].
    #[arg(long, value_name = "AMP[,PERIOD]|off", allow_hyphen_values = true)]
    pub tortuosity: Option<String>,
}

impl TortuosityFlag {
    /// Apply to a scenario, after the flags that change its element length.
    pub fn apply(&self, scenario: &mut Scenario) -> Result<()> {
        let Some(text) = &self.tortuosity else {
            return Ok(());
        };
        let tortuosity = if text.trim().eq_ignore_ascii_case("off") {
            None
        } else {
            let request = parse(text)?;
            let t = request
                .resolve(
                    &scenario.survey_as_given,
                    scenario.survey_is_measured(),
                    scenario.dynamics.element_length_m,
                )
                .map_err(|f| usage(FLAG, format!("`{}`: {}", text.trim(), f.message)))?;
            Some(t)
        };
        *scenario = scenario
            .with_tortuosity(tortuosity)
            .map_err(|m| usage(FLAG, m))?;
        Ok(())
    }
}

/// The request written in the flag's value.
fn parse(text: &str) -> Result<TortuosityRequest> {
    let mut parts = text.split(',').map(str::trim);
    let amplitude = parts.next().unwrap_or_default();
    let mut request = TortuosityRequest {
        amplitude_deg: degrees(amplitude)?,
        ..TortuosityRequest::default()
    };
    for (i, part) in parts.enumerate() {
        match part.split_once('=') {
            None if i == 0 => request.period_m = Some(length(part)?),
            Some(("from", v)) => request.from_md_m = Some(length(v)?),
            Some(("to", v)) => request.to_md_m = Some(length(v)?),
            Some(("phase", v)) => request.phase_deg = Some(degrees(v)?),
            Some(("azimuth", v)) => request.azimuth_amplitude_deg = Some(degrees(v)?),
            _ => return Err(usage(FLAG, format!("expected AMP[,PERIOD][,from=MD][,to=MD][,phase=DEG][,azimuth=DEG] or off, found `{}` in `{}`", part, text.trim()))),
        }
    }
    Ok(request)
}

/// An angle in degrees: `0.5`, `0.5deg` or `0.5°`.
fn degrees(text: &str) -> Result<f64> {
    let t = text.trim();
    let number = t
        .strip_suffix("deg")
        .or_else(|| t.strip_suffix('°'))
        .unwrap_or(t)
        .trim();
    number.parse::<f64>().map_err(|_| {
        usage(
            FLAG,
            format!("expected an angle in degrees such as 0.5deg, found `{t}`"),
        )
    })
}

/// A length: `100`, `100m` or `330ft` (m).
fn length(text: &str) -> Result<f64> {
    parse_quantity(text, Dimension::Length, UnitSystem::Si).map_err(|e| usage(FLAG, e))
}
