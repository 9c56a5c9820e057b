//! The paper's studies (seed Sections 6.3-9) on top of the model: spectra of any output,
//! speed sweeps with resonance peaks attributed to mesh-harmonic / natural-frequency
//! coincidences (Campbell diagram), the shaft-stiffness, rigid-shaft, bearing-fluctuation,
//! phase-angle and gear-mounting studies, and the side-by-side paper report.
//!
//! - [`spectra`]: windowed amplitude spectrum of a chosen output, peaks named k f_m, f_b,
//!   k f_m +- f_b;
//! - [`sweep`]: runs over input speed (rayon), settled windows, peaks and their attribution;
//! - [`stiffness`], [`rigid`], [`bearing`], [`phase`], [`mounting`]: the parameter studies;
//! - [`ltca`]: loaded transmission error over the mesh (`gearbox lte`) and the Harris map;
//! - [`relief_dlf`]: the dynamic load factor against the tip relief amount (`ltca` mesh model);
//! - [`paper`]: `gearbox paper`, all of it in one Markdown report;
//! - [`gear_pair`]: the exact piecewise-analytic response of a single-DOF gear pair with
//!   backlash, the reference of the contact model.
//!
//! Every study returns a serialisable result, renders a text table (`table()`), and writes
//! its SVG plots (`plots(dir)`).

pub mod bearing;
pub mod gear_pair;
pub mod ltca;
pub mod mounting;
pub mod paper;
pub mod phase;
pub mod relief_dlf;
pub mod rigid;
pub mod runup;
pub mod spectra;
pub mod stiffness;
pub mod sweep;

use crate::config::Config;
use crate::dynamics::run::Histories;
use crate::error::{Error, Result};
use crate::gearbox::Gearbox;
use serde::Serialize;

/// One recorded output of a dynamic run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Signal {
    /// Dynamic mesh force of mesh i of the train (N).
    MeshForce(usize),
    /// Bearing force component on the shaft, bearing 0..6, component 0 = v, 1 = w (N).
    BearingForce(usize, usize),
    /// Bearing node acceleration component (m/s^2).
    BearingAcceleration(usize, usize),
}

impl Signal {
    /// Parses a mesh name of the train (e.g. `stage1`), `meshN` (the N-th mesh of the train),
    /// `force:<bearing>:<v|w>`, `accel:<bearing>:<v|w>`, where `<bearing>` is a bearing name
    /// of the model (e.g. `input_a`) or its 1-based index.
    pub fn parse(s: &str, gb: &Gearbox) -> Result<Signal> {
        let bad = |why: &str| {
            Error::invalid(
                "signal",
                s,
                &format!(
                    "{why}; use a mesh ({}), mesh1..mesh{}, force:<bearing>:<v|w> or accel:<bearing>:<v|w>",
                    gb.train.meshes.iter().map(|m| m.name.as_str()).collect::<Vec<_>>().join(", "),
                    gb.train.meshes.len()
                ),
            )
        };
        if let Some((i, _)) = gb.train.mesh(s) {
            return Ok(Signal::MeshForce(i));
        }
        if let Some(n) = s.strip_prefix("mesh").and_then(|n| n.parse::<usize>().ok()) {
            if (1..=gb.train.meshes.len()).contains(&n) {
                return Ok(Signal::MeshForce(n - 1));
            }
            return Err(bad("no such mesh"));
        }
        let parts: Vec<&str> = s.split(':').collect();
        if parts.len() != 3 {
            return Err(bad("unknown signal"));
        }
        let names: Vec<&str> = gb
            .assembly
            .bearings
            .iter()
            .map(|b| b.name.as_str())
            .collect();
        let b = match names.iter().position(|n| *n == parts[1]) {
            Some(i) => i,
            None => match parts[1].parse::<usize>() {
                Ok(i) if (1..=names.len()).contains(&i) => i - 1,
                _ => return Err(bad(&format!("unknown bearing (have {})", names.join(", ")))),
            },
        };
        let c = match parts[2] {
            "v" => 0,
            "w" => 1,
            _ => return Err(bad("component must be v or w")),
        };
        match parts[0] {
            "force" => Ok(Signal::BearingForce(b, c)),
            "accel" => Ok(Signal::BearingAcceleration(b, c)),
            _ => Err(bad("unknown quantity")),
        }
    }

