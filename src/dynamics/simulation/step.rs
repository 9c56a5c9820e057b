//! Stepping a [`Simulation`]: one internal step (load, Newmark step with contact states
//! consistent with its end point, statistics, growth check), a communication step of any
//! length, the mesh end points and the dashpots of the contact states.

use super::meshes::MeshRuntime;
use super::Simulation;
use crate::config::Drive;
use crate::dynamics::contact::{
    consistent_step, ContactModel, ContactState, ContactStats, ContactStepper, MeshEnd,
};
use crate::dynamics::growth::GrowthAlarm;
use crate::error::{Error, Result};
use crate::excitation::MeshStiffnessModel;
use std::f64::consts::PI;

impl Simulation {
    /// Takes one step of the internal time step.
    pub fn step(&mut self) -> Result<()> {
        self.step_of(self.dt)
    }

    pub(super) fn step_of(&mut self, h: f64) -> Result<()> {
        self.advance_state(h)?;
        self.outputs_at(true);
        if !self.out.mesh_force_n.iter().all(|x| x.is_finite()) {
            return Err(Error::Numerical(format!(
                "mesh force not finite at t = {} s",
                self.stepper.time()
            )));
        }
        Ok(())
    }

    /// One step of `h` s without the outputs: load, Newmark step with contact states
    /// consistent with its end point, time, statistics and growth check. The stepper checks
    /// that the new state is finite.
    ///
    /// The per-mesh loops read each buffer through a slice of the mesh count taken once (no
    /// bounds check or reload of a `Vec` inside the loop).
    #[inline]
    pub(super) fn advance_state(&mut self, h: f64) -> Result<()> {
        let nm = self.meshes.len();
        let mut now = std::mem::take(&mut self.scratch.now);
        let mut next = std::mem::take(&mut self.pending_angles);
        self.angles_after(0.0, &mut now);
        self.angles_after(h, &mut next);
        // the deflection and rate at the step's start, kept only for a mesh whose stiffness
        // jumps inside the step (the in-step extremes interpolate them); the statistics
        // state, force and gaps at the start
        let exc_now = self.exc.valid && self.exc.angles == now;
        let mut valid = self.exc.valid;
        {
            let stepper = &self.stepper;
            let meshes = &mut self.meshes[..nm];
            let sc = &mut self.scratch.mesh[..nm];
            let states = &mut self.scratch.states[..nm];
            let (exc_s, last_ds) = (&self.exc.s[..nm], &mut self.last_ds[..nm]);
            let (stat, forces) = (&self.stat_state[..nm], &self.forces[..nm]);
            let (gaps, parts) = (&self.gaps[..nm], &self.back_gap_parts[..nm]);
            let contact = &self.contact[..nm];
            for i in 0..nm {
                let m = &mut meshes[i];
                let s_old = if exc_now { exc_s[i] } else { m.position(&now) };
                let s_new = m.position(&next);
                let ds = s_new - s_old;
                if ds != last_ds[i] {
                    last_ds[i] = ds;
                    valid = false;
                }
                let jump = m.jump_in(s_old, s_new);
                let c = &mut sc[i];
                c.s_old = s_old;
                c.jump = jump;
                if jump.is_some() {
                    let (uq, uv) = stepper.spring_q_v(i);
                    c.dq_old = (m.sigma * uq, m.sigma * uv);
                }
                c.from = stat[i];
                c.f_old = forces[i];
                c.gaps_old = gaps[i];
                c.parts_old = parts[i];
                states[i] = contact[i];
            }
        }
        self.exc.valid = valid;
        self.scratch.now = now;
        self.pending_angles = next;
        self.pending_h = h;
        let mut states = std::mem::take(&mut self.scratch.states);
        let laws = std::mem::take(&mut self.laws);
        // every step the iteration takes sets `contact` to the states it tries: when it
        // returns, `contact` holds the states of the step taken
        let report = consistent_step(self, &laws, &mut states);
        self.laws = laws;
        debug_assert!(report.is_err() || self.contact == states);
        self.scratch.states = states;
        self.finish_step(h, report?.consistent)
    }

