//! Human-readable tables and CSV files of the analyses (units in every column header),
//! written atomically ([`crate::files`]).

use crate::error::Result;
use crate::gearbox::Gearbox;
use crate::model::dof::DofKind;
use crate::paper;
use crate::solve::modal::ModalResult;
use crate::solve::statics::StaticResult;
use crate::solve::ste::SteCurve;
use std::fmt::Write;
use std::path::Path;

pub use crate::files::{write_atomic, write_atomic_bytes};

/// How the printed text names a mesh: the compatibility names "stageN" of the paper's train
/// as "stage N", any other name as it is.
pub fn mesh_label(name: &str) -> String {
    match name.strip_prefix("stage") {
        Some(n) if !n.is_empty() && n.chars().all(|c| c.is_ascii_digit()) => format!("stage {n}"),
        _ => name.to_string(),
    }
}

/// A mesh in running text: "stage N" for the paper's names (`stageN`), "mesh NAME" for any
/// other.
pub fn mesh_words(name: &str) -> String {
    let l = mesh_label(name);
    if l == name {
        format!("mesh {name}")
    } else {
        l
    }
}

fn header(g: &Gearbox) -> String {
    let c = &g.config;
    format!(
        "# {} element, torsion: {}, shaft stiffness factor {}{}, phase angle {} deg, {} DOF\n",
        c.shaft.formulation.name(),
        crate::words::choice(&c.boundary.torsion),
        c.shaft.stiffness_factor,
        if c.shaft.rigid {
            format!(" x rigid {}", c.shaft.rigid_factor)
        } else {
            String::new()
        },
        c.mesh.phase_angle_deg,
        g.assembly.n()
    )
}

/// The static result as tables, with the paper's Section 5.1 values beside.
pub fn statics_table(g: &Gearbox, r: &StaticResult) -> String {
    let mut s = header(g);
    let c = &g.config;
    let _ = writeln!(
        s,
        "# load: output torque {} N m, input torque {:.4} N m (ratio {:.4})\n",
        c.load.output_torque_n_m,
        c.load.output_torque_n_m / c.overall_ratio(),
        c.overall_ratio()
    );
    let _ = writeln!(
        s,
        "{:<8} {:>14} {:>14} {:>10}",
        "mesh", "force (N)", "paper (N)", "diff (%)"
    );
    for (i, f) in r.mesh_forces_n.iter().enumerate() {
        let p = paper::STATIC_MESH_FORCES_N[i];
        let _ = writeln!(
            s,
            "{:<8} {:>14.2} {:>14.1} {:>10.3}",
            g.assembly.meshes[i].name,
            f,
            p,
            100.0 * (f - p) / p
        );
    }
    let _ = writeln!(
        s,
        "\n{:<13} {:>15} {:>6} {:>11} {:>11}  {}",
        "shaft", "max defl. (um)", "node", "paper (um)", "paper node", "why the paper differs"
    );
    for (i, sh) in r.shafts.iter().enumerate() {
        let (_, pd, pn) = paper::STATIC_MAXIMA[i.min(2)];
        let agree = (sh.max_deflection_m - pd).abs() <= paper::AGREEMENT_PCT / 100.0 * pd;
        let _ = writeln!(
            s,
            "{:<13} {:>15.4} {:>6} {:>11.2} {:>11}  {}",
            sh.name,
            sh.max_deflection_m * 1e6,
            sh.node,
            pd * 1e6,
            pn,
            if agree {
                "agrees within 5%"
            } else {
                paper::static_deflection_reason(i)
            }
        );
    }
    let _ = writeln!(
        s,
        "\n{:<16} {:>5} {:>12} {:>12} {:>12}",
        "bearing", "node", "F_v (N)", "F_w (N)", "radial (N)"
    );
    for b in &r.bearings {
        let _ = writeln!(
            s,
            "{:<16} {:>5} {:>12.3} {:>12.3} {:>12.3}",
            b.name, b.node, b.force_n[0], b.force_n[1], b.radial_n
        );
    }
    torsion_reactions_and_balance(&mut s, r);
    let _ = writeln!(
        s,
        "paper Table 5 (\"mean radial loads\", N), shown only: {} -- {}",
        paper::TABLE5_BEARING_LOADS_N
            .iter()
            .map(|p| format!("{} / {}", p[0], p[1]))
            .collect::<Vec<_>>()
            .join(", "),
        paper::TABLE5_REASON
    );
    s
}

