//! The parameters of a [`Simulation`] that may change between two steps, where such a change
//! is physical (a worn or damaged tooth, a damping or backlash what-if, a fault injected
//! mid-run): transmission-error harmonics, mesh damping ratio, backlash, bearing stiffness
//! fluctuation, Rayleigh coefficients. A change applies from the next step on; the state
//! (displacements, velocities, accelerations) carries over. New Rayleigh coefficients
//! refactorise the effective matrix once; everything else is a value in the step's load or
//! in the low-rank part (no refactorisation). Nothing here runs inside a step.

use super::constant_part::damping_rest;
use super::meshes::MeshRuntime;
use super::{Engine, Simulation};
use crate::config::Config;
use crate::dynamics::contact::{back_flank_phase_cycles, ContactLaw};
use crate::error::{Error, Result};
use crate::excitation::{BearingStiffness, TransmissionError};
use crate::gearbox::Gearbox;
use crate::train::Train;

/// The tunable parameters (SI units; TE phases in rad inside [`TransmissionError`]), one
/// entry per mesh of the train.
#[derive(Debug, Clone, PartialEq)]
pub struct Tunables {
    /// Transmission-error harmonics per mesh (amplitudes m, phases rad).
    pub transmission_error: Vec<TransmissionError>,
    /// Mesh damping ratio per mesh (-).
    pub mesh_damping_ratio: Vec<f64>,
    /// Normal backlash per mesh (m).
    pub backlash_m: Vec<f64>,
    /// Bearing stiffness fluctuation amplitude k_a of every bearing (N/m).
    pub bearing_fluctuation_n_per_m: f64,
    /// Rayleigh alpha (1/s) and beta (s).
    pub rayleigh_alpha_per_s: f64,
    pub rayleigh_beta_s: f64,
}

impl Tunables {
    /// The tunable settings of each mesh, after the mesh's key prefix ("mesh.stage1").
    pub const MESH_KEYS: [&'static str; 4] = [
        "te_amplitudes_m",
        "te_phases_deg",
        "damping_ratio",
        "backlash_m",
    ];

    /// The tunable keys that belong to no mesh. The `damping.*` keys resolve to the Rayleigh
    /// coefficients through `damping.mode`.
    pub const SHARED_KEYS: [&'static str; 7] = [
        "bearing.fluctuation_n_per_m",
        "damping.alpha_per_s",
        "damping.beta_s",
        "damping.f1_hz",
        "damping.zeta1",
        "damping.f2_hz",
        "damping.zeta2",
    ];

    /// Configuration keys of `train` whose change between steps is physical (array keys
    /// whole): [`Self::MESH_KEYS`] after each mesh's key prefix, then
    /// [`Self::SHARED_KEYS`].
    pub fn keys(train: &Train) -> Vec<String> {
        train
            .meshes
            .iter()
            .flat_map(|m| {
                Self::MESH_KEYS
                    .iter()
                    .map(move |k| format!("{}.{k}", m.key))
            })
            .chain(Self::SHARED_KEYS.iter().map(|k| k.to_string()))
            .collect()
    }

    /// The forms of the tunable keys, a mesh's written `mesh.<mesh>.<setting>`.
    pub fn key_forms() -> Vec<String> {
        Self::MESH_KEYS
            .iter()
            .map(|k| format!("mesh.<mesh>.{k}"))
            .chain(Self::SHARED_KEYS.iter().map(|k| k.to_string()))
            .collect()
    }

    /// Whether configuration key `key` has the form of a tunable key (of some mesh), without
    /// a train to check the mesh against ([`Self::is_tunable_key`]).
    pub fn is_tunable_key_form(key: &str) -> bool {
        if Self::SHARED_KEYS.contains(&key) {
            return true;
        }
        match key.strip_prefix("mesh.").and_then(|k| k.split_once('.')) {
            Some((mesh, setting)) => !mesh.is_empty() && Self::MESH_KEYS.contains(&setting),
            None => false,
        }
    }

