//! Building a [`Simulation`] from a [`Gearbox`]: the settings checked, the parts built
//! (meshes, bearings, back flanks, the rigid-rotation projection, the energy accounting, the
//! integrator, the input reaction) and put together, then the start at t = 0.

use super::engine::Engine;
use super::load::Excitation;
use super::outputs::Outputs;
use super::{bearings, constant_part, energy_terms, engine, meshes, reactions};
use super::{Integrator, MeshScratch, Scratch, Simulation, StepWindow, Tunables};
use crate::config::Drive;
use crate::dynamics::contact::{ContactLaw, ContactModel, ContactState, ContactStats, MAX_MESHES};
use crate::dynamics::energy::Energies;
use crate::dynamics::growth::GrowthMonitor;
use crate::error::{Error, Result};
use crate::excitation::MeshStiffnessModel;
use crate::gearbox::Gearbox;
use crate::model::dof::DofKind;
use crate::solve::newmark::NewmarkParams;
use crate::solve::statics;
use std::f64::consts::PI;

impl Simulation {
    /// As [`Self::new`] with an explicit integrator (the dense reference path for checks and
    /// benchmarks, or a reduction independent of the configuration).
    pub fn with_integrator(gb: &Gearbox, integrator: Integrator) -> Result<Simulation> {
        let cfg = &gb.config;
        let sim = &cfg.simulation;
        let drive = sim.drive;
        cfg.validate_simulation()?;
        let params = NewmarkParams::new(sim.newmark_beta, sim.newmark_gamma, sim.time_step_s)
            .map_err(|e| Error::invalid("simulation", "newmark", e.to_string()))?;
        let asm = &gb.assembly;
        let sys = &gb.system;
        check_time_stepping_covers(sys, integrator)?;
        let n = asm.n();
        let train = &gb.train;
        let ratio: Vec<f64> = train.shafts.iter().map(|s| s.speed_ratio).collect();
        let sense: Vec<f64> = train.shafts.iter().map(|s| s.sense).collect();
        let (nm, nb, ns) = (asm.meshes.len(), asm.bearings.len(), sys.shafts.len());
        if train.meshes.len() != nm || train.bearings.len() != nb || train.shafts.len() != ns {
            return Err(Error::invalid(
                "train",
                format!(
                    "{} meshes, {} bearings, {} shafts",
                    train.meshes.len(),
                    train.bearings.len(),
                    train.shafts.len()
                ),
                format!("must match the system's {nm} meshes, {nb} bearings, {ns} shafts"),
            ));
        }
        if nm > MAX_MESHES {
            return Err(Error::invalid(
                "train",
                format!("{nm} meshes"),
                format!("the time simulation takes at most {MAX_MESHES} meshes"),
            ));
        }
        // springs: meshes, then bearings (v, w), then back flanks (backlash model), then the
        // couplings that would widen the band
        let mut springs = Vec::new();
        let mut c = asm.c.clone();
        let mut meshes = meshes::build_meshes(gb, &mut c, &mut springs)?;
        let bearings = bearings::build_bearings(gb, &mut springs)?;
        meshes::add_back_flanks(gb, &mut meshes, &mut springs)?;
        let couplings = constant_part::low_rank_couplings(gb, &mut springs)?;
        let (dense_damping, rigid_rmr) =
            engine::project_rigid_rotation(gb, drive, &sense, &ratio, &mut c);
        let bearing_k: Vec<f64> = asm.bearings.iter().map(|b| b.k).collect();
        let energy = (drive == Drive::Torque).then(|| {
            energy_terms::energy_account(
                gb,
                &meshes,
                &bearings,
                &bearing_k,
                &couplings,
                &springs,
                &dense_damping,
                &sense,
            )
        });
        let engine::Built {
            engine: stepper,
            base,
            dash_const,
        } = engine::build_engine(
            integrator,
            gb,
            &c,
            &springs,
            &meshes,
            &bearings,
            &bearing_k,
            &couplings,
            &dense_damping,
            params,
        )?;
        let (shaft_theta, input_dof, output_dof) = reactions::torsion_dofs(gb);
        let input_reaction = reactions::input_reaction(gb, input_dof);
        let t_out = cfg.load.output_torque_n_m;
        let dim = stepper.dim();
        let laws: Vec<ContactLaw> = meshes.iter().map(|m| m.law).collect();
        // static mesh forces of the configured load (N): the scale of the growth check; the
        // pinion's shaft carries the input torque over its speed ratio (the whole power
        // through each mesh: an upper bound where a pinion drives two gears)
        let t_in = t_out.abs() / train.overall_ratio;
        let static_force: Vec<f64> = sys
            .meshes
            .iter()
            .map(|ms| {
                let p = &sys.gears[ms.pinion];
                t_in / train.shafts[p.at.shaft].speed_ratio / p.base_radius_m
            })
            .collect();
        let tun = Tunables::as_built(gb, &meshes);
        let output_shaft = train.output_end.shaft;
        let input_torque = t_out / train.overall_ratio;
        // the couplings' springs are constant: k minus what the constant matrix holds
        let mut d = vec![0.0; springs.len()];
        for cs in &couplings {
            d[cs.spring] = cs.k - base[cs.spring];
        }
        let scratch = Scratch {
            now: vec![0.0; ns],
            out: vec![0.0; ns],
            mesh: vec![MeshScratch::default(); nm],
            states: vec![ContactState::Drive; nm],
        };
        let mut this = Simulation {
            tun,
            rigid_rmr,
            bearing_k,
            stepper,
            integrator,
            base,
            dt: sim.time_step_s,
            drive,
            meshes,
            laws,
            dash_const,
            bearings,
            ratio,
            sense,
            shaft_theta,
            output_shaft,
            input_dof,
            output_dof,
            input_reaction,
            angle_in: 0.0,
            speed_in: cfg.load.input_speed_rpm * 2.0 * PI / 60.0,
            input_torque,
            load_torque: t_out,
            contact: vec![ContactState::Drive; nm],
            dash_state: vec![ContactState::Drive; nm],
            pending_angles: vec![0.0; ns],
            pending_h: 0.0,
            gaps: vec![[0.0; 2]; nm],
            back_gap_parts: vec![(f64::NAN, f64::NAN); nm],
            last_ds: vec![0.0; nm],
            contact_total: vec![ContactStats::default(); nm],
            contact_window: vec![ContactStats::default(); nm],
            step_extremes: vec![[0.0; 2]; nm],
            growth: GrowthMonitor::new(&static_force),
            forces: vec![0.0; nm],
            end_cache: vec![None; nm],
            end_deflection: vec![0.0; nm],
            stat_state: vec![ContactState::Drive; nm],
            force_range: vec![[f64::INFINITY, f64::NEG_INFINITY]; nm],
            spring_c: vec![0.0; springs.len()],
            f_base_full: vec![0.0; n],
            f_base: vec![0.0; dim],
            d,
            couplings,
            f: vec![0.0; dim],
            exc: Excitation::sized(nm, nb, ns),
            out: Outputs::sized(nm, nb, ns),
            energy,
            spring_k: vec![0.0; springs.len()],
            spring_te: vec![0.0; springs.len()],
            energies: Energies::default(),
            step_window: StepWindow {
                max_n: vec![0.0; nm],
                min_n: vec![0.0; nm],
                mean_n: vec![0.0; nm],
                duration_s: 0.0,
            },
            window_last_n: vec![0.0; nm],
            scratch,
        };
        this.start(gb)?;
        Ok(this)
    }

