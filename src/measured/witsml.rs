//! A WITSML log as measured hook-load data: the curves hotadvisor uses (hook load, bit
//! depth, flow in, surface rotary speed, in-slips status) in SI, and for a time log its trip
//! segmentation ([`super::trips`]). The adapter sits with the measured logs, over the WITSML
//! reader ([`crate::witsml`]), which knows nothing of them.
//!
//! Curves, first found wins: hook load `HKLD`, `HKLA`, `HKL`; bit depth `BITDEP`, `DBTM`,
//! else `Depth` (on the Volve store `Depth` is the bit depth in TripTime and CementData, and
//! the hole depth in GwdTime, which has `BITDEP`); flow `FLOWIN`, `TFLO`; rotary speed
//! `SURF_RPM`, `RPM`; slips `INSLIPS_STATUS`. A depth-indexed log's index is the bit depth.

use super::trips::{empty_hook_reading_n, segment_trips, Segmentation, TripChannels, TripOptions};
use super::{LogFormat, MeasuredLog, MeasuredPoint};
use crate::witsml::uom::UomQuantity;
use crate::witsml::{IndexKind, WitsmlError, WitsmlLog};

/// Hook-load curve names, in order of preference.
pub const HOOK_LOAD_CURVES: [&str; 3] = ["HKLD", "HKLA", "HKL"];
/// Bit-depth curve names, in order of preference.
pub const BIT_DEPTH_CURVES: [&str; 3] = ["BITDEP", "DBTM", "Depth"];

