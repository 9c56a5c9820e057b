//! Building a [`Simulation`] from a [`Gearbox`]: the settings checked, the parts built
//! (meshes, bearings, back flanks, the rigid-rotation projection, the energy accounting, the
//! integrator, the input reaction) and put together, then the start at t = 0.

use super::engine::Engine;
use super::load::Excitation;
use super::outputs::Outputs;
use super::{bearings, energy_terms, engine, meshes, reactions};
use super::{Integrator, Simulation, StepWindow, Tunables};
use crate::config::Drive;
use crate::dynamics::contact::{ContactLaw, ContactModel, ContactState, ContactStats};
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
        let n = asm.n();
        let ratio = gb.shaft_speed_ratios();
        let sv = sys.rotation_sense();
        let sense = [sv[0], sv[1], sv[2]];
        // springs: meshes, then bearings (v, w), then back flanks (backlash model)
        let mut springs = Vec::new();
        let mut c = asm.c.clone();
        let mut meshes = meshes::build_meshes(gb, &mut c, &mut springs)?;
        let bearings = bearings::build_bearings(gb, &mut springs)?;
        meshes::add_back_flanks(gb, &mut meshes, &mut springs)?;
        let (dense_damping, rigid_rmr) =
            engine::project_rigid_rotation(gb, drive, sense, ratio, &mut c);
        let bearing_k: Vec<f64> = asm.bearings.iter().map(|b| b.k).collect();
        let energy = (drive == Drive::Torque).then(|| {
            energy_terms::energy_account(
                gb,
                &meshes,
                &bearings,
                &bearing_k,
                &springs,
                &dense_damping,
                sense,
            )
        });
        let bearing_offset =
            bearing_k.first().copied().unwrap_or(0.0) - gb.bearing_stiffness.mean();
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
            &dense_damping,
            params,
        )?;
        let (shaft_theta, input_dof, output_dof) = reactions::torsion_dofs(gb);
        let input_reaction = reactions::input_reaction(gb, input_dof);
        let t_out = cfg.load.output_torque_n_m;
        let dim = stepper.dim();
        let laws = std::array::from_fn(|i| {
            meshes.get(i).map_or(
                ContactLaw {
                    model: ContactModel::Linear,
                    backlash_m: 0.0,
                },
                |m| m.law,
            )
        });
        // static mesh forces of the configured load (N): the scale of the growth check
        let static_force = {
            let t_in = t_out.abs() / cfg.overall_ratio();
            let r1 = gb.system.gears[gb.system.meshes[0].pinion].base_radius_m;
            let r2 = gb.system.gears[gb.system.meshes[1].pinion].base_radius_m;
            let u1 = cfg.gear.gear1.teeth as f64 / cfg.gear.pinion1.teeth as f64;
            [t_in / r1, t_in * u1 / r2]
        };
        let tun = Tunables::as_built(gb, &meshes);
        let bearing_dofs = bearings
            .iter()
            .zip(&bearing_k)
            .flat_map(|(b, &k)| b.dof.map(|i| (i, k)))
            .collect();
        let mut this = Simulation {
            tun,
            rigid_rmr,
            bearing_dofs,
            stepper,
            integrator,
            base,
            bearing_offset,
            dt: sim.time_step_s,
            drive,
            meshes,
            laws,
            dash_const,
            bearing_law: gb.bearing_stiffness,
            bearings,
            ratio,
            sense,
            shaft_theta,
            input_dof,
            output_dof,
            input_reaction,
            angle_in: 0.0,
            speed_in: cfg.load.input_speed_rpm * 2.0 * PI / 60.0,
            input_torque: t_out / cfg.overall_ratio(),
            load_torque: t_out,
            contact: [ContactState::Drive; 2],
            dash_state: [ContactState::Drive; 2],
            pending: ([0.0; 3], 0.0),
            gaps: [[0.0; 2]; 2],
            back_gap_parts: [(f64::NAN, f64::NAN); 2],
            last_ds: [0.0; 2],
            contact_total: [ContactStats::default(); 2],
            contact_window: [ContactStats::default(); 2],
            step_extremes: [[0.0; 2]; 2],
            growth: GrowthMonitor::new(static_force),
            forces: [0.0; 2],
            end_cache: [None; 2],
            end_deflection: [0.0; 2],
            stat_state: [ContactState::Drive; 2],
            force_range: [[f64::INFINITY, f64::NEG_INFINITY]; 2],
            spring_c: vec![0.0; springs.len()],
            f_base_full: vec![0.0; n],
            f_base: vec![0.0; dim],
            d: vec![0.0; springs.len()],
            f: vec![0.0; dim],
            exc: Excitation::default(),
            out: Outputs::default(),
            energy,
            spring_k: vec![0.0; springs.len()],
            spring_te: vec![0.0; springs.len()],
            energies: Energies::default(),
            step_window: StepWindow::default(),
            window_last_n: [0.0; 2],
        };
        this.start(gb)?;
        Ok(this)
    }

    pub(super) fn start(&mut self, gb: &Gearbox) -> Result<()> {
        let n = gb.assembly.n();
        self.update_base_load();
        let angles = self.nominal_angles(0.0);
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
        self.load_at(angles);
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
                    .map(|m| m.stiffness.stiffness_at(self.position(m, angles)))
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
        let guess = self.contact;
        for i in 0..self.meshes.len().min(2) {
            let end = self.mesh_end_now(i);
            self.contact[i] = self.laws[i].implied(&end);
        }
        if self.contact != guess {
            self.apply_dashpots();
            self.exc.valid = false;
            self.load_at(angles);
            let (q, v) = (self.stepper.q().to_vec(), self.stepper.v().to_vec());
            self.stepper
                .set_state(&q, &v, &self.d, &self.f)
                .map_err(|e| Error::Numerical(format!("initial state: {e}")))?;
        }
        self.end_cache = [None; 2];
        self.note_end_point();
        self.mark_energy();
        self.compute_outputs();
        self.step_extremes = [[self.out.mesh_force_n[0]; 2], [self.out.mesh_force_n[1]; 2]];
        self.growth.restart(self.stepper.time());
        Ok(())
    }
}
