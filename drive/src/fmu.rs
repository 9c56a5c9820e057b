//! The drive as an FMI 2.0 Co-Simulation model on the generic layer [`fmi_cs`].
//!
//! Parameters (all fixed) are stored as set and turned into [`Params`] (validated, errors
//! naming the variable, its value and the rule) in `fmi2ExitInitializationMode`; the drive then
//! starts at rest (i = 0, x_I = 0). Each `fmi2DoStep(t, h)` takes the held inputs and
//! integrates exactly h ([`Drive::advance`]).

use std::path::Path;

use fmi_cs::table::{entry, get_boolean, get_real, real_of, settable, start_values};
use fmi_cs::variables::Value;
use fmi_cs::{CoSimModel, ModelError, Phase, ValueRef, VarType, VariableSpec};

use crate::motor::{Drive, Params, State};
use crate::table::{self, Bind, Input, Output, Param, VARS};

/// `modelIdentifier`: the shared library is `binaries/linux64/DcMotorDrive.so`.
pub const MODEL_IDENTIFIER: &str = "DcMotorDrive";

/// The FMU's GUID; make a new one whenever the variable table changes (the test
/// `description::guid_follows_the_table` fails until [`TABLE_FINGERPRINT`] is updated too).
pub const GUID: &str = "{3f6a9d02-7c1e-4b85-a9d3-e2b40c7f5a18}";

/// FNV-1a 64 of the table's names, value references, types, causalities and variabilities
/// for which [`GUID`] was made.
pub const TABLE_FINGERPRINT: u64 = 0xf7d6_2dc7_79b0_3223;

/// The fingerprint of the variable table (the framework's [`fmi_cs::variables::table_fingerprint`]).
pub fn table_fingerprint() -> u64 {
    fmi_cs::variables::table_fingerprint(VARS.iter().map(|v| &v.spec))
}

const STATE_MAGIC: &[u8; 8] = b"DCDRV002";

/// The drive FMU model.
pub struct DriveFmu {
    /// Value of every table entry (outputs: placeholders), index = value reference.
    values: Vec<Value>,
    drive: Option<Drive>,
}

/// The parameters the values (table order) describe, validated.
pub fn params_of(values: &[Value]) -> Result<Params, ModelError> {
    let mut p = Params::default();
    for (var, value) in VARS.iter().zip(values) {
        let Bind::Param(which) = var.bind else {
            continue;
        };
        let x = real_of(value);
        match which {
            Param::Resistance => p.resistance_ohm = x,
            Param::Inductance => p.inductance_h = x,
            Param::TorqueConstant => p.torque_constant_n_m_per_a = x,
            Param::Inertia => p.inertia_kg_m2 = x,
            Param::ViscousLoss => p.viscous_n_m_s_per_rad = x,
            Param::SupplyVoltage => p.supply_voltage_v = x,
            Param::Kp => p.kp_n_m_s_per_rad = x,
            Param::Ki => p.ki_n_m_per_rad = x,
            Param::TorqueLimit => p.torque_limit_n_m = x,
            Param::CurrentGain => p.current_gain_ohm = x,
            Param::AntiWindup => p.anti_windup = matches!(value, Value::Boolean(true)),
            Param::TimeStep => p.time_step_s = x,
            Param::SpeedFilterTimeConstant => p.speed_filter_time_constant_s = x,
        }
    }
    p.validate()
        .map_err(|e| ModelError::invalid_value(e.name, e.value, e.rule))?;
    Ok(p)
}

impl DriveFmu {
    fn input(&self, i: Input) -> f64 {
        real_of(&self.values[table::vr_of(Bind::Input(i)) as usize])
    }

    fn apply_inputs(&mut self) {
        let (w_ref, w) = (self.input(Input::Setpoint), self.input(Input::ShaftSpeed));
        if let Some(d) = self.drive.as_mut() {
            d.setpoint_rad_s = w_ref;
            d.speed_rad_s = w;
        }
    }

    fn output(&self, o: Output) -> f64 {
        let Some(d) = &self.drive else { return 0.0 };
        let out = d.outputs();
        let s = &d.state;
        match o {
            Output::ShaftTorque => out.shaft_torque_n_m,
            Output::AirGapTorque => out.air_gap_torque_n_m,
            Output::Current => out.current_a,
            Output::Voltage => out.voltage_v,
            Output::TorqueReference => out.torque_reference_n_m,
            Output::SpeedError => out.speed_error_rad_s,
            Output::FilteredSpeed => out.filtered_speed_rad_s,
            Output::TorqueLimited => f64::from(u8::from(out.torque_limited)),
            Output::VoltageLimited => f64::from(u8::from(out.voltage_limited)),
            Output::ElectricalEnergy => s.electrical_energy_j,
            Output::ShaftEnergy => s.shaft_energy_j,
            Output::CopperLoss => s.copper_loss_j,
            Output::ViscousLoss => s.viscous_loss_j,
        }
    }
}

impl CoSimModel for DriveFmu {
    const MODEL_IDENTIFIER: &'static str = MODEL_IDENTIFIER;
    const GUID: &'static str = GUID;