/// A time log cut into trips.
#[derive(Debug, Clone)]
pub struct TripLog {
    /// The files, comma separated.
    pub source: String,
    /// The log's name (e.g. "GwdTime").
    pub name: String,
    /// (role, mnemonic) of the curves used.
    pub curves: Vec<(&'static str, String)>,
    /// The log's empty-hook reading (N), used as the block weight of the in-slips test.
    pub empty_hook_n: f64,
    /// The trips.
    pub segmentation: Segmentation,
    /// Per row: "file:line".
    row_lines: Vec<u64>,
    /// Rows repeated at part boundaries, dropped when the parts were joined.
    pub repeated_rows_dropped: usize,
    /// The log's warnings ([`WitsmlLog::warnings`]).
    pub warnings: Vec<String>,
}

impl TripLog {
    /// The kept samples of `segments` (1-based numbers; all when empty) as a measured log
    /// against bit depth, in time order.
    pub fn measured_log(&self, segments: &[usize]) -> MeasuredLog {
        let mut points: Vec<MeasuredPoint> = self
            .segmentation
            .segments
            .iter()
            .filter(|s| segments.is_empty() || segments.contains(&s.span.number))
            .flat_map(|s| s.samples.iter())
            .map(|s| MeasuredPoint {
                md_m: Some(s.bit_md_m),
                time_s: Some(s.time_s),
                hook_load_n: s.hook_load_n,
                line: self.row_lines[s.row],
            })
            .collect();
        points.sort_by(|a, b| a.time_s.unwrap_or(0.0).total_cmp(&b.time_s.unwrap_or(0.0)));
        MeasuredLog {
            source: self.source.clone(),
            format: LogFormat::Witsml,
            points,
            skipped_rows: self.segmentation.rows
                - self
                    .segmentation
                    .segments
                    .iter()
                    .map(|s| s.samples.len())
                    .sum::<usize>(),
            warnings: self.warnings.clone(),
        }
    }
}

fn missing(log: &WitsmlLog, what: &str, names: &[&str]) -> WitsmlError {
    WitsmlError::File {
        file: log.files.join(", "),
        message: format!(
            "log `{}` has no {what} curve ({}); found: {}",
            log.name,
            names.join(", "),
            log.mnemonics()
        ),
    }
}

/// The hook load (N) of every row; an error if the log has no hook-load curve.
pub fn hook_load_curve(log: &WitsmlLog) -> Result<(String, Vec<f64>), WitsmlError> {
    log.curve_si(&HOOK_LOAD_CURVES, UomQuantity::Force)?
        .ok_or_else(|| missing(log, "hook-load", &HOOK_LOAD_CURVES))
}

/// Cuts a time log into trips (see the module documentation); the in-slips test uses the
/// log's own empty-hook reading. `options` gives the thresholds (its block weight is
/// replaced by the empty-hook reading).
pub fn trip_log(log: &WitsmlLog, options: TripOptions) -> Result<TripLog, WitsmlError> {
    let file = log.files.join(", ");
    if log.index_kind != IndexKind::Time {
        return Err(WitsmlError::File {
            file,
            message: format!("log `{}` is indexed by depth; trips are cut from a time log (indexType `date time`)", log.name),
        });
    }
    let (hook_name, hook) = hook_load_curve(log)?;
    let (depth_name, depth) = log
        .curve_si(&BIT_DEPTH_CURVES, UomQuantity::Length)?
        .ok_or_else(|| missing(log, "bit-depth", &BIT_DEPTH_CURVES))?;
    for (role, name, values) in [
        ("hook-load", &hook_name, &hook),
        ("bit-depth", &depth_name, &depth),
    ] {
        if !values.iter().any(|v| v.is_finite()) {
            return Err(WitsmlError::File {
                file,
                message: format!(
                    "log `{}`: its {role} curve {name} has no reading on any of its {} rows (every value null, empty or NaN); curves with readings: {}",
                    log.name,
                    values.len(),
                    log.curves
                        .iter()
                        .filter(|c| c.values.iter().any(|v| v.is_finite()))
                        .map(|c| c.mnemonic.as_str())
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            });
        }
    }
    let flow = log.curve_si(&["FLOWIN", "TFLO"], UomQuantity::FlowRate)?;
    let rotary = log.curve_si(&["SURF_RPM", "RPM"], UomQuantity::Frequency)?;
    let slips = log.curve("INSLIPS_STATUS").map(|c| c.values.clone());
    let empty_hook_n = empty_hook_reading_n(&hook).ok_or_else(|| WitsmlError::File {
        file: file.clone(),
        message: format!(
            "log `{}`: no hook-load reading in curve {hook_name}",
            log.name
        ),
    })?;
    let mut curves = vec![("hook load", hook_name), ("bit depth", depth_name)];
    if let Some((name, _)) = &flow {
        curves.push(("flow in", name.clone()));
    }
    if let Some((name, _)) = &rotary {
        curves.push(("rotary speed", name.clone()));
    }
    if slips.is_some() {
        curves.push(("in slips", "INSLIPS_STATUS".into()));
    }
    let channels = TripChannels {
        time_s: &log.index,
        bit_md_m: &depth,
        hook_load_n: &hook,
        flow_m3_per_s: flow.as_ref().map(|f| f.1.as_slice()),
        rotary_rev_per_s: rotary.as_ref().map(|r| r.1.as_slice()),
        in_slips: slips.as_deref(),
    };
    let segmentation = segment_trips(
        &channels,
        &TripOptions {
            block_weight_n: empty_hook_n,
            ..options
        },
    );
    Ok(TripLog {
        source: file,
        name: log.name.clone(),
        curves,
        empty_hook_n,
        segmentation,
        row_lines: log.row_origin.iter().map(|&(_, l)| u64::from(l)).collect(),
        repeated_rows_dropped: log.repeated_rows_dropped,
        warnings: log.warnings.clone(),
    })
}

/// A WITSML log as a measured log: a depth log's (bit depth, hook load) rows, or a time log's
/// trip samples (see [`trip_log`], default thresholds).
pub fn measured_log(log: &WitsmlLog) -> Result<MeasuredLog, WitsmlError> {
    match log.index_kind {
        IndexKind::Time => {
            Ok(trip_log(log, TripOptions::with_block_weight(0.0))?.measured_log(&[]))
        }
        IndexKind::Depth => {
            let (_, hook) = hook_load_curve(log)?;
            let points: Vec<MeasuredPoint> = log
                .index
                .iter()
                .zip(&hook)
                .zip(&log.row_origin)
                .filter(|((d, h), _)| d.is_finite() && h.is_finite() && **h > 0.0)
                .map(|((d, h), (_, line))| MeasuredPoint {
                    md_m: Some(*d),
                    time_s: None,
                    hook_load_n: *h,
                    line: u64::from(*line),
                })
                .collect();
            Ok(MeasuredLog {
                source: log.files.join(", "),
                format: LogFormat::Witsml,
                skipped_rows: log.index.len() - points.len(),
                points,
                warnings: log.warnings.clone(),
            })
        }
    }
}
