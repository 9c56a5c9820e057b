//! What a [`Simulation`] gives the energy accounting of the torque drive ([`EnergyAccount`]):
//! the model's own M, C and K_shaft, the spring stiffnesses, transmission-error forces and
//! dashpots of each load, the torques of each instant.

use super::bearings::BearingRuntime;
use super::constant_part::CouplingSpring;
use super::meshes::MeshRuntime;
use super::Simulation;
use crate::dynamics::contact::ContactState;
use crate::dynamics::energy::{Energies, EnergyAccount, Instant};
use crate::gearbox::Gearbox;
use crate::model::dof::DofKind;
use crate::solve::newmark::{SparseVec, SymBand};

/// The energy accounting of the torque drive: the model's own M, C and K_shaft (see
/// `dynamics/energy.rs`), independent of the integrator, with the springs, the meshes'
/// dashpots and the dense damping terms.
pub(super) fn energy_account(
    gb: &Gearbox,
    meshes: &[MeshRuntime],
    bearings: &[BearingRuntime],
    bearing_k: &[f64],
    couplings: &[CouplingSpring],
    springs: &[SparseVec],
    dense_damping: &[(Vec<f64>, f64)],
    sense: &[f64],
) -> Box<EnergyAccount> {
    let asm = &gb.assembly;
    let sys = &gb.system;
    let d = &asm.dofs;
    let part = super::constant_part::constant_part(gb, bearings, bearing_k);
    let (kb, cb) = (&part.kb, part.damping(gb));
    let dash =
        super::engine::spring_dashpots(meshes, couplings, sys.rayleigh_beta_s, springs.len());
    let theta_end =
        |shaft: usize, node: usize| d.reduced(sys.node_offset(shaft) + node, DofKind::Theta);
    Box::new(EnergyAccount::new(
        SymBand::from_dense(&asm.m),
        SymBand::from_dense(&cb),
        SymBand::from_dense(kb),
        springs.to_vec(),
        dash,
        dense_damping.to_vec(),
        theta_end(gb.train.input_end.shaft, gb.train.input_end.node),
        theta_end(gb.train.output_end.shaft, gb.train.output_end.node),
        sense[gb.train.output_end.shaft],
    ))
}

impl Simulation {
    /// Full spring stiffnesses, TE force magnitudes and dashpots of the last load (energy
    /// accounting).
    pub(super) fn spring_values(&mut self) {
        for (i, (k, (d, b))) in self
            .spring_k
            .iter_mut()
            .zip(self.d.iter().zip(&self.base))
            .enumerate()
        {
            *k = d + b;
            self.spring_te[i] = 0.0;
            self.spring_c[i] = 0.0;
        }
        // the couplings of the low-rank part: their share of the Rayleigh damping
        for c in &self.couplings {
            self.spring_c[c.spring] = self.tun.rayleigh_beta_s * c.k;
        }
        for i in 0..self.meshes.len() {
            let (k_back, e_back) = if self.contact[i] == ContactState::Back {
                (self.back_stiffness(i), self.back_te(i))
            } else {
                (0.0, 0.0)
            };
            let m = &self.meshes[i];
            match self.contact[i] {
                ContactState::Drive => {
                    self.spring_te[i] = self.exc.k[i] * self.exc.e[i] * m.sigma;
                    self.spring_c[i] = m.dash;
                }
                ContactState::Back => {
                    if let Some(b) = &m.back {
                        self.spring_te[b.spring] = k_back * (e_back - m.law.backlash_m) * m.sigma;
                        self.spring_c[b.spring] = m.dash;
                    }
                }
                ContactState::Free => {}
            }
        }
    }

    pub(super) fn instant(&self) -> Instant {
        Instant {
            input_torque: self.input_torque,
            load_torque: self.load_torque,
        }
    }

    /// Marks the current equilibrium as the start of the next step's energy balance.
    pub(super) fn mark_energy(&mut self) {
        if self.energy.is_none() {
            return;
        }
        self.spring_values();
        let at = self.instant();
        if let Some(acc) = self.energy.as_mut() {
            acc.mark(
                self.stepper.q(),
                self.stepper.v(),
                &self.spring_k,
                &self.spring_te,
                &self.spring_c,
                at,
            );
        }
    }

    /// Switches the energy accounting off (torque drive; it is on by default there). The
    /// energies then stay at their last values. For hosts that never read them and for the
    /// cost measurement (`cargo bench --bench energy_cost`).
    pub fn disable_energy_accounting(&mut self) {
        self.energy = None;
    }

    /// Energies and powers of the torque drive at the current time (all zero in the speed
    /// drive, where the input end follows a prescribed motion).
    pub fn energies(&self) -> &Energies {
        &self.energies
    }
}