    /// The rest of [`Self::advance_state`] after the step was taken: energy, drive angle,
    /// end point, statistics, extremes, growth check, the communication step's window.
    #[inline]
    fn finish_step(&mut self, h: f64, consistent: bool) -> Result<()> {
        let nm = self.meshes.len();
        if self.energy.is_some() {
            // the load of this step (k, e at t_{n+1}) is still in d and exc
            self.spring_values();
            let at = self.instant();
            if let Some(acc) = self.energy.as_mut() {
                acc.step(
                    h,
                    self.stepper.q(),
                    self.stepper.v(),
                    &self.spring_k,
                    &self.spring_te,
                    &self.spring_c,
                    at,
                );
            }
        }
        if self.drive == Drive::Speed {
            self.angle_in += self.speed_in * h;
        }
        let t = self.stepper.time();
        self.note_end_point();
        {
            let stepper = &self.stepper;
            let meshes = &self.meshes[..nm];
            let sc = &self.scratch.mesh[..nm];
            let (stat, contact) = (&self.stat_state[..nm], &self.contact[..nm]);
            let (gaps, parts) = (&self.gaps[..nm], &self.back_gap_parts[..nm]);
            let (forces, exc_s) = (&self.forces[..nm], &self.exc.s[..nm]);
            let total = &mut self.contact_total[..nm];
            let window = &mut self.contact_window[..nm];
            let extremes = &mut self.step_extremes[..nm];
            let range = &mut self.force_range[..nm];
            let w = &mut self.step_window;
            let (w_max, w_min) = (&mut w.max_n[..nm], &mut w.min_n[..nm]);
            let (w_mean, w_last) = (&mut w.mean_n[..nm], &mut self.window_last_n[..nm]);
            for i in 0..nm {
                let m = &meshes[i];
                let c = &sc[i];
                let to = stat[i];
                let closing = if to == ContactState::Back {
                    let g_old = recorded_back_gap(m, c.gaps_old[1], c.parts_old);
                    let g = recorded_back_gap(m, gaps[i][1], parts[i]);
                    (g - g_old) / h
                } else {
                    (gaps[i][0] - c.gaps_old[0]) / h
                };
                let from = c.from;
                total[i].record(h, t, from, to, closing, consistent);
                window[i].record(h, t, from, to, closing, consistent);
                // extremes inside the step: end points and the stiffness jumps crossed in
                // contact
                let (f0, f1) = (c.f_old, forces[i]);
                let mut ext = [f0.min(f1), f0.max(f1)];
                if from == ContactState::Drive && contact[i] == ContactState::Drive {
                    if let Some(sj) = c.jump {
                        // the step's end position is the one the jump was looked for with
                        let s_new = exc_s[i];
                        let (uq, uv) = stepper.spring_q_v(i);
                        let th = (sj - c.s_old) / (s_new - c.s_old);
                        let (d, dd) = hermite(c.dq_old, (m.sigma * uq, m.sigma * uv), h, th);
                        let g = d - m.te.value_at(sj);
                        // teeth in contact only push: an interpolated pull at the jump means
                        // they let go for an instant (the linear spring pulls)
                        let floor = if m.law.model == ContactModel::Linear {
                            f64::NEG_INFINITY
                        } else {
                            0.0
                        };
                        for k in [
                            m.stiffness.stiffness_at(sj - 1e-9),
                            m.stiffness.stiffness_at(sj + 1e-9),
                        ] {
                            let f = (k * g + m.dash * dd).max(floor);
                            ext = [ext[0].min(f), ext[1].max(f)];
                        }
                    }
                }
                extremes[i] = ext;
                let r = &mut range[i];
                *r = [r[0].min(ext[0]), r[1].max(ext[1])];
                // the communication step's window (trapezoidal mean from the previous
                // step's force; extremes including the jumps inside the step)
                w_max[i] = w_max[i].max(ext[1]);
                w_min[i] = w_min[i].min(ext[0]);
                w_mean[i] += 0.5 * h * (w_last[i] + f1);
                w_last[i] = f1;
            }
            w.duration_s += h;
        }
        if let Some(a) = self.growth.observe(t, &self.forces) {
            // the window's statistics of this step are kept: the run stops here
            return Err(self.unbounded_error(&a));
        }
        Ok(())
    }

