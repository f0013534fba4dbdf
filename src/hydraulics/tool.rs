//! The HOT as a catalogue entry, MODEL.md Section 14 "The tool". **Decision** (an orifice-like
//! valve driven by a positive-displacement power section):
//!
//! ```text
//! ΔPhot(Q, ρ) = ΔPref·(ρ/ρref)·(Q/Qref)²
//! f(Q)        = fref·Q/Qref
//! Fa(Q, ρ)    = Apo·ζ·ΔPhot(Q, ρ)
//! ```
//!
//! or a measured curve (Q against ΔP, f and Fa) interpolated linearly and never extrapolated;
//! the curve's ΔP and Fa scale with ρ/ρcurve (the same orifice reasoning), its f does not.

/// The default ζ: the pulse's half-range over the mean drop (MODEL.md Section 14).
pub const DEFAULT_PULSE_RATIO: f64 = 0.5;

/// The tool sheet's reference point and the shock tool's pump-open area.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ToolReference {
    /// Reference flow rate Qref (m³/s).
    pub flow_rate_m3_s: f64,
    /// Reference mud density ρref (kg/m³).
    pub density_kg_m3: f64,
    /// Pressure drop at the reference point ΔPref (Pa).
    pub pressure_drop_pa: f64,
    /// Frequency at the reference point fref (Hz).
    pub frequency_hz: f64,
    /// The shock tool's pump-open area Apo (m²).
    pub pump_open_area_m2: f64,
    /// ζ, the pulse's half-range over the mean drop.
    pub pulse_ratio: f64,
}

/// One row of a measured tool curve.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ToolCurveRow {
    /// Flow rate (m³/s).
    pub flow_rate_m3_s: f64,
    /// Mean pressure drop (Pa).
    pub pressure_drop_pa: f64,
    /// Frequency (Hz).
    pub frequency_hz: f64,
    /// Force amplitude (N).
    pub amplitude_n: f64,
}

/// How the tool's drop, frequency and force follow the flow.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ToolModel {
    /// Scaled from a reference point.
    Reference(ToolReference),
    /// A measured curve at mud density `density_kg_m3`, rows rising in flow rate (at least 2).
    Curve {
        /// The curve's mud density (kg/m³).
        density_kg_m3: f64,
        /// The rows, by rising flow rate.
        rows: Vec<ToolCurveRow>,
    },
}

/// One tool of the catalogue.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct HotTool {
    /// The tool's name in reports.
    pub name: String,
    /// Its drop, frequency and force against the flow.
    pub model: ToolModel,
    /// Its allowed flow range (m³/s); within the curve's span for a curve.
    pub flow_range_m3_s: (f64, f64),
}

/// What a tool delivers at one flow rate.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ToolOperatingPoint {
    /// The tool's name.
    pub name: String,
    /// Valve frequency f (Hz).
    #[serde(rename = "frequency_Hz")]
    pub frequency_hz: f64,
    /// Axial force amplitude Fa (N).
    #[serde(rename = "amplitude_N")]
    pub amplitude_n: f64,
    /// Mean pressure drop ΔPhot (Pa).
    #[serde(rename = "pressure_drop_Pa")]
    pub pressure_drop_pa: f64,
}

/// A flow at which a tool curve has no value.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("the flow rate {flow_rate_m3_s:.6} m³/s is outside the measured curve of tool `{tool}` ({low:.6} to {high:.6} m³/s): a tool curve is never extrapolated")]
pub struct ToolError {
    /// The tool.
    pub tool: String,
    /// The flow asked for (m³/s).
    pub flow_rate_m3_s: f64,
    /// The curve's first flow (m³/s).
    pub low: f64,
    /// The curve's last flow (m³/s).
    pub high: f64,
}

impl HotTool {
    /// The tool's drop, frequency and force at `flow_rate_m3_s` of density `density_kg_m3`.
    pub fn at(
        &self,
        density_kg_m3: f64,
        flow_rate_m3_s: f64,
    ) -> Result<ToolOperatingPoint, ToolError> {
        let (frequency_hz, amplitude_n, pressure_drop_pa) = match &self.model {
            ToolModel::Reference(r) => {
                let ratio = flow_rate_m3_s / r.flow_rate_m3_s;
                let drop = r.pressure_drop_pa * (density_kg_m3 / r.density_kg_m3) * ratio * ratio;
                (
                    r.frequency_hz * ratio,
                    r.pump_open_area_m2 * r.pulse_ratio * drop,
                    drop,
                )
            }
            ToolModel::Curve {
                density_kg_m3: curve_density,
                rows,
            } => {
                let row = interpolate(rows, flow_rate_m3_s).ok_or_else(|| ToolError {
                    tool: self.name.clone(),
                    flow_rate_m3_s,
                    low: rows.first().map_or(f64::NAN, |r| r.flow_rate_m3_s),
                    high: rows.last().map_or(f64::NAN, |r| r.flow_rate_m3_s),
                })?;
                let scale = density_kg_m3 / curve_density;
                (
                    row.frequency_hz,
                    row.amplitude_n * scale,
                    row.pressure_drop_pa * scale,
                )
            }
        };
        Ok(ToolOperatingPoint {
            name: self.name.clone(),
            frequency_hz,
            amplitude_n,
            pressure_drop_pa,
        })
    }
}

/// The row at `q` interpolated linearly between the rows around it; `None` outside the rows.
fn interpolate(rows: &[ToolCurveRow], q: f64) -> Option<ToolCurveRow> {
    let upper = rows.iter().position(|r| r.flow_rate_m3_s >= q)?;
    let hi = rows[upper];
    if upper == 0 {
        return (hi.flow_rate_m3_s == q).then_some(hi);
    }
    let lo = rows[upper - 1];
    let t = (q - lo.flow_rate_m3_s) / (hi.flow_rate_m3_s - lo.flow_rate_m3_s);
    let lerp = |a: f64, b: f64| a + t * (b - a);
    Some(ToolCurveRow {
        flow_rate_m3_s: q,
        pressure_drop_pa: lerp(lo.pressure_drop_pa, hi.pressure_drop_pa),
        frequency_hz: lerp(lo.frequency_hz, hi.frequency_hz),
        amplitude_n: lerp(lo.amplitude_n, hi.amplitude_n),
    })
}
