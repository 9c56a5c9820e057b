//! A [`Simulation`]'s complete dynamic state as bytes (FMU states, checkpoints): the
//! integrator's snapshot, drive, energy accounting, statistics, contact and the tunable
//! parameters as applied; little-endian f64/u64, versioned, checked before anything changes.
//!
//! Version 5 adds, after the contact part, the mesh force per mesh at the current time (N,
//! the value the next step's extremes start from) and the force range per mesh since the
//! start (N). A version 4 state still loads: its mesh forces are then evaluated from the
//! restored state (the same value in the speed drive; in the torque drive a step's forces
//! are those of the excitation at its predicted angles, which a version 4 state does not
//! hold) and the force range is left as it was.

use super::{Simulation, Tunables};
use crate::dynamics::contact::{ContactState, ContactStats};
use crate::dynamics::energy::Instant;
use crate::error::{Error, Result};
use crate::solve::newmark::StepperSnapshot;

/// Floats per mesh of the contact part of a saved state: gaps 2, step advance 1, statistics
/// state 1, statistics 2 x 9, step extremes 2; then the growth monitor's.
const CONTACT_FLOATS_PER_MESH: usize = 24;

/// Floats per mesh after the contact part (version 5): mesh force 1, force range 2.
const FORCE_FLOATS_PER_MESH: usize = 3;

/// The format written, and the older one still read (without the mesh forces).
const MAGIC: &[u8; 8] = b"GBSIM005";
const MAGIC_V4: &[u8; 8] = b"GBSIM004";

impl Simulation {
    /// The complete dynamic state as bytes (little-endian f64/u64; versioned).
    pub fn save_state(&self) -> Vec<u8> {
        let s = self.stepper.snapshot();
        let mut b = Vec::with_capacity(16 + 8 * (12 + 3 * s.q.len()));
        b.extend_from_slice(MAGIC);
        b.extend_from_slice(&(s.q.len() as u64).to_le_bytes());
        for x in [
            s.epoch_time,
            s.dt,
            self.angle_in,
            self.speed_in,
            self.input_torque,
            self.load_torque,
        ] {
            b.extend_from_slice(&x.to_le_bytes());
        }
        for x in [s.epoch_step, s.steps]
            .into_iter()
            .chain(self.contact.iter().map(|c| c.index() as u64))
        {
            b.extend_from_slice(&x.to_le_bytes());
        }
        for v in [&s.q, &s.v, &s.a] {
            for x in v.iter() {
                b.extend_from_slice(&x.to_le_bytes());
            }
        }
        // energy accounting: accumulated works (J) and the torques of the last equilibrium
        let acc = self.energy.as_ref().map_or([0.0; 4], |a| a.accumulated());
        let at = self.energy.as_ref().map_or([0.0; 2], |a| a.last_torques());
        let (k, te) = self
            .energy
            .as_ref()
            .map_or((&[][..], &[][..]), |a| a.last_springs());
        let zeros = vec![0.0; self.d.len()];
        let (k, te) = if k.is_empty() {
            (&zeros[..], &zeros[..])
        } else {
            (k, te)
        };
        for x in acc.iter().chain(&at).chain(k).chain(te) {
            b.extend_from_slice(&x.to_le_bytes());
        }
        // mesh-force statistics of the last communication step
        let w = &self.step_window;
        for x in w
            .max_n
            .iter()
            .chain(&w.min_n)
            .chain(&w.mean_n)
            .chain([&w.duration_s])
        {
            b.extend_from_slice(&x.to_le_bytes());
        }
        // contact: gaps, step advance, statistics (total, window), step extremes, growth
        for x in self.contact_floats() {
            b.extend_from_slice(&x.to_le_bytes());
        }
        // the mesh forces now (where the next step's extremes start) and the force range
        for x in self.forces.iter().chain(self.force_range.iter().flatten()) {
            b.extend_from_slice(&x.to_le_bytes());
        }
        // the parameters changed between steps, as applied (variable length, last)
        for x in self.tun.to_floats() {
            b.extend_from_slice(&x.to_le_bytes());
        }
        b
    }

    /// Length of [`Self::contact_floats`].
    fn contact_float_count(&self) -> usize {
        CONTACT_FLOATS_PER_MESH * self.meshes.len() + self.growth.floats()
    }

