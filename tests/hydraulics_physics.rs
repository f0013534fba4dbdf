//! The circulating system against closed forms (MODEL.md Section 14 "Tests"; issue 19 item 4).
//! Every expected value is written out here from its textbook formula, not from the code.

use hotadvisor::hydraulics::friction_factor::fanning;
use hotadvisor::hydraulics::*;

const PSI_PA: f64 = 6894.757293168361;
const PPG_KG_M3: f64 = 119.826427316897;
const GPM_M3_S: f64 = 3.785411784e-3 / 60.0;
const INCH_M: f64 = 0.0254;
const FOOT_M: f64 = 0.3048;

fn newtonian(viscosity_pa_s: f64) -> PowerLaw {
    PowerLaw {
        flow_behaviour_index: 1.0,
        consistency_pa_sn: viscosity_pa_s,
    }
}

fn pipe(d: f64) -> Conduit {
    Conduit::Pipe {
        inner_diameter_m: d,
    }
}

fn annulus(hole: f64, od: f64) -> Conduit {
    Conduit::Annulus {
        hole_diameter_m: hole,
        pipe_outer_diameter_m: od,
    }
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    ((a - b) / b).abs() <= tol
}

/// Laminar Newtonian pipe flow is Hagen–Poiseuille `dP/dL = 32·μ·V/D²`, to round-off: at
/// Re ≈ 100 the transitional and turbulent terms enter the blend at (ftrans/flam)^12 ≈ 1e-30.
#[test]
fn newtonian_laminar_pipe_is_hagen_poiseuille() {
    let (mu, d, rho) = (0.5, 0.1, 1200.0);
    for v in [0.05, 0.2, 0.5] {
        let q = v * std::f64::consts::PI / 4.0 * d * d;
        let flow = pipe(d).flow(&newtonian(mu), rho, q);
        let expected = 32.0 * mu * v / (d * d);
        assert!(
            close(flow.pressure_gradient_pa_per_m, expected, 1e-12),
            "{} vs {expected}",
            flow.pressure_gradient_pa_per_m
        );
        // Re = 8ρV²/τw is ρVD/μ for a Newtonian fluid in a pipe.
        assert!(close(flow.reynolds, rho * v * d / mu, 1e-12));
    }
}

/// Laminar Newtonian annulus flow is the narrow slot `dP/dL = 48·μ·V/Dh²`, to round-off.
#[test]
fn newtonian_laminar_annulus_is_the_narrow_slot() {
    let (mu, rho, hole, od) = (0.5, 1200.0, 0.2159, 0.127);
    let dh = hole - od;
    let area = std::f64::consts::PI / 4.0 * (hole * hole - od * od);
    for v in [0.05, 0.3] {
        let flow = annulus(hole, od).flow(&newtonian(mu), rho, v * area);
        let expected = 48.0 * mu * v / (dh * dh);
        assert!(
            close(flow.pressure_gradient_pa_per_m, expected, 1e-12),
            "{} vs {expected}",
            flow.pressure_gradient_pa_per_m
        );
    }
}

/// A shear-thinning mud (n = 0.5) in laminar flow loses `4·τw/D` with `τw = K·(G·γN)^n`
/// (G = (3n+1)/(4n) = 1.25 in a pipe, (2n+1)/(3n) = 4/3 in an annulus); an effective
/// viscosity `K·γw^(n−1)` without G would give 1/G of it: 20 % low in the pipe, 25 % in the
/// annulus, which the n = 1 tests cannot see.
#[test]
fn shear_thinning_laminar_loss_is_four_wall_stresses_over_d() {
    let law = PowerLaw {
        flow_behaviour_index: 0.5,
        consistency_pa_sn: 2.0,
    };
    let rho = 1200.0;
    let cases = [
        (pipe(0.08), 8.0, 1.25, 0.08),
        (annulus(0.2159, 0.127), 12.0, 4.0 / 3.0, 0.2159 - 0.127),
    ];
    for (conduit, rate_factor, g, d) in cases {
        let v = 0.1;
        let flow = conduit.flow(&law, rho, v * conduit.area_m2());
        let gamma_n = rate_factor * v / d;
        let tau_w = 2.0 * (g * gamma_n).powf(0.5);
        assert!(flow.reynolds < 200.0, "laminar: Re {}", flow.reynolds);
        assert!(
            close(flow.pressure_gradient_pa_per_m, 4.0 * tau_w / d, 1e-12),
            "{conduit:?}"
        );
        let without_g = 4.0 * 2.0 * (g * gamma_n).powf(-0.5) * gamma_n / d;
        let low = 1.0 - without_g / flow.pressure_gradient_pa_per_m;
        assert!(
            close(low, 1.0 - 1.0 / g, 1e-12) && (0.2..=0.25 + 1e-12).contains(&low),
            "{low}"
        );
    }
}

