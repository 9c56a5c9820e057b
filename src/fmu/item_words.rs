//! The documentation page's words for a system file's items ([`items_section`]): every shaft,
//! gear, mesh, bearing and coupling by its name, with its values from the file (derived ones
//! from the table's start values), its parameter count and its variables' names.

use super::description::doc_real;
use super::system::FmuSystem;
use super::table::Table;
use crate::fmi::{Causality, Start};

/// A value as the page writes it: the shortest form, in powers of ten beyond 1e5 (`5e8`).
fn num(x: f64) -> String {
    if x != 0.0 && x.abs() >= 1e5 {
        format!("{x:e}")
    } else {
        doc_real(x)
    }
}

fn esc(s: &str) -> String {
    quick_xml::escape::escape(s).into_owned()
}

/// The parameters of `t` whose names start with one of `prefixes`.
fn parameters_under(t: &Table, prefixes: &[String]) -> usize {
    t.vars
        .iter()
        .filter(|v| v.spec.causality == Causality::Parameter)
        .filter(|v| prefixes.iter().any(|p| v.spec.name.starts_with(p.as_str())))
        .count()
}

/// "1 parameter" / "n parameters".
fn parameters(n: usize) -> String {
    if n == 1 {
        "1 parameter".to_string()
    } else {
        format!("{n} parameters")
    }
}

/// The start value of Real variable `name`, if the table has it.
fn start(t: &Table, name: &str) -> Option<f64> {
    match t.by_name(name)?.spec.start {
        Some(Start::Real(x)) => Some(x),
        _ => None,
    }
}

/// "n things" with the plural for n != 1.
fn count(n: usize, one: &str, many: &str) -> String {
    format!("{n} {}", if n == 1 { one } else { many })
}

