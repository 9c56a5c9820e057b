//! Validation of the configuration (errors name the key, the value and the rule) and the
//! [`System`] it describes: node placement, line-of-action directions, flank signs, loads.

use super::{Config, GearConfig, MeshModel, ShaftConfig, StageConfig, TorsionBoundary};
use crate::error::{Error, Result};
use crate::model::gear::GearBody;
use crate::model::shaft::Section;
use crate::model::system::Torque;
use crate::model::{BearingSpec, GearSpec, LumpedInertia, MeshSpec, NodeRef, ShaftSpec, System};
use std::f64::consts::PI;

/// Shaft keys in system order.
pub const SHAFTS: [&str; 3] = ["input", "intermediate", "output"];
/// Gear keys in system order, with the shaft each sits on.
pub const GEARS: [(&str, usize); 4] = [("pinion1", 0), ("gear1", 1), ("pinion2", 1), ("gear2", 2)];
/// Stage keys, with (pinion, gear) indices into [`GEARS`].
pub const STAGES: [(&str, usize, usize); 2] = [("stage1", 0, 1), ("stage2", 2, 3)];

fn positive(key: &str, v: f64) -> Result<()> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(Error::invalid(key, v, "must be finite and > 0"))
    }
}

fn non_negative(key: &str, v: f64) -> Result<()> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(Error::invalid(key, v, "must be finite and >= 0"))
    }
}

/// Geometry of one spur stage derived from the gear data (standard full-depth teeth,
/// no profile shift, standard centre distance).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StageGeometry {
    /// Teeth of pinion and gear.
    pub teeth: [u32; 2],
    /// Base radii (m): m z cos(alpha) / 2.
    pub base_radius_m: [f64; 2],
    /// Transverse contact ratio from the geometry.
    pub contact_ratio_geometric: f64,
    /// Contact ratio in use (the configured one, or the geometric one when 0).
    pub contact_ratio: f64,
}

/// Contact ratio of an external spur pair at standard centre distance:
/// eps = (sqrt(ra1^2 - rb1^2) + sqrt(ra2^2 - rb2^2) - a sin(alpha)) / (pi m cos(alpha)).
pub fn contact_ratio(
    z1: u32,
    z2: u32,
    module_m: f64,
    alpha: f64,
    addendum_coefficient: f64,
) -> f64 {
    let r1 = module_m * z1 as f64 / 2.0;
    let r2 = module_m * z2 as f64 / 2.0;
    let (ra1, ra2) = (
        r1 + addendum_coefficient * module_m,
        r2 + addendum_coefficient * module_m,
    );
    let (rb1, rb2) = (r1 * alpha.cos(), r2 * alpha.cos());
    let a = r1 + r2;
    ((ra1 * ra1 - rb1 * rb1).sqrt() + (ra2 * ra2 - rb2 * rb2).sqrt() - a * alpha.sin())
        / (PI * module_m * alpha.cos())
}

impl StageConfig {
    /// Mesh stiffness (N/m) at position `s` in the mesh cycle (fraction of a base pitch,
    /// any real; periodic with period 1). Rectangular model: double contact on
    /// [0, eps - 1), single contact on [eps - 1, 1).
    pub fn stiffness_at(&self, contact_ratio: f64, s: f64) -> f64 {
        match self.model {
            MeshModel::Constant => self.stiffness_n_per_m,
            MeshModel::Rectangular => {
                let (single, double) = self.single_double(contact_ratio);
                if s.rem_euclid(1.0) < contact_ratio - 1.0 {
                    double
                } else {
                    single
                }
            }
        }
    }

    /// Single- and double-contact stiffness (N/m) of the rectangular wave whose mean over a
    /// cycle is `stiffness_n_per_m`: mean = k_s (2 - eps) + k_d (eps - 1), k_d = ratio k_s.
    pub fn single_double(&self, contact_ratio: f64) -> (f64, f64) {
        let e = contact_ratio;
        let single = self.stiffness_n_per_m / ((2.0 - e) + self.stiffness_ratio * (e - 1.0));
        (single, self.stiffness_ratio * single)
    }
}

