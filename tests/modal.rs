//! Tests of the modal analysis (MODEL.md Section 9) against closed forms, a transcendental
//! frequency equation solved here, and a dense reference eigensolver.

use std::f64::consts::PI;
use std::time::Instant;

use hotadvisor::modal::{AxialChain, ModalError, Mode, ResonanceRule};
use nalgebra::{DMatrix, SymmetricEigen};

/// Steel, MODEL.md Section 2.
const E: f64 = 206e9;

/// An owned chain (masses with the hook entry, stiffnesses, bit spring).
struct Owned {
    m: Vec<f64>,
    k: Vec<f64>,
    kb: f64,
}

impl Owned {
    fn chain(&self) -> AxialChain<'_> {
        AxialChain {
            node_mass_kg: &self.m,
            element_stiffness_n_per_m: &self.k,
            bit_spring_n_per_m: self.kb,
        }
    }
}

/// Sections listed from the hook down: (length m, EA N, linear mass kg/m, elements).
/// Lumped masses: half of each adjacent element (MODEL.md Section 3).
fn sections(spec: &[(f64, f64, f64, usize)], kb: f64) -> Owned {
    let mut m = vec![0.0];
    let mut k = Vec::new();
    for &(len, ea, mlin, ne) in spec {
        let h = len / ne as f64;
        for _ in 0..ne {
            k.push(ea / h);
            *m.last_mut().unwrap() += 0.5 * mlin * h;
            m.push(0.5 * mlin * h);
        }
    }
    Owned { m, k, kb }
}

fn uniform(len: f64, ea: f64, mlin: f64, n: usize, kb: f64) -> Owned {
    sections(&[(len, ea, mlin, n)], kb)
}

/// A steel bar, area 2.46e-3 m², density 7850 kg/m³: c = sqrt(E/ρ).
const AREA: f64 = 2.46e-3;
const RHO: f64 = 7850.0;

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn fixed_free_uniform_bar_matches_closed_form_and_converges_as_h_squared() {
    let len = 1000.0;
    let c = (E / RHO).sqrt();
    let exact = |r: usize| (2 * r - 1) as f64 * c / (4.0 * len);
    let mut previous: Option<Vec<f64>> = None;
    for n in [250, 500, 1000, 2000] {
        let bar = uniform(len, E * AREA, RHO * AREA, n, 0.0);
        let f = bar
            .chain()
            .frequencies_in_band(0.0, exact(5) * 1.01)
            .unwrap();
        assert_eq!(f.len(), 5, "n = {n}: {f:?}");
        let err: Vec<f64> = (1..=5).map(|r| rel(f[r - 1], exact(r))).collect();
        let shown: Vec<String> = err.iter().map(|e| format!("{e:.3e}")).collect();
        println!("fixed-free n = {n:5}: relative errors {}", shown.join(" "));
        if n >= 1000 {
            assert!(err.iter().all(|&e| e < 1e-3), "n = {n}: {err:?}");
        }
        if let Some(prev) = &previous {
            for r in 0..5 {
                let ratio = prev[r] / err[r];
                assert!((3.8..4.2).contains(&ratio), "mode {}: ratio {ratio}", r + 1);
            }
        }
        previous = Some(err);
    }
}

#[test]
fn fixed_free_mode_shapes_are_quarter_sines() {
    // The lumped chain with a half mass at the free end has the exact discrete modes
    // φ_j = sin((2r − 1)πj/(2n)).
    let n = 600;
    let bar = uniform(1000.0, E * AREA, RHO * AREA, n, 0.0);
    let modes = bar.chain().modes_in_band(0.0, 20.0).unwrap();
    assert!(modes.len() >= 5);
    for (r, mode) in modes.iter().enumerate().take(5) {
        let q = (2 * r + 1) as f64 * PI / (2.0 * n as f64);
        let sign = ((2 * r + 1) as f64 * PI / 2.0).sin().signum();
        for (j, &phi) in mode.shape.iter().enumerate() {
            assert!(
                (phi - sign * (q * j as f64).sin()).abs() < 1e-9,
                "mode {r} node {j}"
            );
        }
        assert!((mode.bit_participation() - 1.0).abs() < 1e-9);
    }
}

