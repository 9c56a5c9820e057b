//! Modal analysis (seed Section 6.1): (K - omega^2 M) phi = 0 with the mean mesh stiffness.
//!
//! Solved as a standard symmetric problem through the Cholesky factor of M (M = L L^T,
//! A = L^-1 K L^-T, phi = L^-T y), so the shapes come out M-orthonormal. Rigid-body modes
//! (eigenvalue below 1e-10 of the largest) are counted separately. Every elastic mode gets
//! its kind from energy shares: kinetic energy in torsion > 1/2 -> torsional; otherwise
//! bearing strain energy > shaft strain energy -> translational (shafts moving on their
//! bearings), else lateral (shaft bending/shear).

use super::linear::quad;
use crate::assembly::Assembly;
use crate::error::{Error, Result};
use crate::model::dof::DofKind;
use crate::model::System;
use faer::{Mat, Side};
use serde::Serialize;

/// Kind of a mode from its energy distribution.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ModeKind {
    /// Kinetic energy mostly in torsion (the paper's RV, rotational vibration).
    Torsional,
    /// Transverse, strain energy mostly in the shafts (the paper's LV, lateral vibration).
    Lateral,
    /// Transverse, strain energy mostly in the bearings (the paper's TV, translational).
    Translational,
}

impl ModeKind {
    /// The paper's abbreviation (Table 7): RV, LV, TV.
    pub fn paper_code(self) -> &'static str {
        match self {
            ModeKind::Torsional => "RV",
            ModeKind::Lateral => "LV",
            ModeKind::Translational => "TV",
        }
    }
}

/// One elastic mode.
#[derive(Debug, Clone, Serialize)]
pub struct Mode {
    /// Order among the elastic modes, 1-based.
    pub order: usize,
    /// Natural frequency (Hz).
    pub frequency_hz: f64,
    /// Kind from the energy shares.
    pub kind: ModeKind,
    /// Shaft with the largest kinetic energy share.
    pub shaft: String,
    /// Share of the strain energy in the gear meshes (-).
    pub mesh_energy_share: f64,
    /// Share of the strain energy in the bearings (-).
    pub bearing_energy_share: f64,
    /// Share of the strain energy in the shafts (-).
    pub shaft_energy_share: f64,
    /// Share of the kinetic energy in torsional DOFs (-).
    pub torsional_kinetic_share: f64,
    /// Kinetic energy share per shaft, in shaft order (-).
    pub shaft_kinetic_shares: Vec<f64>,
    /// Modal damping ratio of the Rayleigh damping, alpha/(2 omega) + beta omega / 2 (-).
    pub damping_ratio: f64,
    /// M-orthonormal shape on the full DOF vector (held DOFs zero).
    #[serde(skip)]
    pub shape_full: Vec<f64>,
}

/// Result of the modal analysis.
#[derive(Debug, Clone, Serialize)]
pub struct ModalResult {
    /// Number of DOFs.
    pub dof: usize,
    /// Number of rigid-body modes.
    pub rigid_body_modes: usize,
    /// Elastic modes, ascending.
    pub modes: Vec<Mode>,
}

/// Computes every mode of the assembled system.
pub fn solve(sys: &System, asm: &Assembly) -> Result<ModalResult> {
    let n = asm.n();
    let llt = asm
        .m
        .llt(Side::Lower)
        .map_err(|e| Error::Numerical(format!("mass matrix is not positive definite ({e:?})")))?;
    let l = llt.L();
    // A = L^-1 K L^-T: solve L X = K, then L Y = X^T (A symmetric).
    let mut x = asm.k.clone();
    l.solve_lower_triangular_in_place(x.as_mut());
    let mut a = x.transpose().to_owned();
    l.solve_lower_triangular_in_place(a.as_mut());
    let a = Mat::from_fn(n, n, |i, j| 0.5 * (a[(i, j)] + a[(j, i)]));
    let evd = a
        .self_adjoint_eigen(Side::Lower)
        .map_err(|e| Error::Numerical(format!("eigen decomposition failed ({e:?})")))?;
    let lam = evd.S().column_vector();
    let mut y = evd.U().to_owned();
    // phi = L^-T y
    l.transpose().solve_upper_triangular_in_place(y.as_mut());
    let lmax = (0..n).map(|i| lam[i].abs()).fold(0.0, f64::max);
    let tol = 1e-10 * lmax;
    let rigid = (0..n).filter(|&i| lam[i] < tol).count();
    let mut modes = Vec::with_capacity(n - rigid);
    for i in 0..n {
        if lam[i] < tol {
            continue;
        }
        let omega = lam[i].sqrt();
        let phi: Vec<f64> = (0..n).map(|r| y[(r, i)]).collect();
        let shape_full = asm.dofs.expand(&phi);
        modes.push(describe(sys, asm, modes.len() + 1, omega, shape_full));
    }
    Ok(ModalResult {
        dof: n,
        rigid_body_modes: rigid,
        modes,
    })
}

