//! The friction factor of a reading (MODEL.md Section 16): the factor for which the model's
//! hook load (pick-up, slack-off; Section 4) or off-bottom torque (Section 4.1) at the
//! reading's bit depth equals the reading, by a bracketed one-dimensional root on [0, 1]. The
//! factor varied is the open-hole one with the cased factor held, or the cased one while the
//! bit is inside casing (then every element is cased). None, with the reason, when no factor
//! in [0, 1] explains the reading. The expected band is the model at the planned factor ±
//! `band_half_width`.

use super::no_factor::NoFactor;
use super::options::MonitorOptions;
use super::pumps_on::{pumps_on_correction, PumpsOnCorrection};
use super::readings::{Operation, RawReading, SlideDrag};
use super::words::Recorded;
use crate::scenario::Scenario;
use crate::statics::{solve, surface_torque_n_m, TripMode};
use crate::string::Mesh;

/// A reading with the model applied.
#[derive(Debug, Clone, PartialEq)]
pub struct Reading {
    /// The measured reading.
    pub raw: RawReading,
    /// The friction factor that explains it, if one in [0, 1] does.
    pub friction_factor: Option<f64>,
    /// Why there is none.
    pub no_factor: Option<NoFactor>,
    /// Why there is none, as recorded (SI first: [`NoFactor::describe`] with [`Recorded`]).
    pub reason: Option<String>,
    /// The model at the planned factors (N or N·m), where the string can be built.
    pub model: Option<f64>,
    /// Lowest value of the expected band (N or N·m).
    pub expected_low: Option<f64>,
    /// Highest value of the expected band (N or N·m).
    pub expected_high: Option<f64>,
    /// Buoyed weight of the string at the reading's depth (N), where it can be built.
    pub buoyed_weight_n: Option<f64>,
    /// A slide reading's drag against the model with and without the HOT (set by the
    /// engine, [`super::hot_check`]); `None` for the other operations.
    pub slide_drag: Option<SlideDrag>,
    /// The hydraulic forces added to a pumps-on hook load before its factor is found
    /// (MODEL.md 16.1, [`super::pumps_on`]); `None` pumps off, for torque and slides, or
    /// where it cannot be made (then `pumps_on_note` says why).
    pub pumps_on_correction: Option<PumpsOnCorrection>,
    /// Why a pumps-on hook load was not corrected.
    pub pumps_on_note: Option<String>,
}

/// The string at one bit depth with what the model needs.
pub struct ModelAt<'a> {
    scenario: &'a Scenario,
    mesh: Mesh,
    cased: Vec<bool>,
    bit_in_casing: bool,
    radius_m: Vec<f64>,
}

impl<'a> ModelAt<'a> {
    /// The string of `scenario` with the bit at `bit_md_m`, `None` when it cannot be built.
    pub fn new(scenario: &'a Scenario, bit_md_m: f64) -> Option<Self> {
        let mesh = scenario.mesh_at_bit_depth(bit_md_m)?;
        let cased: Vec<bool> = (0..mesh.elements())
            .map(|e| scenario.wellbore.is_cased_at(mesh.element_mid_md_m(e)))
            .collect();
        let radius_m = mesh
            .element_section
            .iter()
            .map(|&s| mesh.sections[s].contact_radius_m())
            .collect();
        Some(ModelAt {
            bit_in_casing: scenario.wellbore.is_cased_at(bit_md_m),
            scenario,
            mesh,
            cased,
            radius_m,
        })
    }

    /// The string's axial compliance ΣL/(EA) (m/N).
    pub fn compliance_m_per_n(&self) -> f64 {
        self.mesh
            .element_stiffness_n_per_m
            .iter()
            .map(|k| 1.0 / k)
            .sum()
    }

    /// The planned factor of the elements the reading's factor varies: the field factor
    /// (`Scenario::field_factor`, resolved with the scheme) of the cased interval while the
    /// bit is in casing, else of the open hole; the rotating factor for off-bottom torque
    /// where the scenario gives one.
    pub fn planned_factor(&self, operation: Operation) -> f64 {
        match (operation, self.scenario.rotating_friction_factor) {
            (Operation::OffBottomTorque, Some(mu)) => mu,
            _ => self.scenario.field_factor(self.bit_in_casing).mu,
        }
    }

