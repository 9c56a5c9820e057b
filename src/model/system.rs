//! The general geared rotor-bearing system: shafts, gears, meshes, bearings, supports.
//!
//! Indices are 0-based inside; every report converts to the paper's 1-based node numbers.

use super::dof::{DofKind, DofMap};
use super::gear::GearBody;
use super::shaft::Section;
use crate::error::{Error, Result};
use serde::{Deserialize, Serialize};

/// Shaft element formulation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum Formulation {
    /// The paper's element: v, w, theta per node; shear and torsion stiffness only.
    #[default]
    Paper,
    /// Timoshenko beam: v, w, phi_v, phi_w, theta per node; bending with shear deformation
    /// and rotary inertia.
    Timoshenko,
}

impl Formulation {
    /// Name as written in the configuration.
    pub fn name(self) -> &'static str {
        match self {
            Formulation::Paper => "paper",
            Formulation::Timoshenko => "timoshenko",
        }
    }
}

/// A node of a shaft: shaft index and local node index (both 0-based).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct NodeRef {
    /// Shaft index in [`System::shafts`].
    pub shaft: usize,
    /// Local node index on that shaft, 0 ..= elements.
    pub node: usize,
}

/// A uniform shaft divided into equal elements.
#[derive(Debug, Clone, PartialEq)]
pub struct ShaftSpec {
    /// Name used in reports ("input", "intermediate", "output").
    pub name: String,
    /// Length (m).
    pub length_m: f64,
    /// Number of equal elements.
    pub elements: usize,
    /// Section and material.
    pub section: Section,
}

impl ShaftSpec {
    /// Element length (m).
    pub fn element_length(&self) -> f64 {
        self.length_m / self.elements as f64
    }
}

/// A gear on a shaft node.
#[derive(Debug, Clone, PartialEq)]
pub struct GearSpec {
    /// Name used in reports.
    pub name: String,
    /// Where it sits.
    pub at: NodeRef,
    /// Lumped inertia.
    pub body: GearBody,
    /// Base radius r_b (m).
    pub base_radius_m: f64,
}

/// A gear mesh between two gears of [`System::gears`].
#[derive(Debug, Clone, PartialEq)]
pub struct MeshSpec {
    /// Name used in reports ("stage1", "stage2").
    pub name: String,
    /// Index of the pinion (driving gear).
    pub pinion: usize,
    /// Index of the driven gear.
    pub gear: usize,
    /// Direction angle of the line of action in the transverse plane (rad).
    pub direction_rad: f64,
    /// Mean mesh stiffness (N/m): the value in K for statics and modes.
    pub stiffness_n_per_m: f64,
    /// Active flank, +1 or -1: the reported deflection is sigma u^T q, chosen so that the
    /// driving torque gives a positive (compressive) mesh force.
    pub flank_sign: f64,
}

/// A bearing: springs on both transverse translations of its node.
#[derive(Debug, Clone, PartialEq)]
pub struct BearingSpec {
    /// Name used in reports.
    pub name: String,
    /// Where it sits.
    pub at: NodeRef,
    /// Static (mean) radial stiffness k_bs on v and on w (N/m).
    pub stiffness_n_per_m: f64,
}

/// A rigid inertia attached to a node's torsion (motor or load), kg m^2.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LumpedInertia {
    /// Where it sits.
    pub at: NodeRef,
    /// Polar inertia (kg m^2).
    pub polar_inertia_kg_m2: f64,
}

/// External static torque on a node's torsion (N m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Torque {
    /// Where it acts.
    pub at: NodeRef,
    /// Torque about the shaft axis (N m), positive in the input shaft's driving sense.
    pub torque_n_m: f64,
}

