//! The bearings of a [`super::Simulation`]: each one's stiffness law over the angle of its
//! shaft, and their springs (v and w of every bearing, after the mesh springs).

use crate::error::{Error, Result};
use crate::excitation::BearingStiffness;
use crate::gearbox::Gearbox;
use crate::solve::newmark::SparseVec;

#[derive(Debug, Clone)]
pub(super) struct BearingRuntime {
    pub(super) shaft: usize,
    pub(super) dof: [usize; 2],
    /// stiffness law k(phi) over the shaft angle (N/m)
    pub(super) law: BearingStiffness,
    /// static stiffness of the assembly minus the mean of the law (N/m)
    pub(super) offset: f64,
    /// the previous bearing has the same shaft, law and offset: its stiffness is this one's
    /// (evaluated once)
    pub(super) as_previous: bool,
    /// its stiffness matrix beyond the mean radial stiffness, `K_bearing - k_bs I`, as
    /// [vv, vw, ww] (N/m; zero for an isotropic bearing): constant, in the banded part
    pub(super) stiffness_rest: [f64; 3],
    /// its dampers [c_vv, c_vw, c_ww] (N s/m)
    pub(super) damper: [f64; 3],
    /// `stiffness_rest` or `damper` is nonzero: its force needs the full 2 x 2 matrices
    pub(super) general: bool,
}

impl BearingRuntime {
    /// Stiffness at shaft angle `phi` (rad) (N/m).
    #[inline]
    pub(super) fn stiffness_at(&self, phi: f64) -> f64 {
        self.law.stiffness_at(phi) + self.offset
    }

    /// Force of the bearing on its shaft [F_v, F_w] (N) at radial stiffness `k` (N/m), the
    /// node's displacements `q` (m) and velocities `v` (m/s):
    /// `-(k I + K_bearing - k_bs I) q - C_bearing v`.
    #[inline]
    pub(super) fn force(&self, k: f64, q: [f64; 2], v: [f64; 2]) -> [f64; 2] {
        if !self.general {
            return [-k * q[0], -k * q[1]];
        }
        let [dvv, dvw, dww] = self.stiffness_rest;
        let [cvv, cvw, cww] = self.damper;
        [
            -((k + dvv) * q[0] + dvw * q[1]) - (cvv * v[0] + cvw * v[1]),
            -(dvw * q[0] + (k + dww) * q[1]) - (cvw * v[0] + cww * v[1]),
        ]
    }
}

/// The bearing springs (appended to `springs`: v and w of every bearing) and the bearings'
/// runtime.
pub(super) fn build_bearings(
    gb: &Gearbox,
    springs: &mut Vec<SparseVec>,
) -> Result<Vec<BearingRuntime>> {
    let asm = &gb.assembly;
    let sys = &gb.system;
    let n = asm.n();
    let d = &asm.dofs;
    let mut bearings: Vec<BearingRuntime> = Vec::new();
    for (bi, b) in asm.bearings.iter().enumerate() {
        let dv = d.reduced_of_full(b.full[0]).expect("bearing DOFs are free");
        let dw = d.reduced_of_full(b.full[1]).expect("bearing DOFs are free");
        for i in [dv, dw] {
            springs.push(
                SparseVec::unit(n, i).map_err(|e| Error::Numerical(format!("bearing: {e}")))?,
            );
        }
        let law = gb.train.bearings[bi].stiffness;
        let shaft = sys.bearings[bi].at.shaft;
        let offset = b.k - law.mean();
        let as_previous = bearings
            .last()
            .is_some_and(|p| p.shaft == shaft && p.law == law && p.offset == offset);
        let (km, cm) = (b.k_matrix, b.c_matrix);
        let stiffness_rest = [km[0][0] - b.k, km[0][1], km[1][1] - b.k];
        let damper = [cm[0][0], cm[0][1], cm[1][1]];
        let general = stiffness_rest.iter().chain(&damper).any(|&x| x != 0.0);
        bearings.push(BearingRuntime {
            shaft,
            dof: [dv, dw],
            law,
            offset,
            as_previous,
            stiffness_rest,
            damper,
            general,
        });
    }
    Ok(bearings)
}