    fn variables() -> &'static [VariableSpec] {
        &table::SPECS
    }

    fn new(_resources: Option<&Path>) -> Result<Self, ModelError> {
        Ok(DriveFmu {
            values: start_values(&VARS),
            drive: None,
        })
    }

    fn get_real(&self, vr: ValueRef) -> Result<f64, ModelError> {
        get_real(&VARS, &self.values, vr, |o| self.output(o))
    }

    fn set_real(&mut self, vr: ValueRef, value: f64, _phase: Phase) -> Result<(), ModelError> {
        settable(entry(&VARS, VarType::Real, vr)?)?;
        self.values[vr as usize] = Value::Real(value);
        self.apply_inputs();
        Ok(())
    }

    fn get_boolean(&self, vr: ValueRef) -> Result<bool, ModelError> {
        get_boolean(&VARS, &self.values, vr, |o| self.output(o))
    }

    fn set_boolean(&mut self, vr: ValueRef, value: bool, _phase: Phase) -> Result<(), ModelError> {
        settable(entry(&VARS, VarType::Boolean, vr)?)?;
        self.values[vr as usize] = Value::Boolean(value);
        Ok(())
    }

    fn exit_initialization(&mut self) -> Result<(), ModelError> {
        let p = params_of(&self.values)?;
        self.drive =
            Some(Drive::new(p).map_err(|e| ModelError::invalid_value(e.name, e.value, e.rule))?);
        self.apply_inputs();
        // the speed filter starts in steady state at the initial shaft speed
        if let Some(d) = self.drive.as_mut() {
            d.settle_filter();
        }
        Ok(())
    }

    fn do_step(&mut self, _t: f64, h: f64) -> Result<(), ModelError> {
        self.apply_inputs();
        let d = self
            .drive
            .as_mut()
            .ok_or_else(|| ModelError::new("no drive (not initialised)"))?;
        d.advance(h);
        if !(d.state.current_a.is_finite() && d.state.integral_n_m.is_finite()) {
            return Err(ModelError::new(format!(
                "drive state not finite after the step of {h} s (inputs: speed.setpoint = {}, shaft.speed = {})",
                d.setpoint_rad_s, d.speed_rad_s
            )));
        }
        Ok(())
    }

    fn save_state(&self) -> Vec<u8> {
        let mut b = Vec::with_capacity(8 + 9 * VARS.len() + 64);
        b.extend_from_slice(STATE_MAGIC);
        for v in &self.values {
            let x = match v {
                Value::Boolean(x) => f64::from(u8::from(*x)),
                other => real_of(other),
            };
            b.extend_from_slice(&x.to_le_bytes());
        }
        match &self.drive {
            None => b.push(0),
            Some(d) => {
                b.push(1);
                let s = &d.state;
                for x in [
                    s.current_a,
                    s.integral_n_m,
                    s.electrical_energy_j,
                    s.shaft_energy_j,
                    s.copper_loss_j,
                    s.viscous_loss_j,
                    s.filtered_speed_rad_s,
                ] {
                    b.extend_from_slice(&x.to_le_bytes());
                }
                b.extend_from_slice(&s.steps.to_le_bytes());
            }
        }
        b
    }

    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let n = VARS.len();
        let head = 8 + 8 * n + 1;
        if bytes.len() < head || &bytes[..8] != STATE_MAGIC {
            return Err(ModelError::new(
                "drive state rejected: unknown format or version",
            ));
        }
        let word =
            |k: usize| -> [u8; 8] { bytes[8 + 8 * k..16 + 8 * k].try_into().expect("8 bytes") };
        let mut values = Vec::with_capacity(n);
        for (k, var) in VARS.iter().enumerate() {
            let x = f64::from_le_bytes(word(k));
            values.push(match var.spec.var_type {
                VarType::Boolean => Value::Boolean(x != 0.0),
                _ => Value::Real(x),
            });
        }
        let has_drive = bytes[head - 1] != 0;
        let want = if has_drive { head + 8 * 8 } else { head };
        if bytes.len() != want {
            return Err(ModelError::new(format!(
                "drive state rejected: {} bytes, expected {want}",
                bytes.len()
            )));
        }
        let drive = if has_drive {
            let f = |k: usize| {
                f64::from_le_bytes(
                    bytes[head + 8 * k..head + 8 * k + 8]
                        .try_into()
                        .expect("8 bytes"),
                )
            };
            let p = params_of(&values)?;
            let mut d =
                Drive::new(p).map_err(|e| ModelError::invalid_value(e.name, e.value, e.rule))?;
            d.state = State {
                current_a: f(0),
                integral_n_m: f(1),
                electrical_energy_j: f(2),
                shaft_energy_j: f(3),
                copper_loss_j: f(4),
                viscous_loss_j: f(5),
                filtered_speed_rad_s: f(6),
                steps: u64::from_le_bytes(bytes[head + 56..head + 64].try_into().expect("8 bytes")),
            };
            Some(d)
        } else {
            None
        };
        self.values = values;
        self.drive = drive;
        self.apply_inputs();
        Ok(())
    }
}
