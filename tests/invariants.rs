//! Invariants of the assembled gearbox: symmetry, definiteness, rigid-body modes per boundary,
//! M-orthonormal modes, static equilibrium, positive mesh forces.

mod common;
use common::*;
use gearbox::config::{Config, TorsionBoundary};
use gearbox::gearbox::Gearbox;
use gearbox::model::Formulation;

fn configs() -> Vec<Config> {
    let mut out = Vec::new();
    for f in [Formulation::Paper, Formulation::Timoshenko] {
        for b in [
            TorsionBoundary::Free,
            TorsionBoundary::InputHeld,
            TorsionBoundary::OutputHeld,
            TorsionBoundary::BothHeld,
            TorsionBoundary::Inertias,
        ] {
            let mut c = Config::default();
            c.shaft.formulation = f;
            c.boundary.torsion = b;
            out.push(c);
        }
    }
    out
}

#[test]
fn matrices_are_symmetric_and_mass_positive_definite() {
    for c in configs() {
        let g = Gearbox::new(&c).unwrap();
        let a = &g.assembly;
        assert!(symmetric_error(&a.k) < 1e-14, "K symmetric");
        assert!(symmetric_error(&a.m) < 1e-14, "M symmetric");
        assert!(symmetric_error(&a.c) < 1e-14, "C symmetric");
        assert!(a.m.llt(faer::Side::Lower).is_ok(), "M positive definite");
    }
}

#[test]
fn dof_counts() {
    let mut c = Config::default();
    assert_eq!(
        Gearbox::new(&c).unwrap().assembly.n(),
        95,
        "paper element, output held: 32 x 3 - 1"
    );
    c.shaft.formulation = Formulation::Timoshenko;
    assert_eq!(
        Gearbox::new(&c).unwrap().assembly.n(),
        159,
        "Timoshenko: 32 x 5 - 1"
    );
    c.boundary.torsion = TorsionBoundary::BothHeld;
    assert_eq!(Gearbox::new(&c).unwrap().assembly.n(), 158);
}

#[test]
fn rigid_body_modes_per_torsional_boundary() {
    for c in configs() {
        let expected = match c.boundary.torsion {
            TorsionBoundary::Free | TorsionBoundary::Inertias => 1,
            _ => 0,
        };
        let r = Gearbox::new(&c).unwrap().modes().unwrap();
        assert_eq!(
            r.rigid_body_modes, expected,
            "{:?} {:?}: lowest elastic {} Hz",
            c.shaft.formulation, c.boundary.torsion, r.modes[0].frequency_hz
        );
        assert_eq!(r.modes.len() + r.rigid_body_modes, r.dof);
        assert!(
            r.modes[0].frequency_hz > 10.0,
            "first elastic mode well above the rigid one"
        );
    }
}

#[test]
fn modes_are_m_orthonormal_and_diagonalise_k() {
    for f in [Formulation::Paper, Formulation::Timoshenko] {
        let mut c = Config::default();
        c.shaft.formulation = f;
        let g = Gearbox::new(&c).unwrap();
        let r = g.modes().unwrap();
        let d = &g.assembly.dofs;
        let red =
            |full: &[f64]| -> Vec<f64> { (0..d.n()).map(|i| full[d.full_of_reduced(i)]).collect() };
        let shapes: Vec<Vec<f64>> = r
            .modes
            .iter()
            .take(30)
            .map(|m| red(&m.shape_full))
            .collect();
        // eigen solvers are accurate to eps * ||A||: scale the K tolerance by the largest eigenvalue
        let lam_max = (2.0 * std::f64::consts::PI * r.modes.last().unwrap().frequency_hz).powi(2);
        for (i, a) in shapes.iter().enumerate() {
            for (j, b) in shapes.iter().enumerate() {
                let m = gearbox::solve::linear::quad(&g.assembly.m, a, b);
                let expect = if i == j { 1.0 } else { 0.0 };
                assert!((m - expect).abs() < 1e-9, "{f:?} phi_{i}^T M phi_{j} = {m}");
                let k = gearbox::solve::linear::quad(&g.assembly.k, a, b);
                let w2 = (2.0 * std::f64::consts::PI * r.modes[i].frequency_hz).powi(2);
                let expect = if i == j { w2 } else { 0.0 };
                assert!(
                    (k - expect).abs() < 1e-12 * lam_max + 1e-9 * w2,
                    "{f:?} phi_{i}^T K phi_{j} = {k} vs {expect}"
                );
            }
        }
        for m in &r.modes {
            let s = m.mesh_energy_share + m.bearing_energy_share + m.shaft_energy_share;
            assert!((s - 1.0).abs() < 1e-9, "strain energy shares sum to 1: {s}");
            let k: f64 = m.shaft_kinetic_shares.iter().sum();
            assert!((k - 1.0).abs() < 1e-9, "kinetic shares sum to 1: {k}");
        }
    }
}