/// Newtonian turbulent flow, Re 1e4 to 1e5: the Fanning factor is within 1 % of Blasius
/// `0.0791·Re^−0.25` (the API fit's a = 3.93/50 = 0.0786 sits 0.6 % below it).
#[test]
fn newtonian_turbulent_is_blasius_within_one_percent() {
    for i in 0..=20 {
        let re = 1e4 * 10f64.powf(i as f64 / 20.0);
        let f = fanning(re, 1.0);
        let blasius = 0.0791 * re.powf(-0.25);
        assert!(close(f, blasius, 0.01), "Re {re}: {f} vs Blasius {blasius}");
    }
    // And through a conduit: water-like mud in a 3 in pipe at 3 m/s (Re ≈ 2.3e5 / 10).
    let (mu, d, rho, v) = (0.01, 0.0762, 1000.0, 2.0);
    let flow = pipe(d).flow(&newtonian(mu), rho, v * std::f64::consts::PI / 4.0 * d * d);
    let re = rho * v * d / mu;
    assert!((1e4..=1e5).contains(&re));
    assert!(close(
        flow.pressure_gradient_pa_per_m,
        2.0 * 0.0791 * re.powf(-0.25) * rho * v * v / d,
        0.01
    ));
}

/// A 12 ppg mud at 400 gpm through three 13/32-in nozzles (At = 0.3889 in²) loses 1169 psi
/// at the bit with Cd = 0.95; the field form `8.311e-5·ρ·Q²/(Cd²·At²)` gives the same.
#[test]
fn the_1169_psi_bit_case() {
    let at = parse_nozzles("3x13").unwrap();
    assert!(close(at / (INCH_M * INCH_M), 0.3889, 1e-4));
    let bit = Bit {
        total_flow_area_m2: at,
        discharge_coefficient: 0.95,
    };
    let psi = bit.pressure_drop_pa(12.0 * PPG_KG_M3, 400.0 * GPM_M3_S) / PSI_PA;
    assert!((psi - 1169.0).abs() < 1.0, "{psi} psi");
    let at_in2 = at / (INCH_M * INCH_M);
    let field = 8.311e-5 * 12.0 * 400.0f64.powi(2) / (0.95f64.powi(2) * at_in2 * at_in2);
    assert!(close(psi, field, 1e-3), "{psi} vs field {field}");
}

/// The SI gradient `2·f·ρ·V²/D` agrees with the field check
/// `dP/dL [psi/ft] = 1.076·f·ρ[ppg]·V[ft/min]²/(10⁵·D[in])` (the field constant is rounded to
/// four digits: 0.05 %).
#[test]
fn field_and_si_forms_agree() {
    let law = PowerLaw {
        flow_behaviour_index: 0.6,
        consistency_pa_sn: 0.4,
    };
    let rho_ppg = 10.5;
    for (conduit, q_gpm) in [
        (pipe(0.0848), 400.0),
        (annulus(0.1715, 0.1016), 400.0),
        (pipe(0.0848), 40.0),
    ] {
        let flow = conduit.flow(&law, rho_ppg * PPG_KG_M3, q_gpm * GPM_M3_S);
        let si_psi_per_ft = flow.pressure_gradient_pa_per_m * FOOT_M / PSI_PA;
        let v_ft_min = flow.velocity_m_s / FOOT_M * 60.0;
        let d_in = flow.diameter_m / INCH_M;
        let field = 1.076 * flow.fanning * rho_ppg * v_ft_min * v_ft_min / (1e5 * d_in);
        assert!(
            close(si_psi_per_ft, field, 1e-3),
            "{conduit:?}: {si_psi_per_ft} vs {field}"
        );
    }
}

fn reference_tool() -> HotTool {
    HotTool {
        name: "agitator".into(),
        model: ToolModel::Reference(ToolReference {
            flow_rate_m3_s: 0.026,
            density_kg_m3: 1200.0,
            pressure_drop_pa: 5e6,
            frequency_hz: 16.0,
            pump_open_area_m2: 0.008,
            pulse_ratio: 0.5,
        }),
        flow_range_m3_s: (0.015, 0.035),
    }
}