    pub(super) fn start(&mut self, gb: &Gearbox) -> Result<()> {
        let n = gb.assembly.n();
        self.update_base_load();
        let mut angles = vec![0.0; self.ratio.len()];
        self.angles_after(0.0, &mut angles);
        // first guess of the contact states from the sign of the load
        let reversed = self.load_torque < 0.0;
        for (c, m) in self.contact.iter_mut().zip(&self.meshes) {
            *c = match (m.law.model, reversed) {
                (ContactModel::Backlash, true) => ContactState::Back,
                (ContactModel::SingleFlank, true) => ContactState::Free,
                _ => ContactState::Drive,
            };
        }
        self.apply_dashpots();
        self.load_at(&angles);
        match self.drive {
            Drive::Speed => {
                self.stepper
                    .set_static(&self.d, &self.f)
                    .map_err(|e| Error::Numerical(format!("static start: {e}")))?;
            }
            Drive::Torque => {
                // static deflection under the balanced torques (rotation gauge at the output end),
                // then the rigid rotation at the initial speed
                let k: Vec<f64> = self
                    .meshes
                    .iter()
                    .map(|m| m.stiffness.stiffness_at(self.position(m, &angles)))
                    .collect();
                let dm = &gb.assembly.dofs;
                // no load (e.g. a fan-law load at rest): the static deflection is zero
                let mut q0: Vec<f64> = if gb.assembly.f_full.iter().all(|&f| f == 0.0) {
                    vec![0.0; n]
                } else {
                    let st = statics::solve_with_mesh_stiffness(&gb.system, &gb.assembly, &k)?;
                    (0..n).map(|i| st.q_full[dm.full_of_reduced(i)]).collect()
                };
                let mut v0 = vec![0.0; n];
                for (node, _) in (0..dm.nodes()).zip(0..) {
                    if let Some(i) = dm.reduced(node, DofKind::Theta) {
                        let s = gb.system.locate(node).shaft;
                        v0[i] = self.sense[s] * self.ratio[s] * self.speed_in;
                    }
                }
                if let Engine::Modal(r) = &self.stepper {
                    q0 = r.coordinates(&gb.assembly.m, &q0);
                    v0 = r.coordinates(&gb.assembly.m, &v0);
                }
                self.stepper
                    .set_state(&q0, &v0, &self.d, &self.f)
                    .map_err(|e| Error::Numerical(format!("initial state: {e}")))?;
            }
        }
        // the states the start implies (gaps closed or open); a0 again if they changed
        let guess = self.contact.clone();
        for i in 0..self.meshes.len() {
            let end = self.mesh_end_now(i);
            self.contact[i] = self.laws[i].implied(&end);
        }
        if self.contact != guess {
            self.apply_dashpots();
            self.exc.valid = false;
            self.load_at(&angles);
            let (q, v) = (self.stepper.q().to_vec(), self.stepper.v().to_vec());
            self.stepper
                .set_state(&q, &v, &self.d, &self.f)
                .map_err(|e| Error::Numerical(format!("initial state: {e}")))?;
        }
        self.end_cache.fill(None);
        self.note_end_point();
        self.mark_energy();
        self.compute_outputs();
        for (e, &f) in self.step_extremes.iter_mut().zip(&self.out.mesh_force_n) {
            *e = [f; 2];
        }
        self.growth.restart(self.stepper.time());
        Ok(())
    }
}

/// Refuses a system the time stepping does not take: a train without a mesh, and bearing
/// dampers in a modal reduction (its damping is modal: Rayleigh and the meshes' own). Every
/// integrator takes couplings and anisotropic bearings; the banded and the dense path take
/// bearing dampers.
fn check_time_stepping_covers(sys: &crate::model::System, integrator: Integrator) -> Result<()> {
    if sys.meshes.is_empty() {
        return Err(Error::invalid(
            "meshes",
            "none",
            "a time simulation needs at least one gear mesh (statics and modes take a shaft alone)",
        ));
    }
    if let Integrator::Modal(_) = integrator {
        if let Some(b) = sys.bearings.iter().find(|b| {
            b.damping_matrix_n_s_per_m
                .iter()
                .flatten()
                .any(|&c| c != 0.0)
        }) {
            return Err(Error::invalid(
                format!("bearings.{}", b.name),
                "a bearing damper",
                "a modal reduction (simulation.reduction = \"modal\") does not take bearing dampers (its damping is modal); the full model (simulation.reduction = \"none\") does",
            ));
        }
    }
    Ok(())
}
