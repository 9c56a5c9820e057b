//! The schematic of a gear train: what it is drawn from ([`Schematic`], built from a
//! configuration: the one build path of every train), and the drawing, two views side by side
//! in one SVG (and the PNG rasterised from it):
//!
//! ```text
//! side_view.rs  the shafts in power-flow order, each to scale along its axis with its
//!               sections (a hollow one with its bore), the gears as pitch diameter x face
//!               width, the bearings, the couplings, the finite-element nodes as ticks, each
//!               mesh's gears joined
//! end_view.rs   the housing plane (y, z) seen from +x: each shaft's axis, the pitch circles,
//!               each mesh's line of action in the model's direction, the rotation senses
//! ```
//!
//! Every item is labelled with its name from the file; labels are placed where they overlap
//! no other label.

mod end_view;
pub mod side_view;

use crate::config::Config;
use crate::error::{Error, Result};
use crate::model::NodeRef;
use crate::plot::canvas::{compose, Align, Canvas, Placed, Rect, Spot};
use std::path::{Path, PathBuf};

/// A section run of a shaft: consecutive elements of one section.
#[derive(Debug, Clone, PartialEq)]
pub struct SectionRun {
    /// Start, from the shaft's first end (m).
    pub from_m: f64,
    /// End (m).
    pub to_m: f64,
    /// Outer radius (m).
    pub outer_radius_m: f64,
    /// Bore radius (m), 0 for a solid section.
    pub inner_radius_m: f64,
}

/// A shaft as drawn.
#[derive(Debug, Clone, PartialEq)]
pub struct ShaftPart {
    /// Name from the file.
    pub name: String,
    /// Axis position in the housing plane (y, z) (m).
    pub axis_m: [f64; 2],
    /// Rotation sense about +x relative to the driven shaft (+1 or -1).
    pub sense: f64,
    /// Length (m).
    pub length_m: f64,
    /// Axial positions of the finite-element nodes (m).
    pub nodes_m: Vec<f64>,
    /// The sections, first end to last.
    pub sections: Vec<SectionRun>,
}

impl ShaftPart {
    /// Outer radius at axial position `x_m` (m): the larger of the sections meeting there.
    pub fn radius_at(&self, x_m: f64) -> f64 {
        self.sections
            .iter()
            .filter(|s| s.from_m - 1e-12 <= x_m && x_m <= s.to_m + 1e-12)
            .map(|s| s.outer_radius_m)
            .fold(0.0, f64::max)
    }
    /// Largest outer radius (m).
    pub fn max_radius(&self) -> f64 {
        self.sections
            .iter()
            .map(|s| s.outer_radius_m)
            .fold(0.0, f64::max)
    }
}

/// A gear as drawn.
#[derive(Debug, Clone, PartialEq)]
pub struct GearPart {
    /// Name from the file.
    pub name: String,
    /// Index of its shaft.
    pub shaft: usize,
    /// Axial position of its node (m).
    pub position_m: f64,
    /// Teeth (-).
    pub teeth: u32,
    /// Reference pitch radius m z / 2 (m).
    pub pitch_radius_m: f64,
    /// Base radius (m).
    pub base_radius_m: f64,
    /// Face width (m).
    pub face_width_m: f64,
}

/// A mesh as drawn.
#[derive(Debug, Clone, PartialEq)]
pub struct MeshPart {
    /// Name from the file.
    pub name: String,
    /// Index of the driving gear.
    pub pinion: usize,
    /// Index of the driven gear.
    pub gear: usize,
    /// The model's direction angle a of the line of action (rad): unit vector (sin a, cos a)
    /// on (y, z).
    pub direction_rad: f64,
    /// Working pressure angle alpha_w (rad).
    pub working_pressure_angle_rad: f64,
}

/// A bearing as drawn.
#[derive(Debug, Clone, PartialEq)]
pub struct BearingPart {
    /// Name from the file.
    pub name: String,
    /// Index of its shaft.
    pub shaft: usize,
    /// Axial position of its node (m).
    pub position_m: f64,
}

