//! The parameter cases of `tests/support/bad_argument_cases.rs`: values outside their
//! physical range, refused by the setter (the min / max of the model description) or by the
//! exit of initialisation (the model's rules), each named with the value and the rule; the same
//! in both standards.

use super::{param, Case, P::*};

pub fn cases() -> Vec<Case> {
    let mut v = Vec::new();
    // --- parameters outside their physical range ----------------------------------------------
    // rejected by fmi2SetXXX (min / max of modelDescription.xml)
    v.push(param(
        "gear.pinion1.mass",
        R(-1.0),
        "-1",
        "below min = 0",
        &[],
    ));
    v.push(param(
        "shaft.input.length",
        R(-0.1),
        "-0.1",
        "below min = 0",
        &[],
    ));
    v.push(param(
        "bearing.stiffness",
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
    v.push(param(
        "gear.pressureAngle",
        R(60.0),
        "60",
        "above max = 45",
        &[],
    ));
    v.push(param(
        "stage1.mesh.stiffnessRatio",
        R(0.5),
        "0.5",
        "below min = 1",
        &[],
    ));
    v.push(param(
        "shaft.input.elements",
        I(201),
        "201",
        "above max = 200",
        &[],
    ));
    v.push(param(
        "shaft.input.elements",
        I(0),
        "0",
        "below min = 1",
        &[],
    ));
    v.push(param("gear.pinion1.node", I(0), "0", "below min = 1", &[]));
    v.push(param("gear.pinion1.teeth", I(4), "4", "below min = 5", &[]));
    // the drive's Integer code: 1 = speed, 2 = torque
    v.push(param("drive", I(3), "3", "above max = 2", &[]));
    v.push(param("drive", I(0), "0", "below min = 1", &[]));
    // rejected by fmi2ExitInitializationMode (the model's rules)
    for var in [
        "gear.pinion1.mass",
        "gear.gear2.polarInertia",
        "shaft.input.length",
        "shaft.output.radius",
        "shaft.density",
        "shaft.shearModulus",
        "stage1.mesh.stiffness",
        "stage2.mesh.stiffness",
        "bearing.stiffness",
        "gear.module",
        "gear.faceWidth",
        "boundary.motorInertia",
    ] {
        v.push(param(var, R(0.0), "= 0 rejected", "> 0", &[]));
    }
    v.push(param(
        "stage1.mesh.contactRatio",
        R(0.5),
        "0.5",
        "contact ratio must be in [1, 2)",
        &[],
    ));
    v.push(param(
        "stage2.mesh.contactRatio",
        R(2.5),
        "2.5",
        "contact ratio must be in [1, 2)",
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
    v.push(param(
        "damping.f2",
        R(50.0),
        "50",
        "must be > damping.f1_hz = 100",
        &[],
    ));
    v.push(param(
        "mesh.phaseAngle",
        R(10.0),
        "10",
        "below min = 54",
        &[],
    ));
    v.push(param("input.speed", R(-10.0), "-10", ">= 0 rad/s", &[]));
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
    v.push(param(
        "stage1.mesh.model",
        S("bouncy"),
        "\"bouncy\"",
        "rejected",
        &[],
    ));
    v.push(param(
        "stage1.mesh.tableFile",
        S("/nonexistent/k.csv"),
        "/nonexistent/k.csv",
        "",
        &[("stage1.mesh.model", S("table"))],
    ));
    v
}
