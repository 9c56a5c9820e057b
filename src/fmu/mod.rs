//! The two-stage gearbox as an FMI 2.0 Co-Simulation FMU, on the generic layer [`crate::fmi`].
//!
//! ```text
//! table.rs        the variable table generated from the system: spec (XML) + binding
//!                 (config key / input / output)
//! system.rs       the system of an instance: resources/system.toml or the paper's; its
//!                 model name, GUID (a hash of the system) and table, built once per process
//! mod.rs          GearboxFmu: values of parameters and inputs, config built from them in
//!                 exit_initialization, Simulation stepped in do_step, FMU states
//! configure.rs    the configuration the values describe, errors naming the variable
//! state_bytes.rs  the bytes of an FMU state's model part (writer and reader)
//! description.rs  modelDescription.xml, documentation/index.html, README table (from the table)
//! item_words.rs   the documentation page's words for a system file's items
//! schematic.rs    the schematic of the documentation: the drawing of the FMU's own system
//! step_resolution.rs  the warnings when the input speed rises above what solver.timeStep resolves
//!                 and when the communication step samples a mesh less than twice per period
//! package.rs      the archives of a system: documents, library, resources/system.toml
//! exports.rs      export_fmi2!/export_fmi3!(GearboxFmu): the C symbols of both standards
//! ```
//!
//! Life cycle: `fmi2Instantiate` reads the system from the archive's `resources/system.toml`
//! (the paper's gearbox without one) and holds the start values of its table. Parameters and
//! inputs are stored as set. `fmi2ExitInitializationMode`
//! writes every parameter onto its configuration key (`Config::with_overrides`), the input
//! values onto `load.input_speed_rpm` / `load.output_torque_n_m`, chooses the torsional
//! boundary for the drive, validates and builds the [`Gearbox`] and its [`Simulation`] (which
//! starts from the static solution). Each `fmi2DoStep` hands the current inputs to the
//! simulation and advances it by exactly h (internal Newmark steps of `solver.timeStep`, the
//! last one shortened).
//!
//! Tunable parameters (transmission-error harmonics, mesh damping, backlash, bearing
//! fluctuation, Rayleigh damping) may also be set between steps: each value is checked at
//! the set (through the configuration it makes, so the rules are those of the CLI; a bad value
//! is refused with the rule and changes nothing) and applied to the simulation at the start of
//! the next `fmi2DoStep` ([`Simulation::set_tunables`]: new Rayleigh coefficients refactorise
//! once).

pub mod description;
pub mod exports;
pub mod package;
pub mod schematic;
pub mod system;
pub mod table;

mod configure;
mod item_words;
mod state_bytes;
mod step_resolution;

pub use configure::{build_config, var_for_key};
use configure::{input_value, model_error, string_of};
use state_bytes::{put_value, Bytes};
use step_resolution::{MeshSampling, StepResolution};

use std::path::{Path, PathBuf};

use crate::config::{Config, Drive};
use crate::dynamics::contact::ContactState;
use crate::dynamics::sampling::MeshHarmonics;
pub use crate::dynamics::{Outputs, Simulation, Tunables};
use crate::fmi::table::{entry, get_boolean, get_real, real_of, settable, start_values};
use crate::fmi::variables::Value;
use crate::fmi::{CoSimModel, ModelError, Phase, ValueRef, VarType, VariableSpec};
use crate::gearbox::Gearbox;
use system::FmuSystem;
use table::{Bind, EnergyOutput, Input, Output, Table, Var};

/// `modelIdentifier`: the shared library is `binaries/linux64/TwoStageGearbox.so`.
pub const MODEL_IDENTIFIER: &str = "TwoStageGearbox";

/// The GUID of the paper's gearbox (`systems/paper.toml`, the system of an archive without
/// a system file): [`system::guid_of`] of its name, configuration and table, kept here as a
/// constant for the layer; the test `fmu_description::guid_is_the_hash_of_the_paper_system`
/// fails until it is updated after a change of the paper's system or of its table.
pub const GUID: &str = "{7b6eac45-80dc-de10-ccbd-dddcf3749fba}";

/// The fingerprint of the paper's variable table ([`crate::fmi::variables::table_fingerprint`]).
pub fn table_fingerprint() -> u64 {
    table::paper().fingerprint()
}

