//! Generated documents, all from the one variable table [`super::table::VARS`]:
//! `modelDescription.xml` (FMI 2.0.5 section 2.2), `documentation/index.html` and the README's
//! variable table.

use std::io;

use quick_xml::events::{BytesDecl, Event};
use quick_xml::{Reader, Writer};

use super::table::VARS;
use super::{GUID, MODEL_IDENTIFIER};
use crate::fmi::{xml, Start, LOG_CATEGORIES};

/// The default experiment: the paper's operating point window.
pub const DEFAULT_START_S: f64 = 0.0;
/// s.
pub const DEFAULT_STOP_S: f64 = 1.2;
/// Communication step, s.
pub const DEFAULT_STEP_S: f64 = 1e-3;

/// rad/s -> rpm.
pub const RPM_PER_RAD_S: f64 = 9.549296585513721;

/// One `<Unit>`: name, SI base exponents (kg, m, s, rad), factor.
pub struct UnitDef {
    pub name: &'static str,
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub rad: i32,
    pub factor: f64,
}

const fn u(name: &'static str, kg: i32, m: i32, s: i32, rad: i32, factor: f64) -> UnitDef {
    UnitDef {
        name,
        kg,
        m,
        s,
        rad,
        factor,
    }
}

/// Every unit the table may use.
pub const UNITS: [UnitDef; 18] = [
    u("rad/s", 0, 0, -1, 1, 1.0),
    u("N.m", 1, 2, -2, 0, 1.0),
    u("N", 1, 1, -2, 0, 1.0),
    u("m", 0, 1, 0, 0, 1.0),
    u("m/s2", 0, 1, -2, 0, 1.0),
    u("N/m", 1, 0, -2, 0, 1.0),
    u("kg", 1, 0, 0, 0, 1.0),
    u("kg.m2", 1, 2, 0, 0, 1.0),
    u("Pa", 1, -1, -2, 0, 1.0),
    u("kg/m3", 1, -3, 0, 0, 1.0),
    u("s", 0, 0, 1, 0, 1.0),
    u("1/s", 0, 0, -1, 0, 1.0),
    u("Hz", 0, 0, -1, 0, 1.0),
    u("rad", 0, 0, 0, 1, 1.0),
    u("deg", 0, 0, 0, 1, 0.017453292519943295),
    u("J", 1, 2, -2, 0, 1.0),
    u("W", 1, 2, -3, 0, 1.0),
    u("1", 0, 0, 0, 0, 1.0),
];

/// The units the table uses, in the order of [`UNITS`].
pub fn used_units() -> Vec<&'static UnitDef> {
    UNITS
        .iter()
        .filter(|d| VARS.iter().any(|v| v.spec.unit == Some(d.name)))
        .collect()
}

/// One-paragraph description of the model.
pub const MODEL_SUMMARY: &str = "System at the start values: speed drive with the input end \
held at the prescribed input.speed (an ideal speed source), output.loadTorque at the output, \
backlash tooth contact (stageN.mesh.contact), rectangular mesh stiffness in both stages, paper \
shaft element (95 DOF): the system of 'gearbox simulate' (the paper's own, output end held, is \
'gearbox simulate --paper'). Finite-element dynamic model of the two-stage spur gear \
transmission of 'Finite Element Modeling of Two-Stage Spur Gear Transmission Systems': three \
shafts, four spur gears, two time-varying gear meshes with transmission error, six ball \
bearings with varying stiffness, Rayleigh damping, Newmark time integration. Speed drive: \
input.speed prescribed, drive.inputTorque the torque needed; torque drive: input.torque \
applied, shaft.input.speed integrated. output.loadTorque acts at the output in both. A \
communication step longer than half the period of the highest mesh harmonic the internal step \
resolves aliases stageN.meshForce: use stageN.meshForceStepMean and stageN.meshForceStepMax \
(a warning is logged once).";

fn real_text(x: f64) -> String {
    format!("{x:?}")
}