#[test]
fn fixed_fixed_bar_with_very_stiff_bit_spring() {
    let len = 1000.0;
    let n = 1000;
    let c = (E / RHO).sqrt();
    let k_el = E * AREA / (len / n as f64);
    for factor in [1e3, 1e6] {
        let bar = uniform(len, E * AREA, RHO * AREA, n, factor * k_el);
        let f = bar
            .chain()
            .frequencies_in_band(0.0, 5.5 * c / (2.0 * len))
            .unwrap();
        assert_eq!(f.len(), 5);
        for (r, fr) in f.iter().enumerate() {
            let exact = (r + 1) as f64 * c / (2.0 * len);
            let e = rel(*fr, exact);
            println!(
                "fixed-fixed kb = {factor:.0e}·k: mode {} error {e:.2e}",
                r + 1
            );
            assert!(e < 1e-3);
        }
    }
}

/// Frequency equation of a bar fixed at the top, free at the bottom, made of an upper section
/// (length l1, impedance z1 = A1·sqrt(E1 ρ1), wave speed c1) over a lower one (l2, z2, c2).
/// Section 1: u = sin(β1 x); section 2: u = B cos(β2 (l2 − y)) (free end at y = l2).
/// Continuity of u and of the force EA u' at the joint gives
/// z1 cos(θ1) cos(θ2) − z2 sin(θ1) sin(θ2) = 0 with θi = ω li / ci.
fn two_section_equation(omega: f64, l1: f64, z1: f64, c1: f64, l2: f64, z2: f64, c2: f64) -> f64 {
    let (t1, t2) = (omega * l1 / c1, omega * l2 / c2);
    z1 * t1.cos() * t2.cos() - z2 * t1.sin() * t2.sin()
}

#[test]
fn two_section_bar_matches_its_transcendental_frequency_equation() {
    // Drill pipe over drill collars.
    let (l1, a1, rho1) = (3000.0, 2.46e-3, 9512.0);
    let (l2, a2, rho2) = (300.0, 1.5e-2, 7850.0);
    let (c1, c2) = ((E / rho1).sqrt(), (E / rho2).sqrt());
    let (z1, z2) = (a1 * (E * rho1).sqrt(), a2 * (E * rho2).sqrt());
    let g = |w: f64| two_section_equation(w, l1, z1, c1, l2, z2, c2);
    // Roots by scanning for sign changes, then bisection.
    let mut roots = Vec::new();
    let step = 1e-3;
    let mut w = step;
    while roots.len() < 4 {
        if g(w) * g(w + step) < 0.0 {
            let (mut a, mut b) = (w, w + step);
            for _ in 0..200 {
                let mid = 0.5 * (a + b);
                if g(a) * g(mid) <= 0.0 {
                    b = mid;
                } else {
                    a = mid;
                }
            }
            roots.push(0.5 * (a + b) / (2.0 * PI));
        }
        w += step;
    }
    let bar = sections(
        &[(l1, E * a1, rho1 * a1, 3000), (l2, E * a2, rho2 * a2, 300)],
        0.0,
    );
    let f = bar
        .chain()
        .frequencies_in_band(0.0, roots[3] * 1.02)
        .unwrap();
    assert!(f.len() >= 4, "{f:?} vs {roots:?}");
    for r in 0..4 {
        let e = rel(f[r], roots[r]);
        println!(
            "two-section mode {}: {:.6} Hz vs {:.6} Hz, error {e:.2e}",
            r + 1,
            f[r],
            roots[r]
        );
        assert!(e < 2e-3);
    }
    // The band holds exactly the roots below its top (no spurious or missing modes).
    assert_eq!(f.len(), 4);
}