    /// Whether configuration key `key` may change between steps in `train`.
    pub fn is_tunable_key(train: &Train, key: &str) -> bool {
        Self::keys(train).iter().any(|k| k == key)
    }

    /// The tunable values a configuration describes (validated as a whole: the errors name
    /// the configuration key, the value and the rule).
    pub fn from_config(cfg: &Config) -> Result<Tunables> {
        cfg.validate()?;
        let (alpha, beta) = cfg.rayleigh();
        let meshes = crate::train::mesh_settings(cfg)?;
        Ok(Tunables {
            mesh_damping_ratio: meshes.iter().map(|(st, _)| st.damping_ratio).collect(),
            backlash_m: meshes.iter().map(|(st, _)| st.backlash_m).collect(),
            transmission_error: meshes.into_iter().map(|(_, te)| te).collect(),
            bearing_fluctuation_n_per_m: cfg.bearing.fluctuation_n_per_m,
            rayleigh_alpha_per_s: alpha,
            rayleigh_beta_s: beta,
        })
    }

    /// As floats for a saved state: alpha, beta, k_a, then per mesh the damping ratio, the
    /// backlash, the harmonic count n and n amplitudes and n phases.
    pub fn to_floats(&self) -> Vec<f64> {
        let mut x = vec![
            self.rayleigh_alpha_per_s,
            self.rayleigh_beta_s,
            self.bearing_fluctuation_n_per_m,
        ];
        for i in 0..self.transmission_error.len() {
            let te = &self.transmission_error[i];
            x.extend([
                self.mesh_damping_ratio[i],
                self.backlash_m[i],
                te.harmonics() as f64,
            ]);
            x.extend_from_slice(te.amplitudes());
            x.extend_from_slice(te.phases());
        }
        x
    }

    /// Inverse of [`Self::to_floats`] for `meshes` meshes; `Err` says what does not fit.
    pub fn from_floats(x: &[f64], meshes: usize) -> std::result::Result<Tunables, String> {
        let short = || format!("{} parameter values are too few", x.len());
        if x.len() < 3 {
            return Err(short());
        }
        let mut at = 3;
        let mut te = Vec::with_capacity(meshes);
        let mut zeta = Vec::with_capacity(meshes);
        let mut backlash = Vec::with_capacity(meshes);
        for i in 0..meshes {
            let head = x.get(at..at + 3).ok_or_else(short)?;
            let n = head[2];
            if !(n >= 0.0 && n.fract() == 0.0 && n <= 1e6) {
                return Err(format!("harmonic count {n} is not a whole number"));
            }
            let n = n as usize;
            let body = x.get(at + 3..at + 3 + 2 * n).ok_or_else(short)?;
            te.push(TransmissionError::new(&body[..n], &body[n..]).map_err(|e| {
                format!(
                    "transmission error of mesh {} (in the train's order): {e}",
                    i + 1
                )
            })?);
            zeta.push(head[0]);
            backlash.push(head[1]);
            at += 3 + 2 * n;
        }
        if at != x.len() {
            return Err(format!("{} values after the parameters", x.len() - at));
        }
        Ok(Tunables {
            transmission_error: te,
            mesh_damping_ratio: zeta,
            backlash_m: backlash,
            bearing_fluctuation_n_per_m: x[2],
            rayleigh_alpha_per_s: x[0],
            rayleigh_beta_s: x[1],
        })
    }
}

impl Tunables {
    /// The values a simulation of `gb` is built with (its meshes' transmission errors,
    /// backlash and damping ratios, the bearing fluctuation of the first bearing, the
    /// system's Rayleigh coefficients).
    pub(super) fn as_built(gb: &Gearbox, meshes: &[MeshRuntime]) -> Tunables {
        let sys = &gb.system;
        Tunables {
            transmission_error: meshes.iter().map(|m| m.te.clone()).collect(),
            mesh_damping_ratio: meshes.iter().map(|m| m.damping_ratio).collect(),
            backlash_m: meshes.iter().map(|m| m.law.backlash_m).collect(),
            bearing_fluctuation_n_per_m: gb
                .train
                .bearings
                .first()
                .map_or(0.0, |b| b.stiffness.amplitude()),
            rayleigh_alpha_per_s: sys.rayleigh_alpha_per_s,
            rayleigh_beta_s: sys.rayleigh_beta_s,
        }
    }
}

