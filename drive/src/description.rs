//! Generated documents, all from the one variable table [`crate::table::VARS`]:
//! `modelDescription.xml` (FMI 2.0), `documentation/index.html` and the README's variable table.

use fmi_cs::description::{ModelInfo, UnitDef};

use crate::fmu::{GUID, MODEL_IDENTIFIER};
use crate::table::{counts, SPECS};

/// Default experiment: start (s).
pub const DEFAULT_START_S: f64 = 0.0;
/// Stop (s).
pub const DEFAULT_STOP_S: f64 = 0.5;
/// Communication step (s).
pub const DEFAULT_STEP_S: f64 = 1e-3;
/// rad/s -> rpm.
pub const RPM_PER_RAD_S: f64 = 9.549296585513721;

/// Every unit the table may use: SI base exponents `[kg, m, s, A, rad]`.
const UNITS: [UnitDef; 12] = [
    UnitDef::si("rad/s", [0, 0, -1, 0, 1]).display("rpm", RPM_PER_RAD_S),
    UnitDef::si("Ohm", [1, 2, -3, -2, 0]),
    UnitDef::si("H", [1, 2, -2, -2, 0]),
    UnitDef::si("N.m/A", [1, 2, -2, -1, 0]),
    UnitDef::si("kg.m2", [1, 2, 0, 0, 0]),
    UnitDef::si("N.m.s/rad", [1, 2, -1, 0, -1]),
    UnitDef::si("V", [1, 2, -3, -1, 0]),
    UnitDef::si("N.m/rad", [1, 2, -2, 0, -1]),
    UnitDef::si("N.m", [1, 2, -2, 0, 0]),
    UnitDef::si("s", [0, 0, 1, 0, 0]),
    UnitDef::si("A", [0, 0, 0, 1, 0]),
    UnitDef::si("J", [1, 2, -2, 0, 0]),
];

/// What the model descriptions of both standards are written from.
pub static INFO: ModelInfo = ModelInfo::new(MODEL_IDENTIFIER, GUID, MODEL_SUMMARY, &SPECS)
    .units(&UNITS)
    .default_experiment([DEFAULT_START_S, DEFAULT_STOP_S, DEFAULT_STEP_S])
    .generated_by(fmi_cs::generated_by!(
        "dc-motor-drive",
        "drive/src/table.rs"
    ));

/// One-paragraph description of the model.
pub const MODEL_SUMMARY: &str = "DC motor (armature resistance and inductance, torque constant, \
viscous loss) with a cascade controller: speed PI (anti-windup, torque limit) -> current \
controller with resistive and back-emf feed-forward (supply-voltage limit). Shaft port of the \
TwoStageGearbox torque drive: output shaft.torque -> input.torque, input shaft.speed <- \
shaft.input.speed. The rotor inertia is counted in the gearbox (boundary.motorInertia).";

fmi_cs::model_documents!(INFO);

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
         {DEFAULT_START_S} to {DEFAULT_STOP_S} s, step {DEFAULT_STEP_S} s.</p>\n"
    ));
    s.push_str(&fmi_cs::description::html_variable_table(INFO.variables));
    s.push_str("</body>\n</html>\n");
    s
}
