//! The excitation and the load of a step: shaft angles, mesh positions, mesh and bearing
//! stiffness and transmission error at those angles (one evaluation per instant), the
//! integrator's spring stiffnesses and the load vector.

use super::engine::Engine;
use super::meshes::MeshRuntime;
use super::Simulation;
use crate::config::Drive;
use crate::dynamics::contact::ContactState;
use std::f64::consts::PI;

/// Excitation evaluated for one set of shaft angles, reused by the outputs of the same
/// instant (speed drive: the angles of the load and of the outputs are bitwise equal).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(super) struct Excitation {
    pub(super) angles: [f64; 3],
    pub(super) valid: bool,
    /// mesh stiffness (mean over the step's dual cell) and transmission error per stage
    pub(super) k: [f64; 2],
    pub(super) e: [f64; 2],
    /// back-flank stiffness and TE per stage (0 without back flanks); both are NaN until
    /// first asked for (see [`Simulation::back_stiffness`], [`Simulation::back_te`]): only a
    /// back flank whose gap can close needs them
    pub(super) k_back: [f64; 2],
    pub(super) e_back: [f64; 2],
    /// mesh position per stage (cycles, not reduced)
    pub(super) s: [f64; 2],
    /// bearing stiffness per shaft
    pub(super) kb: [f64; 3],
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
            self.f_base_full[o] -= self.sense[2] * self.load_torque;
        }
        match &self.stepper {
            Engine::Modal(r) => r.project(&self.f_base_full, &mut self.f_base),
            _ => self.f_base.copy_from_slice(&self.f_base_full),
        }
    }

    /// Input angles of each shaft (own sense, rad) at time t in the speed drive, or from the
    /// current state predicted to t in the torque drive.
    pub(super) fn nominal_angles(&self, t: f64) -> [f64; 3] {
        self.angles_after(t - self.stepper.time())
    }

    /// Shaft angles h seconds after the current time (speed drive: nominal; torque drive:
    /// predicted from the current state). With h = 0 in the speed drive these are bitwise
    /// the angles the previous step's load used.
    #[inline]
    pub(super) fn angles_after(&self, h: f64) -> [f64; 3] {
        match self.drive {
            Drive::Speed => {
                let a = if h == 0.0 {
                    self.angle_in
                } else {
                    self.angle_in + self.speed_in * h
                };
                [a * self.ratio[0], a * self.ratio[1], a * self.ratio[2]]
            }
            Drive::Torque => {
                let (q, v) = (self.stepper.q(), self.stepper.v());
                std::array::from_fn(|s| match self.shaft_theta[s] {
                    Some(i) => self.sense[s] * (q[i] + v[i] * h),
                    None => 0.0,
                })
            }
        }
    }

    /// Mesh position of `m` (cycles, not reduced) at the shaft `angles` (rad).
    pub(super) fn position(&self, m: &MeshRuntime, angles: [f64; 3]) -> f64 {
        m.cycles_per_pinion_rev * angles[m.pinion_shaft] / (2.0 * PI) + m.phase_cycles
    }

    /// Mesh stiffness (mean over the dual cell of the last step's mesh advance) and TE per
    /// stage and the bearing stiffness per shaft at `angles` (cached: one evaluation per
    /// instant, reused by the state iteration and the outputs). The back flanks' stiffness
    /// and TE are left for their first use ([`Self::back_stiffness`], [`Self::back_te`]).
    #[inline]
    pub(super) fn excitation(&mut self, angles: [f64; 3]) -> &Excitation {
        if !(self.exc.valid && self.exc.angles == angles) {
            self.evaluate_excitation(angles);
        }
        &self.exc
    }

    /// [`Self::excitation`] evaluated, in place.
    fn evaluate_excitation(&mut self, angles: [f64; 3]) {
        self.exc = Excitation {
            angles,
            valid: true,
            ..Excitation::default()
        };
        for i in 0..self.meshes.len().min(2) {
            let s = self.position(&self.meshes[i], angles);
            let ds = self.last_ds[i];
            let m = &mut self.meshes[i];
            let x = &mut self.exc;
            x.s[i] = s;
            x.k[i] = m.cell_mean(s, ds);
            x.e[i] = m.te.value_at(s);
            if m.back.is_some() {
                x.k_back[i] = f64::NAN;
                x.e_back[i] = f64::NAN;
            }
        }
        for (kb, &a) in self.exc.kb.iter_mut().zip(&angles) {
            *kb = self.bearing_law.stiffness_at(a) + self.bearing_offset;
        }
    }

    /// Fills the integrator's spring stiffnesses (k_i(t) minus what its constant matrix
    /// holds) and the load vector for the given angles and the current contact states.
    pub(super) fn load_at(&mut self, angles: [f64; 3]) {
        let x = self.excitation(angles);
        let (k_drive, e_drive, kb) = (x.k, x.e, x.kb);
        self.f.copy_from_slice(&self.f_base);
        let nm = self.meshes.len();
        for i in 0..nm.min(2) {
            let st = self.contact[i];
            let (k_back, e_back) = if st == ContactState::Back {
                (self.back_stiffness(i), self.back_te(i))
            } else {
                (0.0, 0.0)
            };
            let m = &self.meshes[i];
            if st == ContactState::Drive {
                let k = k_drive[i];
                self.d[i] = k - self.base[i];
                let e = e_drive[i];
                if e != 0.0 {
                    self.stepper.spring_axpy(i, k * e * m.sigma, &mut self.f);
                }
            } else {
                self.d[i] = -self.base[i];
            }
            if let Some(b) = &m.back {
                let j = b.spring;
                if st == ContactState::Back {
                    let k = k_back;
                    self.d[j] = k - self.base[j];
                    let off = e_back - m.law.backlash_m;
                    self.stepper.spring_axpy(j, k * off * m.sigma, &mut self.f);
                } else {
                    self.d[j] = -self.base[j];
                }
            }
        }
        for (b, br) in self.bearings.iter().enumerate() {
            let k = kb[br.shaft];
            self.d[nm + 2 * b] = k - self.base[nm + 2 * b];
            self.d[nm + 2 * b + 1] = k - self.base[nm + 2 * b + 1];
        }
    }
}
