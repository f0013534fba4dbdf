//! Every threshold of the well monitor (MODEL.md Section 16), each an input with its default
//! here, once: the command line's flags and `--help` read these defaults.

/// The thresholds of rig states, readings, alarms and the plan update (SI).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct MonitorOptions {
    /// Width of the centred window the state flags are evaluated on (s); default 30 s
    /// (three samples of a 15 s log).
    pub window_s: f64,
    /// A hook load below block weight + this is in slips (N); default 50 kN.
    pub slips_margin_n: f64,
    /// Hole depth − bit depth below this is on bottom (m); default 0.2 m.
    pub on_bottom_m: f64,
    /// A bit depth deeper than the hole depth by more than this is implausible and dropped
    /// (m, MODEL.md 16.1); default 2 m (a hole-depth curve updated a little late).
    pub hole_depth_tolerance_m: f64,
    /// A bit-depth rate beyond this is moving (m/s); default 0.01 m/s.
    pub moving_m_per_s: f64,
    /// A window-mean |RPM| above this is rotating (rev/s); default 10 rpm.
    pub rotating_rev_per_s: f64,
    /// A flow above this is pumping (m³/s); default 50 L/min.
    pub pumping_flow_m3_per_s: f64,
    /// Or a standpipe pressure above this (Pa); default 100 kPa.
    pub pumping_spp_pa: f64,
    /// The least length of a pick-up or slack-off dropped at its start (m); default 1.5 m.
    pub min_breakover_m: f64,
    /// Fewest samples of a reading; default 3.
    pub min_samples: usize,
    /// A rotating-off-bottom hook load is steady when its 10–90 % spread is within this (N);
    /// default 25 kN.
    pub steady_hook_load_n: f64,
    /// And the torque when its spread is within this fraction of its median; default 0.15.
    pub steady_torque_fraction: f64,
    /// Half-width of the alarm band around the planned friction factor; default 0.1.
    pub band_half_width: f64,
    /// A free-rotating weight off the model by more than this raises an alarm (N); default
    /// 50 kN.
    pub free_rotating_tolerance_n: f64,
    /// Readings the smoothed trend averages over (the latest in the window); default 5.
    pub smoothing_readings: usize,
    /// Half-width of the trend's depth window in stands of `stand_length_m` (MODEL.md 16.1):
    /// the smoothed factor at a reading uses only the readings within this many stands of
    /// its bit depth; default 3 (84 m).
    pub trend_window_stands: f64,
    /// A smoothed factor rising more than this over `trend_readings` readings raises an
    /// alarm; default 0.05.
    pub trend_rise: f64,
    /// Readings the rise is measured over; default 5.
    pub trend_readings: usize,
    /// Length of a stand (m): the plan is updated at most once per stand, and the HOT's
    /// drag reduction of the slide check is run at most once per stand; default 28 m.
    pub stand_length_m: f64,
    /// The HOT check of a slide reading is made only where the model's drag reduction is at
    /// least this (below it the models with and without the tool cannot be told apart);
    /// default 0.05.
    pub hot_check_min_drag_reduction: f64,
}

impl Default for MonitorOptions {
    fn default() -> Self {
        MonitorOptions {
            window_s: 30.0,
            slips_margin_n: 50e3,
            on_bottom_m: 0.2,
            hole_depth_tolerance_m: 2.0,
            moving_m_per_s: 0.01,
            rotating_rev_per_s: 10.0 / 60.0,
            pumping_flow_m3_per_s: 50e-3 / 60.0,
            pumping_spp_pa: 100e3,
            min_breakover_m: 1.5,
            min_samples: 3,
            steady_hook_load_n: 25e3,
            steady_torque_fraction: 0.15,
            band_half_width: 0.1,
            free_rotating_tolerance_n: 50e3,
            smoothing_readings: 5,
            trend_window_stands: 3.0,
            trend_rise: 0.05,
            trend_readings: 5,
            stand_length_m: 28.0,
            hot_check_min_drag_reduction: 0.05,
        }
    }
}
