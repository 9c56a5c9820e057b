//! The mesh phase that the teeth of a gear in two meshes fix (an idler, a pinion driving two
//! gears, a gear driven by two pinions): the two meshes' cycles are not independent, because
//! the same teeth go through both.
//!
//! The mesh position s of a mesh (docs/systems.md, "The mesh phase of a shared gear") puts a
//! tooth pair in contact at the distance g_A + (s + j) p_b from the driving gear's tangent point
//! T_1 along the line of action (j integer, g_A the distance T_1 A to the start of contact,
//! p_b the base pitch). Seen from a gear G of z teeth, base radius r_b and half base-circle
//! tooth thickness theta_b (rad), turned by its own angle theta (in its rotation sense), an
//! involute flank with base point at angle beta crosses the line tangent to its base circle
//! at angle tau (measured in G's rotation sense) at the signed distance r_b (beta + theta - tau)
//! from the tangent point, in G's direction of motion there. G drives on the leading flanks
//! (beta = c + theta_b for the tooth centred at c) and is driven on the trailing ones
//! (beta = c - theta_b), so with r_b / p_b = z / (2 pi)
//!
//!   G driving:  s = z (c + theta_b + theta - tau) / (2 pi) - g_A / p_b,
//!   G driven:   s = z (c - theta_b + theta - tau) / (2 pi) + (L - g_A) / p_b,
//!
//! L = T_1 T_2 the length of the line of action. In two meshes 1 and 2 the tooth centres c and
//! the angle theta are the same, so the phase of mesh 2 is that of mesh 1 plus
//!
//!   d = z ((sigma_2 - sigma_1) theta_b - (tau_2 - tau_1)) / (2 pi) + kappa_2 - kappa_1 (mod 1),
//!
//! sigma = +1 and kappa = -g_A / p_b where G drives, sigma = -1 and kappa = (L - g_A) / p_b
//! where it is driven. The tangent points follow from the line of action (direction angle a,
//! docs/systems.md): r_b (-cos a, sin a) from the driving gear's axis, r_b (cos a, -sin a) from
//! the driven gear's, i.e. at the polar angles pi - a and -a from +y towards +z, which G's
//! rotation sense s_G turns into tau = s_G (polar angle). The nominal tooth thickness is taken
//! (no backlash allowance): the model's backlash sits in each mesh's own back-flank law.

use crate::excitation::{Member, SpurPairGeometry};
use std::f64::consts::PI;

/// Where a gear sits in one mesh: the pair's geometry, the gear's member in it, the mesh's
/// direction angle (rad) and the gear's rotation sense (+1 or -1).
#[derive(Debug, Clone, Copy)]
pub struct GearInMesh<'a> {
    /// The pair's involute geometry.
    pub geometry: &'a SpurPairGeometry,
    /// The gear is the pinion (driving) or the gear (driven) of the pair.
    pub member: Member,
    /// The mesh's direction angle a (rad): unit vector (sin a, cos a) on (y, z).
    pub direction_rad: f64,
    /// The gear's rotation sense about +x (-).
    pub sense: f64,
}

impl GearInMesh<'_> {
    /// Polar angle (rad, from +y towards +z) of the gear's tangent point on the line of action.
    pub fn tangent_polar_angle_rad(&self) -> f64 {
        let a = self.direction_rad;
        match self.member {
            Member::Pinion => PI - a,
            Member::Gear => -a,
        }
    }

    /// The mesh position of the pair at zero gear angle less z c / (2 pi) (cycles, not
    /// reduced): the terms of the module documentation that depend on the mesh.
    fn offset_cycles(&self) -> f64 {
        let g = self.geometry;
        let tooth = g.tooth(self.member);
        let z = match self.member {
            Member::Pinion => g.params().z_pinion,
            Member::Gear => g.params().z_gear,
        } as f64;
        let tau = self.sense * self.tangent_polar_angle_rad();
        let (sigma, kappa) = match self.member {
            Member::Pinion => (1.0, -g.start_of_contact() / g.base_pitch()),
            Member::Gear => (
                -1.0,
                (g.line_of_action_length() - g.start_of_contact()) / g.base_pitch(),
            ),
        };
        z * (sigma * tooth.half_angle_base - tau) / (2.0 * PI) + kappa
    }
}

/// The phase of the mesh `second` minus that of the mesh `first` (cycles, in [0, 1)) that the
/// teeth of the gear they share fix.
pub fn shared_gear_phase_cycles(first: &GearInMesh, second: &GearInMesh) -> f64 {
    (second.offset_cycles() - first.offset_cycles()).rem_euclid(1.0)
}
