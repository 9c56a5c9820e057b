//! The meshes of a [`super::Simulation`]: their runtime (stiffness, transmission error,
//! damping, contact law, back flanks) and their springs along the lines of action (drive
//! flanks first; back flanks of the backlash model after the bearings).

use crate::dynamics::contact::{
    back_flank_direction, back_flank_phase_cycles, ContactLaw, ContactModel,
};
use crate::error::{Error, Result};
use crate::excitation::{JumpBound, MeshStiffness, TransmissionError};
use crate::gearbox::Gearbox;
use crate::solve::newmark::SparseVec;
use faer::Mat;
use std::f64::consts::PI;

#[derive(Debug, Clone)]
pub(super) struct MeshRuntime {
    pub(super) stiffness: MeshStiffness,
    /// where the stiffness jumps in a mesh cycle ([`MeshStiffness::jumps`], found once):
    /// positions in [0, 1) and their count
    pub(super) jumps: ([f64; 4], usize),
    /// what the drive flank's last jump searches found: most steps' windows hold no jump
    /// and need no search
    pub(super) jump_bound: JumpBound,
    pub(super) te: TransmissionError,
    pub(super) k_mean: f64,
    pub(super) sigma: f64,
    /// mesh damping along the line of action (N s/m), from its ratio and the pair's base
    /// radii and polar inertias [r_p, J_p, r_g, J_g] (m, kg m^2)
    pub(super) damping: f64,
    pub(super) damping_pair: [f64; 4],
    /// the mesh's whole dashpot along its line of action while in contact: beta k_mean +
    /// damping (N s/m)
    pub(super) dash: f64,
    pub(super) law: ContactLaw,
    /// back-flank contact (backlash model only)
    pub(super) back: Option<BackFlank>,
    /// mesh cycles per revolution of the pinion's shaft: cycles per input revolution over
    /// the shaft's speed ratio (the quotient the position needs, kept)
    pub(super) cycles_per_pinion_rev: f64,
    pub(super) phase_cycles: f64,
    /// shaft of the pinion (its angle drives the position in torque drive)
    pub(super) pinion_shaft: usize,
    /// configuration key prefix of its settings ("mesh.stage1"), for error messages
    pub(super) key: String,
    /// the mesh's name, for messages
    pub(super) name: String,
    /// mesh damping ratio as built (-)
    pub(super) damping_ratio: f64,
}

impl MeshRuntime {
    /// Mesh position (cycles, not reduced) at the shaft `angles` (rad).
    #[inline]
    pub(super) fn position(&self, angles: &[f64]) -> f64 {
        self.cycles_per_pinion_rev * angles[self.pinion_shaft] / (2.0 * PI) + self.phase_cycles
    }

    /// The jump positions of the stiffness in a mesh cycle (-).
    #[inline]
    pub(super) fn jump_positions(&self) -> &[f64] {
        &self.jumps.0[..self.jumps.1]
    }

    /// The first stiffness jump in (a, b] (mesh positions, a <= b), or None: the drive
    /// flank's windows, which move forward with the mesh.
    #[inline]
    pub(super) fn jump_in(&mut self, a: f64, b: f64) -> Option<f64> {
        let (jumps, n) = &self.jumps;
        self.jump_bound.first_jump_in(&jumps[..*n], a, b)
    }

    /// Mean stiffness over the dual cell of a drive-flank end point at mesh position `s`
    /// with mesh advance `ds` per step (N/m).
    #[inline]
    pub(super) fn cell_mean(&mut self, s: f64, ds: f64) -> f64 {
        let h = 0.5 * ds.abs();
        let (jumps, n) = &self.jumps;
        let bound = &mut self.jump_bound;
        self.stiffness.window_mean_by(s - h, s + h, |lo, hi| {
            bound.first_jump_in(&jumps[..*n], lo, hi)
        })
    }

    /// [`Self::cell_mean`] at a back-flank position (it moves the other way: no bound).
    #[inline]
    pub(super) fn back_cell_mean(&self, s: f64, ds: f64) -> f64 {
        self.stiffness.cell_mean_among(self.jump_positions(), s, ds)
    }
}

/// The back flanks of a mesh: their spring (line of action mirrored about the line of
/// centres), stiffness k_b(s) = ratio k(s_b) and TE e(s_b) at the back-flank mesh position
/// s_b = origin - s (the back-flank path is traversed the other way).
#[derive(Debug, Clone)]
pub(super) struct BackFlank {
    pub(super) spring: usize,
    pub(super) origin_cycles: f64,
    pub(super) ratio: f64,
    /// origin without the tooth-thickness phase (cycles), circular pitch (m) and pressure
    /// angle (rad): the origin again for another backlash
    pub(super) origin_pitch_point: f64,
    pub(super) pitch_m: f64,
    pub(super) pressure_rad: f64,
}

