//! What a [`Simulation`] reports after a step ([`Outputs`]: mesh forces, contact states,
//! transmission errors, bearing forces, shaft speeds, input torque) and the check of the
//! state at a communication point.

use super::step::force_in;
use super::{Simulation, ABSURD_MESH_DEFLECTION_M};
use crate::config::Drive;
use crate::dynamics::contact::ContactState;
use crate::error::{Error, Result};

/// Everything a master or a report reads after a step: one entry per mesh, bearing and
/// shaft of the train, in its order (sized when the simulation is built; a step refills
/// them without allocating).
#[derive(Debug, PartialEq, Default)]
pub struct Outputs {
    /// Simulation time (s).
    pub time_s: f64,
    /// Dynamic mesh force per mesh along the line of action (N): on the drive flanks
    /// k (delta - e) + c delta' (> 0), on the back flanks k_b (delta_b - e_b + B) + c
    /// delta_b' (< 0), 0 in free flight. c is the mesh's whole dashpot (its share of the
    /// Rayleigh damping beta k_mean plus the mesh damping). The linear model's force may be
    /// negative (tension, reported as contact loss).
    pub mesh_force_n: Vec<f64>,
    /// Contact state per mesh: back flank, free, drive flank.
    pub contact_state: Vec<ContactState>,
    /// Dynamic transmission error per mesh: elastic deflection along the line of action
    /// sigma u^T q (m).
    pub transmission_error_m: Vec<f64>,
    /// Mesh stiffness per mesh at the current position (N/m).
    pub mesh_stiffness_n_per_m: Vec<f64>,
    /// Force of each bearing on its shaft [F_v, F_w] (N), bearings in the train's order
    /// (the paper's: input a/b, intermediate a/b, output a/b): its springs and dampers,
    /// `-K_bearing(t) q - C_bearing q'` on its node's (v, w).
    pub bearing_force_n: Vec<[f64; 2]>,
    /// Acceleration of each bearing node [a_v, a_w] (m/s^2).
    pub bearing_acceleration_m_s2: Vec<[f64; 2]>,
    /// Speed of each shaft in its own rotation sense (rad/s).
    pub shaft_speed_rad_s: Vec<f64>,
    /// Angle of each shaft in its own rotation sense (rad).
    pub shaft_angle_rad: Vec<f64>,
    /// Input torque (N m): the applied one (torque drive, or the static input torque of the
    /// output-held speed drive) or the reaction needed to hold the prescribed speed
    /// (input-held speed drive).
    pub input_torque_n_m: f64,
    /// True when the drive flanks of any mesh are apart (free flight or back flank), or the
    /// linear model's force is negative.
    pub contact_loss: bool,
}

impl Clone for Outputs {
    fn clone(&self) -> Self {
        Outputs {
            time_s: self.time_s,
            mesh_force_n: self.mesh_force_n.clone(),
            contact_state: self.contact_state.clone(),
            transmission_error_m: self.transmission_error_m.clone(),
            mesh_stiffness_n_per_m: self.mesh_stiffness_n_per_m.clone(),
            bearing_force_n: self.bearing_force_n.clone(),
            bearing_acceleration_m_s2: self.bearing_acceleration_m_s2.clone(),
            shaft_speed_rad_s: self.shaft_speed_rad_s.clone(),
            shaft_angle_rad: self.shaft_angle_rad.clone(),
            input_torque_n_m: self.input_torque_n_m,
            contact_loss: self.contact_loss,
        }
    }

    /// Field by field, reusing `self`'s buffers (no allocation when the sizes agree).
    fn clone_from(&mut self, o: &Self) {
        self.time_s = o.time_s;
        self.mesh_force_n.clone_from(&o.mesh_force_n);
        self.contact_state.clone_from(&o.contact_state);
        self.transmission_error_m
            .clone_from(&o.transmission_error_m);
        self.mesh_stiffness_n_per_m
            .clone_from(&o.mesh_stiffness_n_per_m);
        self.bearing_force_n.clone_from(&o.bearing_force_n);
        self.bearing_acceleration_m_s2
            .clone_from(&o.bearing_acceleration_m_s2);
        self.shaft_speed_rad_s.clone_from(&o.shaft_speed_rad_s);
        self.shaft_angle_rad.clone_from(&o.shaft_angle_rad);
        self.input_torque_n_m = o.input_torque_n_m;
        self.contact_loss = o.contact_loss;
    }
}