impl Config {
    /// Speed ratio of the whole train, output speed = input speed / ratio.
    pub fn overall_ratio(&self) -> f64 {
        let g = &self.gear;
        (g.gear1.teeth as f64 / g.pinion1.teeth as f64)
            * (g.gear2.teeth as f64 / g.pinion2.teeth as f64)
    }

    /// The gear config by index of [`GEARS`].
    pub fn gear_by_index(&self, i: usize) -> &GearConfig {
        [
            &self.gear.pinion1,
            &self.gear.gear1,
            &self.gear.pinion2,
            &self.gear.gear2,
        ][i]
    }

    /// The shaft config by index of [`SHAFTS`].
    pub fn shaft_by_index(&self, i: usize) -> &ShaftConfig {
        [
            &self.shaft.input,
            &self.shaft.intermediate,
            &self.shaft.output,
        ][i]
    }

    /// The stage config by index of [`STAGES`].
    pub fn stage_by_index(&self, i: usize) -> &StageConfig {
        [&self.mesh.stage1, &self.mesh.stage2][i]
    }

    /// Pressure angle (rad).
    pub fn pressure_angle_rad(&self) -> f64 {
        self.gear.pressure_angle_deg.to_radians()
    }

    /// Geometry of stage `i` (0 or 1).
    pub fn stage_geometry(&self, i: usize) -> StageGeometry {
        let (_, p, g) = STAGES[i];
        let (zp, zg) = (self.gear_by_index(p).teeth, self.gear_by_index(g).teeth);
        let a = self.pressure_angle_rad();
        let m = self.gear.module_m;
        let eps = contact_ratio(zp, zg, m, a, self.gear.addendum_coefficient);
        let configured = self.stage_by_index(i).contact_ratio;
        StageGeometry {
            teeth: [zp, zg],
            base_radius_m: [m * zp as f64 * a.cos() / 2.0, m * zg as f64 * a.cos() / 2.0],
            contact_ratio_geometric: eps,
            contact_ratio: if configured > 0.0 { configured } else { eps },
        }
    }

    /// Line-of-action direction of stage `i` (rad): alpha for stage 1 and
    /// alpha_2 = beta - pi/2 + alpha for stage 2 (seed Section 4).
    pub fn mesh_direction_rad(&self, i: usize) -> f64 {
        let a = self.pressure_angle_rad();
        if i == 0 {
            a
        } else {
            self.mesh.phase_angle_deg.to_radians() - PI / 2.0 + a
        }
    }

    /// Rayleigh coefficients (alpha 1/s, beta s): given, or from two (f, zeta) pairs with
    /// zeta(omega) = alpha / (2 omega) + beta omega / 2.
    pub fn rayleigh(&self) -> (f64, f64) {
        let d = &self.damping;
        match d.mode {
            super::DampingMode::Coefficients => (d.alpha_per_s, d.beta_s),
            super::DampingMode::Ratios => {
                let (w1, w2) = (2.0 * PI * d.f1_hz, 2.0 * PI * d.f2_hz);
                let beta = 2.0 * (d.zeta2 * w2 - d.zeta1 * w1) / (w2 * w2 - w1 * w1);
                let alpha = 2.0 * d.zeta1 * w1 - beta * w1 * w1;
                (alpha, beta)
            }
        }
    }

