//! The gearbox FMU's one variable table: every FMI variable with its [`VariableSpec`] (what
//! `modelDescription.xml` says) and its [`Bind`] (where its value lives: a configuration key,
//! an input of the simulation or a field of its outputs). Value references are the table
//! positions (0, 1, 2, ...), assigned by [`numbered`]; get/set, the XML, the HTML
//! documentation and the README table are all generated from [`VARS`].
//!
//! Here: the rows in value-reference order and the lookups; `rows`: the row builders and
//! the macros of the groups of rows that repeat; `bind`: the bindings.

use crate::fmi::VariableSpec;

mod bind;
#[macro_use]
mod rows;

use crate::fmi::table::{numbered, specs};
pub use bind::{Bind, EnergyOutput, Input, Output, Var};
use rows::*;

/// Default normal backlash of stage 1 (m): the ISO/TR 10064-2 minimum
/// 2/3 (0.06 + 0.0005 a + 0.03 m_n) mm at a = 94.5 mm, m_n = 1.5 mm (the configuration's
/// default, checked by a test).
pub const STAGE1_BACKLASH_M: f64 = 2.0 / 3.0 * (0.06 + 0.0005 * 94.5 + 0.03 * 1.5) * 1e-3;
/// Default normal backlash of stage 2 (m), a = 96.75 mm.
pub const STAGE2_BACKLASH_M: f64 = 2.0 / 3.0 * (0.06 + 0.0005 * 96.75 + 0.03 * 1.5) * 1e-3;

/// 500 rpm in rad/s.
pub const DEFAULT_SPEED_RAD_S: f64 = 500.0 * std::f64::consts::PI / 30.0;

/// Concatenates fixed-size arrays of [`Var`] in a const context.
macro_rules! cat {
    ($($part:expr),* $(,)?) => {{
        const PARTS: &[&[Var]] = &[$(&$part),*];
        const LEN: usize = {
            let mut n = 0;
            let mut i = 0;
            while i < PARTS.len() {
                n += PARTS[i].len();
                i += 1;
            }
            n
        };
        const OUT: [Var; LEN] = {
            let mut out = [PARTS[0][0]; LEN];
            let (mut k, mut i) = (0, 0);
            while i < PARTS.len() {
                let mut j = 0;
                while j < PARTS[i].len() {
                    out[k] = PARTS[i][j];
                    k += 1;
                    j += 1;
                }
                i += 1;
            }
            out
        };
        OUT
    }};
}

