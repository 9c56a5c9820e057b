//! Mode-shape plots: v, w and theta along each shaft for the first modes, one figure per mode
//! (`gearbox modes --plot DIR`).

use crate::error::Result;
use crate::gearbox::Gearbox;
use crate::model::dof::DofKind;
use crate::plot::{Chart, Legend, Marker, Panels};
use crate::solve::modal::{ModalResult, Mode};
use std::path::{Path, PathBuf};

/// The shape of `mode` along the shafts: per shaft (name, points (x in m, [v, w, theta]))
/// with v and w divided by the largest |v|, |w| of the mode and theta by the largest |theta|.
pub fn normalised_shape(g: &Gearbox, mode: &Mode) -> Vec<(String, Vec<(f64, [f64; 3])>)> {
    let d = &g.assembly.dofs;
    let at = |node: usize, k: DofKind| d.full(node, k).map_or(0.0, |i| mode.shape_full[i]);
    let (mut t_max, mut r_max) = (0.0f64, 0.0f64);
    for node in 0..d.nodes() {
        t_max = t_max
            .max(at(node, DofKind::V).abs())
            .max(at(node, DofKind::W).abs());
        r_max = r_max.max(at(node, DofKind::Theta).abs());
    }
    let scale = |x: f64, m: f64| if m > 0.0 { x / m } else { 0.0 };
    let mut out: Vec<(String, Vec<(f64, [f64; 3])>)> = g
        .system
        .shafts
        .iter()
        .map(|s| (s.name.clone(), Vec::new()))
        .collect();
    for node in 0..d.nodes() {
        let loc = g.system.locate(node);
        out[loc.shaft].1.push((
            g.system.axial_position_m(loc),
            [
                scale(at(node, DofKind::V), t_max),
                scale(at(node, DofKind::W), t_max),
                scale(at(node, DofKind::Theta), r_max),
            ],
        ));
    }
    out
}

/// "pinion1" -> "pinion 1".
fn spaced(name: &str) -> String {
    match name.find(|c: char| c.is_ascii_digit()) {
        Some(i) if i > 0 && !name[..i].ends_with(' ') => format!("{} {}", &name[..i], &name[i..]),
        _ => name.to_string(),
    }
}

/// Writes `mode_shape_<order>.svg` / `.png` into `dir` for each mode of `r`; returns the SVG
/// paths.
pub fn write(g: &Gearbox, r: &ModalResult, dir: &Path) -> Result<Vec<PathBuf>> {
    let mut files = Vec::new();
    let labels = [
        "v / largest |v|, |w| (-)",
        "w / largest |v|, |w| (-)",
        "theta / largest |theta| (-)",
    ];
    let names = ["transverse v", "transverse w", "torsion theta"];
    for m in &r.modes {
        let shape = normalised_shape(g, m);
        let charts = (0..3)
            .map(|c| {
                let mut ch = Chart::new(names[c], "axial position along the shaft (m)", labels[c]);
                for (shaft, pts) in &shape {
                    ch = ch.with(
                        &format!("{shaft} shaft"),
                        pts.iter().map(|p| (p.0, p.1[c])).collect(),
                    );
                }
                ch.y_range = Some((-1.15, 1.3));
                ch.legend = Legend::LowerRight;
                ch.markers = g
                    .system
                    .gears
                    .iter()
                    .map(|gear| Marker {
                        label: format!(
                            "{} ({})",
                            spaced(&gear.name),
                            g.system.shafts[gear.at.shaft].name
                        ),
                        x: g.system.axial_position_m(gear.at),
                    })
                    .collect();
                ch
            })
            .collect::<Vec<Chart>>();
        let mut charts = charts;
        charts[0].title = format!(
            "transverse v (strain energy: mesh {:.0}%, bearings {:.0}%; kinetic energy in torsion {:.0}%)",
            100.0 * m.mesh_energy_share,
            100.0 * m.bearing_energy_share,
            100.0 * m.torsional_kinetic_share
        );
        let title = format!(
            "mode {}: {:.1} Hz, {}, mostly the {} shaft",
            m.order,
            m.frequency_hz,
            crate::words::mode_kind(m.kind),
            m.shaft
        );
        let p = dir.join(format!("mode_shape_{:02}.svg", m.order));
        Panels::new(&title, charts, 1000, 300).write(&p)?;
        files.push(p);
    }
    Ok(files)
}