/// The modes as a table, with the paper's Table 4 (or Table 6 rigid) beside.
pub fn modes_table(g: &Gearbox, r: &ModalResult) -> String {
    let mut s = header(g);
    let c = &g.config;
    let (ptab, pname): (&[f64], &str) = if c.shaft.rigid {
        (&paper::TABLE6_RIGID_HZ, "Table 6 rigid")
    } else {
        (&paper::TABLE4_FREQUENCIES_HZ, "Table 4")
    };
    let _ = writeln!(
        s,
        "# {} DOF, {} rigid-body mode(s); paper column: {}",
        r.dof, r.rigid_body_modes, pname
    );
    let _ = writeln!(
        s,
        "{:>5} {:>10} {:>10} {:>8}  {:<18} {:<13} {:>7} {:>9} {:>10} {:>7}  {}",
        "order",
        "freq (Hz)",
        "paper (Hz)",
        "diff (%)",
        "kind",
        "shaft",
        "mesh E",
        "bearing E",
        "torsion KE",
        "zeta",
        "why the paper differs"
    );
    for m in &r.modes {
        let (p, d, why) = match ptab.get(m.order - 1) {
            Some(&p) => {
                let d = 100.0 * (m.frequency_hz - p) / p;
                let why = if c.shaft.rigid {
                    paper::table6_reason(d, c.shaft.rigid_factor)
                } else {
                    paper::table4_reason(m.order, d, m.mesh_energy_share).to_string()
                };
                (format!("{p:.0}"), format!("{d:.1}"), why)
            }
            None => ("-".into(), "-".into(), String::new()),
        };
        let _ = writeln!(
            s,
            "{:>5} {:>10.2} {:>10} {:>8}  {:<18} {:<13} {:>7.4} {:>9.4} {:>10.4} {:>7.4}  {}",
            m.order,
            m.frequency_hz,
            p,
            d,
            crate::words::mode_kind(m.kind),
            m.shaft,
            m.mesh_energy_share,
            m.bearing_energy_share,
            m.torsional_kinetic_share,
            m.damping_ratio,
            why
        );
    }
    s
}

/// Mode shapes per node as CSV: one row per (mode, node), columns per DOF kind.
pub fn mode_shapes_csv(g: &Gearbox, r: &ModalResult) -> String {
    let d = &g.assembly.dofs;
    let kinds = d.kinds();
    let unit = |k: &DofKind| match k {
        DofKind::V => "v_m",
        DofKind::W => "w_m",
        DofKind::PhiV => "phi_v_rad",
        DofKind::PhiW => "phi_w_rad",
        DofKind::Theta => "theta_rad",
    };
    let mut s = String::from("mode,frequency_hz,node,shaft,x_m");
    for k in kinds {
        s.push(',');
        s.push_str(unit(k));
    }
    s.push('\n');
    for m in &r.modes {
        for node in 0..d.nodes() {
            let at = g.system.locate(node);
            let _ = write!(
                s,
                "{},{:.6},{},{},{:.6}",
                m.order,
                m.frequency_hz,
                node + 1,
                g.system.shafts[at.shaft].name,
                g.system.axial_position_m(at)
            );
            for k in kinds {
                let _ = write!(s, ",{:.9e}", m.shape_full[d.full(node, *k).unwrap()]);
            }
            s.push('\n');
        }
    }
    s
}

/// STE curves as CSV.
pub fn ste_csv(curves: &[SteCurve]) -> String {
    let mut s = String::from("stage,position,input_angle_rad,stiffness_n_per_m,ste_m,force_n\n");
    for c in curves {
        for i in 0..c.position.len() {
            let _ = writeln!(
                s,
                "{},{:.6},{:.9e},{:.6e},{:.9e},{:.6}",
                c.stage,
                c.position[i],
                c.input_angle_rad[i],
                c.stiffness_n_per_m[i],
                c.ste_m[i],
                c.force_n[i]
            );
        }
    }
    s
}

