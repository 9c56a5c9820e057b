//! The drive FMU's one variable table: every FMI variable with its [`VariableSpec`] (what
//! `modelDescription.xml` says) and its [`Bind`] (a motor/controller parameter, an input, an
//! output). Value references are the table positions; get/set, the XML, the HTML
//! documentation and the README table are generated from [`VARS`].

use fmi_cs::table::{numbered, specs, Binding, TableVar};
use fmi_cs::{Causality, VariableSpec};

/// The parameters (fields of [`crate::motor::Params`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Param {
    Resistance,
    Inductance,
    TorqueConstant,
    Inertia,
    ViscousLoss,
    SupplyVoltage,
    Kp,
    Ki,
    TorqueLimit,
    CurrentGain,
    AntiWindup,
    TimeStep,
    SpeedFilterTimeConstant,
}

/// The inputs, held over each communication step.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Input {
    /// Speed set-point (rad/s).
    Setpoint,
    /// Measured shaft speed (rad/s): the gearbox's `shaft.input.speed`.
    ShaftSpeed,
}

/// The outputs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Output {
    ShaftTorque,
    AirGapTorque,
    Current,
    Voltage,
    TorqueReference,
    SpeedError,
    FilteredSpeed,
    TorqueLimited,
    VoltageLimited,
    ElectricalEnergy,
    ShaftEnergy,
    CopperLoss,
    ViscousLoss,
}

/// Where a variable's value lives.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Bind {
    Param(Param),
    Input(Input),
    Output(Output),
}

impl Binding for Bind {
    type Output = Output;
    fn output(self) -> Option<Output> {
        let Bind::Output(o) = self else { return None };
        Some(o)
    }
}

/// One FMI variable: its spec and its [`Bind`].
pub type Var = TableVar<Bind>;

/// A motor or controller parameter (fixed Real with a unit).
const fn param(name: &'static str, p: Param, unit: &'static str, x: f64, d: &'static str) -> Var {
    Var::real(Causality::Parameter, name, unit, x, d, Bind::Param(p))
}

/// A speed input (rad/s, shown in rpm), starting at 0.
const fn input(name: &'static str, i: Input, d: &'static str) -> Var {
    Var::real(Causality::Input, name, "rad/s", 0.0, d, Bind::Input(i)).display_unit("rpm")
}

const fn output(name: &'static str, o: Output, unit: &'static str, d: &'static str) -> Var {
    Var::real_output(name, unit, d, Bind::Output(o))
}

const fn flag_output(name: &'static str, o: Output, d: &'static str) -> Var {
    Var::boolean_output(name, d, Bind::Output(o))
}

/// Number of variables.
pub const N: usize = 28;