/// Doubling Q and ρ: the drop × 2·2² = 8, the frequency × 2, the force × 8 (MODEL.md
/// Section 14); at the reference point Fa = Apo·ζ·ΔPref.
#[test]
fn tool_scales_with_flow_and_density() {
    let tool = reference_tool();
    let at_ref = tool.at(1200.0, 0.026).unwrap();
    assert!(close(at_ref.amplitude_n, 0.008 * 0.5 * 5e6, 1e-12));
    assert!(close(at_ref.frequency_hz, 16.0, 1e-12));
    let (a, b) = (
        tool.at(1000.0, 0.02).unwrap(),
        tool.at(2000.0, 0.04).unwrap(),
    );
    assert!(close(b.pressure_drop_pa, 8.0 * a.pressure_drop_pa, 1e-12));
    assert!(close(b.frequency_hz, 2.0 * a.frequency_hz, 1e-12));
    assert!(close(b.amplitude_n, 8.0 * a.amplitude_n, 1e-12));
}

/// A measured curve is interpolated linearly between its rows and never extrapolated.
#[test]
fn a_tool_curve_is_never_extrapolated() {
    let row = |q: f64, dp: f64, f: f64, fa: f64| ToolCurveRow {
        flow_rate_m3_s: q,
        pressure_drop_pa: dp,
        frequency_hz: f,
        amplitude_n: fa,
    };
    let tool = HotTool {
        name: "measured".into(),
        model: ToolModel::Curve {
            density_kg_m3: 1200.0,
            rows: vec![row(0.02, 3e6, 12.0, 12e3), row(0.03, 6e6, 18.0, 24e3)],
        },
        flow_range_m3_s: (0.02, 0.03),
    };
    let mid = tool.at(1200.0, 0.025).unwrap();
    assert!(
        close(mid.pressure_drop_pa, 4.5e6, 1e-12)
            && close(mid.frequency_hz, 15.0, 1e-12)
            && close(mid.amplitude_n, 18e3, 1e-12)
    );
    assert!(close(
        tool.at(1200.0, 0.02).unwrap().pressure_drop_pa,
        3e6,
        1e-15
    ));
    assert!(close(
        tool.at(1200.0, 0.03).unwrap().amplitude_n,
        24e3,
        1e-15
    ));
    // Density scales the drop and the force, not the frequency.
    let heavy = tool.at(2400.0, 0.025).unwrap();
    assert!(close(heavy.pressure_drop_pa, 9e6, 1e-12) && close(heavy.frequency_hz, 15.0, 1e-12));
    for q in [0.0199999, 0.0300001, 0.0, 1.0] {
        let e = tool.at(1200.0, q).unwrap_err();
        assert!(e.to_string().contains("never extrapolated"), "{e}");
    }
}

/// A small circuit: 3000 m of 4 in DP in an 8.5 in hole, motor, MWD, a HOT, the bit.
fn circuit(tool: HotTool) -> CirculatingSystem {
    let span = |a: f64, b: f64| MdSpan {
        md_from_m: a,
        md_to_m: b,
    };
    let rheology = Rheology::from_fann(&FannReadings {
        theta600: 56.0,
        theta300: 36.0,
        theta100: 25.0,
        theta3: 4.0,
    })
    .unwrap();
    let orifice = |dp: f64| FlowDatum {
        pressure_drop_pa: dp,
        flow_rate_m3_s: 0.03,
        density_kg_m3: 1200.0,
        flow_exponent: 2.0,
    };
    CirculatingSystem {
        density_kg_m3: 1200.0,
        rheology,
        surface: Some(FlowDatum {
            flow_exponent: 1.86,
            ..orifice(0.5e6)
        }),
        pipe: vec![Interval {
            name: "DP".into(),
            span: span(0.0, 2900.0),
            conduit: pipe(0.0848),
        }],
        motor: Some(Placed {
            span: span(2990.0, 2999.7),
            item: Motor {
                no_load: orifice(1e6),
                differential_pressure_pa: 3e6,
                flow_range_m3_s: (0.012, 0.034),
            },
        }),
        mwd: Some(Placed {
            span: span(2980.0, 2990.0),
            item: orifice(1.5e6),
        }),
        tools: vec![Placed {
            span: span(2900.0, 2904.0),
            item: tool,
        }],
        bit: Placed {
            span: span(2999.7, 3000.0),
            item: Bit {
                total_flow_area_m2: parse_nozzles("3x13, 2x12").unwrap(),
                discharge_coefficient: 0.95,
            },
        },
        annulus: vec![Interval {
            name: "DP annulus".into(),
            span: span(0.0, 3000.0),
            conduit: annulus(0.2159, 0.1016),
        }],
        bit_tvd_m: 2500.0,
    }
}