/// STE summary table.
pub fn ste_table(curves: &[SteCurve]) -> String {
    let mut s = format!(
        "{:<8} {:>12} {:>16} {:>16} {:>16}\n",
        "stage", "samples", "mean STE (um)", "p-p STE (um)", "k range (N/m)"
    );
    for c in curves {
        let (lo, hi) = c
            .stiffness_n_per_m
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x)));
        let _ = writeln!(
            s,
            "{:<8} {:>12} {:>16.5} {:>16.5} {:>8.3e}-{:.3e}",
            c.stage,
            c.position.len(),
            c.mean_m * 1e6,
            c.peak_to_peak_m * 1e6,
            lo,
            hi
        );
    }
    s
}

/// A progress bar on stderr (hidden when `show` is false or stderr is not a terminal).
pub fn progress_bar(show: bool, what: &str) -> indicatif::ProgressBar {
    use std::io::IsTerminal;
    if !show || !std::io::stderr().is_terminal() {
        return indicatif::ProgressBar::hidden();
    }
    let bar = indicatif::ProgressBar::new(100);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{msg} [{bar:40}] {pos}% ({eta} left)")
            .expect("valid template")
            .progress_chars("=> "),
    );
    bar.set_message(what.to_string());
    bar
}

/// Which system a dynamic run simulates: boundary, drive, contact and mesh model (the first
/// lines of `simulate`, the `system` object of its JSON document).
#[derive(Debug, Clone, serde::Serialize)]
pub struct SystemStatement {
    /// Torsional boundary (`boundary.torsion`).
    pub boundary: String,
    /// Drive (`simulation.drive`).
    pub drive: String,
    /// Mesh names, in the train's order.
    pub meshes: Vec<String>,
    /// Tooth contact model per mesh (`mesh.NAME.contact`): "backlash", "single_flank"
    /// or "linear".
    pub contact: Vec<String>,
    /// Mesh stiffness model per mesh.
    pub mesh_models: Vec<String>,
    /// Shaft element (`shaft.formulation`).
    pub shaft_element: String,
    /// Degrees of freedom of the assembled model.
    pub dof: usize,
    /// Input speed (rpm).
    pub input_speed_rpm: f64,
    /// Output torque (N m).
    pub output_torque_n_m: f64,
    /// Internal time step (s).
    pub time_step_s: f64,
    /// The same in one sentence.
    pub summary: String,
}