/// Re-emits an XML fragment's events into `w` (so that the writer indents it).
fn embed(w: &mut Writer<Vec<u8>>, fragment: &str) -> io::Result<()> {
    let mut r = Reader::from_str(fragment);
    r.config_mut().trim_text(true);
    loop {
        match r.read_event().map_err(io::Error::other)? {
            Event::Eof => return Ok(()),
            e => w.write_event(e)?,
        }
    }
}

/// The complete `modelDescription.xml`.
pub fn model_description() -> String {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    let written: io::Result<()> = (|| {
        w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
        let tool = format!(
            "gearbox {} (Rust, generated from src/fmu/table.rs)",
            env!("CARGO_PKG_VERSION")
        );
        w.create_element("fmiModelDescription")
            .with_attribute(("fmiVersion", "2.0"))
            .with_attribute(("modelName", MODEL_IDENTIFIER))
            .with_attribute(("guid", GUID))
            .with_attribute(("description", MODEL_SUMMARY))
            .with_attribute(("version", env!("CARGO_PKG_VERSION")))
            .with_attribute(("license", "MIT"))
            .with_attribute(("generationTool", tool.as_str()))
            .with_attribute(("variableNamingConvention", "structured"))
            .with_attribute(("numberOfEventIndicators", "0"))
            .write_inner_content(|w| {
                w.create_element("CoSimulation")
                    .with_attribute(("modelIdentifier", MODEL_IDENTIFIER))
                    .with_attribute(("needsExecutionTool", "false"))
                    .with_attribute(("canHandleVariableCommunicationStepSize", "true"))
                    .with_attribute(("canInterpolateInputs", "false"))
                    .with_attribute(("maxOutputDerivativeOrder", "0"))
                    .with_attribute(("canRunAsynchronuously", "false"))
                    .with_attribute(("canBeInstantiatedOnlyOncePerProcess", "false"))
                    .with_attribute(("canNotUseMemoryManagementFunctions", "true"))
                    .with_attribute(("canGetAndSetFMUstate", "true"))
                    .with_attribute(("canSerializeFMUstate", "true"))
                    .with_attribute(("providesDirectionalDerivative", "false"))
                    .write_empty()?;
                w.create_element("UnitDefinitions")
                    .write_inner_content(|w| {
                        for d in used_units() {
                            let mut base = Vec::new();
                            for (k, x) in [("kg", d.kg), ("m", d.m), ("s", d.s), ("rad", d.rad)] {
                                if x != 0 {
                                    base.push((k, x.to_string()));
                                }
                            }
                            if d.factor != 1.0 {
                                base.push(("factor", real_text(d.factor)));
                            }
                            w.create_element("Unit")
                                .with_attribute(("name", d.name))
                                .write_inner_content(|w| {
                                    let mut e = w.create_element("BaseUnit");
                                    for (k, x) in &base {
                                        e = e.with_attribute((*k, x.as_str()));
                                    }
                                    e.write_empty()?;
                                    if d.name == "rad/s" {
                                        w.create_element("DisplayUnit")
                                            .with_attribute(("name", "rpm"))
                                            .with_attribute((
                                                "factor",
                                                real_text(RPM_PER_RAD_S).as_str(),
                                            ))
                                            .write_empty()?;
                                    }
                                    Ok(())
                                })?;
                        }
                        Ok(())
                    })?;
                embed(w, &xml::log_categories(&LOG_CATEGORIES))?;
                w.create_element("DefaultExperiment")
                    .with_attribute(("startTime", real_text(DEFAULT_START_S).as_str()))
                    .with_attribute(("stopTime", real_text(DEFAULT_STOP_S).as_str()))
                    .with_attribute(("stepSize", real_text(DEFAULT_STEP_S).as_str()))
                    .write_empty()?;
                embed(w, &xml::model_variables_and_structure(&super::table::SPECS))?;
                Ok(())
            })?;
        Ok(())
    })();
    written.expect("writing to a Vec cannot fail");
    let mut s = String::from_utf8(w.into_inner()).expect("UTF-8 in, UTF-8 out");
    s.push('\n');
    s
}

