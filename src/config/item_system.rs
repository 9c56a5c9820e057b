//! Items -> [`System`]: the one build path of every train (a system file's items, or the
//! paper layout converted). Checks the rules of a train with the items' keys: names, shafts
//! that add up, gears and bearings on their shafts, gears that can mesh at the shafts'
//! distance, torsional loops, lateral support. Places the nodes (the mesh rule), derives the
//! lines of action from the shaft positions and the rotation senses, and the loads.
//!
//! The line of action (derived in docs/systems.md): with psi_c the direction of the line of
//! centres from the driving gear's axis to the driven gear's (from +y towards +z), s = +1 or
//! -1 the driving gear's rotation sense about +x and alpha_w the working pressure angle, the
//! mesh direction angle of the model (its unit vector (sin a, cos a) on (v, w)) is
//! a = 180 deg - psi_c + s alpha_w: the common internal tangent of the base circles on the
//! side the driving torque loads, on which the tooth force pushes the gears apart.

use super::items::{End, Items};
use super::Config;
use crate::error::{Error, Result};
use crate::excitation::{
    BallBearingGeometry, BearingStiffness, Member, SpurPairGeometry, SpurPairParams,
};
use crate::model::gear::GearBody;
use crate::model::shaft::{hollow_shear_coefficient, Section};
use crate::model::system::Torque;
use crate::model::{
    BearingSpec, CouplingSpec, GearSpec, LumpedInertia, MeshSpec, NodeRef, ShaftSpec, System,
    MAX_SHAFT_ELEMENTS,
};
use std::collections::HashMap;
use std::f64::consts::PI;

/// Largest difference between the distance of two shafts' axes and the working centre
/// distance of the gears meshing between them (m): 0.01 mm.
pub const CENTRE_DISTANCE_TOLERANCE_M: f64 = 1e-5;

/// How far an axial position may lie off a node or outside its shaft and still count as
/// on it (m).
pub const POSITION_TOLERANCE_M: f64 = 1e-9;

/// Relative difference of two speed ratios reached around a torsional loop above which the
/// loop is inconsistent (-).
pub const LOOP_RATIO_TOLERANCE: f64 = 1e-9;

/// The system of a train and what the train's description needs beyond it.
#[derive(Debug, Clone)]
pub struct ItemSystem {
    /// The general system.
    pub system: System,
    /// Gear-pair parameters of each mesh.
    pub pairs: Vec<SpurPairParams>,
    /// Involute geometry of each mesh.
    pub geometry: Vec<SpurPairGeometry>,
    /// Teeth of driving and driven gear of each mesh.
    pub teeth: Vec<[u32; 2]>,
    /// Speed of each shaft over the driven shaft's, magnitude (-).
    pub shaft_ratio: Vec<f64>,
    /// Rotation sense of each shaft relative to the driven shaft (-).
    pub shaft_sense: Vec<f64>,
    /// Mesh cycles per revolution of the driven shaft, per mesh (-).
    pub cycles_per_input_rev: Vec<f64>,
    /// Driven-shaft speed over loaded-shaft speed (-).
    pub overall_ratio: f64,
    /// The driven end.
    pub input_end: NodeRef,
    /// The loaded end.
    pub output_end: NodeRef,
    /// Axis position of each shaft (y, z) (m).
    pub positions_m: Vec<[f64; 2]>,
    /// Stiffness law of each bearing.
    pub bearing_laws: Vec<BearingStiffness>,
    /// Stage settings of each mesh, the backlash resolved.
    pub settings: Vec<super::StageConfig>,
    /// Bore radius of each gear (m).
    pub bore_radius_m: Vec<f64>,
}

use super::validate::{non_negative, positive};

fn unique<'a>(kind: &str, names: impl Iterator<Item = (&'a str, &'a str)>) -> Result<()> {
    let mut seen: HashMap<&str, &str> = HashMap::new();
    for (name, key) in names {
        if name.trim().is_empty() {
            return Err(Error::invalid(
                format!("{key}.name"),
                "\"\"",
                "a name is needed",
            ));
        }
        if seen.insert(name, key).is_some() {
            return Err(Error::invalid(
                format!("{kind}.{name}.name"),
                format!("{name:?}"),
                format!("duplicate name: two {kind} are called {name:?}"),
            ));
        }
    }
    Ok(())
}