/// The system statement of `g`.
pub fn system_statement(g: &Gearbox) -> SystemStatement {
    use crate::config::{ContactModel, Drive, MeshModel, TorsionBoundary};
    let c = &g.config;
    let boundary = match c.boundary.torsion {
        TorsionBoundary::OutputHeld => ("output_held", "output end held in torsion, input torque applied at the input (the paper's model)"),
        TorsionBoundary::InputHeld => ("input_held", "input end held at the prescribed speed (an ideal speed source, as a motor-driven rig), load torque at the output"),
        TorsionBoundary::BothHeld => ("both_held", "both ends held in torsion"),
        TorsionBoundary::Free => ("free", "no torsional support, input and load torques applied"),
        TorsionBoundary::Inertias => ("inertias", "motor and load inertias at the ends, input and load torques applied"),
    };
    let drive = match c.simulation.drive {
        Drive::Speed => (
            "speed",
            format!("speed drive at {} rpm", c.load.input_speed_rpm),
        ),
        Drive::Torque => ("torque", "torque drive (rotation integrated)".to_string()),
    };
    let contact_of = |st: &crate::config::StageConfig| match st.contact {
        ContactModel::Linear => {
            "linear (the spring also pulls; negative forces are reported as contact loss)"
                .to_string()
        }
        ContactModel::SingleFlank => "single_flank (the teeth separate, no back flank)".to_string(),
        ContactModel::Backlash => format!(
            "backlash {:.1} um (drive flank, free flight, back flank)",
            st.backlash_m * 1e6
        ),
    };
    let settings: Vec<&crate::config::StageConfig> =
        g.train.meshes.iter().map(|m| &m.settings).collect();
    let contact: Vec<String> = settings
        .iter()
        .map(|st| st.contact.name().to_string())
        .collect();
    let all_same = settings.windows(2).all(|w| w[0].contact == w[1].contact);
    let contact_text = if !all_same {
        format!(
            "tooth contact {}",
            g.train
                .meshes
                .iter()
                .map(|m| format!("{} {}", mesh_label(&m.name), contact_of(&m.settings)))
                .collect::<Vec<_>>()
                .join(", ")
        )
    } else if settings.first().map(|st| st.contact) == Some(ContactModel::Backlash) {
        format!(
            "tooth contact backlash {} um (drive flank, free flight, back flank)",
            settings
                .iter()
                .map(|st| format!("{:.1}", st.backlash_m * 1e6))
                .collect::<Vec<_>>()
                .join(" / ")
        )
    } else {
        format!(
            "tooth contact {}",
            settings
                .first()
                .map(|st| contact_of(st))
                .unwrap_or_default()
        )
    };
    let model = |m: MeshModel| {
        match m {
            MeshModel::Constant => "constant",
            MeshModel::Rectangular => "rectangular",
            MeshModel::Iso6336 => "iso6336",
            MeshModel::PotentialEnergy => "potential_energy",
            MeshModel::Table => "table",
            MeshModel::Ltca => "ltca",
        }
        .to_string()
    };
    let mesh_models: Vec<String> = settings.iter().map(|st| model(st.model)).collect();
    let summary = format!(
        "{}; {}; {}; mesh stiffness {}; {} shaft element, {} DOF; output torque {} N m",
        drive.1,
        boundary.1,
        contact_text,
        mesh_models.join(" / "),
        c.shaft.formulation.name(),
        g.assembly.n(),
        c.load.output_torque_n_m
    );
    SystemStatement {
        boundary: boundary.0.into(),
        drive: drive.0.into(),
        meshes: g.train.meshes.iter().map(|m| m.name.clone()).collect(),
        contact,
        mesh_models,
        shaft_element: c.shaft.formulation.name().to_string(),
        dof: g.assembly.n(),
        input_speed_rpm: c.load.input_speed_rpm,
        output_torque_n_m: c.load.output_torque_n_m,
        time_step_s: c.simulation.time_step_s,
        summary,
    }
}