/// Deterministic pseudo-random numbers in [0, 1).
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Normalises a free-node vector like `Mode::shape`: prepend the hook, max |φ| = 1, bit >= 0.
fn normalise(phi: &[f64]) -> Vec<f64> {
    let peak = phi.iter().fold(0.0_f64, |a, v| a.max(v.abs()));
    let s = if phi[phi.len() - 1] < 0.0 { -1.0 } else { 1.0 } / peak;
    std::iter::once(0.0)
        .chain(phi.iter().map(|v| v * s))
        .collect()
}

fn random_chain(n: usize, seed: u64) -> (Owned, usize) {
    let mut rng = Lcg(seed);
    let mut m = vec![0.0];
    let mut k = Vec::new();
    for _ in 0..n {
        m.push(50.0 + 150.0 * rng.next());
        k.push(5e7 * (0.5 + 1.5 * rng.next()));
    }
    let hot = 2 * n / 3;
    k[hot] = 2e6; // the soft HOT element (κ), joining nodes hot and hot + 1
    (Owned { m, k, kb: 5e7 }, hot)
}

#[test]
fn agrees_with_dense_symmetric_eigen() {
    let n = 200;
    let (ch, _) = random_chain(n, 42);
    // Dense A = M^(-1/2) K M^(-1/2), built here independently of the library.
    let mut a = DMatrix::<f64>::zeros(n, n);
    for i in 0..n {
        let below = if i + 1 < n { ch.k[i + 1] } else { ch.kb };
        a[(i, i)] = (ch.k[i] + below) / ch.m[i + 1];
        if i + 1 < n {
            let b = -ch.k[i + 1] / (ch.m[i + 1] * ch.m[i + 2]).sqrt();
            a[(i, i + 1)] = b;
            a[(i + 1, i)] = b;
        }
    }
    let eig = SymmetricEigen::new(a);
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&p, &q| eig.eigenvalues[p].total_cmp(&eig.eigenvalues[q]));
    let f_max = eig.eigenvalues.max().sqrt() / (2.0 * PI);
    let modes = ch.chain().modes_in_band(0.0, f_max * 1.001).unwrap();
    assert_eq!(modes.len(), n);
    let (mut worst_f, mut worst_phi) = (0.0_f64, 0.0_f64);
    let (mut flipped, mut tiny_bit) = (0, 0.0_f64);
    for (mode, &p) in modes.iter().zip(&order) {
        let f_ref = eig.eigenvalues[p].sqrt() / (2.0 * PI);
        worst_f = worst_f.max(rel(mode.frequency_hz, f_ref));
        let phi: Vec<f64> = (0..n)
            .map(|i| eig.eigenvectors[(i, p)] / ch.m[i + 1].sqrt())
            .collect();
        let reference = normalise(&phi);
        // Equal up to sign (the bit entry that fixes the sign can be tiny in a random chain).
        let diff = |s: f64| {
            mode.shape
                .iter()
                .zip(&reference)
                .fold(0.0_f64, |a, (x, y)| a.max((x - s * y).abs()))
        };
        let d = diff(1.0).min(diff(-1.0));
        if diff(1.0) > 1e-7 {
            flipped += 1;
            tiny_bit = tiny_bit.max(mode.bit_participation());
        }
        worst_phi = worst_phi.max(d);
    }
    println!(
        "dense reference: worst frequency error {worst_f:.2e}, worst shape error {worst_phi:.2e}"
    );
    println!("  {flipped} localised modes differ in sign; their bit entries are <= {tiny_bit:.1e}");
    assert!(tiny_bit < 1e-12, "a sign flip on a mode that moves the bit");
    assert!(worst_f < 1e-9);
    assert!(worst_phi < 1e-7);
}

