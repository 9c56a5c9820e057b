//! The constant part of the banded path and where each item of the train goes: the shaft
//! elements, each bearing's stiffness beyond its mean radial stiffness and its dampers, and
//! the couplings whose DOFs lie inside the shaft elements' band go into the banded matrices;
//! the couplings that would widen the band become constant springs of the low-rank part,
//! beside the meshes and the bearings' radial springs.
//!
//! The DOFs stay in their natural order (shaft by shaft, node by node): every shaft's
//! elements keep the band as narrow as the element makes it whatever the topology, because
//! every spring between distant DOFs (a mesh, a back flank, a coupling between shafts that
//! are not neighbours in the file) is a column of the low-rank part, never an entry of the
//! band. A bearing's radial springs carry its mean stiffness k_bs and the ball-pass
//! variation on v and w (the low-rank part, as for an isotropic bearing); the rest of its
//! 2 x 2 stiffness, `K_bearing - k_bs I` (zero for an isotropic bearing), and its 2 x 2
//! damper are constant entries on its node's (v, w) in the band.

use super::bearings::BearingRuntime;
use crate::gearbox::Gearbox;
use crate::solve::newmark::SparseVec;
use faer::Mat;

/// A coupling's spring between two DOFs in the low-rank part: u = e_a - e_b, constant
/// stiffness (N/m or N m/rad) and its index among the simulation's springs.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct CouplingSpring {
    pub(super) spring: usize,
    /// stiffness k (N/m, or N m/rad for a torsional spring)
    pub(super) k: f64,
}

/// The couplings' DOF pairs as reduced indices with their stiffness: both DOFs free, one
/// held (a spring to ground on the other) or both held (nothing).
fn coupling_pairs(gb: &Gearbox) -> Vec<(Option<usize>, Option<usize>, f64)> {
    let asm = &gb.assembly;
    let d = &asm.dofs;
    let mut out = Vec::new();
    for c in &asm.couplings {
        for (i, k) in [(0, c.k_lateral), (1, c.k_lateral), (2, c.k_torsion)] {
            if k != 0.0 {
                out.push((d.reduced_of_full(c.a[i]), d.reduced_of_full(c.b[i]), k));
            }
        }
    }
    out
}

/// Half-bandwidth of the shaft elements and the mass in the reduced DOF order.
fn element_band(kb: &Mat<f64>, m: &Mat<f64>) -> usize {
    let n = kb.nrows();
    let mut band = 0;
    for j in 0..n {
        for i in j + 1..n {
            if kb[(i, j)] != 0.0 || m[(i, j)] != 0.0 {
                band = band.max(i - j);
            }
        }
    }
    band
}

/// The couplings that would widen the band: their springs u = e_a - e_b, appended to
/// `springs` (after every other spring), with their stiffness.
pub(super) fn low_rank_couplings(
    gb: &Gearbox,
    springs: &mut Vec<SparseVec>,
) -> crate::error::Result<Vec<CouplingSpring>> {
    let asm = &gb.assembly;
    let n = asm.n();
    let kb = crate::assembly::reduce(&asm.dofs, &asm.k_shaft_full);
    let band = element_band(&kb, &asm.m);
    let mut out = Vec::new();
    for (a, b, k) in coupling_pairs(gb) {
        if let (Some(a), Some(b)) = (a, b) {
            if a.abs_diff(b) > band {
                let u = SparseVec::new(n, &[(a, 1.0), (b, -1.0)])
                    .map_err(|e| crate::error::Error::Numerical(format!("coupling spring: {e}")))?;
                out.push(CouplingSpring {
                    spring: springs.len(),
                    k,
                });
                springs.push(u);
            }
        }
    }
    Ok(out)
}

/// The constant banded part: `K_b` (shaft elements, each bearing's `K_bearing - k_bs I`,
/// the couplings inside the band) and the damping beside `alpha M + beta K_b`: beta k_bs on
/// every bearing's v and w and the bearings' dampers, as entries (i, j, c) with i >= j
/// (N s/m).
pub(super) struct ConstantPart {
    pub(super) kb: Mat<f64>,
    pub(super) rest: Vec<(usize, usize, f64)>,
}

impl ConstantPart {
    /// `C_b = alpha M + beta K_b + rest` with the system's Rayleigh coefficients.
    pub(super) fn damping(&self, gb: &Gearbox) -> Mat<f64> {
        let asm = &gb.assembly;
        let n = asm.n();
        let (alpha, beta) = (gb.system.rayleigh_alpha_per_s, gb.system.rayleigh_beta_s);
        let mut cb = Mat::from_fn(n, n, |i, j| alpha * asm.m[(i, j)] + beta * self.kb[(i, j)]);
        for &(i, j, c) in &self.rest {
            cb[(i, j)] += c;
            if i != j {
                cb[(j, i)] += c;
            }
        }
        cb
    }

    /// The rest off the diagonal is empty: `C_b` is Rayleigh plus a diagonal.
    pub(super) fn rest_is_diagonal(&self) -> bool {
        self.rest.iter().all(|&(i, j, _)| i == j)
    }
}

/// The rest of the damping beside `alpha M + beta K_b` for Rayleigh coefficient `beta` (s):
/// beta k_bs on each bearing's v and w (its radial springs are in the low-rank part), its
/// dampers (N s/m), as entries (i, j, c), i >= j.
pub(super) fn damping_rest(
    bearings: &[BearingRuntime],
    bearing_k: &[f64],
    beta: f64,
) -> Vec<(usize, usize, f64)> {
    let mut rest = Vec::new();
    for (b, &k) in bearings.iter().zip(bearing_k) {
        let [v, w] = b.dof;
        rest.push((v, v, beta * k));
        rest.push((w, w, beta * k));
        let [cvv, cvw, cww] = b.damper;
        for (i, j, c) in [(v, v, cvv), (w, w, cww), (v.max(w), v.min(w), cvw)] {
            if c != 0.0 {
                rest.push((i, j, c));
            }
        }
    }
    rest
}

/// The constant banded part of `gb` with its bearings (see [`ConstantPart`]).
pub(super) fn constant_part(
    gb: &Gearbox,
    bearings: &[BearingRuntime],
    bearing_k: &[f64],
) -> ConstantPart {
    let asm = &gb.assembly;
    let mut kb = crate::assembly::reduce(&asm.dofs, &asm.k_shaft_full);
    let band = element_band(&kb, &asm.m);
    for b in bearings {
        let [v, w] = b.dof;
        let [dvv, dvw, dww] = b.stiffness_rest;
        if dvv != 0.0 {
            kb[(v, v)] += dvv;
        }
        if dww != 0.0 {
            kb[(w, w)] += dww;
        }
        if dvw != 0.0 {
            kb[(v, w)] += dvw;
            kb[(w, v)] += dvw;
        }
    }
    for (a, b, k) in coupling_pairs(gb) {
        match (a, b) {
            (Some(a), Some(b)) if a.abs_diff(b) <= band => {
                kb[(a, a)] += k;
                kb[(b, b)] += k;
                kb[(a, b)] -= k;
                kb[(b, a)] -= k;
            }
            (Some(i), None) | (None, Some(i)) => kb[(i, i)] += k,
            _ => {}
        }
    }
    ConstantPart {
        kb,
        rest: damping_rest(bearings, bearing_k, gb.system.rayleigh_beta_s),
    }
}