// A const (not a static) so that both statics below can be computed from it at compile time.
#[allow(clippy::large_const_arrays)]
const ALL: [Var; N] = numbered(cat![
    [
        input("input.speed", Input::Speed, "rad/s", DEFAULT_SPEED_RAD_S,
            "Input shaft speed: prescribed in speed drive, initial speed in torque drive")
            .display_unit("rpm"),
        input("input.torque", Input::Torque, "N.m", 11.6,
            "Input torque applied at the input end (torque drive only)"),
        input("output.loadTorque", Input::LoadTorque, "N.m", 100.0,
            "Load torque at the output end (resisting the drive)"),
        choice("drive", "simulation.drive", "speed",
            "Drive mode: speed (input.speed prescribed, drive.inputTorque the needed torque) or torque (input.torque applied, shaft.input.speed integrated)"),
        Var {
            spec: VariableSpec::string(0, "boundary.torsion",
                "Torsional boundary: auto (speed drive: input_held, torque drive: inertias), free, input_held, output_held, both_held or inertias")
                .parameter()
                .start_string("auto"),
            bind: Bind::Boundary,
        },
        real("boundary.motorInertia", "boundary.motor_inertia_kg_m2", "kg.m2", 5e-3,
            "Motor rotor inertia at the input end (boundary inertias)").min(0.0),
        real("boundary.loadInertia", "boundary.load_inertia_kg_m2", "kg.m2", 0.5,
            "Load inertia at the output end (boundary inertias)").min(0.0),
        real("solver.timeStep", "simulation.time_step_s", "s", 5e-6,
            "Internal Newmark time step (each communication step is split into steps of this size, the last one shortened); 5e-6 s gives mesh force maxima converged to 1 % up to 2777 rpm (use 2.5e-6 s up to 5555 rpm); 1e-5 s takes half the steps, its stage-2 maximum 1.4 % lower at 500 rpm")
            .min(0.0),
        ratio("solver.newmarkBeta", "simulation.newmark_beta", 0.25, "Newmark beta (0 < beta <= 0.5)")
            .min(0.0).max(0.5),
        ratio("solver.newmarkGamma", "simulation.newmark_gamma", 0.5, "Newmark gamma (>= 0.5)")
            .min(0.5),
        choice("shaft.formulation", "shaft.formulation", "paper",
            "Shaft element: paper (v, w, theta per node, shear and torsion) or timoshenko"),
        real("shaft.youngsModulus", "shaft.youngs_modulus_pa", "Pa", 2.08e11,
            "Young's modulus of the shafts (Timoshenko bending)").min(0.0),
        real("shaft.shearModulus", "shaft.shear_modulus_pa", "Pa", 8e10, "Shear modulus of the shafts").min(0.0),
        real("shaft.density", "shaft.density_kg_m3", "kg/m3", 7850.0, "Density of the shafts").min(0.0),
        ratio("shaft.shearCoefficient", "shaft.shear_coefficient", 10.0 / 9.0,
            "Shear coefficient kappa of GA/(kappa l)").min(0.0),
        ratio("shaft.stiffnessFactor", "shaft.stiffness_factor", 1.0,
            "Shaft stiffness factor (1 = nominal)").min(0.0),
        flag("shaft.rigid", "shaft.rigid", false, "Rigid shafts: shaft stiffness times shaft.rigidFactor"),
        ratio("shaft.rigidFactor", "shaft.rigid_factor", 1e3, "Stiffness multiplier of the rigid-shaft model")
            .min(1.0),
    ],
    shaft!("input", 0.24, 12, 13, "input"),
    shaft!("intermediate", 0.16, 8, 9, "intermediate"),
    shaft!("output", 0.18, 9, 10, "output"),
    [
        real("gear.module", "gear.module_m", "m", 1.5e-3, "Gear module").min(0.0),
        real("gear.pressureAngle", "gear.pressure_angle_deg", "deg", 20.0, "Pressure angle").min(0.0).max(45.0),
        real("gear.faceWidth", "gear.face_width_m", "m", 0.012, "Face width").min(0.0),
        ratio("gear.addendumCoefficient", "gear.addendum_coefficient", 1.0, "Addendum coefficient h_a*").min(0.0),
        ratio("gear.dedendumCoefficient", "gear.dedendum_coefficient", 1.25, "Dedendum coefficient h_f*").min(0.0),
        ratio("gear.rootFilletCoefficient", "gear.root_fillet_coefficient", 0.38,
            "Root fillet radius coefficient rho_f* of the basic rack").min(0.0),
        real("gear.youngsModulus", "gear.youngs_modulus_pa", "Pa", 2.1e11,
            "Young's modulus of the gears (potential-energy mesh stiffness)").min(0.0),
        ratio("gear.poissonRatio", "gear.poisson_ratio", 0.3,
            "Poisson's ratio of the gears (potential-energy mesh stiffness)").min(0.0).max(0.5),
    ],
    gear!("pinion1", 36, 0.16, 2e-4, 7, "first-stage pinion (input shaft)"),
    gear!("gear1", 90, 1.3, 3.04e-3, 3, "first-stage gear (intermediate shaft)"),
    gear!("pinion2", 29, 0.09, 1e-4, 7, "second-stage pinion (intermediate shaft)"),
    gear!("gear2", 100, 1.6, 8.71e-3, 7, "second-stage gear (output shaft)"),
    [
        real("mesh.phaseAngle", "mesh.phase_angle_deg", "deg", 180.0,
            "Two-stage phase angle beta between the stage centre lines").min(54.0).max(306.0),
    ],
    stage!(1, STAGE1_BACKLASH_M),
    stage!(2, STAGE2_BACKLASH_M),
    [
        real("bearing.stiffness", "bearing.stiffness_n_per_m", "N/m", 8.58e8,
            "Static radial stiffness of each ball bearing").min(0.0),
        real("bearing.fluctuation", "bearing.fluctuation_n_per_m", "N/m", 3.7e7,
            "Bearing stiffness fluctuation amplitude (ball passage), below bearing.stiffness; tunable").min(0.0).tunable(),
        count("bearing.balls", "bearing.balls", 8, "Number of balls per bearing").min(1.0),
        real("bearing.ballDiameter", "bearing.ball_diameter_m", "m", 8.7e-3, "Ball diameter").min(0.0),
        real("bearing.pitchDiameter", "bearing.pitch_diameter_m", "m", 37.65e-3, "Pitch diameter").min(0.0),
        real("bearing.phase", "bearing.phase_deg", "deg", 0.0, "Initial phase of the bearing stiffness fluctuation"),
        choice("damping.mode", "damping.mode", "ratios",
            "Rayleigh damping given as coefficients (damping.alpha, damping.beta) or ratios (two frequency / ratio pairs)"),
        real("damping.alpha", "damping.alpha_per_s", "1/s", 0.0, "Rayleigh alpha (mode coefficients); tunable (a change refactorises once)").min(0.0).tunable(),
        real("damping.beta", "damping.beta_s", "s", 0.0, "Rayleigh beta (mode coefficients); tunable (a change refactorises once)").min(0.0).tunable(),
        real("damping.f1", "damping.f1_hz", "Hz", 100.0, "First frequency (mode ratios); tunable").min(0.0).tunable(),
        ratio("damping.zeta1", "damping.zeta1", 0.02, "Damping ratio at damping.f1 (mode ratios); tunable").min(0.0).max(1.0).tunable(),
        real("damping.f2", "damping.f2_hz", "Hz", 5000.0, "Second frequency (mode ratios); tunable").min(0.0).tunable(),
        ratio("damping.zeta2", "damping.zeta2", 0.02, "Damping ratio at damping.f2 (mode ratios); tunable").min(0.0).max(1.0).tunable(),
    ],
    stage_outputs!(1, 0),
    stage_outputs!(2, 1),
    bearing_outputs!(1, 0),
    bearing_outputs!(2, 1),
    bearing_outputs!(3, 2),
    bearing_outputs!(4, 3),
    bearing_outputs!(5, 4),
    bearing_outputs!(6, 5),
    shaft_outputs!("input", 0, "input"),
    shaft_outputs!("intermediate", 1, "intermediate"),
    shaft_outputs!("output", 2, "output"),
    [
        output("drive.inputTorque", Output::InputTorque, "N.m",
            "Torque at the input end: in speed drive the torque needed to hold the prescribed speed, in torque drive the applied input torque"),
        Var {
            spec: VariableSpec::boolean(0, "mesh.contactLoss",
                "True when the drive flanks of either stage are apart (free flight or back-flank contact) at the end of the last step, or the linear contact model's force is negative")
                .output(),
            bind: Bind::Output(Output::ContactLoss),
        },
        output("energy.input", Output::Energy(EnergyOutput::Input), "J",
            "Work of input.torque on the input end since the start (torque drive; 0 in speed drive)"),
        output("energy.output", Output::Energy(EnergyOutput::Output), "J",
            "Work delivered against output.loadTorque at the output end since the start (torque drive)"),
        output("energy.damping", Output::Energy(EnergyOutput::Damping), "J",
            "Energy dissipated by Rayleigh and mesh damping since the start (torque drive)"),
        output("energy.excitation", Output::Energy(EnergyOutput::Excitation), "J",
            "Work of the internal excitation (transmission-error forces, time-varying mesh and bearing stiffness) since the start (torque drive)"),
        output("energy.kinetic", Output::Energy(EnergyOutput::Kinetic), "J",
            "Kinetic energy now, rigid rotation and boundary inertias included (torque drive)"),
        output("energy.potential", Output::Energy(EnergyOutput::Potential), "J",
            "Strain energy of shafts, meshes and bearings now (torque drive); input - output - damping + excitation = change of kinetic + potential"),
        output("power.input", Output::Energy(EnergyOutput::InputPower), "W",
            "Input power: input.torque times the input-end speed (torque drive)"),
        output("power.output", Output::Energy(EnergyOutput::OutputPower), "W",
            "Output power: output.loadTorque times the output-end speed (torque drive)"),
        output("stage1.meshForceStepMax", Output::MeshForceStepMax(0), "N",
            "Largest stage-1 mesh force over the internal steps of the last communication step"),
        output("stage1.meshForceStepMean", Output::MeshForceStepMean(0), "N",
            "Time mean of the stage-1 mesh force over the last communication step (trapezoidal over the internal steps)"),
        output("stage2.meshForceStepMax", Output::MeshForceStepMax(1), "N",
            "Largest stage-2 mesh force over the internal steps of the last communication step"),
        output("stage2.meshForceStepMean", Output::MeshForceStepMean(1), "N",
            "Time mean of the stage-2 mesh force over the last communication step (trapezoidal over the internal steps)"),
        output_integer("stage1.contactState", Output::ContactState(0),
            "Contact state of stage 1 at the end of the last step: 1 drive flanks, 0 free flight inside the backlash, -1 back flanks"),
        output_integer("stage1.impacts", Output::Impacts(0),
            "Tooth impacts of stage 1 since the start (drive-flank contact made again after a separation, and back-flank hits)"),
        output("stage1.separationFraction", Output::SeparationFraction(0), "1",
            "Fraction of the last communication step that stage 1 spent without drive-flank contact"),
        output_integer("stage2.contactState", Output::ContactState(1),
            "Contact state of stage 2 at the end of the last step: 1 drive flanks, 0 free flight inside the backlash, -1 back flanks"),
        output_integer("stage2.impacts", Output::Impacts(1),
            "Tooth impacts of stage 2 since the start (drive-flank contact made again after a separation, and back-flank hits)"),
        output("stage2.separationFraction", Output::SeparationFraction(1), "1",
            "Fraction of the last communication step that stage 2 spent without drive-flank contact"),
        Var {
            spec: VariableSpec::boolean(0, "energy.accounting",
                "Energy accounting of the torque drive (outputs energy.* and power.*; they stay 0 when false): about +34 % time per step")
                .parameter()
                .start_boolean(false),
            bind: Bind::EnergyAccounting,
        },
    ],
    // relief and errors last, so that the value references before them stay
    flanks!("pinion1", "first-stage pinion"),
    flanks!("gear1", "first-stage gear"),
    flanks!("pinion2", "second-stage pinion"),
    flanks!("gear2", "second-stage gear"),
]);