#[test]
fn count_below_is_consistent_with_modes_in_band() {
    let (ch, _) = random_chain(300, 7);
    let chain = ch.chain();
    let all = chain.modes_in_band(0.0, 60.0).unwrap();
    assert!(all.len() > 20);
    assert!(all
        .windows(2)
        .all(|w| w[0].frequency_hz < w[1].frequency_hz));
    for (i, mode) in all.iter().enumerate() {
        let f = mode.frequency_hz;
        assert_eq!(chain.count_below(f * (1.0 - 1e-9)).unwrap(), i);
        assert_eq!(chain.count_below(f * (1.0 + 1e-9)).unwrap(), i + 1);
    }
    for (lo, hi) in [(0.0, 10.0), (3.3, 17.9), (17.9, 60.0), (25.0, 25.0)] {
        let band = chain.modes_in_band(lo, hi).unwrap();
        let expected = chain.count_below(hi).unwrap() - chain.count_below(lo).unwrap();
        assert_eq!(band.len(), expected, "[{lo}, {hi}]");
        for m in &band {
            assert!((lo..=hi).contains(&m.frequency_hz));
            let same = all
                .iter()
                .find(|a| rel(a.frequency_hz, m.frequency_hz) < 1e-12);
            assert!(same.is_some());
        }
    }
    assert_eq!(chain.count_below(0.0).unwrap(), 0);
    assert_eq!(chain.count_below(-5.0).unwrap(), 0);
    assert_eq!(chain.count_below(1e6).unwrap(), 300);
}

/// φᵀMφ for the free nodes.
fn m_dot(m: &[f64], a: &Mode, b: &Mode) -> f64 {
    (1..m.len()).map(|j| m[j] * a.shape[j] * b.shape[j]).sum()
}

#[test]
fn five_thousand_node_chain_timing_orthogonality_and_residuals() {
    // 3500 m of drill pipe in 5000 elements, a κ element 206 m above the bit, kb = 5e7 N/m.
    let n = 5000;
    let mut ch = uniform(3500.0, E * AREA, 23.4, n, 5e7);
    let h = 3500.0 / n as f64;
    let hot = n - (206.0 / h).round() as usize - 1;
    ch.k[hot] = 2e6;
    let chain = ch.chain();
    let start = Instant::now();
    let freqs = chain.frequencies_in_band(0.0, 40.0).unwrap();
    let bisection = start.elapsed();
    let start = Instant::now();
    let modes = chain.modes_in_band(0.0, 40.0).unwrap();
    let elapsed = start.elapsed();
    println!(
        "TIMING: {} modes in 0-40 Hz of a {n}-node chain in {:.1} ms ({:.1} ms of it bisection)",
        modes.len(),
        elapsed.as_secs_f64() * 1e3,
        bisection.as_secs_f64() * 1e3
    );
    assert_eq!(freqs.len(), modes.len());
    assert!(modes.len() > 50);
    // Backward error ‖Kφ − ω²Mφ‖∞ / (‖K‖∞ ‖φ‖∞), and M-orthogonality.
    let mut worst_res = 0.0_f64;
    for mode in &modes {
        let w2 = (2.0 * PI * mode.frequency_hz).powi(2);
        let phi = &mode.shape;
        let (mut res, mut scale) = (0.0_f64, 0.0_f64);
        for j in 1..=n {
            let up = ch.k[j - 1] * (phi[j] - phi[j - 1]);
            let down = if j < n {
                ch.k[j] * (phi[j + 1] - phi[j])
            } else {
                -ch.kb * phi[j]
            };
            let kphi = up - down;
            res = res.max((kphi - w2 * ch.m[j] * phi[j]).abs());
            scale = scale.max(2.0 * (ch.k[j - 1] + ch.k.get(j).copied().unwrap_or(ch.kb)));
        }
        worst_res = worst_res.max(res / scale);
    }
    let mut worst_cos = 0.0_f64;
    for i in 0..modes.len() {
        for j in 0..i {
            let c = m_dot(&ch.m, &modes[i], &modes[j])
                / (m_dot(&ch.m, &modes[i], &modes[i]) * m_dot(&ch.m, &modes[j], &modes[j])).sqrt();
            worst_cos = worst_cos.max(c.abs());
        }
    }
    println!("5000 nodes: worst backward error {worst_res:.2e}, worst M-cosine {worst_cos:.2e}");
    assert!(worst_res < 1e-12);
    assert!(worst_cos < 1e-9);
}