/// A coupling as drawn.
#[derive(Debug, Clone, PartialEq)]
pub struct CouplingPart {
    /// Name from the file.
    pub name: String,
    /// First end: shaft index and axial position (m).
    pub a: (usize, f64),
    /// Second end: shaft index and axial position (m).
    pub b: (usize, f64),
}

/// Everything the drawing shows, from the built system.
#[derive(Debug, Clone, PartialEq)]
pub struct Schematic {
    /// The shafts, in the system's order.
    pub shafts: Vec<ShaftPart>,
    /// The gears.
    pub gears: Vec<GearPart>,
    /// The meshes.
    pub meshes: Vec<MeshPart>,
    /// The bearings.
    pub bearings: Vec<BearingPart>,
    /// The couplings.
    pub couplings: Vec<CouplingPart>,
    /// The driven end: shaft index and axial position (m).
    pub driven_end: (usize, f64),
    /// The loaded end: shaft index and axial position (m).
    pub loaded_end: (usize, f64),
    /// Text written at the driven end.
    pub driven_note: String,
    /// Text written at the loaded end.
    pub loaded_note: String,
}

impl Schematic {
    /// The schematic of the train `config` describes (a system file's items or the paper
    /// layout), after the configuration's validation and the items' build (their errors).
    pub fn of_config(config: &Config) -> Result<Schematic> {
        config.validate()?;
        let items = config.items();
        let built = items.build(config, None)?;
        let sys = &built.system;
        let at = |r: NodeRef| (r.shaft, sys.axial_position_m(r));
        let shafts = sys
            .shafts
            .iter()
            .enumerate()
            .map(|(i, s)| {
                let nodes_m: Vec<f64> = (0..=s.elements).map(|n| s.node_position_m(n)).collect();
                let mut sections: Vec<SectionRun> = Vec::new();
                for (e, sec) in s.sections.iter().enumerate() {
                    let (from_m, to_m) = (nodes_m[e], nodes_m[e + 1]);
                    match sections.last_mut() {
                        Some(last)
                            if last.outer_radius_m == sec.radius_m
                                && last.inner_radius_m == sec.inner_radius_m =>
                        {
                            last.to_m = to_m
                        }
                        _ => sections.push(SectionRun {
                            from_m,
                            to_m,
                            outer_radius_m: sec.radius_m,
                            inner_radius_m: sec.inner_radius_m,
                        }),
                    }
                }
                ShaftPart {
                    name: s.name.clone(),
                    axis_m: built.positions_m[i],
                    sense: built.shaft_sense[i],
                    length_m: s.length_m,
                    nodes_m,
                    sections,
                }
            })
            .collect();
        let gears = sys
            .gears
            .iter()
            .zip(&items.gears)
            .map(|(g, item)| GearPart {
                name: g.name.clone(),
                shaft: g.at.shaft,
                position_m: sys.axial_position_m(g.at),
                teeth: item.teeth,
                pitch_radius_m: item.module_m * f64::from(item.teeth) / 2.0,
                base_radius_m: g.base_radius_m,
                face_width_m: item.face_width_m,
            })
            .collect();
        let meshes = sys
            .meshes
            .iter()
            .zip(&built.geometry)
            .map(|(m, geo)| MeshPart {
                name: m.name.clone(),
                pinion: m.pinion,
                gear: m.gear,
                direction_rad: m.direction_rad,
                working_pressure_angle_rad: geo.working_pressure_angle(),
            })
            .collect();
        let bearings = sys
            .bearings
            .iter()
            .map(|b| BearingPart {
                name: b.name.clone(),
                shaft: b.at.shaft,
                position_m: sys.axial_position_m(b.at),
            })
            .collect();
        let couplings = sys
            .couplings
            .iter()
            .map(|c| CouplingPart {
                name: c.name.clone(),
                a: at(c.a),
                b: at(c.b),
            })
            .collect();
        Ok(Schematic {
            shafts,
            gears,
            meshes,
            bearings,
            couplings,
            driven_end: at(built.input_end),
            loaded_end: at(built.output_end),
            driven_note: "driven end".into(),
            loaded_note: "loaded end".into(),
        })
    }