#[test]
fn reactions_balance_mesh_forces_and_mesh_forces_are_positive() {
    for c0 in configs() {
        if c0.boundary.torsion == TorsionBoundary::BothHeld {
            continue; // no torque can be applied: statics refuses (tested below)
        }
        for beta in [54.0, 120.0, 180.0, 277.0, 306.0] {
            let mut c = c0.clone();
            c.mesh.phase_angle_deg = beta;
            let g = Gearbox::new(&c).unwrap();
            let r = g.statics().unwrap();
            assert!(
                r.equilibrium_residual_relative < 1e-9,
                "{:?} {:?} beta {beta}: residual {}",
                c.shaft.formulation,
                c.boundary.torsion,
                r.equilibrium_residual_relative
            );
            for (i, f) in r.mesh_forces_n.iter().enumerate() {
                let expect = gearbox::paper::STATIC_MESH_FORCES_N[i];
                assert!(*f > 0.0, "mesh {i} force {f} must be compressive");
                assert!((f - expect).abs() < 0.05, "mesh {i}: {f} vs {expect}");
            }
            // torsional reactions: the held end carries the torque it must; free: about zero
            for t in &r.torsion_reactions {
                let expect = match c.boundary.torsion {
                    TorsionBoundary::OutputHeld => 100.0,
                    TorsionBoundary::InputHeld => 100.0 / c.overall_ratio(),
                    _ => 0.0,
                };
                assert!(
                    (t.torque_n_m.abs() - expect).abs() < 1e-6,
                    "{:?}: {}",
                    c.boundary.torsion,
                    t.torque_n_m
                );
            }
        }
    }
}

#[test]
fn both_held_statics_is_refused_with_reason() {
    let mut c = Config::default();
    c.boundary.torsion = TorsionBoundary::BothHeld;
    let e = Gearbox::new(&c).unwrap().statics().unwrap_err().to_string();
    assert!(e.contains("both_held"), "{e}");
}

#[test]
fn stiffness_factor_scales_torsional_first_mode_as_square_root() {
    // first mode is torsional, governed by shaft torsion: f ~ sqrt(factor) when the mesh is
    // stiff; the bearings (not scaled) couple a little transverse motion in: 2% tolerance
    let f_at = |k: f64| {
        let mut c = Config::default();
        c.shaft.stiffness_factor = k;
        c.mesh.stage1.stiffness_n_per_m = 1e12;
        c.mesh.stage2.stiffness_n_per_m = 1e12;
        Gearbox::new(&c).unwrap().modes().unwrap().modes[0].frequency_hz
    };
    let r = f_at(4.0) / f_at(1.0);
    assert!((r - 2.0).abs() < 0.04, "ratio {r}");
}

#[test]
fn gyroscopic_matrix_is_skew_and_scales_with_spin() {
    let mut c = Config::default();
    c.shaft.formulation = Formulation::Timoshenko;
    let g = Gearbox::new(&c).unwrap();
    let spin = [52.36, -20.94, 6.07];
    let gm = g.assembly.gyroscopic(&g.system, &spin);
    let g2 = g.assembly.gyroscopic(&g.system, &spin.map(|w| 2.0 * w));
    let mut max: f64 = 0.0;
    for i in 0..gm.nrows() {
        for j in 0..gm.ncols() {
            assert!((gm[(i, j)] + gm[(j, i)]).abs() < 1e-18, "skew-symmetric");
            assert!((g2[(i, j)] - 2.0 * gm[(i, j)]).abs() < 1e-15);
            max = max.max(gm[(i, j)].abs());
        }
    }
    assert!(max > 0.0);
    let paper = Gearbox::paper();
    let gp = paper.assembly.gyroscopic(&paper.system, &spin);
    assert!(
        (0..gp.nrows()).all(|i| (0..gp.ncols()).all(|j| gp[(i, j)] == 0.0)),
        "paper element: none"
    );
}