/// Version of the model part of an FMU state ([`GearboxFmu::save_state`]). 2: the tunable
/// values at initialisation follow the initial inputs.
const STATE_VERSION: u32 = 2;

/// Table positions (= value references) of the tunable parameters of the paper's table.
pub fn tunable_indices() -> impl Iterator<Item = usize> {
    table::paper().tunable_indices()
}

/// The input values at `fmi2ExitInitializationMode` (they set the static start solution).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InitialInputs {
    /// rad/s.
    pub speed: f64,
    /// N m.
    pub torque: f64,
    /// N m.
    pub load_torque: f64,
}

/// One running simulation and the configuration it was built from.
struct Run {
    init: InitialInputs,
    /// The tunable values at initialisation (table order of [`Table::tunable_indices`]): with
    /// `init` and the fixed parameters they give `config`.
    init_tunables: Vec<Value>,
    config: Config,
    sim: Simulation,
    /// Outputs at the last communication point that passed [`Simulation::check_state`].
    last_good: Outputs,
    /// After a failed step: the outputs reported from then on (`last_good` at the failure).
    failed: Option<Outputs>,
    /// Mesh harmonics of the gearbox (the internal-step rule of tunable changes).
    harmonics: MeshHarmonics,
    /// The communication step against the mesh frequencies (a warning once per run).
    sampling: MeshSampling,
    /// The highest input speed `solver.timeStep` resolves (a warning at each crossing).
    resolution: StepResolution,
    /// Table position of `input.speed` (read at every step).
    speed_index: usize,
}

/// The gearbox FMU model.
pub struct GearboxFmu {
    /// The system: its configuration and variable table.
    system: &'static FmuSystem,
    /// Value of every table entry (outputs: unused placeholders), index = value reference.
    values: Vec<Value>,
    resources: Option<PathBuf>,
    run: Option<Run>,
    /// Warnings for the layer to log ([`CoSimModel::take_warnings`]).
    warnings: Vec<String>,
    /// Information for the layer to log ([`CoSimModel::take_infos`]).
    infos: Vec<String>,
    /// A tunable parameter was set since the last step: apply at the next one.
    tunables_pending: bool,
}

impl GearboxFmu {
    /// The configuration the current parameter and input values describe.
    pub fn config(&self) -> Result<Config, ModelError> {
        build_config(
            self.table(),
            &self.system.config,
            &self.values,
            self.current_inputs(),
            self.resources.as_deref(),
        )
    }