fn start_text(s: Option<Start>) -> String {
    match s {
        None => String::new(),
        Some(Start::Real(x)) => real_text(x),
        Some(Start::Integer(i)) => i.to_string(),
        Some(Start::Boolean(b)) => b.to_string(),
        Some(Start::String(s)) => format!("\"{s}\""),
    }
}

fn bound_text(x: Option<f64>) -> String {
    x.map(real_text).unwrap_or_default()
}

/// The variable table as Markdown rows (README).
pub fn markdown_table() -> String {
    let mut s = String::from(
        "| name | causality | variability | type | unit | start | min | max | description |\n\
         |---|---|---|---|---|---|---|---|---|\n",
    );
    for v in VARS.iter() {
        let sp = &v.spec;
        s.push_str(&format!(
            "| `{}` | {} | {} | {} | {} | {} | {} | {} | {} |\n",
            sp.name,
            sp.causality.name(),
            sp.variability.name(),
            sp.var_type.name(),
            sp.unit
                .map(|u| match sp.display_unit {
                    Some(d) => format!("{u} ({d})"),
                    None => u.to_string(),
                })
                .unwrap_or_default(),
            start_text(sp.start),
            bound_text(sp.min),
            bound_text(sp.max),
            sp.description.replace('|', "/"),
        ));
    }
    s
}

fn esc(s: &str) -> String {
    quick_xml::escape::escape(s).into_owned()
}

/// `documentation/index.html`.
pub fn documentation_html() -> String {
    let (p, i, o) = super::table::counts();
    let mut s = String::new();
    s.push_str("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n");
    s.push_str(&format!("<title>{MODEL_IDENTIFIER} FMU</title>\n"));
    s.push_str("<style>body{font-family:sans-serif;max-width:80em;margin:auto}table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:2px 6px;text-align:left}</style>\n");
    s.push_str("</head>\n<body>\n");
    s.push_str(&format!(
        "<h1>{MODEL_IDENTIFIER}: two-stage spur gear transmission (FMI 2.0 Co-Simulation)</h1>\n"
    ));
    s.push_str(&format!("<p>{}</p>\n", esc(MODEL_SUMMARY)));
    s.push_str(&format!(
        "<p>GUID <code>{GUID}</code>, version {}. {p} parameters (all fixed: they are written onto the \
         configuration and the model is built in fmi2ExitInitializationMode), {i} inputs (held over each \
         communication step), {o} outputs. Each fmi2DoStep integrates exactly to t + h with internal Newmark \
         steps of solver.timeStep, the last one shortened. FMU states can be got, set and serialised.</p>\n",
        env!("CARGO_PKG_VERSION")
    ));
    s.push_str(&format!(
        "<h2>Default experiment</h2>\n<p>Start {DEFAULT_START_S} s, stop {DEFAULT_STOP_S} s, communication step \
         {DEFAULT_STEP_S} s: the paper's operating point, 500 rpm input speed and 100 N m output torque \
         (the start values of input.speed and output.loadTorque).</p>\n"
    ));
    s.push_str("<h2>Variables</h2>\n<table>\n<tr><th>vr</th><th>name</th><th>causality</th><th>variability</th><th>type</th><th>unit</th><th>start</th><th>min</th><th>max</th><th>description</th></tr>\n");
    for v in VARS.iter() {
        let sp = &v.spec;
        s.push_str(&format!(
            "<tr><td>{}</td><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            sp.vr,
            esc(sp.name),
            sp.causality.name(),
            sp.variability.name(),
            sp.var_type.name(),
            esc(&sp.unit.map(|u| match sp.display_unit {
                Some(d) => format!("{u} (display {d})"),
                None => u.to_string(),
            }).unwrap_or_default()),
            esc(&start_text(sp.start)),
            bound_text(sp.min),
            bound_text(sp.max),
            esc(sp.description),
        ));
    }
    s.push_str("</table>\n</body>\n</html>\n");
    s
}