impl Items {
    /// The phase of every mesh that shares a gear with an earlier mesh of the file: the
    /// earlier mesh's phase plus what the shared gear's teeth fix
    /// ([`super::mesh_phase`]). A phase written for such a mesh is refused (its key, the
    /// shared gear and the mesh to set instead).
    fn shared_gear_phases(
        &self,
        mesh_gears: &[(usize, usize)],
        gear_shaft: &[usize],
        ratio: &[(f64, f64, f64, f64, f64)],
        geometry: &[SpurPairGeometry],
        meshes: &[MeshSpec],
        settings: &mut [super::StageConfig],
    ) -> Result<()> {
        use super::mesh_phase::{shared_gear_phase_cycles, GearInMesh};
        let place = |k: usize, g: usize| GearInMesh {
            geometry: &geometry[k],
            member: if mesh_gears[k].0 == g {
                Member::Pinion
            } else {
                Member::Gear
            },
            direction_rad: meshes[k].direction_rad,
            sense: ratio[gear_shaft[g]].1,
        };
        for k in 0..mesh_gears.len() {
            let (p, q) = mesh_gears[k];
            let earlier = (0..k).find_map(|j| {
                let (a, b) = mesh_gears[j];
                [p, q]
                    .into_iter()
                    .find(|g| *g == a || *g == b)
                    .map(|g| (j, g))
            });
            let Some((j, g)) = earlier else { continue };
            let m = &self.meshes[k];
            if m.settings.phase_cycles != 0.0 {
                return Err(Error::invalid(
                    format!("{}.phase_cycles", m.key),
                    m.settings.phase_cycles,
                    format!(
                        "mesh {:?} shares gear {:?} with mesh {:?}: its phase follows from the teeth of that gear and the shafts' positions (set the phase of {:?} instead, or leave this key out)",
                        m.name, self.gears[g].name, self.meshes[j].name, self.meshes[j].name
                    ),
                ));
            }
            let d = shared_gear_phase_cycles(&place(j, g), &place(k, g));
            settings[k].phase_cycles = (settings[j].phase_cycles + d).rem_euclid(1.0);
        }
        Ok(())
    }

    fn shaft_index(&self, key: &str, name: &str) -> Result<usize> {
        self.shafts
            .iter()
            .position(|s| s.name == name)
            .ok_or_else(|| {
                Error::invalid(
                    key,
                    format!("{name:?}"),
                    format!(
                        "no shaft of that name (shafts: {})",
                        self.shafts
                            .iter()
                            .map(|s| s.name.as_str())
                            .collect::<Vec<_>>()
                            .join(", ")
                    ),
                )
            })
    }

    fn gear_index(&self, key: &str, name: &str) -> Result<usize> {
        self.gears
            .iter()
            .position(|g| g.name == name)
            .ok_or_else(|| {
                Error::invalid(
                    key,
                    format!("{name:?}"),
                    format!(
                        "no gear of that name (gears: {})",
                        self.gears
                            .iter()
                            .map(|g| g.name.as_str())
                            .collect::<Vec<_>>()
                            .join(", ")
                    ),
                )
            })
    }