    /// The variable table of the instance's system.
    fn table(&self) -> &'static Table {
        &self.system.table
    }

    /// The instance's system.
    pub fn system(&self) -> &'static FmuSystem {
        self.system
    }

    fn current_inputs(&self) -> InitialInputs {
        let t = self.table();
        InitialInputs {
            speed: input_value(t, &self.values, Input::Speed),
            torque: input_value(t, &self.values, Input::Torque),
            load_torque: input_value(t, &self.values, Input::LoadTorque),
        }
    }

    fn start_run(&self, init: InitialInputs) -> Result<Run, ModelError> {
        self.start_run_with(&self.values, init)
    }

    /// A run built from the parameter `values` (table order) and the initial inputs.
    fn start_run_with(&self, values: &[Value], init: InitialInputs) -> Result<Run, ModelError> {
        let table = self.table();
        let config = build_config(
            table,
            &self.system.config,
            values,
            init,
            self.resources.as_deref(),
        )?;
        // the host's step, always explicit here (the command line's automatic 0 is not offered)
        crate::config::validate::check_time_step_range(config.simulation.time_step_s)
            .map_err(|e| model_error(table, e, "time step", values))?;
        let gearbox = Gearbox::new(&config)
            .map_err(|e| model_error(table, e, "gearbox not built", values))?;
        let harmonics = MeshHarmonics::of(&gearbox);
        harmonics
            .check_time_step(config.simulation.time_step_s, config.load.input_speed_rpm)
            .map_err(|e| model_error(table, e, "time step", values))?;
        let mut sim = Simulation::new(&gearbox)
            .map_err(|e| model_error(table, e, "simulation not built", values))?;
        let accounting =
            table.vars.iter().zip(values).any(|(v, x)| {
                v.bind == Bind::EnergyAccounting && matches!(x, Value::Boolean(true))
            });
        if !accounting {
            sim.disable_energy_accounting();
        }
        let last_good = sim.outputs().clone();
        let cycles: Vec<f64> = gearbox
            .train
            .meshes
            .iter()
            .map(|m| m.cycles_per_input_rev)
            .collect();
        let resolution = StepResolution::new(config.simulation.time_step_s, &cycles)
            .named(&self.system.meshes, &cycles);
        let mut run = Run {
            init,
            init_tunables: table.tunable_indices().map(|i| values[i].clone()).collect(),
            config,
            sim,
            last_good,
            failed: None,
            harmonics,
            sampling: MeshSampling::new(&cycles, table),
            resolution,
            speed_index: table.input_index(Input::Speed),
        };
        run.apply_inputs(table, &self.values);
        run.sim.check_state().map_err(|e| {
            ModelError::new(format!(
                "the initial (static) state is not usable, the model is singular or ill-conditioned: {e}"
            ))
        })?;
        run.last_good.clone_from(run.sim.outputs());
        Ok(run)
    }

    fn output(&self, o: Output) -> f64 {
        let Some(run) = &self.run else { return 0.0 };
        let out = run.failed.as_ref().unwrap_or(run.sim.outputs());
        match o {
            Output::MeshForce(i) => out.mesh_force_n[i],
            Output::TransmissionError(i) => out.transmission_error_m[i],
            Output::MeshStiffness(i) => out.mesh_stiffness_n_per_m[i],
            Output::BearingForce(b, a) => out.bearing_force_n[b][a],
            Output::BearingAcceleration(b, a) => out.bearing_acceleration_m_s2[b][a],
            Output::ShaftSpeed(s) => out.shaft_speed_rad_s[s],
            Output::ShaftAngle(s) => out.shaft_angle_rad[s],
            Output::InputTorque => out.input_torque_n_m,
            Output::ContactLoss => f64::from(u8::from(out.contact_loss)),
            Output::MeshForceStepMax(i) => run.sim.step_window().max_n[i],
            Output::MeshForceStepMean(i) => run.sim.step_window().mean_n[i],
            Output::ContactState(i) => f64::from(out.contact_state[i].as_i32()),
            Output::Impacts(i) => run.sim.contact_statistics()[i].impacts() as f64,
            Output::SeparationFraction(i) => {
                let f = run.sim.contact_statistics_window()[i].separation_fraction();
                if f.is_finite() {
                    f
                } else {
                    // no step yet: the state now
                    f64::from(u8::from(out.contact_state[i] != ContactState::Drive))
                }
            }
            Output::Energy(e) => {
                let x = run.sim.energies();
                match e {
                    EnergyOutput::Input => x.input_j,
                    EnergyOutput::Output => x.output_j,
                    EnergyOutput::Damping => x.damping_j,
                    EnergyOutput::Excitation => x.excitation_j,
                    EnergyOutput::Kinetic => x.kinetic_j,
                    EnergyOutput::Potential => x.potential_j,
                    EnergyOutput::InputPower => x.input_power_w,
                    EnergyOutput::OutputPower => x.output_power_w,
                }
            }
        }
    }

    /// The tunable values that the current parameter values describe, checked against the
    /// running simulation, and the mesh harmonics they excite (with `rate_rule`, the
    /// time-step rule is checked at the current input speed, as at initialisation). Errors
    /// name the FMU variable, the value and the rule.
    fn pending_tunables(&self, rate_rule: bool) -> Result<(Tunables, MeshHarmonics), ModelError> {
        let run = self
            .run
            .as_ref()
            .ok_or_else(|| ModelError::new("no simulation (not initialised)"))?;
        let table = self.table();
        let config = build_config(
            table,
            &self.system.config,
            &self.values,
            run.init,
            self.resources.as_deref(),
        )?;
        let mut t = Tunables::from_config(&config)
            .map_err(|e| model_error(table, e, "tunable parameters", &self.values))?;
        if config.has_items() {
            // a system file's bearings carry their own ball-pass law, fixed in the FMU (the
            // shared tunable amplitude is the paper layout's [bearing] key): keep it as built
            t.bearing_fluctuation_n_per_m = run.sim.tunables().bearing_fluctuation_n_per_m;
        }
        run.sim
            .check_tunables(&t)
            .map_err(|e| model_error(table, e, "tunable parameters", &self.values))?;
        let harmonics = run.harmonics.with_transmission_error(&t.transmission_error);
        let rpm = match run.config.simulation.drive {
            Drive::Speed => input_value(table, &self.values, Input::Speed),
            Drive::Torque => run.sim.outputs().shaft_speed_rad_s[0],
        }
        .abs()
            * 30.0
            / std::f64::consts::PI;
        if rate_rule {
            harmonics
                .check_time_step(run.config.simulation.time_step_s, rpm)
                .map_err(|e| model_error(table, e, "time step", &self.values))?;
        }
        Ok((t, harmonics))
    }

    /// Checks the tunable values as they now stand (see [`Self::pending_tunables`]).
    fn check_tunables(&self) -> Result<(), ModelError> {
        self.pending_tunables(true).map(|_| ())
    }

    fn entry(&self, ty: VarType, vr: ValueRef) -> Result<&'static Var, ModelError> {
        entry(&self.table().vars, ty, vr)
    }
}

