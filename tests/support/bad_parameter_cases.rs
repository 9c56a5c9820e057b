//! The parameter cases of `tests/support/bad_argument_cases.rs`: values outside their
//! physical range, refused by the setter (the min / max of the model description) or by the
//! exit of initialisation (the model's rules), each named with the value and the rule; the same
//! in both standards.

//!
//! The variables are picked from the instance's own table by role (the first gear's mass, the
//! first shaft's length, each mesh's stiffness: `tests/support/in_process.rs`), so the cases run
//! on the FMU of any system file (`GEARBOX_SYSTEM`); the rows only the paper's layout has
//! (gear and bearing nodes, ball-pass bearings, the two-stage phase angle, pitch-error grades)
//! are skipped elsewhere with the reason.

use super::in_process::{self, first_real, last_real, mesh, min_of, params_named};
use super::{param, Case, P::*};
use gearbox::fmi::VarType;

/// `true` when the rows of these cases are the paper layout's only (a line says so).
fn paper_rows(what: &str) -> bool {
    !in_process::skip_unless_paper(what, "rows of the paper's layout only")
}

pub fn cases() -> Vec<Case> {
    let mut v = Vec::new();
    let gear_mass = first_real("gear.", ".mass");
    let shaft_length = first_real("shaft.", ".length");
    let bearing_stiffness = first_real("bearing.", ".stiffness");
    let pressure_angle = first_real("gear.", ".pressureAngle");
    let meshes = in_process::mesh_forces().len();
    let first_mesh = mesh(0);
    let last_mesh = mesh(meshes - 1);
    let leaked = |s: String| -> &'static str { Box::leak(s.into_boxed_str()) };
    let stiffness_ratio = leaked(format!("{first_mesh}.mesh.stiffnessRatio"));
    let elements = params_named(VarType::Integer, "shaft.", ".elements")[0];
    let teeth = params_named(VarType::Integer, "gear.", ".teeth")[0];
    // --- parameters outside their physical range ----------------------------------------------
    // rejected by fmi2SetXXX (min / max of modelDescription.xml)
    v.push(param(gear_mass, R(-1.0), "-1", "below min = 0", &[]));
    v.push(param(shaft_length, R(-0.1), "-0.1", "below min = 0", &[]));
    v.push(param(
        bearing_stiffness,
        R(-1e8),
        "-100000000",
        "below min = 0",
        &[],
    ));
    v.push(param(
        "solver.newmarkBeta",
        R(0.7),
        "0.7",
        "above max = 0.5",
        &[],
    ));
    v.push(param(pressure_angle, R(60.0), "60", "above max = 45", &[]));
    v.push(param(stiffness_ratio, R(0.5), "0.5", "below min = 1", &[]));
    v.push(param(elements, I(201), "201", "above max = 200", &[]));
    // one below the table's min (the paper's gearbox: 1 element, 5 teeth; a system file's
    // items: 0 elements = the mesh rule, 1 tooth)
    for var in [elements, teeth] {
        let below = min_of(var) as i32 - 1;
        v.push(param(
            var,
            I(below),
            &below.to_string(),
            &format!("below min = {}", min_of(var)),
            &[],
        ));
    }
    if paper_rows("gear.pinion1.node = 0") {
        v.push(param("gear.pinion1.node", I(0), "0", "below min = 1", &[]));
    }
    // the drive's Integer code: 1 = speed, 2 = torque
    v.push(param("drive", I(3), "3", "above max = 2", &[]));
    v.push(param("drive", I(0), "0", "below min = 1", &[]));
    // rejected by fmi2ExitInitializationMode (the model's rules)
    let mesh_stiffness: Vec<&'static str> = (0..meshes)
        .map(|i| leaked(format!("{}.mesh.stiffness", mesh(i))))
        .collect();
    let shaft_radius = params_named(VarType::Real, "shaft.", ".radius")
        .last()
        .copied()
        .unwrap_or_else(|| last_real("shaft.", ".outerDiameter"));
    for var in [
        gear_mass,
        last_real("gear.", ".polarInertia"),
        shaft_length,
        shaft_radius,
        first_real("shaft.", ".density"),
        first_real("shaft.", ".shearModulus"),
        bearing_stiffness,
        first_real("gear.", ".module"),
        first_real("gear.", ".faceWidth"),
        "boundary.motorInertia",
    ]
    .into_iter()
    .chain(mesh_stiffness)
    {
        v.push(param(var, R(0.0), "= 0 rejected", "> 0", &[]));
    }
    // the paper layout words both bounds in one rule, a system file's meshes each
    let (low, high) = if in_process::is_paper() {
        (
            "contact ratio must be in [1, 2)",
            "contact ratio must be in [1, 2)",
        )
    } else {
        ("must be >= 1", "must be < 2")
    };
    v.push(param(
        leaked(format!("{first_mesh}.mesh.contactRatio")),
        R(0.5),
        "0.5",
        low,
        &[],
    ));
    v.push(param(
        leaked(format!("{last_mesh}.mesh.contactRatio")),
        R(2.5),
        "2.5",
        high,
        &[],
    ));
    v.push(param(
        "solver.timeStep",
        R(1e-12),
        "0.000000000001",
        "must be in [1e-8, 1e-2] s",
        &[],
    ));
    v.push(param(
        "solver.timeStep",
        R(0.0),
        "= 0",
        "must be in [1e-8, 1e-2] s",
        &[],
    ));
    v.push(param(
        "solver.newmarkBeta",
        R(0.0),
        "= 0",
        "must be in (0, 0.5]",
        &[],
    ));
    if paper_rows("bearing.fluctuation and bearing.ballDiameter") {
        v.push(param(
            "bearing.fluctuation",
            R(9e8),
            "900000000",
            "must be < bearing.stiffness_n_per_m",
            &[],
        ));
        v.push(param(
            "bearing.ballDiameter",
            R(0.05),
            "0.05",
            "must be < bearing.pitch_diameter_m",
            &[],
        ));
    }
    v.push(param(
        "damping.f2",
        R(50.0),
        "50",
        "must be > damping.f1_hz = 100",
        &[],
    ));
    v.push(param("input.speed", R(-10.0), "-10", ">= 0 rad/s", &[]));
    if paper_rows("mesh.phaseAngle, bearing.balls, pitch-error grades, gear and bearing nodes") {
        v.push(param(
            "mesh.phaseAngle",
            R(10.0),
            "10",
            "below min = 54",
            &[],
        ));
        v.push(param("bearing.balls", I(2), "2", "must be >= 3", &[]));
        // an Integer the configuration holds unsigned: refused with the model's rule, not the
        // type of the configuration field
        for (grade, shown) in [(-1, "= -1 rejected"), (13, "= 13 rejected")] {
            v.push(param(
                "gear.pinion1.pitchError.grade",
                I(grade),
                shown,
                "ISO 1328-1 flank tolerance class 1 to 12",
                &[],
            ));
        }
        v.push(param("gear.pinion1.node", I(14), "14", "outside", &[]));
        v.push(param("gear.gear2.node", I(11), "11", "outside", &[]));
        v.push(param(
            "shaft.input.bearingNode[2]",
            I(20),
            "20",
            "bearing node outside its shaft",
            &[],
        ));
    }
    v.push(param(
        "shaft.formulation",
        S("euler"),
        "\"euler\"",
        "rejected",
        &[],
    ));
    v.push(param(
        "boundary.torsion",
        S("output_held"),
        "\"output_held\"",
        "input_held",
        &[],
    ));
    v.push(param(
        "boundary.torsion",
        S("input_held"),
        "\"input_held\"",
        "free or inertias",
        &[("drive", I(2))],
    ));
    let model = leaked(format!("{first_mesh}.mesh.model"));
    v.push(param(model, S("bouncy"), "\"bouncy\"", "rejected", &[]));
    v.push(param(
        leaked(format!("{first_mesh}.mesh.tableFile")),
        S("/nonexistent/k.csv"),
        "/nonexistent/k.csv",
        "",
        &[(model, S("table"))],
    ));
    v
}