    /// The recorded samples of this signal.
    pub fn samples<'a>(&self, h: &'a Histories) -> &'a [f64] {
        match *self {
            Signal::MeshForce(i) => &h.mesh_force_n[i],
            Signal::BearingForce(b, c) => &h.bearing_force_n[b][c],
            Signal::BearingAcceleration(b, c) => &h.bearing_acceleration_m_s2[b][c],
        }
    }

    /// A readable name, e.g. "stage 1 mesh force" or "input_a acceleration v".
    pub fn label(&self, gb: &Gearbox) -> String {
        let comp = |c: usize| if c == 0 { "v" } else { "w" };
        match *self {
            Signal::MeshForce(i) => format!(
                "{} mesh force",
                crate::report::mesh_label(&gb.train.meshes[i].name)
            ),
            Signal::BearingForce(b, c) => {
                format!(
                    "{} (node {}) force {}",
                    gb.assembly.bearings[b].name,
                    gb.assembly.bearings[b].node + 1,
                    comp(c)
                )
            }
            Signal::BearingAcceleration(b, c) => format!(
                "{} (node {}) acceleration {}",
                gb.assembly.bearings[b].name,
                gb.assembly.bearings[b].node + 1,
                comp(c)
            ),
        }
    }

    /// Unit of the signal.
    pub fn unit(&self) -> &'static str {
        match self {
            Signal::MeshForce(_) | Signal::BearingForce(..) => "N",
            Signal::BearingAcceleration(..) => "m/s^2",
        }
    }

    /// The shaft (index in the train) the bearing of a bearing signal sits on.
    pub fn shaft(&self, gb: &Gearbox) -> Option<usize> {
        match *self {
            Signal::MeshForce(_) => None,
            Signal::BearingForce(b, _) | Signal::BearingAcceleration(b, _) => {
                gb.system.bearings.get(b).map(|x| x.at.shaft)
            }
        }
    }
}

/// One line describing the configuration a result used (element, boundary, mesh model,
/// stiffness factor, phase angle, damping, bearing fluctuation, load).
pub fn config_summary(c: &Config) -> String {
    if c.has_items() {
        return items_summary(c);
    }
    format!(
        "{} element, torsion: {}, mesh stiffness {} / {}, k_mean {:.3e}/{:.3e} N/m ratio {}/{}, TE {:?}/{:?} m, shaft factor {}{}, phase angle {} deg, bearing k_bs {:.3e} k_a {:.3e} N/m, Rayleigh zeta {} at {} Hz / {} at {} Hz, output torque {} N m, dt {} s",
        c.shaft.formulation.name(),
        crate::words::choice(&c.boundary.torsion),
        crate::words::choice(&c.mesh.stage1.model),
        crate::words::choice(&c.mesh.stage2.model),
        c.mesh.stage1.stiffness_n_per_m,
        c.mesh.stage2.stiffness_n_per_m,
        c.mesh.stage1.stiffness_ratio,
        c.mesh.stage2.stiffness_ratio,
        c.mesh.stage1.te_amplitudes_m,
        c.mesh.stage2.te_amplitudes_m,
        c.shaft.stiffness_factor,
        if c.shaft.rigid { format!(" x rigid {}", c.shaft.rigid_factor) } else { String::new() },
        c.mesh.phase_angle_deg,
        c.bearing.stiffness_n_per_m,
        c.bearing.fluctuation_n_per_m,
        c.damping.zeta1,
        c.damping.f1_hz,
        c.damping.zeta2,
        c.damping.f2_hz,
        c.load.output_torque_n_m,
        {
            let mut r = c.clone();
            r.resolve_time_step(c.load.input_speed_rpm);
            if c.simulation.time_step_s == 0.0 {
                format!("{} (automatic)", r.simulation.time_step_s)
            } else {
                r.simulation.time_step_s.to_string()
            }
        }
    )
}