/// The whole geared rotor-bearing system.
#[derive(Debug, Clone, PartialEq)]
pub struct System {
    /// Shaft element formulation.
    pub formulation: Formulation,
    /// Shafts; their nodes are numbered consecutively in this order.
    pub shafts: Vec<ShaftSpec>,
    /// Gears.
    pub gears: Vec<GearSpec>,
    /// Gear meshes.
    pub meshes: Vec<MeshSpec>,
    /// Bearings.
    pub bearings: Vec<BearingSpec>,
    /// Nodes whose torsion is held (removed from the DOF vector).
    pub torsion_held: Vec<NodeRef>,
    /// Attached rigid inertias (motor, load).
    pub inertias: Vec<LumpedInertia>,
    /// Static external torques.
    pub torques: Vec<Torque>,
    /// Rayleigh mass coefficient alpha (1/s): C = alpha M + beta K.
    pub rayleigh_alpha_per_s: f64,
    /// Rayleigh stiffness coefficient beta (s).
    pub rayleigh_beta_s: f64,
}

impl System {
    /// First global node of each shaft.
    pub fn node_offset(&self, shaft: usize) -> usize {
        self.shafts[..shaft].iter().map(|s| s.elements + 1).sum()
    }
    /// Global 0-based node of a node reference.
    pub fn global_node(&self, at: NodeRef) -> usize {
        self.node_offset(at.shaft) + at.node
    }
    /// Total number of nodes.
    pub fn total_nodes(&self) -> usize {
        self.shafts.iter().map(|s| s.elements + 1).sum()
    }
    /// Shaft index and local node of a global node.
    pub fn locate(&self, global: usize) -> NodeRef {
        let mut g = global;
        for (i, s) in self.shafts.iter().enumerate() {
            if g <= s.elements {
                return NodeRef { shaft: i, node: g };
            }
            g -= s.elements + 1;
        }
        panic!("global node {global} outside the system")
    }
    /// Axial position of a node along its shaft (m).
    pub fn axial_position_m(&self, at: NodeRef) -> f64 {
        at.node as f64 * self.shafts[at.shaft].element_length()
    }
    /// The DOF map with the held torsions removed.
    pub fn dof_map(&self) -> DofMap {
        let probe = DofMap::new(self.formulation, self.total_nodes(), &[]);
        let held: Vec<usize> = self
            .torsion_held
            .iter()
            .map(|&at| probe.full(self.global_node(at), DofKind::Theta).unwrap())
            .collect();
        DofMap::new(self.formulation, self.total_nodes(), &held)
    }
    /// Rotation sense of each shaft relative to the first one (+1 or -1): every external
    /// mesh reverses it. Shafts not reached by a mesh chain from shaft 0 get +1.
    pub fn rotation_sense(&self) -> Vec<f64> {
        let mut sense = vec![0.0; self.shafts.len()];
        if sense.is_empty() {
            return sense;
        }
        sense[0] = 1.0;
        for _ in 0..self.meshes.len() + 1 {
            for m in &self.meshes {
                let a = self.gears[m.pinion].at.shaft;
                let b = self.gears[m.gear].at.shaft;
                if sense[a] != 0.0 && sense[b] == 0.0 {
                    sense[b] = -sense[a];
                } else if sense[b] != 0.0 && sense[a] == 0.0 {
                    sense[a] = -sense[b];
                }
            }
        }
        sense
            .iter()
            .map(|&s| if s == 0.0 { 1.0 } else { s })
            .collect()
    }