impl Run {
    /// Hands the current inputs to the simulation (held until the next step).
    fn apply_inputs(&mut self, table: &Table, values: &[Value]) {
        match self.config.simulation.drive {
            Drive::Speed => self
                .sim
                .set_input_speed(input_value(table, values, Input::Speed)),
            Drive::Torque => self
                .sim
                .set_input_torque(input_value(table, values, Input::Torque)),
        }
        self.sim
            .set_load_torque(input_value(table, values, Input::LoadTorque));
    }
}

impl CoSimModel for GearboxFmu {
    const MODEL_IDENTIFIER: &'static str = MODEL_IDENTIFIER;
    const GUID: &'static str = GUID;

    fn variables() -> &'static [VariableSpec] {
        &table::paper().specs
    }

    fn table(&self) -> &'static [VariableSpec] {
        &self.system.table.specs
    }

    fn guid(&self) -> &str {
        self.system.guid
    }

    fn new(resources: Option<&Path>) -> Result<Self, ModelError> {
        // The FMU works on the calling thread: dense factorisations run sequentially, so no
        // thread pool is started in the importer's process. (Process-wide for this library's
        // copy of the linear algebra; a host linking the crate as a library is affected too.)
        faer::set_global_parallelism(faer::Par::Seq);
        let system =
            system::from_resources(resources).map_err(|e| ModelError::new(e.to_string()))?;
        Ok(GearboxFmu {
            system,
            values: start_values(&system.table.vars),
            resources: resources.map(Path::to_path_buf),
            run: None,
            warnings: Vec::new(),
            infos: Vec::new(),
            tunables_pending: false,
        })
    }

    fn get_real(&self, vr: ValueRef) -> Result<f64, ModelError> {
        get_real(&self.table().vars, &self.values, vr, |o| self.output(o))
    }

    fn set_real(&mut self, vr: ValueRef, value: f64, phase: Phase) -> Result<(), ModelError> {
        let var = self.entry(VarType::Real, vr)?;
        settable(var)?;
        let i = vr as usize;
        if phase == Phase::Step && var.spec.variability == crate::fmi::Variability::Tunable {
            // checked now, applied at the next fmi2DoStep; refused values change nothing
            let previous = std::mem::replace(&mut self.values[i], Value::Real(value));
            if let Err(e) = self.check_tunables() {
                self.values[i] = previous;
                return Err(e);
            }
            self.tunables_pending = true;
            return Ok(());
        }
        self.values[i] = Value::Real(value);
        Ok(())
    }

    fn get_integer(&self, vr: ValueRef) -> Result<i32, ModelError> {
        let var = self.entry(VarType::Integer, vr)?;
        if let Bind::Output(o) = var.bind {
            return Ok(self.output(o).clamp(i32::MIN as f64, i32::MAX as f64) as i32);
        }
        match self.values[vr as usize] {
            Value::Integer(i) => Ok(i),
            _ => Err(ModelError::unknown_vr(VarType::Integer, vr)),
        }
    }

    fn set_integer(&mut self, vr: ValueRef, value: i32, _phase: Phase) -> Result<(), ModelError> {
        let var = self.entry(VarType::Integer, vr)?;
        settable(var)?;
        self.values[vr as usize] = Value::Integer(value);
        Ok(())
    }

    fn get_boolean(&self, vr: ValueRef) -> Result<bool, ModelError> {
        get_boolean(&self.table().vars, &self.values, vr, |o| self.output(o))
    }

    fn set_boolean(&mut self, vr: ValueRef, value: bool, _phase: Phase) -> Result<(), ModelError> {
        let var = self.entry(VarType::Boolean, vr)?;
        settable(var)?;
        self.values[vr as usize] = Value::Boolean(value);
        Ok(())
    }

    fn get_string(&self, vr: ValueRef) -> Result<String, ModelError> {
        self.entry(VarType::String, vr)?;
        Ok(string_of(&self.values[vr as usize]).to_string())
    }

    fn set_string(&mut self, vr: ValueRef, value: &str, _phase: Phase) -> Result<(), ModelError> {
        self.entry(VarType::String, vr)?;
        self.values[vr as usize] = Value::String(value.to_string());
        Ok(())
    }

    fn exit_initialization(&mut self) -> Result<(), ModelError> {
        let run = self.start_run(self.current_inputs())?;
        self.infos.push(run.sampling.info());
        self.run = Some(run);
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), ModelError> {
        if self.tunables_pending {
            let (tunables, harmonics) = self.pending_tunables(false)?;
            let run = self
                .run
                .as_mut()
                .ok_or_else(|| ModelError::new("no simulation (not initialised)"))?;
            run.sim.set_tunables(&tunables).map_err(|e| {
                model_error(
                    &self.system.table,
                    e,
                    "tunable parameters not applied",
                    &self.values,
                )
            })?;
            run.harmonics = harmonics;
            self.tunables_pending = false;
        }
        let run = self
            .run
            .as_mut()
            .ok_or_else(|| ModelError::new("no simulation (not initialised)"))?;
        run.apply_inputs(&self.system.table, &self.values);
        let speed = match run.config.simulation.drive {
            Drive::Speed => real_of(&self.values[run.speed_index]),
            Drive::Torque => run.sim.outputs().shaft_speed_rad_s[0],
        };
        if let Some(w) = run.resolution.check(speed, t) {
            self.warnings.push(w);
        }
        if let Some(w) = run.sampling.check(speed, h) {
            self.warnings.push(w);
        }
        let result = run.sim.advance(h).and_then(|()| run.sim.check_state());
        if let Err(e) = result {
            let message = format!("gearbox simulation failed at t = {} s: {e}", run.sim.time());
            // The outputs stay those of the last communication point (finite), not the
            // diverged ones: the instance is in state Error and only reset or freed from here.
            run.failed = Some(run.last_good.clone());
            return Err(ModelError::new(message));
        }
        run.last_good.clone_from(run.sim.outputs());
        Ok(())
    }

    fn take_warnings(&mut self) -> Vec<String> {
        std::mem::take(&mut self.warnings)
    }

    fn take_infos(&mut self) -> Vec<String> {
        std::mem::take(&mut self.infos)
    }

    fn save_state(&self) -> Vec<u8> {
        let mut b = Vec::with_capacity(4096);
        b.extend_from_slice(&STATE_VERSION.to_le_bytes());
        b.extend_from_slice(&(self.values.len() as u32).to_le_bytes());
        for v in &self.values {
            put_value(&mut b, v);
        }
        match &self.run {
            None => b.push(0),
            Some(run) => {
                b.push(1);
                for x in [run.init.speed, run.init.torque, run.init.load_torque] {
                    b.extend_from_slice(&x.to_le_bytes());
                }
                for v in &run.init_tunables {
                    put_value(&mut b, v);
                }
                let sim = run.sim.save_state();
                b.extend_from_slice(&(sim.len() as u64).to_le_bytes());
                b.extend_from_slice(&sim);
            }
        }
        b
    }

    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let mut r = Bytes { b: bytes, at: 0 };
        let version = r.u32("version")?;
        if version != STATE_VERSION {
            return Err(ModelError::new(format!(
                "gearbox state version {version}, this FMU reads version {STATE_VERSION}"
            )));
        }
        let table = self.table();
        let n = r.u32("variable count")? as usize;
        if n != table.vars.len() {
            return Err(ModelError::new(format!(
                "gearbox state holds {n} variables, this FMU has {}",
                table.vars.len()
            )));
        }
        let mut values = Vec::with_capacity(n);
        for var in table.vars.iter() {
            let v = r.value(var.spec.name)?;
            if v.var_type() != var.spec.var_type {
                return Err(ModelError::new(format!(
                    "gearbox state: {} is stored as {}",
                    var.spec.label(),
                    v.var_type().name()
                )));
            }
            values.push(v);
        }
        let has_run = r.take(1, "simulation flag")?[0] != 0;
        let restored = if has_run {
            let init = InitialInputs {
                speed: r.f64("initial speed")?,
                torque: r.f64("initial torque")?,
                load_torque: r.f64("initial load torque")?,
            };
            // the parameter values at initialisation: the restored ones with the tunable
            // values of then
            let mut init_values = values.clone();
            for i in table.tunable_indices() {
                let v = r.value(table.vars[i].spec.name)?;
                if v.var_type() != table.vars[i].spec.var_type {
                    return Err(ModelError::new(format!(
                        "gearbox state: the initial {} is stored as {}",
                        table.vars[i].spec.label(),
                        v.var_type().name()
                    )));
                }
                init_values[i] = v;
            }
            let len =
                u64::from_le_bytes(r.take(8, "simulation size")?.try_into().expect("8 bytes"));
            let sim_bytes = r.take(len as usize, "simulation state")?;
            let previous = std::mem::replace(&mut self.values, values);
            let config = build_config(
                table,
                &self.system.config,
                &init_values,
                init,
                self.resources.as_deref(),
            );
            let outcome = (|| -> Result<Run, ModelError> {
                let config = config?;
                let mut run = match self.run.take() {
                    Some(run) if run.config == config && run.init == init => run,
                    _ => self.start_run_with(&init_values, init)?,
                };
                run.sim
                    .restore_state(sim_bytes)
                    .map_err(|e| ModelError::new(format!("simulation state not restored: {e}")))?;
                run.last_good.clone_from(run.sim.outputs());
                run.failed = None;
                Ok(run)
            })();
            match outcome {
                Ok(run) => Some(run),
                Err(e) => {
                    self.values = previous;
                    return Err(e);
                }
            }
        } else {
            self.values = values;
            None
        };
        if r.at != bytes.len() {
            return Err(ModelError::new(format!(
                "gearbox state has {} trailing bytes",
                bytes.len() - r.at
            )));
        }
        self.run = restored;
        // the simulation holds the tunable values it was saved with; values set after the
        // last step (if any) are applied at the next one
        self.tunables_pending = self.run.is_some();
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::table::start_value;

    fn values() -> Vec<Value> {
        table::VARS.iter().map(|v| start_value(&v.spec)).collect()
    }

    fn build_config(
        values: &[Value],
        init: InitialInputs,
        resources: Option<&Path>,
    ) -> Result<Config, ModelError> {
        super::build_config(
            table::paper(),
            &system::paper().config,
            values,
            init,
            resources,
        )
    }

    fn model_error(e: crate::error::Error, what: &str, values: &[Value]) -> ModelError {
        super::model_error(table::paper(), e, what, values)
    }

    fn init() -> InitialInputs {
        InitialInputs {
            speed: table::DEFAULT_SPEED_RAD_S,
            torque: 11.6,
            load_torque: 100.0,
        }
    }

    #[test]
    fn start_values_give_the_paper_configuration() {
        let c = build_config(&values(), init(), None).unwrap();
        let mut paper = Config::default();
        paper.boundary.torsion = crate::config::TorsionBoundary::InputHeld;
        assert!((c.load.input_speed_rpm - 500.0).abs() < 1e-12);
        paper.load.input_speed_rpm = c.load.input_speed_rpm;
        // the FMU's explicit step is the automatic one of its default speed
        paper.resolve_time_step(c.load.input_speed_rpm);
        assert_eq!(c, paper);
    }

    #[test]
    fn bad_values_name_the_variable_value_and_rule() {
        let mut v = values();
        let i = table::by_name("shaft.input.length").unwrap().spec.vr as usize;
        v[i] = Value::Real(-1.0);
        let c = build_config(&v, init(), None).unwrap();
        let e = model_error(Gearbox::new(&c).unwrap_err(), "x", &v).to_string();
        assert!(
            e.starts_with("shaft.input.length = -1") && e.contains("shaft.input.length_m"),
            "{e}"
        );

        let mut v = values();
        let i = table::by_name("shaft.formulation").unwrap().spec.vr as usize;
        v[i] = Value::String("euler".into());
        let e = build_config(&v, init(), None).unwrap_err().to_string();
        assert!(
            e.starts_with("shaft.formulation = \"euler\" rejected"),
            "{e}"
        );

        let mut v = values();
        let i = table::by_name("boundary.torsion").unwrap().spec.vr as usize;
        v[i] = Value::String("output_held".into());
        let e = build_config(&v, init(), None).unwrap_err().to_string();
        assert!(
            e.contains("boundary.torsion") && e.contains("input_held"),
            "{e}"
        );
    }

    #[test]
    fn te_harmonics_are_trimmed_and_kept() {
        let mut v = values();
        let i = table::by_name("stage2.te.amplitude[2]").unwrap().spec.vr as usize;
        v[i] = Value::Real(1e-6);
        let c = build_config(&v, init(), None).unwrap();
        assert_eq!(c.mesh.stage1.te_amplitudes_m, vec![2e-6]);
        assert_eq!(c.mesh.stage2.te_amplitudes_m, vec![2e-6, 1e-6]);
        assert_eq!(c.mesh.stage2.te_phases_deg, vec![0.0, 0.0]);
    }

    #[test]
    fn relief_and_errors_reach_the_ltca_model_and_bad_ones_are_named() {
        let set = |v: &mut Vec<Value>, name: &str, x: Value| {
            let i = table::by_name(name).unwrap().spec.vr as usize;
            v[i] = x;
        };
        let mut v = values();
        set(&mut v, "stage1.mesh.model", Value::String("ltca".into()));
        set(&mut v, "gear.pinion1.tipRelief.amount", Value::Real(4e-6));
        set(
            &mut v,
            "gear.pinion1.tipRelief.shape",
            Value::String("parabolic".into()),
        );
        set(&mut v, "gear.gear1.runout.amount", Value::Real(5e-6));
        set(&mut v, "gear.gear1.pitchError.grade", Value::Integer(7));
        let c = build_config(&v, init(), None).unwrap();
        assert_eq!(c.gear.pinion1.tip_relief.amount_m, 4e-6);
        assert_eq!(c.gear.gear1.errors.accuracy_grade, 7);
        let gb = Gearbox::new(&c).unwrap();
        match &gb.mesh_stiffness[0] {
            crate::excitation::MeshStiffness::Ltca(t) => assert_eq!(t.cycles(), 90),
            other => panic!("{other:?}"),
        }
        // two starts of one relief: the variable, its value and the rule
        let mut v = values();
        set(
            &mut v,
            "gear.pinion2.tipRelief.startLength",
            Value::Real(1e-3),
        );
        set(
            &mut v,
            "gear.pinion2.tipRelief.startDiameter",
            Value::Real(0.05),
        );
        let c = build_config(&v, init(), None).unwrap();
        let e = model_error(Gearbox::new(&c).unwrap_err(), "x", &v).to_string();
        assert!(
            e.starts_with("gear.pinion2.tipRelief.startLength = 0.001")
                && e.contains("given once")
                && e.contains("0.05"),
            "{e}"
        );
        let mut v = values();
        set(&mut v, "gear.gear2.pitchError.grade", Value::Integer(13));
        let c = build_config(&v, init(), None).unwrap();
        let e = model_error(Gearbox::new(&c).unwrap_err(), "x", &v).to_string();
        assert!(e.starts_with("gear.gear2.pitchError.grade = 13"), "{e}");
    }
}
