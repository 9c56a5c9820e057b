//! The excitation and the load of a step: shaft angles, mesh positions, mesh and bearing
//! stiffness and transmission error at those angles (one evaluation per instant), the
//! integrator's spring stiffnesses and the load vector.

use super::engine::Engine;
use super::meshes::MeshRuntime;
use super::step::{back_stiffness_of, back_te_of};
use super::Simulation;
use crate::config::Drive;
use crate::dynamics::contact::ContactState;

/// Excitation evaluated for one set of shaft angles, reused by the outputs of the same
/// instant (speed drive: the angles of the load and of the outputs are bitwise equal).
/// Sized per mesh, bearing and shaft when the simulation is built.
#[derive(Debug, Clone, PartialEq, Default)]
pub(super) struct Excitation {
    pub(super) angles: Vec<f64>,
    pub(super) valid: bool,
    /// mesh stiffness (mean over the step's dual cell) and transmission error per mesh
    pub(super) k: Vec<f64>,
    pub(super) e: Vec<f64>,
    /// back-flank stiffness and TE per mesh (0 without back flanks); both are NaN until
    /// first asked for (see [`Simulation::back_stiffness`], [`Simulation::back_te`]): only a
    /// back flank whose gap can close needs them
    pub(super) k_back: Vec<f64>,
    pub(super) e_back: Vec<f64>,
    /// mesh position per mesh (cycles, not reduced)
    pub(super) s: Vec<f64>,
    /// stiffness per bearing (N/m)
    pub(super) kb: Vec<f64>,
}

impl Excitation {
    /// Buffers for `meshes` meshes, `bearings` bearings and `shafts` shafts.
    pub(super) fn sized(meshes: usize, bearings: usize, shafts: usize) -> Excitation {
        Excitation {
            angles: vec![0.0; shafts],
            valid: false,
            k: vec![0.0; meshes],
            e: vec![0.0; meshes],
            k_back: vec![0.0; meshes],
            e_back: vec![0.0; meshes],
            s: vec![0.0; meshes],
            kb: vec![0.0; bearings],
        }
    }
}

impl Simulation {
    /// Constant part of the load: input torque at the input end (if free), load torque
    /// against the output's rotation at the output end (if free).
    pub(super) fn update_base_load(&mut self) {
        self.f_base_full.fill(0.0);
        if let Some(i) = self.input_dof {
            self.f_base_full[i] += self.input_torque;
        }
        if let Some(o) = self.output_dof {
            self.f_base_full[o] -= self.sense[self.output_shaft] * self.load_torque;
        }
        match &self.stepper {
            Engine::Modal(r) => r.project(&self.f_base_full, &mut self.f_base),
            _ => self.f_base.copy_from_slice(&self.f_base_full),
        }
    }

    /// Shaft angles (own sense, rad) h seconds after the current time into `out` (speed
    /// drive: nominal; torque drive: predicted from the current state). With h = 0 in the
    /// speed drive these are bitwise the angles the previous step's load used.
    #[inline(always)]
    pub(super) fn angles_after(&self, h: f64, out: &mut [f64]) {
        match self.drive {
            Drive::Speed => {
                let a = if h == 0.0 {
                    self.angle_in
                } else {
                    self.angle_in + self.speed_in * h
                };
                for (o, r) in out.iter_mut().zip(&self.ratio) {
                    *o = a * r;
                }
            }
            Drive::Torque => {
                let (q, v) = (self.stepper.q(), self.stepper.v());
                for (s, o) in out.iter_mut().enumerate() {
                    *o = match self.shaft_theta[s] {
                        Some(i) => self.sense[s] * (q[i] + v[i] * h),
                        None => 0.0,
                    };
                }
            }
        }
    }

    /// Mesh position of `m` (cycles, not reduced) at the shaft `angles` (rad).
    #[inline]
    pub(super) fn position(&self, m: &MeshRuntime, angles: &[f64]) -> f64 {
        m.position(angles)
    }