/// The time step of `c` as a result states it: the configured one, or the automatic one
/// at the configured speed (s).
fn time_step_words(c: &Config) -> String {
    let mut r = c.clone();
    r.resolve_time_step(c.load.input_speed_rpm);
    if c.simulation.time_step_s == 0.0 {
        format!("{} (automatic)", r.simulation.time_step_s)
    } else {
        r.simulation.time_step_s.to_string()
    }
}

/// [`config_summary`] of a system file: per mesh by name its model, mean stiffness and
/// transmission error, the bearings with a ball-pass fluctuation, the shaft options, the
/// damping, the load and the step.
fn items_summary(c: &Config) -> String {
    let meshes: Vec<String> = c
        .meshes
        .iter()
        .map(|m| {
            let st = &m.settings;
            format!(
                "{} {} k_mean {:.3e} N/m TE {:?} m",
                m.name,
                crate::words::choice(&st.model),
                st.stiffness_n_per_m,
                st.te_amplitudes_m
            )
        })
        .collect();
    let fluctuating: Vec<&str> = c
        .bearings
        .iter()
        .filter(|b| {
            b.ball_pass
                .as_ref()
                .is_some_and(|p| p.fluctuation_n_per_m > 0.0)
        })
        .map(|b| b.name.as_str())
        .collect();
    format!(
        "{} element, torsion: {}, meshes: {}; bearing ball-pass fluctuation: {}; shaft factor {}{}, Rayleigh zeta {} at {} Hz / {} at {} Hz, output torque {} N m, dt {} s",
        c.shaft.formulation.name(),
        crate::words::choice(&c.boundary.torsion),
        meshes.join(", "),
        if fluctuating.is_empty() { "none".to_string() } else { fluctuating.join(", ") },
        c.shaft.stiffness_factor,
        if c.shaft.rigid { format!(" x rigid {}", c.shaft.rigid_factor) } else { String::new() },
        c.damping.zeta1,
        c.damping.f1_hz,
        c.damping.zeta2,
        c.damping.f2_hz,
        c.load.output_torque_n_m,
        time_step_words(c)
    )
}

/// Refuses `study` on a train other than the paper's (three shafts, the meshes "stage1" and
/// "stage2", six bearings): one line naming the study and the rule, exit code 2 in the CLI.
pub fn paper_layout_only(gb: &Gearbox, study: &str) -> Result<()> {
    if gb.is_paper_layout() {
        return Ok(());
    }
    Err(Error::invalid(
        "study",
        study,
        format!(
            "needs the paper's layout (three shafts, the meshes stage1 and stage2, six bearings); this train has {} shafts, {} meshes ({}), {} bearings",
            gb.train.shafts.len(),
            gb.train.meshes.len(),
            gb.train.meshes.iter().map(|m| m.name.as_str()).collect::<Vec<_>>().join(", "),
            gb.train.bearings.len()
        ),
    ))
}

/// Refuses `study` unless `gb` was built from the paper layout's own keys (no `--config`, or
/// a file like systems/paper.toml): the paper's studies change those keys (`mesh`,
/// `bearing`, `gear` sections) and compare with the paper's tables. `instead` says what runs on
/// a system file of items ("" when nothing does).
pub fn paper_layout_file_only(gb: &Gearbox, study: &str, instead: &str) -> Result<()> {
    paper_layout_only(gb, study)?;
    if !gb.config.has_items() {
        return Ok(());
    }
    Err(Error::invalid(
        "study",
        study,
        format!(
            "needs the paper's layout file (systems/paper.toml, or no --config): it varies keys of the paper layout's sections, which a file of items does not have{instead}"
        ),
    ))
}

/// The default output directory of a study: `out/<name>`.
pub fn default_out(name: &str) -> std::path::PathBuf {
    std::path::Path::new("out").join(name)
}

/// Relative difference (model - paper) / paper in percent.
pub fn diff_pct(model: f64, paper: f64) -> f64 {
    100.0 * (model - paper) / paper
}