/// The mesh springs (appended to `springs`: u along each line of action) and the meshes'
/// runtime; each mesh's own damping is added to `c` along its u.
pub(super) fn build_meshes(
    gb: &Gearbox,
    c: &mut Mat<f64>,
    springs: &mut Vec<SparseVec>,
) -> Result<Vec<MeshRuntime>> {
    let asm = &gb.assembly;
    let sys = &gb.system;
    let n = asm.n();
    let shafts = &gb.train.shafts;
    let mut meshes = Vec::new();
    for (i, md) in asm.meshes.iter().enumerate() {
        let u = SparseVec::new(n, &asm.mesh_vector_reduced(i))
            .map_err(|e| Error::Numerical(format!("mesh {}: {e}", md.name)))?;
        let run = &gb.train.meshes[i];
        let st = &run.settings;
        let ms = &sys.meshes[i];
        let (p, g) = (&sys.gears[ms.pinion], &sys.gears[ms.gear]);
        let damping = crate::excitation::mesh_damping(
            st.damping_ratio,
            md.k_mean,
            p.base_radius_m,
            p.body.polar_inertia_kg_m2,
            g.base_radius_m,
            g.body.polar_inertia_kg_m2,
        )
        .map_err(|e| Error::from(e.in_context(&run.key)))?;
        if damping > 0.0 {
            for (a, ua) in u.iter() {
                for (b, ub) in u.iter() {
                    c[(a, b)] += damping * ua * ub;
                }
            }
        }
        let law = ContactLaw::new(
            st.contact,
            st.backlash_m,
            &format!("{}.backlash_m", run.key),
        )?;
        meshes.push(MeshRuntime {
            stiffness: run.stiffness.clone(),
            jumps: run.stiffness.jumps(),
            jump_bound: JumpBound::default(),
            te: run.transmission_error.clone(),
            k_mean: md.k_mean,
            sigma: md.sigma,
            damping,
            damping_pair: [
                p.base_radius_m,
                p.body.polar_inertia_kg_m2,
                g.base_radius_m,
                g.body.polar_inertia_kg_m2,
            ],
            dash: sys.rayleigh_beta_s * md.k_mean + damping,
            law,
            back: None,
            cycles_per_pinion_rev: run.cycles_per_input_rev / shafts[p.at.shaft].speed_ratio,
            phase_cycles: st.phase_cycles,
            pinion_shaft: p.at.shaft,
            key: run.key.clone(),
            name: run.name.clone(),
            damping_ratio: st.damping_ratio,
        });
        springs.push(u);
    }
    Ok(meshes)
}

/// The back-flank springs of the meshes with the backlash model (appended to `springs`,
/// after the bearings) and their [`BackFlank`]s.
pub(super) fn add_back_flanks(
    gb: &Gearbox,
    meshes: &mut [MeshRuntime],
    springs: &mut Vec<SparseVec>,
) -> Result<()> {
    let asm = &gb.assembly;
    let sys = &gb.system;
    let n = asm.n();
    let d = &asm.dofs;
    for (i, md) in asm.meshes.iter().enumerate() {
        if meshes[i].law.model != ContactModel::Backlash {
            continue;
        }
        let run = &gb.train.meshes[i];
        let st = &run.settings;
        let ms = &sys.meshes[i];
        let (p, g) = (&sys.gears[ms.pinion], &sys.gears[ms.gear]);
        let alpha = run.pressure_angle_rad;
        let u6 = crate::model::mesh::line_of_action(
            back_flank_direction(ms.direction_rad, alpha),
            p.base_radius_m,
            g.base_radius_m,
        );
        let entries: Vec<(usize, f64)> = md
            .full
            .iter()
            .zip(u6)
            .filter_map(|(&f, x)| d.reduced_of_full(f).map(|r| (r, x)))
            .collect();
        let geo = &run.geometry;
        let pitch = PI * geo.module();
        let origin =
            2.0 * geo.pitch_point_position() + back_flank_phase_cycles(st.backlash_m, pitch, alpha);
        meshes[i].back = Some(BackFlank {
            spring: springs.len(),
            origin_cycles: origin,
            ratio: st.back_flank_stiffness_ratio,
            origin_pitch_point: 2.0 * geo.pitch_point_position(),
            pitch_m: pitch,
            pressure_rad: alpha,
        });
        springs.push(
            SparseVec::new(n, &entries)
                .map_err(|e| Error::Numerical(format!("back flank of {}: {e}", md.name)))?,
        );
    }
    Ok(())
}