    /// Per element: `varied` where the factor varies, the held cased factor elsewhere.
    fn mu(&self, operation: Operation, varied: f64) -> Vec<f64> {
        let held = match (operation, self.scenario.rotating_friction_factor) {
            (Operation::OffBottomTorque, Some(mu)) => mu,
            _ => self.scenario.field_factor(true).mu,
        };
        self.cased
            .iter()
            .map(|&c| {
                if c && !self.bit_in_casing {
                    held
                } else {
                    varied
                }
            })
            .collect()
    }

    /// The model's value of `operation` with the varied factor `mu` (N or N·m): the hook
    /// load (block weight included) or the off-bottom surface torque.
    pub fn value(&self, operation: Operation, mu: f64, wob_n: f64) -> f64 {
        let block = self.scenario.operation.block_weight_n;
        let mus = self.mu(operation, mu);
        let hook = |mode| solve(&self.mesh, &mus, mode, None).hook_load_n(block);
        match operation {
            Operation::PickUp => hook(TripMode::PickUp),
            Operation::SlackOff => hook(TripMode::SlackOff),
            Operation::FreeRotating => hook(TripMode::FreeHanging),
            Operation::Slide => hook(TripMode::Sliding { wob_n }),
            Operation::OffBottomTorque => {
                let state = solve(&self.mesh, &mus, TripMode::FreeHanging, None);
                surface_torque_n_m(&state, &mus, &self.radius_m, 0.0)
            }
        }
    }

    /// The model's slide drag (N) with the varied factor `mu` and the bit's WOB `wob_n`: the
    /// frictionless hook load at that WOB less the sliding hook load (MODEL.md Section 16).
    pub fn slide_drag_n(&self, mu: f64, wob_n: f64) -> f64 {
        self.frictionless_hook_load_n(wob_n) - self.value(Operation::Slide, mu, wob_n)
    }

    /// The hook load (N, block weight included) with the bit at `wob_n` and no friction
    /// anywhere: the reference the slide drags are measured from.
    pub fn frictionless_hook_load_n(&self, wob_n: f64) -> f64 {
        let mus = vec![0.0; self.cased.len()];
        solve(&self.mesh, &mus, TripMode::RotatingOnBottom { wob_n }, None)
            .hook_load_n(self.scenario.operation.block_weight_n)
    }

    /// The buoyed weight of the string (N).
    pub fn buoyed_weight_n(&self) -> f64 {
        self.mesh.buoyed_weight_n()
    }
}

/// The root of `f` on `[lo, hi]` by bisection to `tol`, when `f(lo)` and `f(hi)` bracket it;
/// else `Err((f(lo), f(hi)))`.
pub fn bracketed_root(
    f: impl Fn(f64) -> f64,
    lo: f64,
    hi: f64,
    tol: f64,
) -> Result<f64, (f64, f64)> {
    let (mut a, mut b) = (lo, hi);
    let (mut fa, fb) = (f(a), f(b));
    if fa == 0.0 {
        return Ok(a);
    }
    if fb == 0.0 {
        return Ok(b);
    }
    if !(fa.is_finite() && fb.is_finite()) || fa.signum() == fb.signum() {
        return Err((fa, fb));
    }
    while b - a > tol {
        let m = 0.5 * (a + b);
        let fm = f(m);
        if fm == 0.0 {
            return Ok(m);
        }
        if fm.signum() == fa.signum() {
            a = m;
            fa = fm;
        } else {
            b = m;
        }
    }
    Ok(0.5 * (a + b))
}

/// The pumps-on correction of an off-bottom hook load (pick-up, slack-off, free-rotating)
/// with the pumps on, or why there is none; `(None, None)` for the other readings.
fn correction_of(
    scenario: &Scenario,
    raw: &RawReading,
) -> (Option<PumpsOnCorrection>, Option<String>) {
    let hook_load_off_bottom = matches!(
        raw.operation,
        Operation::PickUp | Operation::SlackOff | Operation::FreeRotating
    );
    if !(raw.pumps_on && hook_load_off_bottom) {
        return (None, None);
    }
    match pumps_on_correction(scenario, raw.bit_md_m, raw.flow_m3_s) {
        Ok(c) => (Some(c), None),
        Err(why) => (None, Some(why)),
    }
}

