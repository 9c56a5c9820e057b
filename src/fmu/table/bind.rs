//! What a row of the gearbox FMU's variable table binds its variable to ([`Bind`]): a
//! configuration key, an input of the simulation or a field of its outputs.

use crate::fmi::table::{Binding, TableVar};

/// Where a variable's value comes from or goes to.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Bind {
    /// A parameter written to this dotted configuration key (`Config::with_overrides`), in
    /// the key's own unit.
    Config(&'static str),
    /// A parameter at a configuration key the system file leaves out for the build to derive
    /// (a gear's mass and inertias from its disc, the ISO/TR 10064-2 backlash of a pair): its
    /// start value is the derived one, and it is written onto the key only when set to another
    /// value, so that a changed tooth count still derives the mass.
    ConfigDerived(&'static str),
    /// Element `i` (0-based) of the array at this configuration key. Transmission-error
    /// harmonics with zero amplitude after the last non-zero one are dropped.
    ConfigArray(&'static str, usize),
    /// `boundary.torsion`, where `"auto"` follows the drive (see [`super::build_config`]).
    Boundary,
    /// `drive`: the drive mode as an Integer code (1 = speed, 2 = torque,
    /// [`crate::config::Drive::code`]), written to `simulation.drive` as its name. An Integer,
    /// not a String, so that SSP hosts apply it from a parameter set (OMSimulator applies
    /// Real, Integer and Boolean values only).
    Drive,
    /// `energy.accounting`: the torque drive's energy accounting on or off (not a
    /// configuration key; it costs about a third of a step, so it is off unless asked for).
    EnergyAccounting,
    /// An input of the simulation, held over each communication step.
    Input(Input),
    /// A field of the simulation's outputs.
    Output(Output),
}

/// The three inputs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Input {
    /// Input shaft speed, rad/s.
    Speed,
    /// Input torque, N m.
    Torque,
    /// Output load torque, N m.
    LoadTorque,
}

/// The outputs (stage, bearing and shaft indices are 0-based; axis 0 = y (v), 1 = z (w)).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Output {
    MeshForce(usize),
    TransmissionError(usize),
    MeshStiffness(usize),
    BearingForce(usize, usize),
    BearingAcceleration(usize, usize),
    ShaftSpeed(usize),
    ShaftAngle(usize),
    InputTorque,
    ContactLoss,
    /// An energy or power of the torque drive's accounting.
    Energy(EnergyOutput),
    /// Largest mesh force of a stage over the last communication step's internal steps.
    MeshForceStepMax(usize),
    /// Time mean of a stage's mesh force over the last communication step.
    MeshForceStepMean(usize),
    /// Contact state of a stage: -1 back flank, 0 free, 1 drive flank (Integer).
    ContactState(usize),
    /// Impacts of a stage (drive-flank re-contacts and back-flank hits) since the start
    /// (Integer).
    Impacts(usize),
    /// Fraction of the last communication step without drive-flank contact.
    SeparationFraction(usize),
}

/// The energy accounting outputs ([`crate::dynamics::Energies`]; torque drive only).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EnergyOutput {
    Input,
    Output,
    Damping,
    Excitation,
    Kinetic,
    Potential,
    InputPower,
    OutputPower,
}

/// One FMI variable: its spec and its [`Bind`].
pub type Var = TableVar<Bind>;

impl Binding for Bind {
    type Output = Output;
    fn output(self) -> Option<Output> {
        let Bind::Output(o) = self else { return None };
        Some(o)
    }
}