    /// The error of an unbounded response, naming the stage, the time, the speed and the
    /// forces seen.
    pub(super) fn unbounded_error(&self, a: &GrowthAlarm) -> Error {
        let rad_s = match self.drive {
            Drive::Speed => self.speed_in,
            Drive::Torque => self.shaft_speed_now(0),
        };
        let rpm = rad_s * 60.0 / (2.0 * PI);
        let model = self.meshes[a.stage].law.model;
        let maxima: Vec<String> = a
            .maxima_n
            .iter()
            .filter(|x| **x > 0.0)
            .map(|x| format!("{x:.3e}"))
            .collect();
        Error::Unbounded(format!(
            "{} mesh force grew without bound at t = {:.4} s, input speed {:.1} rpm (window maxima {} N over {} ms windows, static force {:.1} N; contact model {}){}",
            crate::report::mesh_label(&self.meshes[a.stage].name),
            a.time_s,
            rpm,
            maxima.join(", "),
            crate::dynamics::growth::WINDOW_S * 1e3,
            a.scale_n,
            model.name(),
            if model == ContactModel::Linear {
                ": the linear mesh is parametrically unstable here (with contact = \"backlash\" the teeth separate and the response stays bounded), or the integration diverged (simulation.time_step_s, simulation.newmark_beta)"
            } else {
                ": the integration diverged (check simulation.time_step_s and simulation.newmark_beta: beta < 1/4 is only conditionally stable) or the model is unstable"
            }
        ))
    }

    /// Integrates exactly `h` seconds: whole internal steps, then one shortened step for the
    /// remainder (two refactorisations of the effective matrix when h is not a multiple).
    /// The outputs are computed once, at the end (nothing reads them in between).
    pub fn advance(&mut self, h: f64) -> Result<()> {
        if !(h.is_finite() && h >= 0.0) {
            return Err(Error::invalid("step size", h, "must be finite and >= 0"));
        }
        let f = &self.out.mesh_force_n;
        self.window_last_n.copy_from_slice(f);
        let w = &mut self.step_window;
        w.max_n.copy_from_slice(f);
        w.min_n.copy_from_slice(f);
        w.mean_n.fill(0.0);
        w.duration_s = 0.0;
        self.contact_window.fill(ContactStats::default());
        let whole = (h / self.dt * (1.0 + 1e-12)).floor();
        let rest = h - whole * self.dt;
        let whole = whole as u64;
        let shortened = rest > 1e-9 * self.dt;
        for k in 0..whole {
            if k + 1 == whole && !shortened {
                self.step_of(self.dt)?;
            } else {
                self.advance_state(self.dt)?;
            }
        }
        if shortened {
            self.stepper
                .set_dt(rest)
                .map_err(|e| Error::Numerical(e.to_string()))?;
            let r = self.step_of(rest);
            self.stepper
                .set_dt(self.dt)
                .map_err(|e| Error::Numerical(e.to_string()))?;
            r?;
        }
        let w = &mut self.step_window;
        for m in &mut w.mean_n {
            *m = if w.duration_s > 0.0 {
                *m / w.duration_s
            } else {
                f64::NAN
            };
        }
        if w.duration_s == 0.0 {
            w.mean_n.copy_from_slice(&self.out.mesh_force_n);
        }
        Ok(())
    }

    /// Records the gaps, forces, deflections and the statistics state of the current end
    /// point (the state iteration's last evaluation when it has one).
    #[inline(always)]
    pub(super) fn note_end_point(&mut self) {
        let nm = self.meshes.len();
        for i in 0..nm {
            if self.end_cache[i].is_none() {
                self.end_cache[i] = Some(self.mesh_end_with_deflection(i));
            }
        }
        let meshes = &self.meshes[..nm];
        let (cache, laws) = (&mut self.end_cache[..nm], &self.laws[..nm]);
        let (contact, exc_s) = (&self.contact[..nm], &self.exc.s[..nm]);
        let (deflection, gaps) = (&mut self.end_deflection[..nm], &mut self.gaps[..nm]);
        let parts = &mut self.back_gap_parts[..nm];
        let (forces, stat) = (&mut self.forces[..nm], &mut self.stat_state[..nm]);
        for i in 0..nm {
            let Some(p) = cache[i].take() else {
                continue;
            };
            let e = p.end;
            deflection[i] = p.deflection;
            gaps[i] = [e.gap_m, e.back_gap_m];
            if e.back_gap_m.is_nan() {
                if let Some(b) = &meshes[i].back {
                    parts[i] = (p.back_deflection, b.origin_cycles - exc_s[i]);
                }
            }
            forces[i] = force_in(contact[i], &e);
            stat[i] = match meshes[i].law.model {
                ContactModel::Linear => laws[i].would_be(&e),
                _ => contact[i],
            };
        }
    }

    /// The integrator's dashpots for the current contact states: a mesh's dashpot acts
    /// along the flank in contact and nowhere in free flight.
    pub(super) fn apply_dashpots(&mut self) {
        for i in 0..self.meshes.len() {
            if self.dash_state[i] == self.contact[i] {
                continue;
            }
            self.set_dashpots(i);
        }
    }