    /// The contact part of the state as floats (counts are exact in f64 below 2^53).
    pub(super) fn contact_floats(&self) -> impl Iterator<Item = f64> + '_ {
        let stats = |s: &ContactStats| {
            [
                s.time_in_state_s[0],
                s.time_in_state_s[1],
                s.time_in_state_s[2],
                s.separations as f64,
                s.back_impacts as f64,
                s.drive_impacts as f64,
                s.max_impact_speed_m_s,
                s.first_separation_s,
                s.unresolved_steps as f64,
            ]
        };
        let g = self.growth.to_floats();
        let gaps = (0..self.meshes.len()).flat_map(move |i| {
            let [d, b] = self.gaps[i];
            [d, self.recorded_back_gap(i, b, self.back_gap_parts[i])]
        });
        gaps.chain(self.last_ds.iter().copied())
            .chain(self.stat_state.iter().map(|s| s.as_i32() as f64))
            .chain(self.contact_total.iter().flat_map(stats))
            .chain(self.contact_window.iter().flat_map(stats))
            .chain(self.step_extremes.iter().flatten().copied())
            .chain(g)
    }

    /// Reads [`Self::contact_floats`] back; `x` has exactly [`Self::contact_float_count`]
    /// values. Checks everything before it changes anything.
    pub(super) fn set_contact_floats(&mut self, x: &[f64]) -> std::result::Result<(), String> {
        let nm = self.meshes.len();
        let mut growth = self.growth.clone();
        growth.set_floats(&x[CONTACT_FLOATS_PER_MESH * nm..])?;
        let stats = |y: &[f64]| -> std::result::Result<ContactStats, String> {
            let count = |v: f64| {
                if v >= 0.0 && v.fract() == 0.0 {
                    Ok(v as u64)
                } else {
                    Err(format!("contact count {v} is not a whole number >= 0"))
                }
            };
            Ok(ContactStats {
                time_in_state_s: [y[0], y[1], y[2]],
                separations: count(y[3])?,
                back_impacts: count(y[4])?,
                drive_impacts: count(y[5])?,
                max_impact_speed_m_s: y[6],
                first_separation_s: y[7],
                unresolved_steps: count(y[8])?,
            })
        };
        let state = |v: f64| {
            ContactState::from_i64(v as i64)
                .filter(|_| v.fract() == 0.0)
                .ok_or(format!("contact state {v} is not -1, 0 or 1"))
        };
        let stat_state = (0..nm)
            .map(|i| state(x[3 * nm + i]))
            .collect::<std::result::Result<Vec<_>, _>>()?;
        let at = |k: usize| 4 * nm + 9 * k;
        let total = (0..nm)
            .map(|i| stats(&x[at(i)..at(i) + 9]))
            .collect::<std::result::Result<Vec<_>, _>>()?;
        let window = (0..nm)
            .map(|i| stats(&x[at(nm + i)..at(nm + i) + 9]))
            .collect::<std::result::Result<Vec<_>, _>>()?;
        for i in 0..nm {
            self.gaps[i] = [x[2 * i], x[2 * i + 1]];
            self.last_ds[i] = x[2 * nm + i];
            self.step_extremes[i] = [x[22 * nm + 2 * i], x[22 * nm + 2 * i + 1]];
        }
        self.back_gap_parts.fill((f64::NAN, f64::NAN));
        self.stat_state = stat_state;
        self.contact_total = total;
        self.contact_window = window;
        self.growth = growth;
        Ok(())
    }

    /// Restores a state from [`Self::save_state`] of a simulation of the same model.
    pub fn restore_state(&mut self, bytes: &[u8]) -> Result<()> {
        let n = self.stepper.dim();
        let bad = |why: &str| Error::Numerical(format!("simulation state rejected: {why}"));
        let with_forces = match bytes.get(..8) {
            Some(m) if m == MAGIC => true,
            Some(m) if m == MAGIC_V4 => false,
            _ => return Err(bad("unknown format or version")),
        };
        if bytes.len() < 16 {
            return Err(bad("wrong size"));
        }
        let word = |k: usize| -> [u8; 8] { bytes[8 + 8 * k..16 + 8 * k].try_into().unwrap() };
        if u64::from_le_bytes(word(0)) as usize != n {
            return Err(bad("DOF count differs from this model"));
        }
        let r = self.d.len();
        let nm = self.meshes.len();
        // header: dofs, 6 floats, 2 counts, one contact state per mesh; then q, v, a
        let h0 = 9 + nm;
        let contact_floats = self.contact_float_count();
        let force_floats = if with_forces {
            FORCE_FLOATS_PER_MESH * nm
        } else {
            0
        };
        let words = h0 + 3 * n + 6 + 2 * r + 3 * nm + 1 + contact_floats + force_floats;
        if bytes.len() < 8 + 8 * words || (bytes.len() - 8) % 8 != 0 {
            return Err(bad("wrong size"));
        }
        let tail: Vec<f64> = bytes[8 + 8 * words..]
            .chunks_exact(8)
            .map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes")))
            .collect();
        let tun = Tunables::from_floats(&tail, nm).map_err(|why| bad(&why))?;
        let f = |k: usize| f64::from_le_bytes(word(k));
        let u = |k: usize| u64::from_le_bytes(word(k));
        let vec_at = |k: usize| -> Vec<f64> { (0..n).map(|i| f(k + i)).collect() };
        // the first separation time is NaN until one happens (statistics, 2 per mesh)
        let c0 = words - force_floats - contact_floats;
        let may_be_nan = |k: usize| {
            k >= c0 && k - c0 >= 4 * nm && k - c0 < 22 * nm && (k - c0 - 4 * nm) % 9 == 7
        };
        // the force range is [inf, -inf] before the first step
        let r0 = words - force_floats + nm;
        let may_be_infinite = |k: usize| {
            k >= r0
                && f(k)
                    == if (k - r0) % 2 == 0 {
                        f64::INFINITY
                    } else {
                        f64::NEG_INFINITY
                    }
        };
        if let Some(k) = (1..7)
            .chain(h0..words)
            .find(|&k| !f(k).is_finite() && !may_be_nan(k) && !may_be_infinite(k))
        {
            return Err(bad(&format!("value {k} is not finite ({})", f(k))));
        }
        if f(2) != self.dt {
            return Err(bad(&format!(
                "time step {} s differs from this model's {} s",
                f(2),
                self.dt
            )));
        }
        let snap = StepperSnapshot {
            epoch_time: f(1),
            dt: f(2),
            epoch_step: u(7),
            steps: u(8),
            q: vec_at(h0),
            v: vec_at(h0 + n),
            a: vec_at(h0 + 2 * n),
        };
        let state = |v: u64| {
            ContactState::from_i64(v as i64 - 1)
                .ok_or_else(|| bad(&format!("contact state word {v} is not 0, 1 or 2")))
        };
        let contact = (0..nm)
            .map(|i| state(u(9 + i)))
            .collect::<Result<Vec<_>>>()?;
        let floats: Vec<f64> = (c0..words - force_floats).map(f).collect();
        let kept = self.clone();
        if let Err(e) = self.set_tunables(&tun) {
            *self = kept;
            return Err(bad(&format!("its parameters: {e}")));
        }
        if let Err(why) = self.set_contact_floats(&floats) {
            *self = kept;
            return Err(bad(&why));
        }
        if let Err(e) = self.stepper.restore(&snap) {
            *self = kept;
            return Err(bad(&e.to_string()));
        }
        self.contact = contact;
        self.angle_in = f(3);
        self.speed_in = f(4);
        self.input_torque = f(5);
        self.load_torque = f(6);
        self.apply_dashpots();
        self.exc.valid = false;
        self.update_base_load();
        let e0 = h0 + 3 * n;
        let (acc, at) = (
            [f(e0), f(e0 + 1), f(e0 + 2), f(e0 + 3)],
            [f(e0 + 4), f(e0 + 5)],
        );
        if let Some(a) = self.energy.as_mut() {
            let k: Vec<f64> = (0..r).map(|i| f(e0 + 6 + i)).collect();
            let te: Vec<f64> = (0..r).map(|i| f(e0 + 6 + r + i)).collect();
            let mut c = vec![0.0; r];
            for (i, m) in self.meshes.iter().enumerate() {
                match self.contact[i] {
                    ContactState::Drive => c[i] = m.dash,
                    ContactState::Back => {
                        if let Some(b) = &m.back {
                            c[b.spring] = m.dash;
                        }
                    }
                    ContactState::Free => {}
                }
            }
            for cs in &self.couplings {
                c[cs.spring] = self.tun.rayleigh_beta_s * cs.k;
            }
            let (q, v) = (self.stepper.q(), self.stepper.v());
            a.mark(q, v, &k, &te, &c, Instant::default());
            a.set_accumulated(acc);
            a.set_last_torques(at);
        }
        let w0 = e0 + 6 + 2 * r;
        for i in 0..nm {
            self.step_window.max_n[i] = f(w0 + i);
            self.step_window.min_n[i] = f(w0 + nm + i);
            self.step_window.mean_n[i] = f(w0 + 2 * nm + i);
        }
        self.step_window.duration_s = f(w0 + 3 * nm);
        self.compute_outputs();
        if with_forces {
            let f0 = words - force_floats;
            for i in 0..nm {
                self.forces[i] = f(f0 + i);
                self.force_range[i] = [f(r0 + 2 * i), f(r0 + 2 * i + 1)];
            }
        } else {
            self.forces.copy_from_slice(&self.out.mesh_force_n);
        }
        self.check_state()
    }
}
