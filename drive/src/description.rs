//! Generated documents, all from the one variable table [`crate::table::VARS`]:
//! `modelDescription.xml` (FMI 2.0), `documentation/index.html` and the README's variable table.

use std::io;

use fmi2::{xml, Start, LOG_CATEGORIES};
use quick_xml::events::{BytesDecl, Event};
use quick_xml::{Reader, Writer};

use crate::fmu::{GUID, MODEL_IDENTIFIER};
use crate::table::{counts, VARS};

/// Default experiment: start (s).
pub const DEFAULT_START_S: f64 = 0.0;
/// Stop (s).
pub const DEFAULT_STOP_S: f64 = 0.5;
/// Communication step (s).
pub const DEFAULT_STEP_S: f64 = 1e-3;
/// rad/s -> rpm.
pub const RPM_PER_RAD_S: f64 = 9.549296585513721;

/// One `<Unit>`: name and SI base exponents (kg, m, s, A, rad).
struct UnitDef {
    name: &'static str,
    exp: [i32; 5],
}

const UNITS: [UnitDef; 12] = [
    UnitDef {
        name: "rad/s",
        exp: [0, 0, -1, 0, 1],
    },
    UnitDef {
        name: "Ohm",
        exp: [1, 2, -3, -2, 0],
    },
    UnitDef {
        name: "H",
        exp: [1, 2, -2, -2, 0],
    },
    UnitDef {
        name: "N.m/A",
        exp: [1, 2, -2, -1, 0],
    },
    UnitDef {
        name: "kg.m2",
        exp: [1, 2, 0, 0, 0],
    },
    UnitDef {
        name: "N.m.s/rad",
        exp: [1, 2, -1, 0, -1],
    },
    UnitDef {
        name: "V",
        exp: [1, 2, -3, -1, 0],
    },
    UnitDef {
        name: "N.m/rad",
        exp: [1, 2, -2, 0, -1],
    },
    UnitDef {
        name: "N.m",
        exp: [1, 2, -2, 0, 0],
    },
    UnitDef {
        name: "s",
        exp: [0, 0, 1, 0, 0],
    },
    UnitDef {
        name: "A",
        exp: [0, 0, 0, 1, 0],
    },
    UnitDef {
        name: "J",
        exp: [1, 2, -2, 0, 0],
    },
];

/// One-paragraph description of the model.
pub const MODEL_SUMMARY: &str = "DC motor (armature resistance and inductance, torque constant, \
viscous loss) with a cascade controller: speed PI (anti-windup, torque limit) -> current \
controller with resistive and back-emf feed-forward (supply-voltage limit). Shaft port of the \
TwoStageGearbox torque drive: output shaft.torque -> input.torque, input shaft.speed <- \
shaft.input.speed. The rotor inertia is counted in the gearbox (boundary.motorInertia).";

fn real_text(x: f64) -> String {
    format!("{x:?}")
}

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
            "dc-motor-drive {} (Rust, generated from drive/src/table.rs)",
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
                        for d in UNITS
                            .iter()
                            .filter(|d| VARS.iter().any(|v| v.spec.unit == Some(d.name)))
                        {
                            w.create_element("Unit")
                                .with_attribute(("name", d.name))
                                .write_inner_content(|w| {
                                    let mut e = w.create_element("BaseUnit");
                                    let texts: Vec<(&str, String)> = ["kg", "m", "s", "A", "rad"]
                                        .iter()
                                        .zip(d.exp)
                                        .filter(|(_, x)| *x != 0)
                                        .map(|(k, x)| (*k, x.to_string()))
                                        .collect();
                                    for (k, x) in &texts {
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
                embed(w, &xml::model_variables_and_structure(&crate::table::SPECS))?;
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

fn unit_text(u: Option<&str>, d: Option<&str>) -> String {
    match (u, d) {
        (Some(u), Some(d)) => format!("{u} ({d})"),
        (Some(u), None) => u.to_string(),
        _ => String::new(),
    }
}

/// The variable table as Markdown rows (README).
pub fn markdown_table() -> String {
    let mut s = String::from(
        "| name | causality | variability | type | unit | start | min | description |\n\
         |---|---|---|---|---|---|---|---|\n",
    );
    for v in VARS.iter() {
        let sp = &v.spec;
        s.push_str(&format!(
            "| `{}` | {} | {} | {} | {} | {} | {} | {} |\n",
            sp.name,
            sp.causality.name(),
            sp.variability.name(),
            sp.var_type.name(),
            unit_text(sp.unit, sp.display_unit),
            start_text(sp.start),
            sp.min.map(real_text).unwrap_or_default(),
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
    let (p, i, o) = counts();
    let mut s =
        String::from("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n");
    s.push_str(&format!(
        "<title>{MODEL_IDENTIFIER} FMU</title>\n</head>\n<body>\n"
    ));
    s.push_str(&format!("<h1>{MODEL_IDENTIFIER}: DC motor drive with PI speed control (FMI 2.0 Co-Simulation)</h1>\n"));
    s.push_str(&format!("<p>{}</p>\n", esc(MODEL_SUMMARY)));
    s.push_str(&format!(
        "<p>GUID <code>{GUID}</code>. {p} parameters (fixed, validated in fmi2ExitInitializationMode), {i} inputs \
         (held over each communication step), {o} outputs. Each fmi2DoStep splits h into ceil(h / control.timeStep) \
         equal sub-steps, each solved exactly (exponentials) for its current/voltage regime. Default experiment \
         {DEFAULT_START_S} to {DEFAULT_STOP_S} s, step {DEFAULT_STEP_S} s.</p>\n<table>\n"
    ));
    for v in VARS.iter() {
        let sp = &v.spec;
        s.push_str(&format!(
            "<tr><td>{}</td><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            sp.vr,
            esc(sp.name),
            sp.causality.name(),
            sp.var_type.name(),
            esc(&unit_text(sp.unit, sp.display_unit)),
            esc(&start_text(sp.start)),
            esc(sp.description),
        ));
    }
    s.push_str("</table>\n</body>\n</html>\n");
    s
}