    /// The integrator's dashpots of mesh `i` for its current contact state, whatever it held
    /// before.
    #[inline]
    pub(super) fn set_dashpots(&mut self, i: usize) {
        let st = self.contact[i];
        let m = &self.meshes[i];
        let on = |flank: ContactState| if st == flank { m.dash } else { 0.0 };
        let (drive, back) = (on(ContactState::Drive), on(ContactState::Back));
        self.stepper
            .set_spring_damping(i, drive - self.dash_const[i]);
        if let Some(b) = &m.back {
            self.stepper
                .set_spring_damping(b.spring, back - self.dash_const[b.spring]);
        }
        self.dash_state[i] = st;
    }

    /// Gaps, rates and flank forces of mesh `i` at the integrator's current state with the
    /// excitation last evaluated. The back flank's force is evaluated only where it can
    /// act (its gap closed, or the flank in contact); elsewhere it is reported as 0.
    #[inline]
    pub(super) fn mesh_end_now(&mut self, i: usize) -> MeshEnd {
        self.mesh_end_with_deflection(i).end
    }

    /// [`Self::mesh_end_now`] and the deflections behind it. The back gap is left NaN
    /// where it is open whatever the back-flank TE (its deflection beyond the backlash by
    /// more than the TE can reach) and the flank is not in contact: no law reads it there,
    /// and the TE is not evaluated.
    #[inline(always)]
    pub(super) fn mesh_end_with_deflection(&mut self, i: usize) -> EndPoint {
        let m = &self.meshes[i];
        let (sigma, dash, backlash) = (m.sigma, m.dash, m.law.backlash_m);
        let back_spring = m.back.as_ref().map(|b| b.spring);
        let x = &self.exc;
        let (uq, uv) = self.stepper.spring_q_v(i);
        let deflection = sigma * uq;
        let gap = deflection - x.e[i];
        let drive_force_n = x.k[i] * gap + dash * (sigma * uv);
        let mut back_deflection = 0.0;
        let (back_gap_m, back_force_n) = match back_spring {
            Some(j) => {
                back_deflection = sigma * self.stepper.spring_q(j);
                let in_contact = self.contact[i] == ContactState::Back;
                // |e_b| <= the bound, and the gap db - e_b is rounded monotonically: with
                // db - bound >= -B neither g < -B nor g + B < 0 can hold (the margin covers
                // a table's interpolation rounding)
                let reach = 1.001 * m.te.amplitude_bound();
                if !in_contact && back_deflection - reach >= -backlash {
                    (f64::NAN, 0.0)
                } else {
                    let g = back_deflection - self.back_te(i);
                    let f = if g + backlash < 0.0 || in_contact {
                        let bv = self.stepper.spring_v(j);
                        self.back_stiffness(i) * (g + backlash) + dash * (sigma * bv)
                    } else {
                        0.0
                    };
                    (g, f)
                }
            }
            None => (gap, 0.0),
        };
        let end = MeshEnd {
            gap_m: gap,
            back_gap_m,
            drive_force_n,
            back_force_n,
        };
        EndPoint {
            end,
            deflection,
            back_deflection,
        }
    }

    /// Back-flank TE of mesh `i` (m) at the excitation last evaluated, e(s_b) at the back
    /// flank's position, computed on first use and kept with the excitation.
    pub(super) fn back_te(&mut self, i: usize) -> f64 {
        back_te_of(&self.meshes[i], &mut self.exc.e_back[i], self.exc.s[i])
    }

    /// The back gap of mesh `i` as an end point recorded it (m): `gap`, or where that was
    /// left NaN, its back deflection minus the TE at its back-flank position (`parts`),
    /// the same double as if evaluated then.
    pub(super) fn recorded_back_gap(&self, i: usize, gap: f64, parts: (f64, f64)) -> f64 {
        recorded_back_gap(&self.meshes[i], gap, parts)
    }

    /// Evaluates the back gaps the current end point left NaN (before the TE changes, or
    /// to save them).
    pub(super) fn resolve_back_gaps(&mut self) {
        for i in 0..self.meshes.len() {
            self.gaps[i][1] = self.recorded_back_gap(i, self.gaps[i][1], self.back_gap_parts[i]);
        }
    }