    /// Builds the system; `means` are the mean mesh stiffnesses (N/m, one per mesh), `None`
    /// = each mesh's configured `stiffness_n_per_m` (for the geometry only).
    pub fn build(&self, cfg: &Config, means: Option<&[f64]>) -> Result<ItemSystem> {
        if self.shafts.is_empty() {
            return Err(Error::invalid(
                "shafts",
                "[]",
                "a system file needs at least one [[shafts]] item",
            ));
        }
        unique(
            "shafts",
            self.shafts
                .iter()
                .map(|s| (s.name.as_str(), s.key.as_str())),
        )?;
        unique(
            "gears",
            self.gears.iter().map(|s| (s.name.as_str(), s.key.as_str())),
        )?;
        unique(
            "meshes",
            self.meshes
                .iter()
                .map(|s| (s.name.as_str(), s.key.as_str())),
        )?;
        unique(
            "bearings",
            self.bearings
                .iter()
                .map(|s| (s.name.as_str(), s.key.as_str())),
        )?;
        unique(
            "couplings",
            self.couplings
                .iter()
                .map(|s| (s.name.as_str(), s.key.as_str())),
        )?;

        // shaft lengths from the sections
        let mut lengths = Vec::new();
        for s in &self.shafts {
            if s.sections.is_empty() {
                return Err(Error::invalid(
                    format!("{}.sections", s.key),
                    "[]",
                    "a shaft needs at least one section",
                ));
            }
            let mut total = 0.0;
            for (j, sec) in s.sections.iter().enumerate() {
                let k = |f: &str| format!("{}.sections[{j}].{f}", s.key);
                positive(&k("length_m"), sec.length_m)?;
                positive(&k("outer_diameter_m"), sec.outer_diameter_m)?;
                if !(sec.inner_diameter_m.is_finite()
                    && sec.inner_diameter_m >= 0.0
                    && sec.inner_diameter_m < sec.outer_diameter_m)
                {
                    return Err(Error::invalid(
                        k("inner_diameter_m"),
                        sec.inner_diameter_m,
                        format!(
                            "must be >= 0 and < the outer diameter {} m",
                            sec.outer_diameter_m
                        ),
                    ));
                }
                total += sec.length_m;
            }
            if let Some(l) = s.length_m {
                positive(&format!("{}.length_m", s.key), l)?;
                if (total - l).abs() > POSITION_TOLERANCE_M {
                    return Err(Error::invalid(
                        format!("{}.length_m", s.key),
                        l,
                        format!("the sections add up to {total} m, not to the shaft's length"),
                    ));
                }
            }
            let m = &s.material;
            positive(
                &format!("{}.material.youngs_modulus_pa", s.key),
                m.youngs_modulus_pa,
            )?;
            positive(
                &format!("{}.material.shear_modulus_pa", s.key),
                m.shear_modulus_pa,
            )?;
            positive(
                &format!("{}.material.density_kg_m3", s.key),
                m.density_kg_m3,
            )?;
            positive(
                &format!("{}.max_element_length_m", s.key),
                s.max_element_length_m,
            )?;
            lengths.push(total);
        }
        let on_shaft = |key: String, shaft: usize, x: f64| -> Result<()> {
            let l = lengths[shaft];
            if !(x.is_finite() && x >= -POSITION_TOLERANCE_M && x <= l + POSITION_TOLERANCE_M) {
                return Err(Error::invalid(
                    key,
                    x,
                    format!(
                        "outside its shaft {:?} (0 ..= {l} m from its first end)",
                        self.shafts[shaft].name
                    ),
                ));
            }
            Ok(())
        };

        // gears
        let mut gear_shaft = Vec::new();
        for g in &self.gears {
            let si = self.shaft_index(&format!("{}.shaft", g.key), &g.shaft)?;
            on_shaft(format!("{}.position_m", g.key), si, g.position_m)?;
            positive(&format!("{}.module_m", g.key), g.module_m)?;
            positive(&format!("{}.face_width_m", g.key), g.face_width_m)?;
            if g.teeth == 0 {
                return Err(Error::invalid(
                    format!("{}.teeth", g.key),
                    0,
                    "must be >= 1",
                ));
            }
            if !(g.pressure_angle_deg > 0.0 && g.pressure_angle_deg < 45.0) {
                return Err(Error::invalid(
                    format!("{}.pressure_angle_deg", g.key),
                    g.pressure_angle_deg,
                    "must be in (0, 45)",
                ));
            }
            gear_shaft.push(si);
        }

        // mesh pairs
        let mut pairs = Vec::new();
        let mut geometry = Vec::new();
        let mut mesh_gears = Vec::new();
        for m in &self.meshes {
            let p = self.gear_index(&format!("{}.pinion", m.key), &m.pinion)?;
            let q = self.gear_index(&format!("{}.gear", m.key), &m.gear)?;
            // as the paper layout's rule: whatever the model, so that the error names the
            // key written (the rectangular model's own check names its internal mean)
            positive(
                &format!("{}.stiffness_n_per_m", m.key),
                m.settings.stiffness_n_per_m,
            )?;
            let (gp, gq) = (&self.gears[p], &self.gears[q]);
            if gear_shaft[p] == gear_shaft[q] {
                return Err(Error::invalid(
                    format!("{}.gear", m.key),
                    format!("{:?}", m.gear),
                    format!(
                        "sits on the pinion's shaft {:?}: a mesh joins gears on two shafts",
                        gp.shaft
                    ),
                ));
            }
            for (what, a, b) in [
                ("module_m", gp.module_m, gq.module_m),
                (
                    "pressure_angle_deg",
                    gp.pressure_angle_deg,
                    gq.pressure_angle_deg,
                ),
                ("face_width_m", gp.face_width_m, gq.face_width_m),
                (
                    "addendum_coefficient",
                    gp.addendum_coefficient,
                    gq.addendum_coefficient,
                ),
                (
                    "dedendum_coefficient",
                    gp.dedendum_coefficient,
                    gq.dedendum_coefficient,
                ),
                (
                    "root_fillet_coefficient",
                    gp.root_fillet_coefficient,
                    gq.root_fillet_coefficient,
                ),
            ] {
                if a != b {
                    let rule = if what == "face_width_m" {
                        format!("differs from the pinion's {a}: the mesh model takes one face width per pair")
                    } else {
                        format!("differs from the pinion's {a}: the gears cannot mesh")
                    };
                    return Err(Error::invalid(format!("{}.{what}", gq.key), b, rule));
                }
            }
            let params = SpurPairParams {
                z_pinion: gp.teeth,
                z_gear: gq.teeth,
                module_m: gp.module_m,
                pressure_angle_rad: gp.pressure_angle_deg.to_radians(),
                face_width_m: gp.face_width_m,
                addendum_coeff: gp.addendum_coefficient,
                dedendum_coeff: gp.dedendum_coefficient,
                root_fillet_coeff: gp.root_fillet_coefficient,
                shift_pinion: gp.profile_shift,
                shift_gear: gq.profile_shift,
                centre_distance_m: None,
            };
            let geo = SpurPairGeometry::new(params.clone()).map_err(|e| {
                let e: Error = e.into();
                match e {
                    Error::InvalidParameter { key, value, rule } => {
                        let leaf = key.strip_prefix("geometry.").unwrap_or(&key).to_string();
                        Error::InvalidParameter {
                            key: format!("{}.{leaf}", m.key),
                            value,
                            rule,
                        }
                    }
                    other => other,
                }
            })?;
            pairs.push(params);
            geometry.push(geo);
            mesh_gears.push((p, q));
        }

        // shaft positions, with the direction from the `from` shaft where given
        let n = self.shafts.len();
        let mut pos: Vec<Option<[f64; 2]>> = vec![None; n];
        let mut from_dir: Vec<Option<(usize, f64)>> = vec![None; n];
        for (i, s) in self.shafts.iter().enumerate() {
            match (s.y_m, s.z_m, &s.from) {
                (Some(y), Some(z), None) => {
                    if !(y.is_finite() && z.is_finite()) {
                        return Err(Error::invalid(format!("{}.y_m", s.key), y, "must be finite (z_m too)"));
                    }
                    pos[i] = Some([y, z]);
                }
                (None, None, Some(_)) => {}
                _ => {
                    return Err(Error::invalid(
                        format!("{}.from", s.key),
                        format!("{:?}", s.from),
                        "give the axis either as y_m and z_m, or as from (with angle_deg and optionally centre_distance_m)",
                    ))
                }
            }
        }
        for _ in 0..n {
            for (i, s) in self.shafts.iter().enumerate() {
                let Some(from) = &s.from else { continue };
                if pos[i].is_some() {
                    continue;
                }
                let f = self.shaft_index(&format!("{}.from", s.key), from)?;
                let Some(pf) = pos[f] else { continue };
                let angle = s.angle_deg.ok_or_else(|| {
                    Error::invalid(
                        format!("{}.angle_deg", s.key),
                        "none",
                        "a shaft placed from another needs its direction angle_deg",
                    )
                })?;
                if !angle.is_finite() {
                    return Err(Error::invalid(
                        format!("{}.angle_deg", s.key),
                        angle,
                        "must be finite",
                    ));
                }
                let a = match s.centre_distance_m {
                    Some(a) => {
                        positive(&format!("{}.centre_distance_m", s.key), a)?;
                        a
                    }
                    None => {
                        let k = mesh_gears
                            .iter()
                            .position(|&(p, q)| {
                                let (sp, sq) = (gear_shaft[p], gear_shaft[q]);
                                (sp, sq) == (i, f) || (sp, sq) == (f, i)
                            })
                            .ok_or_else(|| {
                                Error::invalid(
                                    format!("{}.centre_distance_m", s.key),
                                    "none",
                                    format!("no mesh joins this shaft and {from:?} to take the centre distance from: give it"),
                                )
                            })?;
                        geometry[k].centre_distance()
                    }
                };
                let psi = angle.to_radians();
                pos[i] = Some([pf[0] + a * psi.cos(), pf[1] + a * psi.sin()]);
                from_dir[i] = Some((f, psi));
            }
        }
        let positions: Vec<[f64; 2]> = pos
            .iter()
            .enumerate()
            .map(|(i, p)| {
                p.ok_or_else(|| {
                    Error::invalid(
                        format!("{}.from", self.shafts[i].key),
                        format!("{:?}", self.shafts[i].from),
                        "the chain of from shafts never reaches a shaft with y_m and z_m (it loops)",
                    )
                })
            })
            .collect::<Result<_>>()?;

        // drive and load ends
        let dk = &self.drive_key;
        let input_shaft = match &self.drive.input_shaft {
            Some(name) => self.shaft_index(&format!("{dk}.input_shaft"), name)?,
            None => 0,
        };
        if input_shaft != 0 {
            return Err(Error::invalid(
                format!("{dk}.input_shaft"),
                format!("{:?}", self.shafts[input_shaft].name),
                "the driven shaft must be the first [[shafts]] item (its nodes are numbered first)",
            ));
        }
        let output_shaft = match &self.drive.output_shaft {
            Some(name) => self.shaft_index(&format!("{dk}.output_shaft"), name)?,
            None => n - 1,
        };
        let end_position = |shaft: usize, e: End| match e {
            End::First => 0.0,
            End::Last => lengths[shaft],
        };

        // torsional graph: speed ratios and senses from the driven shaft
        // (ratio, sense, teeth products of driving and driven gears along the path, inverse ratio)
        let mut ratio: Vec<Option<(f64, f64, f64, f64, f64)>> = vec![None; n];
        ratio[0] = Some((1.0, 1.0, 1.0, 1.0, 1.0));
        let mut edges: Vec<(usize, usize, f64, f64, f64, String, String)> = Vec::new(); // (a, b, zp, zg, sense factor, key, value)
        for (k, m) in self.meshes.iter().enumerate() {
            let (p, q) = mesh_gears[k];
            edges.push((
                gear_shaft[p],
                gear_shaft[q],
                self.gears[p].teeth as f64,
                self.gears[q].teeth as f64,
                -1.0,
                m.key.clone(),
                format!("{:?} -> {:?}", m.pinion, m.gear),
            ));
        }
        let mut coupling_nodes = Vec::new();
        for c in &self.couplings {
            let a = self.shaft_index(&format!("{}.shaft_a", c.key), &c.shaft_a)?;
            let b = self.shaft_index(&format!("{}.shaft_b", c.key), &c.shaft_b)?;
            let xa = c.position_a_m.unwrap_or(lengths[a]);
            let xb = c.position_b_m.unwrap_or(0.0);
            on_shaft(format!("{}.position_a_m", c.key), a, xa)?;
            on_shaft(format!("{}.position_b_m", c.key), b, xb)?;
            non_negative(
                &format!("{}.torsional_stiffness_n_m_per_rad", c.key),
                c.torsional_stiffness_n_m_per_rad,
            )?;
            non_negative(
                &format!("{}.lateral_stiffness_n_per_m", c.key),
                c.lateral_stiffness_n_per_m,
            )?;
            if c.torsional_stiffness_n_m_per_rad == 0.0 && c.lateral_stiffness_n_per_m == 0.0 {
                return Err(Error::invalid(
                    format!("{}.torsional_stiffness_n_m_per_rad", c.key),
                    0,
                    "a coupling needs a torsional or a lateral stiffness > 0",
                ));
            }
            if a == b && (xa - xb).abs() <= POSITION_TOLERANCE_M {
                return Err(Error::invalid(
                    format!("{}.position_b_m", c.key),
                    xb,
                    "couples a node to itself",
                ));
            }
            if c.torsional_stiffness_n_m_per_rad > 0.0 {
                edges.push((
                    a,
                    b,
                    1.0,
                    1.0,
                    1.0,
                    c.key.clone(),
                    format!("{:?} -> {:?}", c.shaft_a, c.shaft_b),
                ));
            }
            coupling_nodes.push((a, xa, b, xb));
        }
        for _ in 0..=edges.len() {
            for (a, b, zp, zg, sf, key, value) in &edges {
                for (from, to, num, den) in [(*a, *b, *zp, *zg), (*b, *a, *zg, *zp)] {
                    let Some((r, s, rn, rd, inv)) = ratio[from] else {
                        continue;
                    };
                    let next = (r * num / den, s * sf, rn * num, rd * den, inv * (den / num));
                    match ratio[to] {
                        None => ratio[to] = Some(next),
                        Some((r2, s2, _, _, _)) => {
                            if (r2 - next.0).abs() > LOOP_RATIO_TOLERANCE * r2 || s2 != next.1 {
                                return Err(Error::invalid(
                                    key.clone(),
                                    value.clone(),
                                    format!(
                                        "closes a torsional loop with inconsistent ratios: shaft {:?} would turn at {} and at {} of the driven shaft's speed{}",
                                        self.shafts[to].name,
                                        s2 * r2,
                                        next.1 * next.0,
                                        if s2 != next.1 { " (opposite senses)" } else { "" }
                                    ),
                                ));
                            }
                        }
                    }
                }
            }
        }
        let ratio: Vec<(f64, f64, f64, f64, f64)> = ratio
            .iter()
            .enumerate()
            .map(|(i, r)| {
                r.ok_or_else(|| {
                    Error::invalid(
                        self.shafts[i].key.clone(),
                        format!("{:?}", self.shafts[i].name),
                        "not connected to the driven shaft by meshes or torsional couplings (its rotation would be free)",
                    )
                })
            })
            .collect::<Result<_>>()?;

        // centre distances against the shafts' positions
        for (k, m) in self.meshes.iter().enumerate() {
            let (p, q) = mesh_gears[k];
            let (a, b) = (positions[gear_shaft[p]], positions[gear_shaft[q]]);
            let d = (b[0] - a[0]).hypot(b[1] - a[1]);
            let aw = geometry[k].centre_distance();
            if (d - aw).abs() > CENTRE_DISTANCE_TOLERANCE_M {
                return Err(Error::invalid(
                    m.key.clone(),
                    format!("{:?} -> {:?}", m.pinion, m.gear),
                    format!(
                        "the shafts' axes are {d} m apart, the gears' working centre distance is {aw} m (tolerance {CENTRE_DISTANCE_TOLERANCE_M} m): the gears cannot mesh"
                    ),
                ));
            }
        }

        // forced node positions per shaft
        let mut forced: Vec<Vec<(f64, String)>> = (0..n)
            .map(|i| {
                let s = &self.shafts[i];
                let mut v = vec![
                    (0.0, format!("{}.sections", s.key)),
                    (lengths[i], format!("{}.sections", s.key)),
                ];
                let mut x = 0.0;
                for (j, sec) in s.sections.iter().enumerate().take(s.sections.len() - 1) {
                    x += sec.length_m;
                    v.push((x, format!("{}.sections[{j}].length_m", s.key)));
                }
                v
            })
            .collect();
        for (g, &si) in self.gears.iter().zip(&gear_shaft) {
            forced[si].push((g.position_m, format!("{}.position_m", g.key)));
        }
        let mut bearing_shaft = Vec::new();
        for b in &self.bearings {
            let si = self.shaft_index(&format!("{}.shaft", b.key), &b.shaft)?;
            on_shaft(format!("{}.position_m", b.key), si, b.position_m)?;
            forced[si].push((b.position_m, format!("{}.position_m", b.key)));
            bearing_shaft.push(si);
        }
        for (c, &(a, xa, b, xb)) in self.couplings.iter().zip(&coupling_nodes) {
            forced[a].push((xa, format!("{}.position_a_m", c.key)));
            forced[b].push((xb, format!("{}.position_b_m", c.key)));
        }
        let x_in = end_position(0, self.drive.input_end);
        let x_out = end_position(output_shaft, self.drive.output_end);
        forced[0].push((x_in, format!("{dk}.input_end")));
        forced[output_shaft].push((x_out, format!("{dk}.output_end")));

        // the mesh of each shaft: node positions and element lengths
        let mut nodes: Vec<Vec<f64>> = Vec::new();
        let mut elem_len: Vec<Vec<f64>> = Vec::new();
        for (i, s) in self.shafts.iter().enumerate() {
            let l = lengths[i];
            let (x, e) = if s.elements > 0 {
                if s.elements > MAX_SHAFT_ELEMENTS {
                    return Err(Error::invalid(
                        format!("{}.elements", s.key),
                        s.elements,
                        format!("must be in 1..={MAX_SHAFT_ELEMENTS}"),
                    ));
                }
                let h = l / s.elements as f64;
                let x: Vec<f64> = (0..=s.elements).map(|j| j as f64 * h).collect();
                for (p, key) in &forced[i] {
                    let j = (p / h).round();
                    if (j * h - p).abs() > POSITION_TOLERANCE_M {
                        return Err(Error::invalid(
                            key.clone(),
                            p,
                            format!(
                                "not on a node of shaft {:?}'s {} equal elements (every {h} m): move it or mesh the shaft by max_element_length_m (elements = 0)",
                                s.name, s.elements
                            ),
                        ));
                    }
                }
                (x, vec![h; s.elements])
            } else {
                let mut p: Vec<f64> = forced[i].iter().map(|(x, _)| x.clamp(0.0, l)).collect();
                p.sort_by(f64::total_cmp);
                p.dedup_by(|a, b| (*a - *b).abs() <= POSITION_TOLERANCE_M);
                let (mut x, mut e) = (vec![0.0], Vec::new());
                for w in p.windows(2) {
                    let len = w[1] - w[0];
                    let k = ((len / s.max_element_length_m) - 1e-9).ceil().max(1.0) as usize;
                    let h = len / k as f64;
                    for j in 1..=k {
                        x.push(if j == k { w[1] } else { w[0] + j as f64 * h });
                        e.push(h);
                    }
                }
                if e.len() > MAX_SHAFT_ELEMENTS {
                    return Err(Error::invalid(
                        format!("{}.max_element_length_m", s.key),
                        s.max_element_length_m,
                        format!("gives {} elements, more than {MAX_SHAFT_ELEMENTS}", e.len()),
                    ));
                }
                (x, e)
            };
            nodes.push(x);
            elem_len.push(e);
        }
        let node_at = |shaft: usize, x: f64| -> usize {
            nodes[shaft]
                .iter()
                .enumerate()
                .min_by(|a, b| (a.1 - x).abs().total_cmp(&(b.1 - x).abs()))
                .map(|(j, _)| j)
                .expect("a shaft has nodes")
        };
        let at = |shaft: usize, x: f64| NodeRef {
            shaft,
            node: node_at(shaft, x),
        };

        // shafts: each element's section from its midpoint
        let sh = &cfg.shaft;
        let factor = sh.stiffness_factor * if sh.rigid { sh.rigid_factor } else { 1.0 };
        let section_at = |i: usize, x: f64| -> &super::items::SectionItem {
            let s = &self.shafts[i];
            let mut start = 0.0;
            for sec in &s.sections {
                if x < start + sec.length_m {
                    return sec;
                }
                start += sec.length_m;
            }
            s.sections.last().expect("a shaft has sections")
        };
        let shafts: Vec<ShaftSpec> = self
            .shafts
            .iter()
            .enumerate()
            .map(|(i, s)| {
                let m = &s.material;
                let nu = m.youngs_modulus_pa / (2.0 * m.shear_modulus_pa) - 1.0;
                let sections = (0..elem_len[i].len())
                    .map(|e| {
                        let sec = section_at(i, 0.5 * (nodes[i][e] + nodes[i][e + 1]));
                        let (r, ri) = (sec.outer_diameter_m / 2.0, sec.inner_diameter_m / 2.0);
                        Section {
                            radius_m: r,
                            inner_radius_m: ri,
                            youngs_modulus_pa: m.youngs_modulus_pa,
                            shear_modulus_pa: m.shear_modulus_pa,
                            density_kg_m3: m.density_kg_m3,
                            shear_coefficient: hollow_shear_coefficient(
                                sh.shear_coefficient,
                                ri / r,
                                nu,
                            ),
                            stiffness_factor: factor,
                        }
                    })
                    .collect();
                ShaftSpec {
                    name: s.name.clone(),
                    length_m: lengths[i],
                    elements: elem_len[i].len(),
                    element_lengths_m: elem_len[i].clone(),
                    sections,
                }
            })
            .collect();

        // gears: base radius from the pair geometry, bodies given or from the disc
        let mut gears = Vec::new();
        let mut bores = Vec::new();
        for (gi, g) in self.gears.iter().enumerate() {
            let si = gear_shaft[gi];
            let base = mesh_gears
                .iter()
                .enumerate()
                .find_map(|(k, &(p, q))| {
                    if p == gi {
                        Some(geometry[k].base_radius(Member::Pinion))
                    } else if q == gi {
                        Some(geometry[k].base_radius(Member::Gear))
                    } else {
                        None
                    }
                })
                .unwrap_or(
                    0.5 * g.module_m * g.teeth as f64 * g.pressure_angle_deg.to_radians().cos(),
                );
            let r = 0.5 * g.module_m * g.teeth as f64;
            let bore = match g.bore_diameter_m {
                Some(d) => d,
                None => {
                    // the larger of the sections meeting at the gear
                    let a = section_at(si, (g.position_m - POSITION_TOLERANCE_M).max(0.0));
                    let b = section_at(si, g.position_m);
                    a.outer_diameter_m.max(b.outer_diameter_m)
                }
            };
            let ri = bore / 2.0;
            bores.push(ri);
            if !(ri.is_finite() && ri >= 0.0 && ri < r) {
                return Err(Error::invalid(
                    format!("{}.bore_diameter_m", g.key),
                    bore,
                    format!("must be >= 0 and < the pitch diameter {} m", 2.0 * r),
                ));
            }
            let b = g.face_width_m;
            let disc_mass = g.density_kg_m3 * PI * (r * r - ri * ri) * b;
            let mass = g.mass_kg.unwrap_or(disc_mass);
            let body = GearBody {
                mass_kg: mass,
                polar_inertia_kg_m2: g
                    .polar_inertia_kg_m2
                    .unwrap_or(mass * (r * r + ri * ri) / 2.0),
                diametral_inertia_kg_m2: g
                    .diametral_inertia_kg_m2
                    .unwrap_or(mass * (3.0 * (r * r + ri * ri) + b * b) / 12.0),
            };
            positive(&format!("{}.mass_kg", g.key), body.mass_kg)?;
            positive(
                &format!("{}.polar_inertia_kg_m2", g.key),
                body.polar_inertia_kg_m2,
            )?;
            non_negative(
                &format!("{}.diametral_inertia_kg_m2", g.key),
                body.diametral_inertia_kg_m2,
            )?;
            gears.push(GearSpec {
                name: g.name.clone(),
                at: at(si, g.position_m),
                body,
                base_radius_m: base,
            });
        }

        // meshes: line of action from the positions and the driving gear's sense
        let mut meshes = Vec::new();
        let mut settings = Vec::new();
        for (k, m) in self.meshes.iter().enumerate() {
            let (p, q) = mesh_gears[k];
            let (sp, sq) = (gear_shaft[p], gear_shaft[q]);
            let psi_c = match (from_dir[sq], from_dir[sp]) {
                (Some((f, psi)), _) if f == sp => psi,
                (_, Some((f, psi))) if f == sq => psi + PI,
                _ => {
                    let (a, b) = (positions[sp], positions[sq]);
                    (b[1] - a[1]).atan2(b[0] - a[0])
                }
            };
            let s = ratio[sp].1;
            // the paper layout keeps its stage directions bit for bit (alpha and
            // beta - 90 deg + alpha, which the rule gives to 1e-15 rad: tests/systems.rs)
            let direction = if self.from_paper_layout {
                cfg.mesh_direction_rad(k)
            } else {
                PI - psi_c + s * geometry[k].working_pressure_angle()
            };
            let stiffness = match means {
                Some(v) => v[k],
                None => m.settings.stiffness_n_per_m.max(1.0),
            };
            meshes.push(MeshSpec {
                name: m.name.clone(),
                pinion: p,
                gear: q,
                direction_rad: direction,
                stiffness_n_per_m: stiffness,
                flank_sign: -s,
            });
            let mut st = m.settings.clone();
            if m.backlash_auto {
                st.backlash_m = crate::dynamics::contact::recommended_backlash_m(
                    pairs[k].module_m,
                    geometry[k].centre_distance(),
                );
            }
            settings.push(st);
        }
        self.shared_gear_phases(
            &mesh_gears,
            &gear_shaft,
            &ratio,
            &geometry,
            &meshes,
            &mut settings,
        )?;

        // bearings
        let mut bearings = Vec::new();
        let mut laws = Vec::new();
        for (bi, b) in self.bearings.iter().enumerate() {
            let si = bearing_shaft[bi];
            let node = at(si, b.position_m);
            if let Some(j) = bearings.iter().position(|o: &BearingSpec| o.at == node) {
                return Err(Error::invalid(
                    format!("{}.position_m", b.key),
                    b.position_m,
                    format!("bearing {:?} sits there already", self.bearings[j].name),
                ));
            }
            // the keys the file gave, for the errors
            let (kyy, kzz, y_key, z_key) = match (b.stiffness_n_per_m, b.k_yy_n_per_m, b.k_zz_n_per_m) {
                (Some(k), None, None) => (k, k, "stiffness_n_per_m", "stiffness_n_per_m"),
                (None, Some(y), Some(z)) => (y, z, "k_yy_n_per_m", "k_zz_n_per_m"),
                _ => {
                    return Err(Error::invalid(
                        format!("{}.stiffness_n_per_m", b.key),
                        format!("{:?}", b.stiffness_n_per_m),
                        "give either one radial stiffness_n_per_m or both k_yy_n_per_m and k_zz_n_per_m",
                    ))
                }
            };
            positive(&format!("{}.{y_key}", b.key), kyy)?;
            positive(&format!("{}.{z_key}", b.key), kzz)?;
            if !(b.k_yz_n_per_m.is_finite() && b.k_yz_n_per_m.powi(2) < kyy * kzz) {
                return Err(Error::invalid(
                    format!("{}.k_yz_n_per_m", b.key),
                    b.k_yz_n_per_m,
                    format!("must satisfy k_yz^2 < k_yy k_zz = {}", kyy * kzz),
                ));
            }
            non_negative(&format!("{}.c_yy_n_s_per_m", b.key), b.c_yy_n_s_per_m)?;
            non_negative(&format!("{}.c_zz_n_s_per_m", b.key), b.c_zz_n_s_per_m)?;
            if !(b.c_yz_n_s_per_m.is_finite()
                && b.c_yz_n_s_per_m.powi(2) <= b.c_yy_n_s_per_m * b.c_zz_n_s_per_m)
            {
                return Err(Error::invalid(
                    format!("{}.c_yz_n_s_per_m", b.key),
                    b.c_yz_n_s_per_m,
                    "must satisfy c_yz^2 <= c_yy c_zz",
                ));
            }
            let k_bs = 0.5 * (kyy + kzz);
            let law = match &b.ball_pass {
                Some(bp) => {
                    let factor = BallBearingGeometry {
                        balls: bp.balls,
                        ball_diameter_m: bp.ball_diameter_m,
                        pitch_diameter_m: bp.pitch_diameter_m,
                        contact_angle_rad: 0.0,
                    }
                    .outer_race_ball_pass_factor()
                    .map_err(|e| Error::from(e.in_context(&format!("{}.ball_pass", b.key))))?;
                    BearingStiffness::new(
                        k_bs,
                        bp.fluctuation_n_per_m,
                        factor,
                        bp.phase_deg.to_radians(),
                    )
                    .map_err(|e| Error::from(e.in_context(&b.key)))?
                }
                // no variation: the factor is immaterial with k_a = 0
                None => BearingStiffness::new(k_bs, 0.0, 1.0, 0.0)
                    .map_err(|e| Error::from(e.in_context(&b.key)))?,
            };
            laws.push(law);
            bearings.push(BearingSpec {
                name: b.name.clone(),
                at: node,
                stiffness_n_per_m: k_bs,
                stiffness_matrix_n_per_m: [[kyy, b.k_yz_n_per_m], [b.k_yz_n_per_m, kzz]],
                damping_matrix_n_s_per_m: [
                    [b.c_yy_n_s_per_m, b.c_yz_n_s_per_m],
                    [b.c_yz_n_s_per_m, b.c_zz_n_s_per_m],
                ],
            });
        }
        let couplings: Vec<CouplingSpec> = self
            .couplings
            .iter()
            .zip(&coupling_nodes)
            .map(|(c, &(a, xa, b, xb))| CouplingSpec {
                name: c.name.clone(),
                a: at(a, xa),
                b: at(b, xb),
                torsional_stiffness_n_m_per_rad: c.torsional_stiffness_n_m_per_rad,
                lateral_stiffness_n_per_m: c.lateral_stiffness_n_per_m,
            })
            .collect();

        // lateral support: bearings on distinct nodes plus lateral couplings
        let timoshenko = cfg.shaft.formulation == crate::model::Formulation::Timoshenko;
        for (i, s) in self.shafts.iter().enumerate() {
            let supports = bearings.iter().filter(|b| b.at.shaft == i).count()
                + couplings
                    .iter()
                    .filter(|c| {
                        c.lateral_stiffness_n_per_m > 0.0
                            && (c.a.shaft == i || c.b.shaft == i)
                            && c.a.shaft != c.b.shaft
                    })
                    .count();
            let need = if timoshenko { 2 } else { 1 };
            if supports < need {
                return Err(Error::invalid(
                    s.key.clone(),
                    format!("{:?}", s.name),
                    format!(
                        "has {supports} lateral support(s) (bearings, lateral couplings): the {} element needs at least {need}",
                        cfg.shaft.formulation.name()
                    ),
                ));
            }
        }

        // ends, boundary, loads
        let input_end = at(0, x_in);
        let output_end = at(output_shaft, x_out);
        let overall_ratio = ratio[output_shaft].4;
        let b = &cfg.boundary;
        use super::TorsionBoundary as T;
        let (torsion_held, inertias) = match b.torsion {
            T::Free => (vec![], vec![]),
            T::InputHeld => (vec![input_end], vec![]),
            T::OutputHeld => (vec![output_end], vec![]),
            T::BothHeld => (vec![input_end, output_end], vec![]),
            T::Inertias => (
                vec![],
                vec![
                    LumpedInertia {
                        at: input_end,
                        polar_inertia_kg_m2: b.motor_inertia_kg_m2,
                    },
                    LumpedInertia {
                        at: output_end,
                        polar_inertia_kg_m2: b.load_inertia_kg_m2,
                    },
                ],
            ),
        };
        let (alpha, beta) = cfg.rayleigh();
        let mut torques = Vec::new();
        let t_out = cfg.load.output_torque_n_m;
        let t_in = t_out / overall_ratio;
        if !torsion_held.contains(&input_end) {
            torques.push(Torque {
                at: input_end,
                torque_n_m: t_in,
            });
        }
        if !torsion_held.contains(&output_end) {
            torques.push(Torque {
                at: output_end,
                torque_n_m: -ratio[output_shaft].1 * t_out,
            });
        }
        let system = System {
            formulation: cfg.shaft.formulation,
            shafts,
            gears,
            meshes,
            bearings,
            couplings,
            torsion_held,
            inertias,
            torques,
            rayleigh_alpha_per_s: alpha,
            rayleigh_beta_s: beta,
        };
        system.validate()?;
        let cycles = mesh_gears
            .iter()
            .map(|&(p, _)| {
                let r = ratio[gear_shaft[p]];
                self.gears[p].teeth as f64 * r.2 / r.3
            })
            .collect();
        Ok(ItemSystem {
            system,
            pairs,
            geometry,
            teeth: mesh_gears
                .iter()
                .map(|&(p, q)| [self.gears[p].teeth, self.gears[q].teeth])
                .collect(),
            shaft_ratio: ratio.iter().map(|r| r.0).collect(),
            shaft_sense: ratio.iter().map(|r| r.1).collect(),
            cycles_per_input_rev: cycles,
            overall_ratio,
            input_end,
            output_end,
            positions_m: positions,
            bearing_laws: laws,
            settings,
            bore_radius_m: bores,
        })
    }
}