/// The dynamic run as tables; the first line says which system it is.
pub fn simulation_table(g: &Gearbox, r: &crate::dynamics::RunResult) -> String {
    let mut s = format!("# system: {}\n", system_statement(g).summary);
    s.push_str(&header(g));
    let c = &g.config;
    let fm = g.mesh_frequencies_hz(c.load.input_speed_rpm);
    let _ = writeln!(
        s,
        "# {} drive, {} rpm, output torque {} N m; dt {} s, {} steps, {} factorisation(s); statistics over {:.3}-{:.3} s",
        match c.simulation.drive {
            crate::config::Drive::Speed => "speed",
            crate::config::Drive::Torque => "torque",
        },
        c.load.input_speed_rpm,
        c.load.output_torque_n_m,
        r.time_step_s,
        r.steps,
        r.factorisations,
        r.discard_s,
        r.duration_s
    );
    let ms = &g.train.meshes;
    let join = |f: &dyn Fn(usize) -> String| (0..ms.len()).map(f).collect::<Vec<_>>().join(" / ");
    let _ = writeln!(
        s,
        "# mesh frequencies {} Hz; mesh stiffness: {}; tooth contact: {} (normal backlash {} um)\n",
        join(&|i| format!("{:.2}", fm[i])),
        join(&|i| crate::words::choice(&ms[i].settings.model).to_string()),
        join(&|i| ms[i].settings.contact.name().to_string()),
        join(&|i| format!("{:.1}", ms[i].settings.backlash_m * 1e6)),
    );
    let _ = writeln!(
        s,
        "{:<8} {:>12} {:>12} {:>12} {:>12} {:>12} {:>8} {:>14} {:>14}",
        "stage",
        "max (N)",
        "min (N)",
        "mean (N)",
        "rms (N)",
        "static (N)",
        "DLF",
        "DTE p-p (um)",
        "contact loss"
    );
    for st in &r.stages {
        let m = &st.mesh_force_n;
        let _ = writeln!(
            s,
            "{:<8} {:>12.2} {:>12.2} {:>12.2} {:>12.2} {:>12.2} {:>8.3} {:>14.4} {:>14}",
            st.name,
            m.max,
            m.min,
            m.mean,
            m.rms,
            st.static_force_n,
            st.dynamic_load_factor,
            (st.transmission_error_m.max - st.transmission_error_m.min) * 1e6,
            if st.contact_loss.occurred {
                format!(
                    "{:.2}% from {:.4} s",
                    100.0 * st.contact_loss.fraction,
                    st.contact_loss.first_time_s.unwrap_or(0.0)
                )
            } else {
                "none".into()
            }
        );
    }
    let _ = writeln!(
        s,
        "\n{:<8} {:<13} {:>10} {:>10} {:>10} {:>12} {:>13} {:>13} {:>18} {:>20}",
        "contact",
        "model",
        "drive (%)",
        "free (%)",
        "back (%)",
        "separations",
        "drive impacts",
        "back impacts",
        "max impact (m/s)",
        "first separation (s)"
    );
    for st in &r.stages {
        let c = &st.contact;
        let total = (c.drive_flank_s + c.free_s + c.back_flank_s).max(f64::MIN_POSITIVE);
        let pct = |x: f64| 100.0 * x / total;
        let _ = writeln!(
            s,
            "{:<8} {:<13} {:>10.2} {:>10.2} {:>10.2} {:>12} {:>13} {:>13} {:>18.4} {:>20}",
            st.name,
            c.model,
            pct(c.drive_flank_s),
            pct(c.free_s),
            pct(c.back_flank_s),
            c.separations,
            c.drive_impacts,
            c.back_impacts,
            c.max_impact_speed_m_s,
            c.first_separation_s
                .map(|t| format!("{t:.5}"))
                .unwrap_or_else(|| "none".into())
        );
    }
    let _ = writeln!(
        s,
        "\n{:<16} {:>5} {:>13} {:>13} {:>13} {:>13} {:>15}",
        "bearing",
        "node",
        "mean F_v (N)",
        "mean F_w (N)",
        "radial max (N)",
        "radial rms (N)",
        "accel rms (m/s2)"
    );
    for b in &r.bearings {
        let _ = writeln!(
            s,
            "{:<16} {:>5} {:>13.2} {:>13.2} {:>13.2} {:>13.2} {:>15.4}",
            b.name,
            b.node,
            b.force_n[0].mean,
            b.force_n[1].mean,
            b.radial_force_n.max,
            b.radial_force_n.rms,
            b.acceleration_m_s2[0].rms.hypot(b.acceleration_m_s2[1].rms)
        );
    }
    s
}

/// Plots of a run at the configured input speed (SVG and PNG): mesh force histories with
/// the static force, and their spectra (linear and in dB) with the largest lines named.
pub fn simulation_plots(g: &Gearbox, r: &crate::dynamics::RunResult, dir: &Path) -> Result<()> {
    let rpm = g.config.load.input_speed_rpm;
    simulation_plots_over(g, r, dir, [rpm, rpm])
}