/// Number of variables.
pub const N: usize = 224;

/// The table. Value reference of `VARS[i]` = `i`.
pub static VARS: [Var; N] = ALL;

/// Table position (= value reference) of input `which`, found when the crate is compiled
/// (a table without the input does not compile), so that reading an input in the time loop
/// is one index.
pub const fn input_index(which: Input) -> usize {
    const fn position(table: &[Var], which: Input) -> usize {
        let mut i = 0;
        while i < table.len() {
            if let Bind::Input(w) = table[i].bind {
                if w as usize == which as usize {
                    return i;
                }
            }
            i += 1;
        }
        panic!("every input is in the table")
    }
    const SPEED: usize = position(&ALL, Input::Speed);
    const TORQUE: usize = position(&ALL, Input::Torque);
    const LOAD_TORQUE: usize = position(&ALL, Input::LoadTorque);
    match which {
        Input::Speed => SPEED,
        Input::Torque => TORQUE,
        Input::LoadTorque => LOAD_TORQUE,
    }
}

/// The specs alone, in table order (what [`crate::fmi::CoSimModel::variables`] returns).
pub static SPECS: [VariableSpec; N] = specs(ALL);

/// The entry with value reference `vr`.
pub fn by_vr(vr: u32) -> Option<&'static Var> {
    crate::fmi::table::by_vr(&VARS, vr)
}

