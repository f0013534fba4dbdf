//! The Fanning friction factor of a power-law mud, MODEL.md Section 14 (API RP 13D 2006):
//! laminar `16/Re`, transitional `16·Re/(3470 − 1370·n)²`, turbulent `a/Re^b` with
//! `a = (log10 n + 3.93)/50`, `b = (1.75 − log10 n)/7`, blended
//! `fint = (ftrans^−8 + fturb^−8)^(−1/8)`, `f = (fint^12 + flam^12)^(1/12)`.

/// The Fanning friction factor (dimensionless) at Reynolds number `reynolds` (the
/// `8·ρ·V²/τw` of MODEL.md Section 14) and flow-behaviour index `n`; 0 for no flow.
pub fn fanning(reynolds: f64, n: f64) -> f64 {
    if reynolds <= 0.0 {
        return 0.0;
    }
    let laminar = 16.0 / reynolds;
    let transitional = 16.0 * reynolds / (3470.0 - 1370.0 * n).powi(2);
    let a = (n.log10() + 3.93) / 50.0;
    let b = (1.75 - n.log10()) / 7.0;
    let turbulent = a / reynolds.powf(b);
    let intermediate = (transitional.powi(-8) + turbulent.powi(-8)).powf(-1.0 / 8.0);
    (intermediate.powi(12) + laminar.powi(12)).powf(1.0 / 12.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn laminar_below_transition_and_turbulent_far_above() {
        // Re = 500: the transitional and turbulent terms are far below 16/Re.
        assert!((fanning(500.0, 0.6) / (16.0 / 500.0) - 1.0).abs() < 1e-9);
        // Re = 1e5, n = 0.6: the turbulent term.
        let n: f64 = 0.6;
        let turbulent = (n.log10() + 3.93) / 50.0 / 1e5f64.powf((1.75 - n.log10()) / 7.0);
        assert!((fanning(1e5, n) / turbulent - 1.0).abs() < 1e-6);
        assert_eq!(fanning(0.0, 0.6), 0.0);
    }
}