#[test]
fn resonance_rule_on_a_fixed_free_bar() {
    // Fixed-free bar, free bit: mode r is sin((2r − 1)πj/(2n)), so a HOT at node 2n/3 sits
    // on a node line of mode 2 (sin π = 0) while modes 1, 3, 4 couple with 0.866.
    let n = 300;
    let hot = 2 * n / 3;
    let bar = uniform(1000.0, E * AREA, RHO * AREA, n, 0.0);
    let modes = bar.chain().modes_in_band(0.0, 10.0).unwrap();
    let f: Vec<f64> = modes.iter().map(|m| m.frequency_hz).collect();
    assert!(modes[1].bit_hot_coupling(hot) < 1e-9);
    for r in [0, 2, 3] {
        assert!((modes[r].bit_hot_coupling(hot) - 0.75_f64.sqrt()).abs() < 1e-9);
    }
    let rule = ResonanceRule::default();
    // Exactly at a strongly coupled mode: violates, margin 0.
    let at = rule.check(f[0], &modes, &[hot]);
    assert!(at.violates);
    assert!(at.margin < 1e-12);
    assert_eq!(at.nearest_strong_mode_hz, Some(f[0]));
    assert!((at.nearest_strong_coupling - 0.75_f64.sqrt()).abs() < 1e-9);
    // Midway between modes 3 and 4: margin min(1/5, 1/7)-ish, no violation.
    let mid = rule.check(0.5 * (f[2] + f[3]), &modes, &[hot]);
    assert!(!mid.violates);
    assert!((mid.margin - (0.5 * (f[2] + f[3]) - f[3]).abs() / f[3]).abs() < 1e-12);
    // At mode 2, whose node line is at the HOT: ignored, nearest strong is mode 3 (40 % away).
    let node = rule.check(f[1], &modes, &[hot]);
    assert!(!node.violates);
    assert_eq!(node.nearest_strong_mode_hz, Some(f[2]));
    assert!((node.margin - 0.4).abs() < 1e-3);
    // A threshold above every coupling: nothing is strong.
    let strict = ResonanceRule {
        coupling_threshold: 0.9,
        ..rule
    };
    let none = strict.check(f[0], &modes, &[hot]);
    assert!(!none.violates && none.margin.is_infinite() && none.nearest_strong_mode_hz.is_none());
    // Invalid inputs are never feasible, and try_check names them.
    assert!(rule.check(f64::NAN, &modes, &[hot]).violates);
    assert!(
        ResonanceRule {
            relative_margin: -1.0,
            ..rule
        }
        .check(1.0, &modes, &[hot])
        .violates
    );
    assert!(matches!(
        rule.try_check(1.0, &modes, &[0]),
        Err(ModalError::BadHotNode { .. })
    ));
    assert!(matches!(
        rule.try_check(1.0, &modes, &[n + 1]),
        Err(ModalError::BadHotNode { .. })
    ));
    assert!(matches!(
        rule.try_check(f64::INFINITY, &modes, &[hot]),
        Err(ModalError::BadFrequency(_))
    ));
    assert!(rule.try_check(f[0], &modes, &[hot]).unwrap().violates);
    assert_eq!(modes[0].bit_hot_coupling(n + 5), 0.0);
}

