//! The rig states against time as a band of coloured intervals with a legend (SVG), each
//! state in words.

use super::words::rig_state;
use crate::monitor::{Monitor, RigState};
use crate::time::format_iso8601;

/// Colours of the state band, one per [`RigState::ALL`].
const STATE_COLOURS: [&str; 11] = [
    "#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e", "#1f78b4", "#a6761d", "#e6ab02",
    "#bbbbbb", "#444444", "#ff0000",
];

/// The rig states against time as a band of coloured intervals with a legend (SVG).
pub fn state_band_svg(m: &Monitor) -> String {
    let (w, h, band) = (900.0, 140.0, 40.0);
    let mut intervals: Vec<_> = m.intervals.iter().collect();
    if let Some(open) = m.open_interval() {
        intervals.push(open);
    }
    let (t0, t1) = match (intervals.first(), intervals.last()) {
        (Some(a), Some(b)) if b.end_s > a.start_s => (a.start_s, b.end_s),
        _ => (0.0, 1.0),
    };
    let x = |t: f64| 10.0 + (w - 20.0) * (t - t0) / (t1 - t0);
    let mut svg = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\"><desc>Rig states against time</desc>"
    );
    for s in &intervals {
        let k = RigState::ALL
            .iter()
            .position(|&r| r == s.state)
            .unwrap_or(10);
        let width = (x(s.end_s) - x(s.start_s)).max(0.5);
        svg.push_str(&format!(
            "<rect x=\"{:.2}\" y=\"10\" width=\"{width:.2}\" height=\"{band}\" fill=\"{}\"><title>{} {} to {}</title></rect>",
            x(s.start_s),
            STATE_COLOURS[k],
            rig_state(s.state),
            format_iso8601(s.start_s),
            format_iso8601(s.end_s)
        ));
    }
    svg.push_str(&format!(
        "<text x=\"10\" y=\"64\" font-size=\"11\" font-family=\"sans-serif\">{}</text><text x=\"{}\" y=\"64\" font-size=\"11\" font-family=\"sans-serif\" text-anchor=\"end\">{}</text>",
        format_iso8601(t0),
        w - 10.0,
        format_iso8601(t1)
    ));
    for (k, state) in RigState::ALL.iter().enumerate() {
        let (lx, ly) = (10.0 + (k % 5) as f64 * 178.0, 82.0 + (k / 5) as f64 * 18.0);
        svg.push_str(&format!(
            "<rect x=\"{lx}\" y=\"{ly}\" width=\"12\" height=\"12\" fill=\"{}\"/><text x=\"{}\" y=\"{}\" font-size=\"11\" font-family=\"sans-serif\">{}</text>",
            STATE_COLOURS[k],
            lx + 16.0,
            ly + 10.0,
            rig_state(*state)
        ));
    }
    svg.push_str("</svg>");
    svg
}