impl Simulation {
    /// The tunable parameters as applied.
    pub fn tunables(&self) -> &Tunables {
        &self.tun
    }

    /// Checks `t` against this simulation without applying it: every value finite and
    /// within its rule, and a Rayleigh change possible for this integrator.
    pub fn check_tunables(&self, t: &Tunables) -> Result<()> {
        let nm = self.meshes.len();
        for (what, len) in [
            ("transmission errors", t.transmission_error.len()),
            ("mesh damping ratios", t.mesh_damping_ratio.len()),
            ("backlashes", t.backlash_m.len()),
        ] {
            if len != nm {
                return Err(Error::invalid(
                    "tunable parameters",
                    format!("{len} {what}"),
                    format!("need one per mesh ({nm})"),
                ));
            }
        }
        for i in 0..nm {
            let m = &self.meshes[i];
            let stage = &m.key;
            ContactLaw::new(m.law.model, t.backlash_m[i], &format!("{stage}.backlash_m"))?;
            let [rp, jp, rg, jg] = m.damping_pair;
            crate::excitation::mesh_damping(t.mesh_damping_ratio[i], m.k_mean, rp, jp, rg, jg)
                .map_err(|e| Error::from(e.in_context(stage)))?;
            let te = &t.transmission_error[i];
            if te.amplitudes().len() != te.phases().len() {
                return Err(Error::invalid(
                    format!("{stage}.te_phases_deg"),
                    te.phases().len(),
                    "needs one phase per amplitude",
                ));
            }
        }
        for br in &self.bearings {
            let b = &br.law;
            BearingStiffness::new(
                b.mean(),
                t.bearing_fluctuation_n_per_m,
                b.ball_pass_factor(),
                b.phase(),
            )
            .map_err(|_| {
                Error::invalid(
                    "bearing.fluctuation_n_per_m",
                    t.bearing_fluctuation_n_per_m,
                    format!(
                        "must be finite and in [0, {}) N/m (below the static bearing stiffness, so that it stays positive)",
                        b.mean()
                    ),
                )
            })?;
        }
        let (alpha, beta) = (t.rayleigh_alpha_per_s, t.rayleigh_beta_s);
        for (key, x) in [("damping.alpha_per_s", alpha), ("damping.beta_s", beta)] {
            if !x.is_finite() {
                return Err(Error::invalid(key, x, "must be finite"));
            }
        }
        let changed = alpha != self.tun.rayleigh_alpha_per_s || beta != self.tun.rayleigh_beta_s;
        if changed && matches!(self.stepper, Engine::Dense(_)) {
            return Err(Error::invalid(
                "damping",
                format!("alpha {alpha} 1/s, beta {beta} s"),
                "the Rayleigh coefficients can change between steps with the banded or the modal integrator only (this run uses the dense reference integrator)",
            ));
        }
        if changed
            && self.drive == crate::config::Drive::Torque
            && self.rigid_rmr.is_none()
            && alpha != 0.0
        {
            return Err(Error::invalid(
                "damping.alpha_per_s",
                alpha,
                "must stay 0 in this torque-drive run: it started without mass-proportional damping, so the projection that keeps that damping off the free rotation was not built",
            ));
        }
        Ok(())
    }