    /// Back-flank stiffness of mesh `i` (N/m) at the excitation last evaluated: the mean
    /// of the drive curve over the dual cell at the back flank's position, computed on
    /// first use and kept with the excitation.
    pub(super) fn back_stiffness(&mut self, i: usize) -> f64 {
        back_stiffness_of(
            &self.meshes[i],
            &mut self.exc.k_back[i],
            self.exc.s[i],
            self.last_ds[i],
        )
    }
}

/// A mesh's end point and the deflections behind it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct EndPoint {
    pub(super) end: MeshEnd,
    /// drive-flank mesh deflection sigma u^T q (m)
    pub(super) deflection: f64,
    /// back-flank deflection sigma u_b^T q (m, 0 without back flanks)
    pub(super) back_deflection: f64,
}

/// [`Simulation::back_te`] of mesh `m` at mesh position `s` (cycles), kept in `cache` (m,
/// NaN until first asked for).
#[inline]
pub(super) fn back_te_of(m: &MeshRuntime, cache: &mut f64, s: f64) -> f64 {
    if !cache.is_nan() {
        return *cache;
    }
    let e = match &m.back {
        Some(b) => m.te.value_at(b.origin_cycles - s),
        None => 0.0,
    };
    *cache = e;
    e
}

/// [`Simulation::back_stiffness`] of mesh `m` at mesh position `s` with mesh advance `ds`
/// per step (cycles), kept in `cache` (N/m, NaN until first asked for).
#[inline]
pub(super) fn back_stiffness_of(m: &MeshRuntime, cache: &mut f64, s: f64, ds: f64) -> f64 {
    if !cache.is_nan() {
        return *cache;
    }
    let k = match &m.back {
        Some(b) => b.ratio * m.back_cell_mean(b.origin_cycles - s, ds),
        None => 0.0,
    };
    *cache = k;
    k
}

/// [`Simulation::recorded_back_gap`] of mesh `m`.
#[inline]
fn recorded_back_gap(m: &MeshRuntime, gap: f64, parts: (f64, f64)) -> f64 {
    if gap.is_nan() {
        parts.0 - m.te.value_at(parts.1)
    } else {
        gap
    }
}

/// The force of a mesh in contact state `st` from its end point (N).
#[inline]
pub(super) fn force_in(st: ContactState, e: &MeshEnd) -> f64 {
    match st {
        ContactState::Drive => e.drive_force_n,
        ContactState::Back => e.back_force_n,
        ContactState::Free => 0.0,
    }
}

/// Cubic Hermite interpolation of (x, x') between (x0, v0) and (x1, v1) over a step `h`
/// at the fraction `th` in [0, 1]: value and rate.
#[inline]
fn hermite((x0, v0): (f64, f64), (x1, v1): (f64, f64), h: f64, th: f64) -> (f64, f64) {
    let (t2, t3) = (th * th, th * th * th);
    let x = (2.0 * t3 - 3.0 * t2 + 1.0) * x0
        + (t3 - 2.0 * t2 + th) * h * v0
        + (-2.0 * t3 + 3.0 * t2) * x1
        + (t3 - t2) * h * v1;
    let dx = ((6.0 * t2 - 6.0 * th) * x0
        + (3.0 * t2 - 4.0 * th + 1.0) * h * v0
        + (-6.0 * t2 + 6.0 * th) * x1
        + (3.0 * t2 - 2.0 * th) * h * v1)
        / h;
    (x, dx)
}

/// The state iteration of [`consistent_step`] on the gearbox: a step is the Newmark step
/// of the pending step length and angles with the given contact states.
impl ContactStepper for Simulation {
    fn take_step(&mut self, states: &[ContactState]) -> Result<()> {
        let n = states.len();
        let mut switch = false;
        {
            let (cache, contact) = (&mut self.end_cache[..n], &mut self.contact[..n]);
            let dash = &self.dash_state[..n];
            for i in 0..n {
                cache[i] = None;
                contact[i] = states[i];
                switch |= dash[i] != states[i];
            }
        }
        if switch {
            self.apply_dashpots();
        }
        let angles = std::mem::take(&mut self.pending_angles);
        self.load_at(&angles);
        self.pending_angles = angles;
        self.stepper
            .step(&self.d, &self.f)
            .map_err(|e| Error::Numerical(e.to_string()))
    }
    fn undo_step(&mut self) {
        self.end_cache.fill(None);
        self.stepper.undo_step();
    }
    fn mesh_end(&mut self, i: usize) -> MeshEnd {
        let p = self.mesh_end_with_deflection(i);
        if let Some(c) = self.end_cache.get_mut(i) {
            *c = Some(p);
        }
        p.end
    }
}
