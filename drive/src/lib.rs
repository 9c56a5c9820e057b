//! DC motor drive with a PI speed controller, as an FMI 2.0 Co-Simulation FMU
//! (`DcMotorDrive.fmu`) on the workspace's generic FMI layer [`fmi_cs`].
//!
//! ```text
//! motor.rs        the physics: DC motor, speed PI with anti-windup and torque limit, current
//!                 loop with supply-voltage limit; exact sub-steps; energies
//! schedule.rs     input signals over time from an input CSV (interpolated, steps)
//! simulate.rs     the run as a master runs the FMU, without FMI (`drive-simulate`)
//! table.rs        the one variable table (value references, XML, docs, README)
//! fmu.rs          DriveFmu: parameters -> Params at initialisation, do_step, FMU-state bytes
//! description.rs  modelDescription.xml, documentation/index.html, README table
//! exports.rs      export_fmi2!/export_fmi3!(DriveFmu): the C symbols of both standards
//! ```
//!
//! Its shaft port is the gearbox's torque-driven mode: output `shaft.torque` -> gearbox
//! `input.torque`, gearbox `shaft.input.speed` -> input `shaft.speed`. The rotor inertia is
//! the gearbox's `boundary.motorInertia` (see [`motor`]). SI units inside.

pub mod description;
pub mod exports;
pub mod fmu;
pub mod motor;
pub mod schedule;
pub mod simulate;
pub mod table;