fn describe(sys: &System, asm: &Assembly, order: usize, omega: f64, phi: Vec<f64>) -> Mode {
    let d = &asm.dofs;
    let is_theta = |i: usize| d.describe(i).1 == DofKind::Theta;
    // strain energies (factor 1/2 dropped: only shares are used)
    let shaft_all = quad(&asm.k_shaft_full, &phi, &phi);
    let mesh: f64 = asm
        .meshes
        .iter()
        .map(|m| {
            let p: f64 = (0..6).map(|k| m.u[k] * phi[m.full[k]]).sum();
            m.k_mean * p * p
        })
        .sum();
    let bearing: f64 = asm
        .bearings
        .iter()
        .map(|b| b.k * (phi[b.full[0]].powi(2) + phi[b.full[1]].powi(2)))
        .sum();
    let strain = shaft_all + mesh + bearing;
    let shaft_torsion: f64 = {
        let t: Vec<f64> = phi
            .iter()
            .enumerate()
            .map(|(i, &v)| if is_theta(i) { v } else { 0.0 })
            .collect();
        quad(&asm.k_shaft_full, &t, &t)
    };
    // kinetic energy per DOF: phi_i (M phi)_i
    let mphi: Vec<f64> = (0..phi.len())
        .map(|i| (0..phi.len()).map(|j| asm.m_full[(i, j)] * phi[j]).sum())
        .collect();
    let ke: Vec<f64> = phi.iter().zip(&mphi).map(|(a, b)| a * b).collect();
    let ke_total: f64 = ke.iter().sum();
    let ke_theta: f64 = ke
        .iter()
        .enumerate()
        .filter(|(i, _)| is_theta(*i))
        .map(|(_, e)| e)
        .sum();
    let shaft_ke: Vec<f64> = (0..sys.shafts.len())
        .map(|si| {
            let off = sys.node_offset(si);
            let nodes = off..off + sys.shafts[si].elements + 1;
            ke.iter()
                .enumerate()
                .filter(|(i, _)| nodes.contains(&d.describe(*i).0))
                .map(|(_, e)| e)
                .sum::<f64>()
                / ke_total
        })
        .collect();
    let torsional_share = ke_theta / ke_total;
    let shaft_transverse = shaft_all - shaft_torsion;
    let kind = if torsional_share > 0.5 {
        ModeKind::Torsional
    } else if bearing > shaft_transverse {
        ModeKind::Translational
    } else {
        ModeKind::Lateral
    };
    let dominant = shaft_ke
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.total_cmp(b.1))
        .map(|(i, _)| i)
        .unwrap_or(0);
    Mode {
        order,
        frequency_hz: omega / (2.0 * std::f64::consts::PI),
        kind,
        shaft: sys.shafts[dominant].name.clone(),
        mesh_energy_share: mesh / strain,
        bearing_energy_share: bearing / strain,
        shaft_energy_share: shaft_all / strain,
        torsional_kinetic_share: torsional_share,
        shaft_kinetic_shares: shaft_ke,
        damping_ratio: sys.rayleigh_alpha_per_s / (2.0 * omega) + sys.rayleigh_beta_s * omega / 2.0,
        shape_full: phi,
    }
}