/// The reading with its factor, model value and band (see the module documentation). A
/// pumps-on hook load is first corrected by the hydraulics (MODEL.md 16.1): its factor is
/// the one whose model hook load equals the reading plus the correction, and its model and
/// band are given pumps on (less the correction), as the reading they are compared with.
pub fn evaluate(scenario: &Scenario, raw: RawReading, options: &MonitorOptions) -> Reading {
    let mut reading = evaluate_pumps_off(scenario, raw, options);
    if let Some(c) = reading.pumps_on_correction {
        for v in [
            &mut reading.model,
            &mut reading.expected_low,
            &mut reading.expected_high,
        ]
        .into_iter()
        .flatten()
        {
            *v -= c.total_n;
        }
    }
    reading
}

fn evaluate_pumps_off(scenario: &Scenario, raw: RawReading, options: &MonitorOptions) -> Reading {
    let at = ModelAt::new(scenario, raw.bit_md_m);
    let buoyed_weight_n = at.as_ref().map(ModelAt::buoyed_weight_n);
    let (pumps_on_correction, pumps_on_note) = correction_of(scenario, &raw);
    let pumps_off_value = raw.value + pumps_on_correction.map_or(0.0, |c| c.total_n);
    let none = |why: NoFactor, model: Option<f64>, band: Option<(f64, f64)>| Reading {
        raw,
        friction_factor: None,
        no_factor: Some(why),
        reason: Some(why.describe(&Recorded)),
        model,
        expected_low: band.map(|b| b.0),
        expected_high: band.map(|b| b.1),
        buoyed_weight_n,
        slide_drag: None,
        pumps_on_correction,
        pumps_on_note: pumps_on_note.clone(),
    };
    if let Some((start, end)) = scenario.operation.outside_string_window(raw.time_s) {
        return none(
            NoFactor::OtherString {
                start_s: start,
                end_s: end,
            },
            None,
            None,
        );
    }
    let Some(at) = at else {
        return none(
            NoFactor::CannotPlace {
                bit_md_m: raw.bit_md_m,
            },
            None,
            None,
        );
    };
    let op = raw.operation;
    let wob_n = raw.wob_n.unwrap_or(scenario.operation.wob_n);
    let planned = at.planned_factor(op);
    let model = at.value(op, planned, wob_n);
    match op {
        Operation::FreeRotating => {
            let tol = options.free_rotating_tolerance_n;
            none(
                NoFactor::FreeRotating { model_n: model },
                Some(model),
                Some((model - tol, model + tol)),
            )
        }
        Operation::Slide => none(NoFactor::Slide, Some(model), None),
        Operation::PickUp | Operation::SlackOff | Operation::OffBottomTorque => {
            let lo = at.value(op, (planned - options.band_half_width).max(0.0), wob_n);
            let hi = at.value(op, planned + options.band_half_width, wob_n);
            let band = Some((lo.min(hi), lo.max(hi)));
            let target = pumps_off_value;
            match bracketed_root(|mu| at.value(op, mu, wob_n) - target, 0.0, 1.0, 1e-5) {
                Ok(mu) => Reading {
                    raw,
                    friction_factor: Some(mu),
                    no_factor: None,
                    reason: None,
                    model: Some(model),
                    expected_low: band.map(|b| b.0),
                    expected_high: band.map(|b| b.1),
                    buoyed_weight_n,
                    slide_drag: None,
                    pumps_on_correction,
                    pumps_on_note,
                },
                Err((at0, at1)) => none(
                    NoFactor::Unexplained {
                        operation: op,
                        value: raw.value,
                        pumps_off: pumps_on_correction.map(|c| (target, c.total_n)),
                        at_zero: at0 + target,
                        at_one: at1 + target,
                    },
                    Some(model),
                    band,
                ),
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::bracketed_root;

    #[test]
    fn bisection_finds_a_bracketed_root_and_refuses_an_unbracketed_one() {
        let r = bracketed_root(|x| x * x - 0.09, 0.0, 1.0, 1e-9).unwrap();
        assert!((r - 0.3).abs() < 1e-8);
        assert!(bracketed_root(|x| x + 1.0, 0.0, 1.0, 1e-9).is_err());
    }
}