    /// Applies `t` from the next step on (checked first: on error nothing changes). Only the
    /// values that differ are touched; new Rayleigh coefficients refactorise the effective
    /// matrix once. Allocates (between steps only).
    pub fn set_tunables(&mut self, t: &Tunables) -> Result<()> {
        if *t == self.tun {
            return Ok(());
        }
        self.check_tunables(t)?;
        let rayleigh_changed = t.rayleigh_alpha_per_s != self.tun.rayleigh_alpha_per_s
            || t.rayleigh_beta_s != self.tun.rayleigh_beta_s;
        // the back gaps recorded with the old TE, before it changes
        self.resolve_back_gaps();
        let kept = rayleigh_changed.then(|| self.clone());
        let (alpha, beta) = (t.rayleigh_alpha_per_s, t.rayleigh_beta_s);
        for i in 0..self.meshes.len() {
            let m = &mut self.meshes[i];
            m.te = t.transmission_error[i].clone();
            let [rp, jp, rg, jg] = m.damping_pair;
            m.damping =
                crate::excitation::mesh_damping(t.mesh_damping_ratio[i], m.k_mean, rp, jp, rg, jg)
                    .map_err(|e| Error::from(e.in_context(&m.key)))?;
            m.damping_ratio = t.mesh_damping_ratio[i];
            m.dash = beta * m.k_mean + m.damping;
            m.law.backlash_m = t.backlash_m[i];
            if let Some(b) = &mut m.back {
                b.origin_cycles = b.origin_pitch_point
                    + back_flank_phase_cycles(t.backlash_m[i], b.pitch_m, b.pressure_rad);
            }
            self.laws[i] = m.law;
        }
        for br in &mut self.bearings {
            let b = br.law;
            br.law = BearingStiffness::new(
                b.mean(),
                t.bearing_fluctuation_n_per_m,
                b.ball_pass_factor(),
                b.phase(),
            )
            .map_err(|e| Error::from(e.in_context("bearing")))?;
        }
        if rayleigh_changed {
            if let Err(e) = self.apply_rayleigh(alpha, beta) {
                if let Some(k) = kept {
                    *self = k;
                }
                return Err(e);
            }
        }
        self.tun = t.clone();
        self.reapply_dashpots();
        self.exc.valid = false;
        Ok(())
    }

    /// New Rayleigh coefficients in the integrator (one refactorisation), the energy
    /// accounting and the input reaction.
    fn apply_rayleigh(&mut self, alpha: f64, beta: f64) -> Result<()> {
        let n = self.f_base_full.len();
        // beside alpha M + beta K_b: the bearings' beta k_bs and dampers, on the diagonal
        // and across (v, w)
        let mut extra = vec![0.0; n];
        let mut pairs = Vec::new();
        for (i, j, c) in damping_rest(&self.bearings, &self.bearing_k, beta) {
            if i == j {
                extra[i] += c;
            } else {
                pairs.push((i, j, c));
            }
        }
        let g: Vec<f64> = self.rigid_rmr.iter().map(|rmr| -alpha / rmr).collect();
        let num = |e: crate::solve::newmark::NewmarkError| {
            Error::Numerical(format!(
                "new Rayleigh coefficients (alpha {alpha} 1/s, beta {beta} s): {e}"
            ))
        };
        match &mut self.stepper {
            Engine::Banded(s) => {
                s.set_rayleigh(alpha, beta, &extra, &pairs, &g)
                    .map_err(num)?;
                // the low-rank couplings' share of the Rayleigh damping
                for c in &self.couplings {
                    s.set_spring_damping(c.spring, beta * c.k);
                }
            }
            Engine::Modal(s) => s.set_rayleigh(alpha, beta, &g).map_err(num)?,
            Engine::Dense(_) => unreachable!("refused by check_tunables"),
        }
        if let Engine::Modal(_) = self.stepper {
            // the modal damping holds the meshes' beta k_mean
            for i in 0..self.meshes.len() {
                self.dash_const[i] = beta * self.meshes[i].k_mean;
            }
        }
        if let Some(acc) = self.energy.as_mut() {
            acc.set_rayleigh(alpha, beta, &extra, &pairs, &g);
        }
        if let Some(r) = self.input_reaction.as_mut() {
            r.c =
                r.mk.iter()
                    .map(|&(j, m, k)| (j, alpha * m + beta * k))
                    .filter(|&(_, v)| v != 0.0)
                    .collect();
        }
        Ok(())
    }

    /// The integrator's dashpots for the current contact states, whatever it held before
    /// (after a change of the mesh dashpots).
    fn reapply_dashpots(&mut self) {
        for i in 0..self.meshes.len() {
            self.set_dashpots(i);
        }
    }
}
