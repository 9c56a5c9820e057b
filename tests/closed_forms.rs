//! Element and assembly checks against closed-form answers. Each test cites its formula.

mod common;
use common::*;
use gearbox::model::dof::{DofKind, DofMap};
use gearbox::model::Formulation;
use gearbox::solve::linear::solve_spd;
use std::f64::consts::PI;

/// Simply supported Timoshenko beam, mode n with k = n pi / L (Timoshenko 1921; Han, Benaroya
/// & Wei 1999, eq. 60): E I k^4 - rho A w^2 - rho I w^2 k^2 (1 + E/(kappa' G)) +
/// rho^2 I w^4 / (kappa' G) = 0; the lower root in w^2 is the bending frequency.
fn timoshenko_ss_exact_hz(n: usize, l: f64, s: &gearbox::model::shaft::Section) -> f64 {
    let (e, g, rho) = (s.youngs_modulus_pa, s.shear_modulus_pa, s.density_kg_m3);
    let (a, i) = (s.area(), s.second_moment());
    let kg = g / s.shear_coefficient; // kappa' G
    let k = n as f64 * PI / l;
    // a2 w^4 + a1 w^2 + a0 = 0
    let a2 = rho * rho * i / kg;
    let a1 = -(rho * a + rho * i * k * k * (1.0 + e / kg));
    let a0 = e * i * k.powi(4);
    let w2 = (-a1 - (a1 * a1 - 4.0 * a2 * a0).sqrt()) / (2.0 * a2);
    w2.sqrt() / (2.0 * PI)
}

/// v-plane only: w, phi_w and theta held everywhere, v held at both ends.
fn ss_bending_frequencies(elements: usize, l: f64, r: f64) -> Vec<f64> {
    let (sys, asm) = beam(Formulation::Timoshenko, l, elements, steel(r));
    let held = constrained(
        &asm,
        &[DofKind::W, DofKind::PhiW, DofKind::Theta],
        &[(0, DofKind::V), (elements, DofKind::V)],
    );
    frequencies_hz(&sys, &asm, &held)
}

#[test]
fn timoshenko_simply_supported_converges_to_exact_frequency_equation() {
    // thick beam: L / r = 10, shear and rotary inertia matter
    let (l, r) = (0.5, 0.05);
    let s = steel(r);
    // The element's shear strain is constant per element (interdependent interpolation,
    // exact in statics), so with shear the eigenvalue error falls as h^2, not h^4.
    let mut previous = [f64::MAX; 3];
    for elements in [4, 8, 16, 32] {
        let f = ss_bending_frequencies(elements, l, r);
        for n in 1..=3 {
            let err = rel(f[n - 1], timoshenko_ss_exact_hz(n, l, &s));
            assert!(
                err < previous[n - 1],
                "mode {n} error must fall with refinement: {err} at {elements} el."
            );
            if elements == 32 {
                let ratio = previous[n - 1] / err;
                assert!(
                    ratio > 3.7,
                    "mode {n}: second-order convergence expected, error ratio {ratio}"
                );
                assert!(err < 2e-3, "mode {n} error {err} at 32 elements");
            }
            previous[n - 1] = err;
        }
    }
}

#[test]
fn timoshenko_slender_beam_reaches_euler_bernoulli_limit() {
    // Euler-Bernoulli simply supported: f_n = (n pi / L)^2 sqrt(E I / (rho A)) / (2 pi)
    let (l, r) = (2.0, 0.002); // L / r = 1000
    let s = steel(r);
    let f = ss_bending_frequencies(40, l, r);
    for n in 1..=3 {
        let eb = (n as f64 * PI / l).powi(2)
            * (s.youngs_modulus_pa * s.second_moment() / (s.density_kg_m3 * s.area())).sqrt()
            / (2.0 * PI);
        assert!(
            rel(f[n - 1], eb) < 1e-4,
            "mode {n}: {} vs EB {eb}",
            f[n - 1]
        );
    }
}

#[test]
fn paper_element_is_a_shear_beam_fixed_free() {
    // shear beam, fixed-free: f_n = (2n - 1) c / (4 L), c = sqrt(G / (kappa rho))
    let (l, el) = (0.24, 60);
    let s = steel(0.0125);
    let (sys, asm) = beam(Formulation::Paper, l, el, s);
    let held = constrained(&asm, &[DofKind::W, DofKind::Theta], &[(0, DofKind::V)]);
    let f = frequencies_hz(&sys, &asm, &held);
    let c = (s.shear_modulus_pa / (s.shear_coefficient * s.density_kg_m3)).sqrt();
    for n in 1..=2 {
        let exact = (2 * n - 1) as f64 * c / (4.0 * l);
        assert!(
            rel(f[n - 1], exact) < 5e-4,
            "mode {n}: {} vs {exact}",
            f[n - 1]
        );
    }
}