    /// The same drawing with other texts at the driven and the loaded end (the FMU names its
    /// inputs there).
    pub fn with_end_notes(mut self, driven: &str, loaded: &str) -> Schematic {
        self.driven_note = driven.into();
        self.loaded_note = loaded.into();
        self
    }

    /// Every item name, shafts, gears, meshes, bearings and couplings in turn.
    pub fn names(&self) -> Vec<&str> {
        let s = self.shafts.iter().map(|x| x.name.as_str());
        let g = self.gears.iter().map(|x| x.name.as_str());
        let m = self.meshes.iter().map(|x| x.name.as_str());
        let b = self.bearings.iter().map(|x| x.name.as_str());
        let c = self.couplings.iter().map(|x| x.name.as_str());
        s.chain(g).chain(m).chain(b).chain(c).collect()
    }

    /// The drawing as an `<svg>` document (no XML declaration, so that it can also stand
    /// inline in an XHTML page), and every text's box in its px.
    pub fn drawing(&self) -> (String, Vec<Placed>) {
        let side = side_view::draw(self);
        let end = end_view::draw(self);
        let (svg, placed) = compose(
            &[&side, &end],
            60.0,
            16.0,
            &format!(
                "Schematic of the gear train: {} shafts, {} gears, {} meshes, {} bearings, {} couplings",
                self.shafts.len(),
                self.gears.len(),
                self.meshes.len(),
                self.bearings.len(),
                self.couplings.len()
            ),
        );
        (svg, placed.into_iter().flatten().collect())
    }

    /// The drawing as an `<svg>` document.
    pub fn svg(&self) -> String {
        self.drawing().0
    }

    /// Writes `dir/<stem>.svg` and `dir/<stem>.png` (the SVG rasterised), each atomically,
    /// both made before either is written, the SVG removed again when the PNG cannot be
    /// written. Returns the two paths.
    pub fn write(&self, dir: &Path, stem: &str) -> Result<[PathBuf; 2]> {
        let svg = self.svg();
        let svg_path = dir.join(format!("{stem}.svg"));
        let png_path = dir.join(format!("{stem}.png"));
        let png = crate::plot::svg_to_png(&svg).map_err(|m| Error::Io {
            path: png_path.display().to_string(),
            message: m,
        })?;
        crate::files::write_atomic(&svg_path, &svg)?;
        if let Err(e) = crate::files::write_atomic_bytes(&png_path, &png) {
            // both or neither
            let _ = std::fs::remove_file(&svg_path);
            return Err(e);
        }
        Ok([svg_path, png_path])
    }
}

/// The shafts in power-flow order: from the driven shaft along the meshes and couplings in
/// the file's order (breadth first), then any shaft not reached.
pub(crate) fn power_flow_order(s: &Schematic) -> Vec<usize> {
    let n = s.shafts.len();
    let mut order = vec![s.driven_end.0];
    let mut seen = vec![false; n];
    seen[s.driven_end.0] = true;
    let links = links(s);
    let mut k = 0;
    while k < order.len() {
        let a = order[k];
        for &(p, q, _, _) in &links {
            for (from, to) in [(p, q), (q, p)] {
                if from == a && !seen[to] {
                    seen[to] = true;
                    order.push(to);
                }
            }
        }
        k += 1;
    }
    order.extend((0..n).filter(|&i| !seen[i]));
    order
}

/// Each mesh and coupling as (shaft a, shaft b, axial position on a (m), on b (m)).
fn links(s: &Schematic) -> Vec<(usize, usize, f64, f64)> {
    let mut l: Vec<(usize, usize, f64, f64)> = s
        .meshes
        .iter()
        .map(|m| {
            let (p, g) = (&s.gears[m.pinion], &s.gears[m.gear]);
            (p.shaft, g.shaft, p.position_m, g.position_m)
        })
        .collect();
    l.extend(s.couplings.iter().map(|c| (c.a.0, c.b.0, c.a.1, c.b.1)));
    l
}