#[rustfmt::skip]
const ALL: [Var; N] = numbered([
    input("speed.setpoint", Input::Setpoint, "Speed set-point of the speed controller"),
    input("shaft.speed", Input::ShaftSpeed, "Measured shaft speed: connect the gearbox's shaft.input.speed"),
    param("motor.resistance", Param::Resistance, "Ohm", 0.2, "Armature resistance R").min(0.0),
    param("motor.inductance", Param::Inductance, "H", 5e-4, "Armature inductance L").min(0.0),
    param("motor.torqueConstant", Param::TorqueConstant, "N.m/A", 0.5,
        "Torque constant k_t, equal to the back-emf constant in V.s/rad").min(0.0),
    param("motor.inertia", Param::Inertia, "kg.m2", 5e-3,
        "Rotor inertia: NOT integrated by the drive; set the gearbox's boundary.motorInertia to it (counted once, there)").min(0.0),
    param("motor.viscousLoss", Param::ViscousLoss, "N.m.s/rad", 1e-3,
        "Viscous loss coefficient b: shaft.torque = k_t i - b w").min(0.0),
    param("supply.voltage", Param::SupplyVoltage, "V", 48.0, "Supply voltage limit of the armature voltage (+-)").min(0.0),
    param("control.kp", Param::Kp, "N.m.s/rad", 1.0, "Proportional gain of the speed PI controller (torque per speed error)").min(0.0),
    param("control.ki", Param::Ki, "N.m/rad", 20.0, "Integral gain of the speed PI controller").min(0.0),
    param("control.torqueLimit", Param::TorqueLimit, "N.m", 30.0,
        "Limit (+-) of the torque reference (current limit torqueLimit / k_t)").min(0.0),
    param("control.currentGain", Param::CurrentGain, "Ohm", 2.0,
        "Proportional gain of the current controller (V per A of current error), with R and back-emf feed-forward").min(0.0),
    Var {
        spec: VariableSpec::boolean(0, "control.antiWindup",
            "Anti-windup: the speed integrator is frozen while the torque reference is limited and the error drives it further")
            .parameter()
            .start_boolean(true),
        bind: Bind::Param(Param::AntiWindup),
    },
    param("control.timeStep", Param::TimeStep, "s", 1e-5,
        "Largest internal sub-step: each communication step is split into ceil(h / timeStep) equal exact sub-steps").min(0.0),
    param("control.speedFilterTimeConstant", Param::SpeedFilterTimeConstant, "s", 0.0,
        "Time constant of the first-order low-pass on the measured shaft speed that the speed PI acts on (encoder / observer filter); 0 = no filter").min(0.0),
    output("shaft.torque", Output::ShaftTorque, "N.m",
        "Shaft torque k_t i - b w: connect to the gearbox's input.torque"),
    output("motor.airGapTorque", Output::AirGapTorque, "N.m", "Air-gap torque k_t i"),
    output("motor.current", Output::Current, "A", "Armature current i"),
    output("motor.voltage", Output::Voltage, "V", "Armature terminal voltage u (after the supply limit)"),
    output("control.torqueReference", Output::TorqueReference, "N.m", "Torque reference of the speed controller (after the limit)"),
    output("control.speedError", Output::SpeedError, "rad/s", "Speed error of the controller: speed.setpoint - control.filteredSpeed"),
    output("control.filteredSpeed", Output::FilteredSpeed, "rad/s",
        "Filtered measured speed that the speed PI acts on (shaft.speed when control.speedFilterTimeConstant = 0)"),
    flag_output("control.torqueLimited", Output::TorqueLimited, "True while the torque reference is at control.torqueLimit"),
    flag_output("control.voltageLimited", Output::VoltageLimited, "True while the armature voltage is at supply.voltage"),
    output("energy.electrical", Output::ElectricalEnergy, "J", "Electrical energy drawn from the supply since the start, integral of u i dt"),
    output("energy.shaft", Output::ShaftEnergy, "J",
        "Mechanical energy delivered at the shaft since the start, integral of shaft.torque times shaft.speed dt (speed held per step)"),
    output("energy.copperLoss", Output::CopperLoss, "J", "Copper loss since the start, integral of R i^2 dt"),
    output("energy.viscousLoss", Output::ViscousLoss, "J", "Viscous loss since the start, integral of b w^2 dt"),
]);

/// The table. Value reference of `VARS[i]` = `i`.
pub static VARS: [Var; N] = ALL;

/// The specs alone, in table order (what [`fmi_cs::CoSimModel::variables`] returns).
pub static SPECS: [VariableSpec; N] = specs(ALL);

/// The entry with value reference `vr`.
pub fn by_vr(vr: u32) -> Option<&'static Var> {
    fmi_cs::table::by_vr(&VARS, vr)
}

/// The entry named `name`.
pub fn by_name(name: &str) -> Option<&'static Var> {
    fmi_cs::table::by_name(&VARS, name)
}

/// The table entry bound to `b`.
pub fn vr_of(b: Bind) -> u32 {
    VARS.iter()
        .position(|v| v.bind == b)
        .expect("every binding is in the table") as u32
}

/// Counts by causality: (parameters, inputs, outputs).
pub fn counts() -> (usize, usize, usize) {
    fmi_cs::table::counts(&VARS)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_is_valid_and_numbered() {
        fmi_cs::table::check_rows(&VARS, &SPECS, |b| matches!(b, Bind::Output(_))).unwrap();
        assert_eq!(counts(), (13, 2, 13));
    }
}