#[test]
fn torsion_rod_fixed_free_gives_c_over_4l_and_3c_over_4l() {
    // torsion rod: f = c / (4 L), 3 c / (4 L), c = sqrt(G / rho); both formulations share it
    let l = 0.18;
    let s = steel(0.0125);
    let c = (s.shear_modulus_pa / s.density_kg_m3).sqrt();
    for formulation in [Formulation::Paper, Formulation::Timoshenko] {
        let (sys, asm) = beam(formulation, l, 60, s);
        let held = constrained(
            &asm,
            &[DofKind::V, DofKind::W, DofKind::PhiV, DofKind::PhiW],
            &[(0, DofKind::Theta)],
        );
        let f = frequencies_hz(&sys, &asm, &held);
        assert!(
            rel(f[0], c / (4.0 * l)) < 5e-4,
            "{formulation:?}: {} vs {}",
            f[0],
            c / (4.0 * l)
        );
        assert!(
            rel(f[1], 3.0 * c / (4.0 * l)) < 5e-4,
            "{formulation:?}: {} vs {}",
            f[1],
            3.0 * c / (4.0 * l)
        );
    }
}

#[test]
fn single_gear_pair_torsional_frequency() {
    // f = sqrt(k_m (r_p^2 / J_p + r_g^2 / J_g)) / (2 pi), transverse motion held
    let (k, rp, rg, jp, jg) = (2.4e8, 0.025372, 0.063429, 2e-4, 3.04e-3);
    let (sys, asm) = gear_pair(k, rp, rg, jp, jg);
    let held = constrained(&asm, &[DofKind::V, DofKind::W], &[]);
    let f = frequencies_hz(&sys, &asm, &held);
    let exact = (k * (rp * rp / jp + rg * rg / jg)).sqrt() / (2.0 * PI);
    assert!(
        f[0].abs() < 1e-3 * exact,
        "rigid rotation of the pair first: {}",
        f[0]
    );
    assert!(rel(f[1], exact) < 1e-6, "{} vs {exact}", f[1]);
}

#[test]
fn timoshenko_cantilever_tip_deflection() {
    // delta = P L^3 / (3 E I) + P L / (kappa' G A), kappa' G A = G A / kappa
    let (l, r, p) = (0.3, 0.02, 1000.0);
    let s = steel(r);
    let (sys, asm) = beam(Formulation::Timoshenko, l, 4, s);
    let held = constrained(
        &asm,
        &[DofKind::W, DofKind::PhiW, DofKind::Theta],
        &[(0, DofKind::V), (0, DofKind::PhiV)],
    );
    let d = DofMap::new(sys.formulation, sys.total_nodes(), &held);
    let k = gearbox::assembly::reduce(&d, &asm.k_full);
    let mut f = vec![0.0; d.n()];
    f[d.reduced(4, DofKind::V).unwrap()] = p;
    let q = solve_spd(&k, &f, "cantilever").unwrap();
    let tip = q[d.reduced(4, DofKind::V).unwrap()];
    let exact = p * l.powi(3) / (3.0 * s.youngs_modulus_pa * s.second_moment())
        + p * l / (s.shear_modulus_pa * s.area() / s.shear_coefficient);
    assert!(rel(tip, exact) < 1e-9, "{tip} vs {exact}");
}

#[test]
fn paper_element_cantilever_is_pure_shear() {
    // shear-only element: delta = P L / (G A / kappa)
    let (l, p) = (0.24, 500.0);
    let s = steel(0.0125);
    let (sys, asm) = beam(Formulation::Paper, l, 12, s);
    let held = constrained(&asm, &[DofKind::W, DofKind::Theta], &[(0, DofKind::V)]);
    let d = DofMap::new(sys.formulation, sys.total_nodes(), &held);
    let k = gearbox::assembly::reduce(&d, &asm.k_full);
    let mut f = vec![0.0; d.n()];
    f[d.reduced(12, DofKind::V).unwrap()] = p;
    let q = solve_spd(&k, &f, "cantilever").unwrap();
    let exact = p * l / (s.shear_modulus_pa * s.area() / s.shear_coefficient);
    assert!(rel(q[d.reduced(12, DofKind::V).unwrap()], exact) < 1e-12);
}
