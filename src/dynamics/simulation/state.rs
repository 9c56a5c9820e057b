//! A [`Simulation`]'s complete dynamic state as bytes (FMU states, checkpoints): the
//! integrator's snapshot, drive, energy accounting, statistics, contact and the tunable
//! parameters as applied; little-endian f64/u64, versioned, checked before anything changes.

use super::{Simulation, StepWindow, Tunables};
use crate::dynamics::contact::{ContactState, ContactStats};
use crate::dynamics::energy::Instant;
use crate::dynamics::growth::GrowthMonitor;
use crate::error::{Error, Result};
use crate::solve::newmark::StepperSnapshot;

/// Floats of the contact part of a saved state: gaps 4, step advance 2, statistics states
/// 2, statistics 4 x 9, step extremes 4, growth monitor.
const CONTACT_FLOATS: usize = 48 + GrowthMonitor::FLOATS;

impl Simulation {
    /// The complete dynamic state as bytes (little-endian f64/u64; versioned).
    pub fn save_state(&self) -> Vec<u8> {
        let s = self.stepper.snapshot();
        let mut b = Vec::with_capacity(16 + 8 * (12 + 3 * s.q.len()));
        b.extend_from_slice(b"GBSIM004");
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
        for x in [
            s.epoch_step,
            s.steps,
            self.contact[0].index() as u64,
            self.contact[1].index() as u64,
        ] {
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
        // the parameters changed between steps, as applied (variable length, last)
        for x in self.tun.to_floats() {
            b.extend_from_slice(&x.to_le_bytes());
        }
        b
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
        let gaps = std::array::from_fn::<_, 2, _>(|i| {
            let [d, b] = self.gaps[i];
            [d, self.recorded_back_gap(i, b, self.back_gap_parts[i])]
        });
        gaps.into_iter()
            .flatten()
            .chain(self.last_ds)
            .chain(self.stat_state.map(|s| s.as_i32() as f64))
            .chain(self.contact_total.iter().flat_map(stats))
            .chain(self.contact_window.iter().flat_map(stats))
            .chain(self.step_extremes.into_iter().flatten())
            .chain(g)
    }

    /// Reads [`Self::contact_floats`] back; `x` has exactly [`CONTACT_FLOATS`] values.
    /// Checks everything before it changes anything.
    pub(super) fn set_contact_floats(&mut self, x: &[f64]) -> std::result::Result<(), String> {
        let mut growth = self.growth.clone();
        growth.set_floats(&x[48..])?;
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
        let stat_state = [state(x[6])?, state(x[7])?];
        let total = [stats(&x[8..17])?, stats(&x[17..26])?];
        let window = [stats(&x[26..35])?, stats(&x[35..44])?];
        self.gaps = [[x[0], x[1]], [x[2], x[3]]];
        self.back_gap_parts = [(f64::NAN, f64::NAN); 2];
        self.last_ds = [x[4], x[5]];
        self.stat_state = stat_state;
        self.contact_total = total;
        self.contact_window = window;
        self.step_extremes = [[x[44], x[45]], [x[46], x[47]]];
        self.growth = growth;
        Ok(())
    }

    /// Restores a state from [`Self::save_state`] of a simulation of the same model.
    pub fn restore_state(&mut self, bytes: &[u8]) -> Result<()> {
        let n = self.stepper.dim();
        let bad = |why: &str| Error::Numerical(format!("simulation state rejected: {why}"));
        if bytes.len() < 16 || &bytes[..8] != b"GBSIM004" {
            return Err(bad("unknown format or version"));
        }
        let word = |k: usize| -> [u8; 8] { bytes[8 + 8 * k..16 + 8 * k].try_into().unwrap() };
        if u64::from_le_bytes(word(0)) as usize != n {
            return Err(bad("DOF count differs from this model"));
        }
        let r = self.d.len();
        let words = 11 + 3 * n + 6 + 2 * r + 7 + CONTACT_FLOATS;
        if bytes.len() < 8 + 8 * words || (bytes.len() - 8) % 8 != 0 {
            return Err(bad("wrong size"));
        }
        let tail: Vec<f64> = bytes[8 + 8 * words..]
            .chunks_exact(8)
            .map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes")))
            .collect();
        let tun = Tunables::from_floats(&tail).map_err(|why| bad(&why))?;
        let f = |k: usize| f64::from_le_bytes(word(k));
        let u = |k: usize| u64::from_le_bytes(word(k));
        let vec_at = |k: usize| -> Vec<f64> { (0..n).map(|i| f(k + i)).collect() };
        // the first separation time is NaN until one happens (statistics, 2 x 2 places)
        let c0 = words - CONTACT_FLOATS;
        let may_be_nan = |k: usize| k >= c0 && [15, 24, 33, 42].contains(&(k - c0));
        if let Some(k) = (1..7)
            .chain(11..words)
            .find(|&k| !f(k).is_finite() && !may_be_nan(k))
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
            q: vec_at(11),
            v: vec_at(11 + n),
            a: vec_at(11 + 2 * n),
        };
        let state = |v: u64| {
            ContactState::from_i64(v as i64 - 1)
                .ok_or_else(|| bad(&format!("contact state word {v} is not 0, 1 or 2")))
        };
        let contact = [state(u(9))?, state(u(10))?];
        let floats: Vec<f64> = (c0..words).map(f).collect();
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
        let e0 = 11 + 3 * n;
        let (acc, at) = (
            [f(e0), f(e0 + 1), f(e0 + 2), f(e0 + 3)],
            [f(e0 + 4), f(e0 + 5)],
        );
        if let Some(a) = self.energy.as_mut() {
            let k: Vec<f64> = (0..r).map(|i| f(e0 + 6 + i)).collect();
            let te: Vec<f64> = (0..r).map(|i| f(e0 + 6 + r + i)).collect();
            let mut c = vec![0.0; r];
            for (i, m) in self.meshes.iter().enumerate().take(2) {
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
            let (q, v) = (self.stepper.q(), self.stepper.v());
            a.mark(q, v, &k, &te, &c, Instant::default());
            a.set_accumulated(acc);
            a.set_last_torques(at);
        }
        let w0 = e0 + 6 + 2 * r;
        self.step_window = StepWindow {
            max_n: [f(w0), f(w0 + 1)],
            min_n: [f(w0 + 2), f(w0 + 3)],
            mean_n: [f(w0 + 4), f(w0 + 5)],
            duration_s: f(w0 + 6),
        };
        self.compute_outputs();
        self.check_state()
    }
}