/// A chain like the reference well (MODEL.md Section 11): 3778 m of 101.6 mm drill pipe
/// (EA = 206 GPa · 2.46e-3 m², 23.4 kg/m) lumped every ~5 m, the HOT a κ = 2e6 N/m element
/// 206 m above the bit, kb = 5e7 N/m. Returns the chain and the HOT's upper node.
fn reference_like() -> (Owned, usize) {
    let len = 3778.0;
    let n = (len / 5.0_f64).ceil() as usize;
    let mut ch = uniform(len, E * AREA, 23.4, n, 5e7);
    let below = (206.0 / (len / n as f64)).round() as usize;
    let hot_element = n - below - 1;
    ch.k[hot_element] = 2e6;
    (ch, hot_element)
}

#[test]
fn default_coupling_threshold_on_a_reference_like_well() {
    let (ch, hot) = reference_like();
    let modes = ch.chain().modes_in_band(0.0, 40.0).unwrap();
    let rule = ResonanceRule::default();
    println!("  f Hz   |φ(bit)| |φ(HOT)| coupling strong");
    for m in &modes {
        let c = m.bit_hot_coupling(hot);
        println!(
            "{:7.3}  {:.4}   {:.4}   {:.4}  {}",
            m.frequency_hz,
            m.bit_participation(),
            m.shape[hot].abs(),
            c,
            if c > rule.coupling_threshold { "*" } else { "" }
        );
    }
    let coupling_at = |f: f64| {
        let m = modes.iter().min_by(|a, b| {
            (a.frequency_hz - f)
                .abs()
                .total_cmp(&(b.frequency_hz - f).abs())
        });
        m.map_or(0.0, |m| m.bit_hot_coupling(hot))
    };
    // Between the lower-section resonances the coupling sits at the static transmissibility of
    // the HOT spring into the bit spring, κ/(κ + kb) ≈ 0.038, well under the threshold.
    let floor = 2e6 / (2e6 + 5e7);
    for f in [11.5, 21.8, 32.5] {
        let c = coupling_at(f);
        assert!(c < 1.2 * floor && c > 0.8 * floor, "{f} Hz: {c}");
    }
    // Near the resonances of the 206 m below the HOT on κ and kb (~16.5, 27, 38 Hz) couplings
    // reach 0.15-0.41: strong.
    for f in [17.3, 27.7, 38.0] {
        assert!(coupling_at(f) > 0.15, "{f} Hz");
    }
    // The threshold flags the cluster peaks; every mode with a sizeable coupling (> 0.09, the
    // cluster flanks) lies inside a strong mode's window and is blocked too.
    for m in &modes {
        if m.bit_hot_coupling(hot) > 0.09 {
            assert!(
                rule.check(m.frequency_hz, &modes, &[hot]).violates,
                "{} Hz",
                m.frequency_hz
            );
        }
    }
    // So does each bit-bounce mode, although its max-normalised coupling is only ~0.05.
    assert!(rule.check(16.51, &modes, &[hot]).violates);
    assert!(rule.check(16.77, &modes, &[hot]).violates);
    // The field frequency 16 Hz sits in that band and violates; 11.5 Hz and 22 Hz are free, and
    // so is the paper's base case 15 Hz (6 % below the 15.96 Hz mode).
    assert!(rule.check(16.0, &modes, &[hot]).violates);
    let base = rule.check(15.0, &modes, &[hot]);
    assert!(!base.violates && base.margin > 0.055, "{base:?}");
    assert!(rule.check(16.6, &modes, &[hot]).violates);
    assert!(!rule.check(11.5, &modes, &[hot]).violates);
    assert!(!rule.check(22.0, &modes, &[hot]).violates);
}