/// The entry named `name`.
pub fn by_name(name: &str) -> Option<&'static Var> {
    crate::fmi::table::by_name(&VARS, name)
}

/// Counts by causality: (parameters, inputs, outputs).
pub fn counts() -> (usize, usize, usize) {
    crate::fmi::table::counts(&VARS)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::Causality;

    #[test]
    fn table_is_valid_and_numbered() {
        crate::fmi::table::check_rows(&VARS, &SPECS, |b| matches!(b, Bind::Output(_))).unwrap();
        assert_eq!(counts(), (165, 3, 56));
        let tunable = VARS
            .iter()
            .filter(|v| v.spec.variability == crate::fmi::Variability::Tunable)
            .count();
        assert_eq!(tunable, 23);
    }

    #[test]
    fn input_positions_are_the_rows_of_the_inputs() {
        for which in [Input::Speed, Input::Torque, Input::LoadTorque] {
            let row = VARS
                .iter()
                .position(|v| v.bind == Bind::Input(which))
                .unwrap();
            assert_eq!(input_index(which), row, "{which:?}");
        }
        // three different rows, all of them inputs
        let rows = [Input::Speed, Input::Torque, Input::LoadTorque].map(input_index);
        assert!(rows[0] != rows[1] && rows[1] != rows[2] && rows[0] != rows[2]);
        for r in rows {
            assert_eq!(VARS[r].spec.causality, Causality::Input);
        }
    }
}