    /// Checks every parameter; the first violation is returned with its key.
    pub fn validate(&self) -> Result<()> {
        let s = &self.shaft;
        positive("shaft.shear_modulus_pa", s.shear_modulus_pa)?;
        positive("shaft.youngs_modulus_pa", s.youngs_modulus_pa)?;
        positive("shaft.density_kg_m3", s.density_kg_m3)?;
        positive("shaft.shear_coefficient", s.shear_coefficient)?;
        positive("shaft.stiffness_factor", s.stiffness_factor)?;
        if !(s.rigid_factor.is_finite() && s.rigid_factor >= 1.0) {
            return Err(Error::invalid(
                "shaft.rigid_factor",
                s.rigid_factor,
                "must be finite and >= 1",
            ));
        }
        for (i, name) in SHAFTS.iter().enumerate() {
            let sh = self.shaft_by_index(i);
            positive(&format!("shaft.{name}.length_m"), sh.length_m)?;
            positive(&format!("shaft.{name}.radius_m"), sh.radius_m)?;
            if sh.elements == 0 || sh.elements > 10_000 {
                return Err(Error::invalid(
                    format!("shaft.{name}.elements"),
                    sh.elements,
                    "must be in 1..=10000",
                ));
            }
            for b in sh.bearing_nodes {
                if b == 0 || b > sh.elements + 1 {
                    return Err(Error::invalid(
                        format!("shaft.{name}.bearing_nodes"),
                        format!("{:?}", sh.bearing_nodes),
                        format!(
                            "bearing node outside its shaft (nodes 1..={})",
                            sh.elements + 1
                        ),
                    ));
                }
            }
            if sh.bearing_nodes[0] == sh.bearing_nodes[1] {
                return Err(Error::invalid(
                    format!("shaft.{name}.bearing_nodes"),
                    format!("{:?}", sh.bearing_nodes),
                    "two bearings on one node",
                ));
            }
        }
        let g = &self.gear;
        positive("gear.module_m", g.module_m)?;
        positive("gear.face_width_m", g.face_width_m)?;
        positive("gear.addendum_coefficient", g.addendum_coefficient)?;
        if !(g.pressure_angle_deg > 0.0 && g.pressure_angle_deg < 45.0) {
            return Err(Error::invalid(
                "gear.pressure_angle_deg",
                g.pressure_angle_deg,
                "must be in (0, 45)",
            ));
        }
        let z_min = 2.0 * g.addendum_coefficient / self.pressure_angle_rad().sin().powi(2);
        for (i, (name, shaft)) in GEARS.iter().enumerate() {
            let gc = self.gear_by_index(i);
            if (gc.teeth as f64) < z_min.floor() {
                return Err(Error::invalid(
                    format!("gear.{name}.teeth"),
                    gc.teeth,
                    format!(
                        "too few teeth: undercut below z_min = 2 h_a*/sin^2(alpha) = {z_min:.1} (no profile shift)"
                    ),
                ));
            }
            positive(&format!("gear.{name}.mass_kg"), gc.mass_kg)?;
            positive(
                &format!("gear.{name}.polar_inertia_kg_m2"),
                gc.polar_inertia_kg_m2,
            )?;
            non_negative(
                &format!("gear.{name}.diametral_inertia_kg_m2"),
                gc.diametral_inertia_kg_m2,
            )?;
            let sh = self.shaft_by_index(*shaft);
            if gc.node == 0 || gc.node > sh.elements + 1 {
                return Err(Error::invalid(
                    format!("gear.{name}.node"),
                    gc.node,
                    format!(
                        "gear node outside its shaft {} (nodes 1..={})",
                        SHAFTS[*shaft],
                        sh.elements + 1
                    ),
                ));
            }
        }
        if g.gear1.node == g.pinion2.node {
            return Err(Error::invalid(
                "gear.pinion2.node",
                g.pinion2.node,
                "two gears on one node (gear.gear1.node)",
            ));
        }
        let m = &self.mesh;
        if !(54.0..=306.0).contains(&m.phase_angle_deg) {
            return Err(Error::invalid(
                "mesh.phase_angle_deg",
                m.phase_angle_deg,
                "must be in 54..=306 (gear interference outside, paper Section 8.1)",
            ));
        }
        for (i, (name, _, _)) in STAGES.iter().enumerate() {
            let st = self.stage_by_index(i);
            positive(
                &format!("mesh.{name}.stiffness_n_per_m"),
                st.stiffness_n_per_m,
            )?;
            if !(st.stiffness_ratio.is_finite() && st.stiffness_ratio >= 1.0) {
                return Err(Error::invalid(
                    format!("mesh.{name}.stiffness_ratio"),
                    st.stiffness_ratio,
                    "must be finite and >= 1",
                ));
            }
            let geo = self.stage_geometry(i);
            if st.contact_ratio != 0.0 && !(st.contact_ratio >= 1.0 && st.contact_ratio < 2.0) {
                return Err(Error::invalid(
                    format!("mesh.{name}.contact_ratio"),
                    st.contact_ratio,
                    "must be 0 (from geometry) or in [1, 2)",
                ));
            }
            if !(geo.contact_ratio >= 1.0 && geo.contact_ratio < 2.0) {
                return Err(Error::invalid(
                    format!("mesh.{name}.contact_ratio"),
                    format!("{:.4} (from the gear geometry)", geo.contact_ratio),
                    "contact ratio must be in [1, 2) for a spur pair with one or two tooth pairs in contact",
                ));
            }
        }
        let b = &self.bearing;
        positive("bearing.stiffness_n_per_m", b.stiffness_n_per_m)?;
        non_negative("bearing.fluctuation_n_per_m", b.fluctuation_n_per_m)?;
        if b.fluctuation_n_per_m >= b.stiffness_n_per_m {
            return Err(Error::invalid(
                "bearing.fluctuation_n_per_m",
                b.fluctuation_n_per_m,
                format!(
                    "must be < bearing.stiffness_n_per_m = {} (stiffness stays positive)",
                    b.stiffness_n_per_m
                ),
            ));
        }
        if b.balls < 3 {
            return Err(Error::invalid("bearing.balls", b.balls, "must be >= 3"));
        }
        positive("bearing.ball_diameter_m", b.ball_diameter_m)?;
        positive("bearing.pitch_diameter_m", b.pitch_diameter_m)?;
        if b.ball_diameter_m >= b.pitch_diameter_m {
            return Err(Error::invalid(
                "bearing.ball_diameter_m",
                b.ball_diameter_m,
                "must be < bearing.pitch_diameter_m",
            ));
        }
        if !b.phase_deg.is_finite() {
            return Err(Error::invalid(
                "bearing.phase_deg",
                b.phase_deg,
                "must be finite",
            ));
        }
        let d = &self.damping;
        match d.mode {
            super::DampingMode::Coefficients => {
                non_negative("damping.alpha_per_s", d.alpha_per_s)?;
                non_negative("damping.beta_s", d.beta_s)?;
            }
            super::DampingMode::Ratios => {
                positive("damping.f1_hz", d.f1_hz)?;
                positive("damping.f2_hz", d.f2_hz)?;
                non_negative("damping.zeta1", d.zeta1)?;
                non_negative("damping.zeta2", d.zeta2)?;
                if d.f2_hz <= d.f1_hz {
                    return Err(Error::invalid(
                        "damping.f2_hz",
                        d.f2_hz,
                        format!("must be > damping.f1_hz = {}", d.f1_hz),
                    ));
                }
                let (alpha, beta) = self.rayleigh();
                if alpha < 0.0 || beta < 0.0 {
                    return Err(Error::invalid(
                        "damping",
                        format!("zeta1 = {} at {} Hz, zeta2 = {} at {} Hz", d.zeta1, d.f1_hz, d.zeta2, d.f2_hz),
                        format!("gives negative Rayleigh coefficients (alpha = {alpha:.4e}, beta = {beta:.4e})"),
                    ));
                }
            }
        }
        let bc = &self.boundary;
        positive("boundary.motor_inertia_kg_m2", bc.motor_inertia_kg_m2)?;
        positive("boundary.load_inertia_kg_m2", bc.load_inertia_kg_m2)?;
        if !self.load.output_torque_n_m.is_finite() {
            return Err(Error::invalid(
                "load.output_torque_n_m",
                self.load.output_torque_n_m,
                "must be finite",
            ));
        }
        non_negative("load.input_speed_rpm", self.load.input_speed_rpm)?;
        Ok(())
    }