/// The axial offset of each shaft (m) that puts the gears of each mesh and the two ends of
/// each coupling in one transverse plane (breadth first from the driven shaft; a loop that
/// disagrees keeps the first offset), the smallest offset 0.
pub(crate) fn axial_offsets(s: &Schematic) -> Vec<f64> {
    let n = s.shafts.len();
    let mut x: Vec<Option<f64>> = vec![None; n];
    x[s.driven_end.0] = Some(0.0);
    let links = links(s);
    for _ in 0..=n {
        for &(a, b, pa, pb) in &links {
            match (x[a], x[b]) {
                (Some(xa), None) => x[b] = Some(xa + pa - pb),
                (None, Some(xb)) => x[a] = Some(xb + pb - pa),
                _ => {}
            }
        }
    }
    let x: Vec<f64> = x.into_iter().map(|v| v.unwrap_or(0.0)).collect();
    let min = x.iter().copied().fold(f64::INFINITY, f64::min);
    x.iter().map(|v| v - min).collect()
}

/// A length in mm for labels: whole mm from 10 mm up, else one decimal.
pub(crate) fn mm(v_m: f64) -> String {
    let v = v_m * 1e3;
    if (v - v.round()).abs() < 1e-6 {
        format!("{v:.0}")
    } else {
        format!("{v:.1}")
    }
}

/// A label's spot: its left, middle or right end at `x`, its middle at `y_mid` (px).
pub(crate) fn spot(x: f64, y_mid: f64, align: Align) -> Spot {
    Spot { x, y_mid, align }
}

/// A view's title at `top` (px) and below it a scale bar of a round length (at most 120 px at
/// `scale` px/m), as both views draw them.
pub(crate) fn title_and_scale_bar(c: &mut Canvas, title: &str, top: f64, scale: f64) {
    c.text(title, 13.0, "#111", spot(0.0, top, Align::Start));
    let bar_m = bar_length_m(120.0 / scale);
    let bar_y = top + 22.0;
    c.solid(
        &format!(
            "<path d=\"M0,{:.1} v6 h{:.1} v-6\" fill=\"none\" stroke=\"#111\" stroke-width=\"1.2\"/>",
            bar_y - 3.0,
            bar_m * scale
        ),
        Rect::new(0.0, bar_y - 3.0, bar_m * scale, bar_y + 3.0),
    );
    c.text(
        &format!("{} mm", mm(bar_m)),
        11.0,
        "#111",
        spot(bar_m * scale + 6.0, bar_y, Align::Start),
    );
}

/// A scale bar's length (m): the largest of 1, 2, 5 x 10^k no longer than `max_m`.
pub(crate) fn bar_length_m(max_m: f64) -> f64 {
    let k = max_m.log10().floor();
    let base = 10f64.powf(k);
    [5.0, 2.0, 1.0]
        .into_iter()
        .map(|f| f * base)
        .find(|&l| l <= max_m)
        .unwrap_or(base)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scale_bars_are_round() {
        assert_eq!(bar_length_m(0.07), 0.05);
        assert!((bar_length_m(0.035) - 0.02).abs() < 1e-15);
        assert!((bar_length_m(0.012) - 0.01).abs() < 1e-15);
        assert_eq!(mm(0.046), "46");
        assert_eq!(mm(0.0125), "12.5");
    }

    #[test]
    fn the_paper_train_in_power_flow_order_with_its_meshes_in_one_plane() {
        let s = Schematic::of_config(&Config::default()).unwrap();
        assert_eq!(power_flow_order(&s), vec![0, 1, 2]);
        let x = axial_offsets(&s);
        for m in &s.meshes {
            let (p, g) = (&s.gears[m.pinion], &s.gears[m.gear]);
            assert!((x[p.shaft] + p.position_m - x[g.shaft] - g.position_m).abs() < 1e-12);
        }
        assert!(x.iter().any(|&v| v == 0.0));
        assert_eq!(s.names().len(), 3 + 4 + 2 + 6);
    }
}