impl Outputs {
    /// Zeros for `meshes` meshes, `bearings` bearings and `shafts` shafts.
    pub fn sized(meshes: usize, bearings: usize, shafts: usize) -> Outputs {
        Outputs {
            time_s: 0.0,
            mesh_force_n: vec![0.0; meshes],
            contact_state: vec![ContactState::default(); meshes],
            transmission_error_m: vec![0.0; meshes],
            mesh_stiffness_n_per_m: vec![0.0; meshes],
            bearing_force_n: vec![[0.0; 2]; bearings],
            bearing_acceleration_m_s2: vec![[0.0; 2]; bearings],
            shaft_speed_rad_s: vec![0.0; shafts],
            shaft_angle_rad: vec![0.0; shafts],
            input_torque_n_m: 0.0,
            contact_loss: false,
        }
    }
}

impl Simulation {
    pub(super) fn compute_outputs(&mut self) {
        self.outputs_at(false);
    }

    /// The outputs of the current time; `after_step`: right after [`Self::advance_state`],
    /// whose end-point forces and deflections are then reused where the outputs see the
    /// same excitation.
    pub(super) fn outputs_at(&mut self, after_step: bool) {
        let mut angles = std::mem::take(&mut self.scratch.out);
        self.angles_after(0.0, &mut angles);
        // the end point's excitation is the outputs' one (speed drive: the same angles)
        let reuse = after_step && self.exc.valid && self.exc.angles == angles;
        if !reuse {
            self.excitation(&angles);
        }
        self.out.time_s = self.stepper.time();
        let nm = self.meshes.len();
        if !reuse {
            for i in 0..nm {
                let end = self.mesh_end_now(i);
                let uq = self.stepper.spring_q(i);
                self.out.mesh_force_n[i] = force_in(self.contact[i], &end);
                self.out.transmission_error_m[i] = self.meshes[i].sigma * uq;
            }
        }
        let mut loss = false;
        {
            let o = &mut self.out;
            let (force, deflection) =
                (&mut o.mesh_force_n[..nm], &mut o.transmission_error_m[..nm]);
            let (state, stiffness) = (
                &mut o.contact_state[..nm],
                &mut o.mesh_stiffness_n_per_m[..nm],
            );
            let (contact, k, k_back) = (
                &self.contact[..nm],
                &self.exc.k[..nm],
                &self.exc.k_back[..nm],
            );
            let (end_force, end_deflection) = (&self.forces[..nm], &self.end_deflection[..nm]);
            for i in 0..nm {
                if reuse {
                    force[i] = end_force[i];
                    deflection[i] = end_deflection[i];
                }
                let c = contact[i];
                loss |= c != ContactState::Drive || force[i] < 0.0;
                state[i] = c;
                stiffness[i] = if c == ContactState::Back {
                    k_back[i]
                } else {
                    k[i]
                };
            }
        }
        let (q, v, a) = (self.stepper.q(), self.stepper.v(), self.stepper.a());
        let o = &mut self.out;
        let nb = self.bearings.len();
        let (kb, bf) = (&self.exc.kb[..nb], &mut o.bearing_force_n[..nb]);
        let ba = &mut o.bearing_acceleration_m_s2[..nb];
        let rows = self
            .bearings
            .iter()
            .zip(kb)
            .zip(bf.iter_mut().zip(ba.iter_mut()));
        for ((br, &k), (force, acceleration)) in rows {
            let [i, j] = br.dof;
            *force = if br.general {
                br.force(k, [q[i], q[j]], [v[i], v[j]])
            } else {
                [-k * q[i], -k * q[j]]
            };
            *acceleration = [a[i], a[j]];
        }
        let ns = self.ratio.len();
        let (theta, sense, ratio) = (
            &self.shaft_theta[..ns],
            &self.sense[..ns],
            &self.ratio[..ns],
        );
        let (angle, speed) = (&mut o.shaft_angle_rad[..ns], &mut o.shaft_speed_rad_s[..ns]);
        let nominal = &angles[..ns];
        for s in 0..ns {
            let (dev_angle, dev_speed) = match theta[s] {
                Some(i) => (sense[s] * q[i], sense[s] * v[i]),
                None => (0.0, 0.0),
            };
            match self.drive {
                Drive::Speed => {
                    angle[s] = nominal[s] + dev_angle;
                    speed[s] = ratio[s] * self.speed_in + dev_speed;
                }
                Drive::Torque => {
                    angle[s] = dev_angle;
                    speed[s] = dev_speed;
                }
            }
        }
        o.input_torque_n_m = match &self.input_reaction {
            Some(r) => r.torque(q, v, a),
            None => self.input_torque,
        };
        o.contact_loss = loss;
        self.scratch.out = angles;
        if let Some(acc) = self.energy.as_mut() {
            self.energies = acc.energies();
        }
    }