    /// Validates and builds the general system.
    pub fn build_system(&self) -> Result<System> {
        self.validate()?;
        let s = &self.shaft;
        let factor = s.stiffness_factor * if s.rigid { s.rigid_factor } else { 1.0 };
        let shafts: Vec<ShaftSpec> = SHAFTS
            .iter()
            .enumerate()
            .map(|(i, name)| {
                let sh = self.shaft_by_index(i);
                ShaftSpec {
                    name: name.to_string(),
                    length_m: sh.length_m,
                    elements: sh.elements,
                    section: Section {
                        radius_m: sh.radius_m,
                        youngs_modulus_pa: s.youngs_modulus_pa,
                        shear_modulus_pa: s.shear_modulus_pa,
                        density_kg_m3: s.density_kg_m3,
                        shear_coefficient: s.shear_coefficient,
                        stiffness_factor: factor,
                    },
                }
            })
            .collect();
        let base = [
            self.stage_geometry(0).base_radius_m,
            self.stage_geometry(1).base_radius_m,
        ];
        let gears: Vec<GearSpec> = GEARS
            .iter()
            .enumerate()
            .map(|(i, (name, shaft))| {
                let gc = self.gear_by_index(i);
                GearSpec {
                    name: name.to_string(),
                    at: NodeRef {
                        shaft: *shaft,
                        node: gc.node - 1,
                    },
                    body: GearBody {
                        mass_kg: gc.mass_kg,
                        polar_inertia_kg_m2: gc.polar_inertia_kg_m2,
                        diametral_inertia_kg_m2: gc.diametral_inertia_kg_m2,
                    },
                    base_radius_m: base[i / 2][i % 2],
                }
            })
            .collect();
        let bearings: Vec<BearingSpec> = (0..3)
            .flat_map(|i| {
                let sh = self.shaft_by_index(i);
                (0..2).map(move |j| (i, j, sh.bearing_nodes[j]))
            })
            .map(|(i, j, node)| BearingSpec {
                name: format!("{}_{}", SHAFTS[i], ["a", "b"][j]),
                at: NodeRef {
                    shaft: i,
                    node: node - 1,
                },
                stiffness_n_per_m: self.bearing.stiffness_n_per_m,
            })
            .collect();
        let input_end = NodeRef { shaft: 0, node: 0 };
        let output_end = NodeRef {
            shaft: 2,
            node: self.shaft.output.elements,
        };
        let (torsion_held, inertias) = match self.boundary.torsion {
            TorsionBoundary::Free => (vec![], vec![]),
            TorsionBoundary::InputHeld => (vec![input_end], vec![]),
            TorsionBoundary::OutputHeld => (vec![output_end], vec![]),
            TorsionBoundary::BothHeld => (vec![input_end, output_end], vec![]),
            TorsionBoundary::Inertias => (
                vec![],
                vec![
                    LumpedInertia {
                        at: input_end,
                        polar_inertia_kg_m2: self.boundary.motor_inertia_kg_m2,
                    },
                    LumpedInertia {
                        at: output_end,
                        polar_inertia_kg_m2: self.boundary.load_inertia_kg_m2,
                    },
                ],
            ),
        };
        let (alpha, beta) = self.rayleigh();
        let mut sys = System {
            formulation: s.formulation,
            shafts,
            gears,
            meshes: Vec::new(),
            bearings,
            torsion_held,
            inertias,
            torques: Vec::new(),
            rayleigh_alpha_per_s: alpha,
            rayleigh_beta_s: beta,
        };
        let sense = {
            // meshes first without flank signs, to get the rotation sense of each shaft
            sys.meshes = STAGES
                .iter()
                .map(|(name, p, g)| MeshSpec {
                    name: name.to_string(),
                    pinion: *p,
                    gear: *g,
                    direction_rad: 0.0,
                    stiffness_n_per_m: 1.0,
                    flank_sign: 1.0,
                })
                .collect();
            sys.rotation_sense()
        };
        // A pinion driven with torque of sign s has raw deflection u^T q of sign -s
        // (equilibrium T + k (u^T q) r_p = 0): the flank sign -s makes the force positive.
        // The driving torque on each pinion has the sign of its shaft's rotation sense.
        for (i, m) in sys.meshes.iter_mut().enumerate() {
            m.direction_rad = self.mesh_direction_rad(i);
            m.stiffness_n_per_m = self.stage_by_index(i).stiffness_n_per_m;
            m.flank_sign = -sense[GEARS[m.pinion].1];
        }
        let t_out = self.load.output_torque_n_m;
        let t_in = t_out / self.overall_ratio();
        if !sys.torsion_held.contains(&input_end) {
            sys.torques.push(Torque {
                at: input_end,
                torque_n_m: t_in,
            });
        }
        if !sys.torsion_held.contains(&output_end) {
            sys.torques.push(Torque {
                at: output_end,
                torque_n_m: -sense[2] * t_out,
            });
        }
        sys.validate()?;
        Ok(sys)
    }
}