    /// Checks the internal consistency of a system built by hand (the configuration checks
    /// the same rules with its own key names first).
    pub fn validate(&self) -> Result<()> {
        let pos = |key: String, v: f64| -> Result<()> {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(Error::invalid(key, v, "must be finite and > 0"))
            }
        };
        let nonneg = |key: String, v: f64| -> Result<()> {
            if v.is_finite() && v >= 0.0 {
                Ok(())
            } else {
                Err(Error::invalid(key, v, "must be finite and >= 0"))
            }
        };
        if self.shafts.is_empty() {
            return Err(Error::invalid("shafts", 0, "at least one shaft is needed"));
        }
        for (i, s) in self.shafts.iter().enumerate() {
            pos(format!("shafts[{i}].length_m"), s.length_m)?;
            if s.elements == 0 {
                return Err(Error::invalid(
                    format!("shafts[{i}].elements"),
                    0,
                    "must be >= 1",
                ));
            }
            pos(format!("shafts[{i}].radius_m"), s.section.radius_m)?;
            pos(
                format!("shafts[{i}].shear_modulus_pa"),
                s.section.shear_modulus_pa,
            )?;
            pos(
                format!("shafts[{i}].density_kg_m3"),
                s.section.density_kg_m3,
            )?;
            pos(
                format!("shafts[{i}].shear_coefficient"),
                s.section.shear_coefficient,
            )?;
            pos(
                format!("shafts[{i}].stiffness_factor"),
                s.section.stiffness_factor,
            )?;
            if self.formulation == Formulation::Timoshenko {
                pos(
                    format!("shafts[{i}].youngs_modulus_pa"),
                    s.section.youngs_modulus_pa,
                )?;
            }
        }
        let check_at = |key: String, at: NodeRef| -> Result<()> {
            if at.shaft >= self.shafts.len() {
                return Err(Error::invalid(
                    key,
                    at.shaft,
                    "shaft index outside the system",
                ));
            }
            let n = self.shafts[at.shaft].elements;
            if at.node > n {
                return Err(Error::invalid(
                    key,
                    at.node + 1,
                    format!("node outside its shaft (nodes 1..={})", n + 1),
                ));
            }
            Ok(())
        };
        for (i, g) in self.gears.iter().enumerate() {
            check_at(format!("gears[{i}].node"), g.at)?;
            pos(format!("gears[{i}].mass_kg"), g.body.mass_kg)?;
            pos(
                format!("gears[{i}].polar_inertia_kg_m2"),
                g.body.polar_inertia_kg_m2,
            )?;
            nonneg(
                format!("gears[{i}].diametral_inertia_kg_m2"),
                g.body.diametral_inertia_kg_m2,
            )?;
            pos(format!("gears[{i}].base_radius_m"), g.base_radius_m)?;
        }
        for (i, m) in self.meshes.iter().enumerate() {
            if m.pinion >= self.gears.len() || m.gear >= self.gears.len() || m.pinion == m.gear {
                return Err(Error::invalid(
                    format!("meshes[{i}]"),
                    format!("{} -> {}", m.pinion, m.gear),
                    "must join two different existing gears",
                ));
            }
            pos(
                format!("meshes[{i}].stiffness_n_per_m"),
                m.stiffness_n_per_m,
            )?;
            if !m.direction_rad.is_finite() {
                return Err(Error::invalid(
                    format!("meshes[{i}].direction_rad"),
                    m.direction_rad,
                    "must be finite",
                ));
            }
            if m.flank_sign.abs() != 1.0 {
                return Err(Error::invalid(
                    format!("meshes[{i}].flank_sign"),
                    m.flank_sign,
                    "must be +1 or -1",
                ));
            }
        }
        for (i, b) in self.bearings.iter().enumerate() {
            check_at(format!("bearings[{i}].node"), b.at)?;
            pos(
                format!("bearings[{i}].stiffness_n_per_m"),
                b.stiffness_n_per_m,
            )?;
            for (j, o) in self.bearings[..i].iter().enumerate() {
                if o.at == b.at {
                    return Err(Error::invalid(
                        format!("bearings[{i}].node"),
                        self.global_node(b.at) + 1,
                        format!("two bearings on one node (bearings[{j}] is there already)"),
                    ));
                }
            }
        }
        for (i, at) in self.torsion_held.iter().enumerate() {
            check_at(format!("torsion_held[{i}]"), *at)?;
        }
        for (i, j) in self.inertias.iter().enumerate() {
            check_at(format!("inertias[{i}].node"), j.at)?;
            pos(
                format!("inertias[{i}].polar_inertia_kg_m2"),
                j.polar_inertia_kg_m2,
            )?;
        }
        for (i, t) in self.torques.iter().enumerate() {
            check_at(format!("torques[{i}].node"), t.at)?;
            if !t.torque_n_m.is_finite() {
                return Err(Error::invalid(
                    format!("torques[{i}].torque_n_m"),
                    t.torque_n_m,
                    "must be finite",
                ));
            }
        }
        nonneg("damping.alpha_per_s".into(), self.rayleigh_alpha_per_s)?;
        nonneg("damping.beta_s".into(), self.rayleigh_beta_s)?;
        Ok(())
    }
}