/// The plots of [`simulation_plots`] for a run whose prescribed input speed spans
/// `rpm_range` (rpm): a run whose speed varies names no spectral lines of one speed and
/// says its speed range in the titles.
pub fn simulation_plots_over(
    g: &Gearbox,
    r: &crate::dynamics::RunResult,
    dir: &Path,
    rpm_range: [f64; 2],
) -> Result<()> {
    use crate::plot::{Chart, Legend};
    use crate::solve::spectrum;
    let h = &r.histories;
    let [lo, hi] = rpm_range;
    let varies = hi - lo > 1e-6 * hi.abs().max(1.0);
    let rpm = hi;
    let speed = if varies {
        format!("input speed varies {lo:.0}-{hi:.0} rpm")
    } else {
        format!("{rpm:.1} rpm")
    };
    let fm = g.mesh_frequencies_hz(if varies { hi } else { rpm });
    // the slowest mesh sets the time window
    let slow = (0..fm.len())
        .min_by(|&a, &b| fm[a].total_cmp(&fm[b]))
        .unwrap_or(0);
    let slow_label = g
        .train
        .meshes
        .get(slow)
        .map_or(String::new(), |m| mesh_label(&m.name));
    let f_fast = fm.iter().copied().fold(0.0, f64::max);
    let window = |t: &[f64], x: &[f64]| -> Vec<(f64, f64)> {
        // the last 5 periods of the slowest mesh
        let t_end = *t.last().unwrap_or(&0.0);
        let t0 = t_end - 5.0 / fm.get(slow).copied().unwrap_or(0.0).max(1e-9);
        t.iter()
            .zip(x)
            .filter(|(tt, _)| **tt >= t0)
            .map(|(a, b)| (*a, *b))
            .collect()
    };
    for (i, mesh) in g.train.meshes.iter().enumerate() {
        let (name, label) = (&mesh.name, mesh_label(&mesh.name));
        let mut c = Chart::new(
            &format!("{label} dynamic mesh force, {speed}, last five {slow_label} mesh periods"),
            "time (s)",
            "mesh force (N)",
        )
        .with("dynamic mesh force", window(&h.time_s, &h.mesh_force_n[i]))
        .with_reference(
            &format!("static force {:.1} N", r.stages[i].static_force_n),
            r.stages[i].static_force_n,
        );
        c.legend = Legend::LowerRight;
        c.write(&dir.join(format!("{name}_mesh_force.svg")))?;
        let sp = spectrum::amplitude_spectrum(&h.mesh_force_n[i], h.dt());
        let fmax = 12.5 * f_fast;
        let keep = sp.frequency_hz.iter().take_while(|f| **f <= fmax).count();
        let sp = spectrum::Spectrum {
            frequency_hz: sp.frequency_hz[..keep].to_vec(),
            amplitude: sp.amplitude[..keep].to_vec(),
            resolution_hz: sp.resolution_hz,
        };
        let lines = crate::studies::spectra::named_lines(g, rpm, fmax);
        let peaks = spectrum::peaks(&sp, &lines, 10, 1.5 * sp.resolution_hz);
        let chart = Chart::new(
            &if varies {
                format!("{label} mesh force spectrum, {speed}: frequency spectrum, no lines named")
            } else {
                format!("{label} mesh force spectrum, {speed}")
            },
            "frequency (Hz)",
            "amplitude (N)",
        )
        .with(
            "amplitude",
            sp.frequency_hz
                .iter()
                .copied()
                .zip(sp.amplitude.iter().copied())
                .collect(),
        );
        let mut chart = chart;
        if !varies {
            chart.markers = crate::studies::spectra::peak_markers(&peaks);
        }
        chart.legend = Legend::MiddleRight;
        chart.write(&dir.join(format!("{name}_mesh_force_spectrum.svg")))?;
        let mut db = chart.in_db(1.0, "N", 80.0);
        db.title = format!("{label} mesh force spectrum in dB, {speed}");
        db.write(&dir.join(format!("{name}_mesh_force_spectrum_db.svg")))?;
    }
    Ok(())
}

/// The static solution's torsional reactions (N m) and its force balance (N), as the static
/// tables of the paper layout and of a system file end.
pub(crate) fn torsion_reactions_and_balance(
    s: &mut String,
    r: &crate::solve::statics::StaticResult,
) {
    for t in &r.torsion_reactions {
        let _ = writeln!(
            s,
            "torsional reaction at node {}: {:.4} N m",
            t.node, t.torque_n_m
        );
    }
    let _ = writeln!(
        s,
        "\nforce balance (bearing reactions + mesh forces, worst shaft): {:.3e} N ({:.3e} of the largest mesh force)",
        r.equilibrium_residual_n, r.equilibrium_residual_relative
    );
}