fn limits() -> HydraulicLimits {
    HydraulicLimits {
        max_pressure_pa: Some(25e6),
        pressure_safety_factor: 0.9,
        pump_power_w: Some(1.2e6),
        pump_efficiency: 0.85,
        min_flow_rate_m3_s: Some(0.018),
        min_annular_velocity_m_s: None,
        max_ecd_kg_m3: Some(1300.0),
    }
}

/// SPP is the sum of the components, and the ECD adds the annulus loss over g·TVD.
#[test]
fn spp_is_the_sum_of_the_budget_and_ecd_adds_the_annulus_loss() {
    let system = circuit(reference_tool());
    let b = system.budget(0.026).unwrap();
    let sum: f64 = b.components.iter().map(|c| c.pressure_drop_pa).sum();
    assert!(close(b.spp_pa, sum, 1e-14));
    let ann = b.drop_of(ComponentKind::Annulus);
    assert!(close(b.ecd_kg_m3, 1200.0 + ann / (9.80665 * 2500.0), 1e-14));
    let kinds: Vec<ComponentKind> = b.components.iter().map(|c| c.kind).collect();
    use ComponentKind::*;
    assert_eq!(kinds, [Surface, Pipe, Hot, Mwd, Motor, Bit, Annulus]);
    // The motor is its no-load datum scaled as ρQ² plus the differential pressure.
    assert!(close(
        b.drop_of(Motor),
        1e6 * (0.026f64 / 0.03).powi(2) + 3e6,
        1e-12
    ));
}

/// The window's ends are the constraints that bind there: at each end the binding
/// constraint's margin is zero (to the bisection's tolerance) and every constraint holds; just
/// outside, the binding one fails.
#[test]
fn the_window_ends_are_where_their_constraints_bind() {
    let system = circuit(reference_tool());
    for limits in [
        limits(),
        HydraulicLimits {
            max_pressure_pa: Some(40e6),
            pump_power_w: Some(0.6e6),
            ..limits()
        },
        HydraulicLimits {
            max_pressure_pa: None,
            pump_power_w: None,
            ..limits()
        },
    ] {
        let w = operating_window(&system, &limits).unwrap();
        assert!(w.q_min_m3_s < w.q_max_m3_s);
        for (q, name, outside) in [
            (w.q_min_m3_s, &w.binding.q_min, w.q_min_m3_s * (1.0 - 1e-6)),
            (w.q_max_m3_s, &w.binding.q_max, w.q_max_m3_s * (1.0 + 1e-6)),
        ] {
            let inside = evaluate_constraints(&system, &limits, &system.budget(q).unwrap());
            assert!(inside.iter().all(|c| c.ok), "{name}: {inside:?}");
            let binding = inside.iter().find(|c| &c.name == name).unwrap();
            assert!(
                binding.margin.abs() <= 1e-9 * binding.limit.abs(),
                "{name}: margin {}",
                binding.margin
            );
            let out = evaluate_constraints(&system, &limits, &system.budget(outside).unwrap());
            assert!(
                !out.iter().find(|c| &c.name == name).unwrap().ok,
                "{name} just outside"
            );
        }
    }
    let w = operating_window(&system, &limits()).unwrap();
    assert_eq!(w.binding.q_min, "hole_cleaning_flow");
}

/// Conflicting constraints give an empty window naming both, not a crash.
#[test]
fn an_empty_window_names_the_conflicting_constraints() {
    let system = circuit(reference_tool());
    let tight = HydraulicLimits {
        max_pressure_pa: Some(8e6),
        ..limits()
    };
    let e = operating_window(&system, &tight).unwrap_err();
    let text = e.to_string();
    assert!(
        text.contains("hole_cleaning_flow") && text.contains("spp"),
        "{text}"
    );
    let ranges = HydraulicLimits {
        min_flow_rate_m3_s: Some(0.04),
        ..limits()
    };
    let text = operating_window(&system, &ranges).unwrap_err().to_string();
    assert!(
        text.contains("hole_cleaning_flow") && text.contains("flow_max"),
        "{text}"
    );
}