#[test]
fn bad_input_is_an_error_not_a_panic() {
    let m = [0.0, 1.0, 1.0];
    let k = [1.0, 1.0];
    let ok = AxialChain {
        node_mass_kg: &m,
        element_stiffness_n_per_m: &k,
        bit_spring_n_per_m: 0.0,
    };
    assert!(ok.validate().is_ok());
    let with = |m: &[f64], k: &[f64], kb: f64| {
        AxialChain {
            node_mass_kg: m,
            element_stiffness_n_per_m: k,
            bit_spring_n_per_m: kb,
        }
        .modes_in_band(0.0, 1.0)
        .unwrap_err()
    };
    assert!(matches!(
        with(&[0.0, 1.0], &k, 0.0),
        ModalError::LengthMismatch {
            masses: 2,
            elements: 2
        }
    ));
    assert!(matches!(
        with(&[0.0, 1.0, 1.0, 1.0], &k, 0.0),
        ModalError::LengthMismatch { .. }
    ));
    assert!(matches!(with(&[0.0], &[], 0.0), ModalError::Empty));
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            with(&[0.0, 1.0, bad], &k, 0.0),
            ModalError::BadMass { node: 2, .. }
        ));
        assert!(matches!(
            with(&m, &[bad, 1.0], 0.0),
            ModalError::BadStiffness { element: 0, .. }
        ));
    }
    for bad in [-1.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(with(&m, &k, bad), ModalError::BadBitSpring(_)));
    }
    // The hook's mass is ignored.
    let hook_nan = [f64::NAN, 1.0, 1.0];
    let c = AxialChain {
        node_mass_kg: &hook_nan,
        ..ok
    };
    assert!(c.validate().is_ok());
    // Overflowing k/m.
    let huge = [0.0, 1e-300, 1e-300];
    let big_k = [1e300, 1e300];
    let c = AxialChain {
        node_mass_kg: &huge,
        element_stiffness_n_per_m: &big_k,
        bit_spring_n_per_m: 0.0,
    };
    assert!(matches!(
        c.count_below(1.0),
        Err(ModalError::Overflow { .. })
    ));
    // Bands and frequencies.
    assert!(matches!(
        ok.modes_in_band(2.0, 1.0),
        Err(ModalError::BadBand { .. })
    ));
    assert!(matches!(
        ok.modes_in_band(-1.0, 1.0),
        Err(ModalError::BadBand { .. })
    ));
    assert!(matches!(
        ok.modes_in_band(0.0, f64::NAN),
        Err(ModalError::BadFrequency(_))
    ));
    assert!(matches!(
        ok.modes_in_band(0.0, f64::INFINITY),
        Err(ModalError::BadFrequency(_))
    ));
    assert!(matches!(
        ok.count_below(f64::NAN),
        Err(ModalError::BadFrequency(_))
    ));
    assert!(matches!(
        ok.frequencies_in_band(f64::NAN, 1.0),
        Err(ModalError::BadFrequency(_))
    ));
    // A huge finite band edge is fine.
    assert_eq!(ok.modes_in_band(0.0, 1e300).unwrap().len(), 2);
    assert_eq!(ok.count_below(1e300).unwrap(), 2);
    // A band with no mode is fine and empty.
    assert!(ok.modes_in_band(10.0, 20.0).unwrap().is_empty());
    // Messages are readable.
    let msg = with(&[0.0, 1.0, -3.0], &k, 0.0).to_string();
    assert!(msg.contains("node 2") && msg.contains("-3"), "{msg}");
}

#[test]
fn single_node_chain() {
    // One mass on one spring (plus a bit spring): f = sqrt((k + kb)/m)/(2π).
    let m = [0.0, 4.0];
    let k = [100.0];
    let c = AxialChain {
        node_mass_kg: &m,
        element_stiffness_n_per_m: &k,
        bit_spring_n_per_m: 300.0,
    };
    let modes = c.modes_in_band(0.0, 10.0).unwrap();
    assert_eq!(modes.len(), 1);
    assert!(rel(modes[0].frequency_hz, 10.0 / (2.0 * PI)) < 1e-13);
    assert_eq!(modes[0].shape, vec![0.0, 1.0]);
}