/// The section "The system" of a system file's page: the counts, the ends, then one list per
/// kind of item.
pub(super) fn items_section(sys: &FmuSystem) -> String {
    let c = &sys.config;
    let t = &sys.table;
    let mut s = String::new();
    s.push_str("<h2>The system</h2>\n");
    let mut kinds = vec![
        count(c.shafts.len(), "shaft", "shafts"),
        count(c.gears.len(), "gear", "gears"),
        count(c.meshes.len(), "mesh", "meshes"),
        count(c.bearings.len(), "bearing", "bearings"),
    ];
    if !c.couplings.is_empty() {
        kinds.push(count(c.couplings.len(), "coupling", "couplings"));
    }
    let drive = c.drive.clone().unwrap_or_default();
    let input = drive
        .input_shaft
        .clone()
        .or_else(|| c.shafts.first().map(|s| s.name.clone()))
        .unwrap_or_default();
    let output = drive
        .output_shaft
        .clone()
        .or_else(|| c.shafts.last().map(|s| s.name.clone()))
        .unwrap_or_default();
    let end = |e: crate::config::items::End| match e {
        crate::config::items::End::First => "first",
        crate::config::items::End::Last => "last",
    };
    s.push_str(&format!(
        "<p>A parallel-axis spur gear train of {}, overall ratio {:.4}, each item named as in the system \
         file; its variables carry the item's name (shaft.NAME.*, gear.NAME.*, MESH.*, bearing.NAME.*, \
         coupling.NAME.*). The inputs act at the {} end of the {} shaft (input.speed, input.torque) and the \
         {} end of the {} shaft (output.loadTorque). Axial positions are measured from each shaft's first \
         end.</p>\n",
        kinds.join(", "),
        sys.overall_ratio,
        end(drive.input_end),
        esc(&input),
        end(drive.output_end),
        esc(&output),
    ));

    s.push_str("<h3>Shafts</h3>\n<ul>\n");
    for sh in &c.shafts {
        let n = format!("shaft.{}", sh.name);
        let sections: Vec<String> = sh
            .sections
            .iter()
            .map(|x| {
                let bore = if x.inner_diameter_m > 0.0 {
                    format!(", bore {} m", doc_real(x.inner_diameter_m))
                } else {
                    String::new()
                };
                format!(
                    "{} m long, {} m diameter{bore}",
                    doc_real(x.length_m),
                    doc_real(x.outer_diameter_m)
                )
            })
            .collect();
        let length: f64 = sh.sections.iter().map(|x| x.length_m).sum();
        let rule = if sh.elements > 0 {
            format!("{} equal elements", sh.elements)
        } else {
            format!(
                "elements no longer than {} m",
                doc_real(sh.max_element_length_m)
            )
        };
        s.push_str(&format!(
            "<li><b>{}</b>: {} m, {} ({}); {rule}; {} ({n}.*), outputs {n}.speed and {n}.angle</li>\n",
            esc(&sh.name),
            doc_real(length),
            count(sh.sections.len(), "section", "sections"),
            esc(&sections.join("; ")),
            parameters(parameters_under(t, &[format!("{n}.")])),
        ));
    }
    s.push_str("</ul>\n<h3>Gears</h3>\n<ul>\n");
    for g in &c.gears {
        let n = format!("gear.{}", g.name);
        let mass = start(t, &format!("{n}.mass")).unwrap_or(0.0);
        let given = if g.mass_kg.is_some() {
            "given"
        } else {
            "from its disc"
        };
        s.push_str(&format!(
            "<li><b>{}</b> on the {} shaft at {} m: {} teeth, module {} m, pressure angle {} deg, face width \
             {} m, mass {} kg ({given}); {} ({n}.*)</li>\n",
            esc(&g.name),
            esc(&g.shaft),
            doc_real(g.position_m),
            g.teeth,
            doc_real(g.module_m),
            doc_real(g.pressure_angle_deg),
            doc_real(g.face_width_m),
            doc_real(super::table::six_digits(mass)),
            parameters(parameters_under(t, &[format!("{n}.")])),
        ));
    }
    s.push_str("</ul>\n<h3>Meshes</h3>\n<ul>\n");
    for m in &c.meshes {
        let teeth = |name: &str| {
            c.gears
                .iter()
                .find(|g| g.name == name)
                .map_or(0, |g| g.teeth)
        };
        let (zp, zg) = (teeth(&m.pinion), teeth(&m.gear));
        let n = &m.name;
        s.push_str(&format!(
            "<li><b>{}</b>: {} ({zp} teeth) drives {} ({zg} teeth), ratio {:.4}; {} ({n}.mesh.*, {n}.te.*), \
             outputs {n}.meshForce, {n}.meshForceStepMax, {n}.meshForceStepMean, {n}.transmissionError, \
             {n}.meshStiffness, {n}.contactState, {n}.impacts, {n}.separationFraction</li>\n",
            esc(n),
            esc(&m.pinion),
            esc(&m.gear),
            f64::from(zg) / f64::from(zp.max(1)),
            parameters(parameters_under(
                t,
                &[format!("{n}.mesh."), format!("{n}.te.")]
            )),
        ));
    }
    s.push_str("</ul>\n<h3>Bearings</h3>\n<ul>\n");
    for b in &c.bearings {
        let n = format!("bearing.{}", b.name);
        let stiffness = match (b.stiffness_n_per_m, b.k_yy_n_per_m, b.k_zz_n_per_m) {
            (Some(k), _, _) => format!("radial stiffness {} N/m", num(k)),
            (None, Some(y), Some(z)) => {
                format!("stiffness {} N/m in y, {} N/m in z", num(y), num(z))
            }
            _ => String::new(),
        };
        let pass = match &b.ball_pass {
            Some(p) => format!(", ball-pass variation of {} balls", p.balls),
            None => ", constant stiffness".to_string(),
        };
        s.push_str(&format!(
            "<li><b>{}</b> on the {} shaft at {} m: {stiffness}{pass}; {} ({n}.*), outputs {n}.force.y, \
             {n}.force.z, {n}.acceleration.y, {n}.acceleration.z</li>\n",
            esc(&b.name),
            esc(&b.shaft),
            doc_real(b.position_m),
            parameters(parameters_under(t, &[format!("{n}.")])),
        ));
    }
    s.push_str("</ul>\n");
    if !c.couplings.is_empty() {
        s.push_str("<h3>Couplings</h3>\n<ul>\n");
        for k in &c.couplings {
            let n = format!("coupling.{}", k.name);
            s.push_str(&format!(
                "<li><b>{}</b> between the {} and the {} shaft: torsional stiffness {} N.m/rad, lateral \
                 stiffness {} N/m; {} ({n}.*)</li>\n",
                esc(&k.name),
                esc(&k.shaft_a),
                esc(&k.shaft_b),
                num(k.torsional_stiffness_n_m_per_rad),
                num(k.lateral_stiffness_n_per_m),
                parameters(parameters_under(t, &[format!("{n}.")])),
            ));
        }
        s.push_str("</ul>\n");
    }
    s
}