    /// Mesh stiffness (mean over the dual cell of the last step's mesh advance) and TE per
    /// mesh and the stiffness per bearing at `angles` into `self.exc` (cached: one evaluation
    /// per instant, reused by the state iteration and the outputs). The back flanks'
    /// stiffness and TE are left for their first use ([`Self::back_stiffness`],
    /// [`Self::back_te`]).
    #[inline]
    pub(super) fn excitation(&mut self, angles: &[f64]) {
        if !(self.exc.valid && self.exc.angles == angles) {
            self.evaluate_excitation(angles);
        }
    }

    /// [`Self::excitation`] evaluated, in place.
    fn evaluate_excitation(&mut self, angles: &[f64]) {
        self.exc.angles.copy_from_slice(angles);
        self.exc.valid = true;
        let nm = self.meshes.len();
        let x = &mut self.exc;
        let (xs, xk, xe) = (&mut x.s[..nm], &mut x.k[..nm], &mut x.e[..nm]);
        let (k_back, e_back) = (&mut x.k_back[..nm], &mut x.e_back[..nm]);
        let last_ds = &self.last_ds[..nm];
        for (i, m) in self.meshes.iter_mut().enumerate() {
            let s = m.position(angles);
            xs[i] = s;
            xk[i] = m.cell_mean(s, last_ds[i]);
            xe[i] = m.te.value_at(s);
            let unknown = if m.back.is_some() { f64::NAN } else { 0.0 };
            k_back[i] = unknown;
            e_back[i] = unknown;
        }
        let nb = self.bearings.len();
        let kb = &mut x.kb[..nb];
        for (b, br) in self.bearings.iter().enumerate() {
            kb[b] = if br.as_previous && b > 0 {
                kb[b - 1]
            } else {
                br.stiffness_at(angles[br.shaft])
            };
        }
    }

    /// Fills the integrator's spring stiffnesses (k_i(t) minus what its constant matrix
    /// holds) and the load vector for the given angles and the current contact states.
    pub(super) fn load_at(&mut self, angles: &[f64]) {
        self.excitation(angles);
        self.f.copy_from_slice(&self.f_base);
        let nm = self.meshes.len();
        let x = &mut self.exc;
        let (xk, xe, xs) = (&x.k[..nm], &x.e[..nm], &x.s[..nm]);
        let (k_back, e_back) = (&mut x.k_back[..nm], &mut x.e_back[..nm]);
        let (contact, last_ds) = (&self.contact[..nm], &self.last_ds[..nm]);
        let (d, base, f) = (&mut self.d[..], &self.base[..], &mut self.f[..]);
        let stepper = &self.stepper;
        for (i, m) in self.meshes.iter().enumerate() {
            let st = contact[i];
            if st == ContactState::Drive {
                let k = xk[i];
                d[i] = k - base[i];
                let e = xe[i];
                if e != 0.0 {
                    stepper.spring_axpy(i, k * e * m.sigma, f);
                }
            } else {
                d[i] = -base[i];
            }
            if let Some(b) = &m.back {
                let j = b.spring;
                if st == ContactState::Back {
                    let k = back_stiffness_of(m, &mut k_back[i], xs[i], last_ds[i]);
                    let off = back_te_of(m, &mut e_back[i], xs[i]) - m.law.backlash_m;
                    d[j] = k - base[j];
                    stepper.spring_axpy(j, k * off * m.sigma, f);
                } else {
                    d[j] = -base[j];
                }
            }
        }
        let nb = self.bearings.len();
        let (kb, d, base) = (
            &self.exc.kb[..nb],
            &mut self.d[nm..nm + 2 * nb],
            &self.base[nm..nm + 2 * nb],
        );
        for ((&k, d), base) in kb
            .iter()
            .zip(d.chunks_exact_mut(2))
            .zip(base.chunks_exact(2))
        {
            d[0] = k - base[0];
            d[1] = k - base[1];
        }
    }
}