    /// Speed of shaft `s` now (rad/s): nominal plus vibration in the speed drive, the
    /// computed one in the torque drive.
    pub(super) fn shaft_speed_now(&self, s: usize) -> f64 {
        let dev = self.shaft_theta[s].map_or(0.0, |i| self.sense[s] * self.stepper.v()[i]);
        match self.drive {
            Drive::Speed => self.ratio[s] * self.speed_in + dev,
            Drive::Torque => dev,
        }
    }

    /// Checks the state at a communication point (not per internal step): every displacement,
    /// velocity and acceleration finite, every output finite, and each mesh deflection below
    /// [`ABSURD_MESH_DEFLECTION_M`]. `Err` names the first offending quantity, its value and the
    /// time: the integration diverged (e.g. `simulation.newmark_beta` < 1/4 with a time step
    /// beyond the stability limit) or the model is singular (no mass to hold a DOF).
    pub fn check_state(&self) -> Result<()> {
        let t = self.stepper.time();
        let bad = |what: String, x: f64, rule: &str| {
            Err(Error::Numerical(format!(
                "{what} = {x:e} at t = {t} s: {rule} (the integration diverged or the model is singular; check simulation.time_step_s, simulation.newmark_beta and the masses)"
            )))
        };
        for (name, unit, xs) in [
            ("displacement", "m or rad", self.stepper.q()),
            ("velocity", "m/s or rad/s", self.stepper.v()),
            ("acceleration", "m/s^2 or rad/s^2", self.stepper.a()),
        ] {
            if let Some((i, &x)) = xs.iter().enumerate().find(|(_, x)| !x.is_finite()) {
                return bad(
                    format!("{name} of reduced DOF {i} ({unit})"),
                    x,
                    "not finite",
                );
            }
        }
        let o = &self.out;
        let outputs = o
            .mesh_force_n
            .iter()
            .chain(&o.transmission_error_m)
            .chain(&o.mesh_stiffness_n_per_m)
            .chain(o.bearing_force_n.iter().flatten())
            .chain(o.bearing_acceleration_m_s2.iter().flatten())
            .chain(&o.shaft_speed_rad_s)
            .chain(&o.shaft_angle_rad)
            .chain([&o.input_torque_n_m]);
        if let Some(&x) = outputs.clone().find(|x| !x.is_finite()) {
            return bad("an output".into(), x, "not finite");
        }
        for (i, &d) in o.transmission_error_m.iter().enumerate() {
            if d.abs() > ABSURD_MESH_DEFLECTION_M {
                return bad(
                    format!(
                        "mesh deflection of {} (m)",
                        crate::report::mesh_words(&self.meshes[i].name)
                    ),
                    d,
                    &format!(
                        "|deflection| > {ABSURD_MESH_DEFLECTION_M} m is absurd for gear teeth"
                    ),
                );
            }
        }
        Ok(())
    }

    /// Outputs at the current time.
    pub fn outputs(&self) -> &Outputs {
        &self.out
    }
}
