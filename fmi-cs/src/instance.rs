//! One FMU instance, in safe Rust and independent of the standard: the state machine, argument
//! rules, status escalation, time keeping and FMU states. The two ABIs ([`super::ffi`] for FMI
//! 2.0, [`super::ffi3`] for FMI 3.0) only convert C arguments and call in here; the instance
//! knows its [`Standard`] only to name functions and states in log lines the way its importer
//! calls them, and to pick that standard's row of the state table. The FMI 2 status queries
//! are in [`super::status2`].
//!
//! Over 700 lines on purpose: the state table check, the status escalation and every operation
//! they guard (life cycle, variables, stepping, FMU states) share the instance's private
//! fields; one file keeps the rule of each operation next to the state changes it makes.

use std::any::Any;
use std::ffi::CString;
use std::os::raw::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;

use super::cosim::{CoSimModel, Experiment, ModelError, Phase};
use super::description::Standard;
use super::logger::{to_c_string, LogSink, Logger};
use super::machine::{Failure, Function, MachineState};
use super::resources;
use super::state::Snapshot;
use super::types::{self, Status};
use super::variables::{validate_table, Value, ValueRef, VarType, VariableIndex, VariableSpec};
use super::xml3::TIME_VR;

/// Relative tolerance on `currentCommunicationPoint` (times max(|t|, h)).
pub const TIME_REL_TOL: f64 = 1e-9;
/// Absolute tolerance on `currentCommunicationPoint`, s.
pub const TIME_ABS_TOL: f64 = 1e-12;

/// The `fmi2Instantiate` / `fmi3InstantiateCoSimulation` arguments, already converted from C
/// (strings copied by the caller).
#[derive(Clone, Copy, Debug)]
pub struct InstantiateArgs<'a> {
    pub standard: Standard,
    /// `None` when the importer passed NULL.
    pub instance_name: Option<&'a str>,
    /// FMI 2 `fmuType` (FMI 3: always co-simulation, the ABI has one function per type).
    pub fmu_type: types::fmi2Type,
    /// FMI 2 GUID / FMI 3 instantiation token.
    pub guid: Option<&'a str>,
    /// FMI 2 resource URI (`file:`), FMI 3 resource path (a directory).
    pub resource_location: Option<&'a str>,
    pub logging_on: bool,
    /// FMI 3 `eventModeUsed` (the FMU has no Event Mode: must be false).
    pub event_mode_used: bool,
    /// FMI 3 `nRequiredIntermediateVariables` (no intermediate update: must be 0).
    pub required_intermediate: usize,
}

impl<'a> InstantiateArgs<'a> {
    /// FMI 2 arguments (no FMI 3 flags).
    pub fn fmi2(
        instance_name: Option<&'a str>,
        fmu_type: types::fmi2Type,
        guid: Option<&'a str>,
        resource_location: Option<&'a str>,
        logging_on: bool,
    ) -> Self {
        InstantiateArgs {
            standard: Standard::Fmi2,
            instance_name,
            fmu_type,
            guid,
            resource_location,
            logging_on,
            event_mode_used: false,
            required_intermediate: 0,
        }
    }
}

/// One instance of model `M`.
pub struct Instance<M: CoSimModel> {
    standard: Standard,
    logger: Logger,
    resource_dir: Option<PathBuf>,
    index: VariableIndex,
    machine: MachineState,
    experiment: Experiment,
    /// The communication point the next `fmi2DoStep` must start from, s.
    time: f64,
    last_successful_time: f64,
    model: M,
    /// Strings returned by the last `fmi2GetString` (valid until the next one).
    strings: Vec<CString>,
}

/// The text of a panic payload.
pub fn panic_message(payload: &(dyn Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "(non-string panic payload)".to_string()
    }
}

impl<M: CoSimModel> Instance<M> {
    /// `fmi2Instantiate` / `fmi3InstantiateCoSimulation`. `None` (after logging the reason)
    /// for an empty name, another `fmuType` than co-simulation, FMI 3 event mode or
    /// intermediate variables requested, a wrong GUID / token, an invalid variable table, or a
    /// model that cannot be created (including a panic in [`CoSimModel::new`]).
    pub fn instantiate(args: InstantiateArgs<'_>, sink: Option<Box<dyn LogSink>>) -> Option<Self> {
        let name = args.instance_name.unwrap_or("");
        let std = args.standard;
        let mut logger = Logger::new(name, sink, args.logging_on);
        let func = match std {
            Standard::Fmi2 => "fmi2Instantiate",
            Standard::Fmi3 => "fmi3InstantiateCoSimulation",
        };
        let (guid_name, guid_desc) = match std {
            Standard::Fmi2 => ("fmuGUID", "GUID"),
            Standard::Fmi3 => ("instantiationToken", "instantiation token"),
        };
        let refuse = |logger: &mut Logger, msg: String| {
            logger.log(Status::Error, &format!("{func}: {msg}"));
            None
        };
        if name.trim().is_empty() {
            return refuse(
                &mut logger,
                "instanceName is NULL, empty or only white space".into(),
            );
        }
        if args.event_mode_used {
            return refuse(
                &mut logger,
                "eventModeUsed = true is not supported: this FMU has no Event Mode (hasEventMode = false)".into(),
            );
        }
        if args.required_intermediate > 0 {
            return refuse(
                &mut logger,
                format!(
                    "nRequiredIntermediateVariables = {} is not supported: this FMU provides no intermediate update \
                     (providesIntermediateUpdate = false), so it must be 0",
                    args.required_intermediate
                ),
            );
        }
        if args.fmu_type != types::fmi2CoSimulation {
            return refuse(
                &mut logger,
                format!(
                    "fmuType = {} is not supported: this FMU implements co-simulation only (fmi2CoSimulation = 1)",
                    args.fmu_type
                ),
            );
        }
        let Some(guid) = args.guid else {
            return refuse(&mut logger, format!("{guid_name} is NULL"));
        };
        let resource_dir = match args.resource_location {
            None | Some("") => None,
            Some(uri) => match resources::resource_dir_in(std, uri) {
                Ok(p) => Some(p),
                Err(e) => {
                    logger.log(
                        Status::Warning,
                        &format!("{func}: {e}; continuing without resources"),
                    );
                    None
                }
            },
        };
        let model = match catch_unwind(AssertUnwindSafe(|| M::new(resource_dir.as_deref()))) {
            Ok(Ok(m)) => m,
            Ok(Err(e)) => {
                return refuse(
                    &mut logger,
                    format!("model {} not created: {e}", M::MODEL_IDENTIFIER),
                )
            }
            Err(p) => {
                return refuse(
                    &mut logger,
                    format!(
                        "panic while creating model {}: {}",
                        M::MODEL_IDENTIFIER,
                        panic_message(&*p)
                    ),
                )
            }
        };
        // the GUID and the table are the instance's: they follow from its resources
        if guid != model.guid() {
            return refuse(
                &mut logger,
                format!(
                    "{guid_name} {guid:?} does not match this FMU's {guid_desc} {:?}",
                    model.guid()
                ),
            );
        }
        if let Err(e) = validate_table(model.table()) {
            return refuse(
                &mut logger,
                format!(
                    "invalid variable table of model {}: {e}",
                    M::MODEL_IDENTIFIER
                ),
            );
        }
        logger.trace(|| {
            format!(
                "{func}: model {} instance {name:?}, resources {}",
                M::MODEL_IDENTIFIER,
                resources::display(resource_dir.as_deref())
            )
        });
        Some(Instance {
            standard: std,
            logger,
            resource_dir,
            index: VariableIndex::new(model.table()),
            machine: MachineState::Instantiated,
            experiment: Experiment::default(),
            time: 0.0,
            last_successful_time: 0.0,
            model,
            strings: Vec::new(),
        })
    }

    pub fn machine(&self) -> MachineState {
        self.machine
    }
    pub fn standard(&self) -> Standard {
        self.standard
    }
    /// The C name of `func` in this instance's standard.
    pub fn fname(&self, func: Function) -> &'static str {
        func.name_in(self.standard)
    }
    /// The time of the last completed communication point, s.
    pub fn last_successful_time(&self) -> f64 {
        self.last_successful_time
    }
    pub fn time(&self) -> f64 {
        self.time
    }
    pub fn model(&self) -> &M {
        &self.model
    }
    pub fn experiment(&self) -> Experiment {
        self.experiment
    }
    pub fn resource_dir(&self) -> Option<&std::path::Path> {
        self.resource_dir.as_deref()
    }
    pub fn instance_name(&self) -> String {
        self.logger.instance_name().to_string_lossy().into_owned()
    }
    pub fn log(&mut self, status: Status, message: &str) {
        self.logger.log(status, message);
    }

    /// Logs the model's pending warnings and information (see [`CoSimModel::take_warnings`],
    /// [`CoSimModel::take_infos`]).
    fn log_model_warnings(&mut self, func: Function) {
        let name = self.fname(func);
        for w in self.model.take_warnings() {
            self.logger.model_warning(&format!("{name}: {w}"));
        }
        for i in self.model.take_infos() {
            self.logger.log(Status::OK, &format!("{name}: {i}"));
        }
    }

    /// Runs `body` as function `func`: refuses it when the state table forbids it, then turns
    /// a [`Failure`] into the returned status, the log line and the state change. This is the
    /// one place where statuses escalate.
    pub fn call<T>(
        &mut self,
        func: Function,
        body: impl FnOnce(&mut Self) -> Result<T, Failure>,
    ) -> Result<T, Status> {
        if !func.allowed(self.standard, self.machine) {
            let state = self.machine.name_in(self.standard);
            let failure = match func {
                Function::CancelStep => Failure::Refused(format!(
                    "no step is in progress (fmi2DoStep never returns fmi2Pending) (state: {state})"
                )),
                Function::Unsupported(_, rule) => Failure::Refused(rule.to_string()),
                _ => Failure::Refused(format!("illegal call sequence (state: {state})")),
            };
            return Err(self.settle(func, failure));
        }
        body(self).map_err(|f| self.settle(func, f))
    }

    fn settle(&mut self, func: Function, failure: Failure) -> Status {
        let name = self.fname(func);
        let free = match self.standard {
            Standard::Fmi2 => "fmi2FreeInstance",
            Standard::Fmi3 => "fmi3FreeInstance",
        };
        match failure {
            Failure::Refused(m) => {
                self.logger.log(Status::Error, &format!("{name}: {m}"));
                Status::Error
            }
            Failure::Failed(m) => {
                if self.machine != MachineState::Fatal {
                    self.machine = MachineState::Error;
                }
                let state = self.machine.name_in(self.standard);
                self.logger.log(
                    Status::Error,
                    &format!("{name}: {m} (instance is now in state {state})"),
                );
                Status::Error
            }
            Failure::Fatal(m) => {
                self.machine = MachineState::Fatal;
                self.logger.log(
                    Status::Fatal,
                    &format!("{name}: {m} (instance is now in state Fatal; only {free} remains)"),
                );
                Status::Fatal
            }
            Failure::Discard(m) => {
                self.logger.log(Status::Discard, &format!("{name}: {m}"));
                Status::Discard
            }
        }
    }

    /// After a panic caught around `func`: the instance enters Error, or Fatal when the panic
    /// hit one of the recovery functions (`fmi2Reset`, `fmi2SetFMUstate`).
    pub fn panicked(&mut self, func: Function, payload: &(dyn Any + Send)) -> Status {
        let msg = format!("panic in model code: {}", panic_message(payload));
        let failure = match func {
            Function::Reset | Function::SetFMUstate => Failure::Fatal(msg),
            _ => Failure::Failed(msg),
        };
        self.settle(func, failure)
    }

    // ----- life cycle -------------------------------------------------------------------

    pub fn set_debug_logging(
        &mut self,
        logging_on: bool,
        categories: &[&str],
    ) -> Result<(), Failure> {
        self.logger
            .set_debug_logging(logging_on, categories)
            .map_err(Failure::Refused)
    }

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<(), Failure> {
        if !start.is_finite() {
            return Err(Failure::refused(format!(
                "startTime must be finite, got {start}"
            )));
        }
        if let Some(tol) = tolerance {
            if !(tol.is_finite() && tol > 0.0) {
                return Err(Failure::refused(format!(
                    "tolerance must be finite and > 0, got {tol}"
                )));
            }
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return Err(Failure::refused(format!(
                    "stopTime must be finite and >= startTime = {start}, got {stop}"
                )));
            }
        }
        self.logger.trace(|| {
            format!(
                "{}: start {start}, stop {stop:?}, tolerance {tolerance:?}",
                Function::SetupExperiment.name_in(self.standard)
            )
        });
        self.experiment = Experiment {
            start_time: start,
            stop_time: stop,
            tolerance,
        };
        self.time = start;
        self.last_successful_time = start;
        Ok(())
    }

    pub fn enter_initialization(&mut self) -> Result<(), Failure> {
        let experiment = self.experiment;
        self.model
            .enter_initialization(&experiment)
            .map_err(|e| Failure::Failed(e.to_string()))?;
        self.machine = MachineState::InitializationMode;
        let name = self.fname(Function::EnterInitializationMode);
        self.logger.trace(|| name.into());
        Ok(())
    }

    pub fn exit_initialization(&mut self) -> Result<(), Failure> {
        self.model
            .exit_initialization()
            .map_err(|e| Failure::Failed(format!("initialization failed: {e}")))?;
        self.log_model_warnings(Function::ExitInitializationMode);
        self.machine = MachineState::StepComplete;
        let name = self.fname(Function::ExitInitializationMode);
        self.logger.trace(|| name.into());
        Ok(())
    }

    pub fn terminate(&mut self) -> Result<(), Failure> {
        self.machine = MachineState::Terminated;
        let name = self.fname(Function::Terminate);
        self.logger.trace(|| format!("{name} at t = {}", self.time));
        Ok(())
    }

    /// Back to exactly the state after `fmi2Instantiate`: a new model with start values,
    /// time 0, default experiment, the logging setting of instantiation.
    pub fn reset(&mut self) -> Result<(), Failure> {
        let model = M::new(self.resource_dir.as_deref())
            .map_err(|e| Failure::Failed(format!("model not re-created: {e}")))?;
        self.model = model;
        self.machine = MachineState::Instantiated;
        self.experiment = Experiment::default();
        self.time = 0.0;
        self.last_successful_time = 0.0;
        self.strings.clear();
        self.logger.reset();
        let name = self.fname(Function::Reset);
        self.logger.trace(|| name.into());
        Ok(())
    }

    // ----- variables --------------------------------------------------------------------

    fn phase(&self) -> Phase {
        match self.machine {
            MachineState::Instantiated => Phase::Instantiated,
            MachineState::InitializationMode => Phase::Initialization,
            // The state table admits set calls only in the three phases.
            _ => Phase::Step,
        }
    }

    fn get_each<T>(
        &self,
        ty: VarType,
        vrs: &[ValueRef],
        out: &mut [T],
        get: impl Fn(&M, ValueRef) -> Result<T, ModelError>,
    ) -> Result<(), Failure> {
        debug_assert_eq!(vrs.len(), out.len());
        for (&vr, slot) in vrs.iter().zip(out.iter_mut()) {
            let spec = self.index.lookup(ty, vr).map_err(Failure::Refused)?;
            *slot = get(&self.model, vr).map_err(|e| {
                Failure::Refused(format!("the model could not report {}: {e}", spec.label()))
            })?;
        }
        Ok(())
    }

    fn set_each<T: Copy + std::fmt::Display>(
        &mut self,
        ty: VarType,
        vrs: &[ValueRef],
        values: &[T],
        check: impl Fn(&VariableSpec, T) -> Result<(), String>,
        set: impl Fn(&mut M, ValueRef, T, Phase) -> Result<(), ModelError>,
    ) -> Result<(), Failure> {
        debug_assert_eq!(vrs.len(), values.len());
        let phase = self.phase();
        // All table rules first, so that a refused call changes nothing.
        for (&vr, &v) in vrs.iter().zip(values) {
            let spec = self.index.lookup(ty, vr).map_err(Failure::Refused)?;
            spec.check_settable(phase, self.standard)
                .map_err(|rule| Failure::Refused(format!("cannot set {}: {rule}", spec.label())))?;
            check(spec, v).map_err(|rule| {
                Failure::Refused(format!("cannot set {} to {v}: {rule}", spec.label()))
            })?;
        }
        for (i, (&vr, &v)) in vrs.iter().zip(values).enumerate() {
            set(&mut self.model, vr, v, phase).map_err(|e| {
                let spec = self.index.lookup(ty, vr).expect("checked above");
                let partial = if i > 0 {
                    " (the values before it in this call were applied)"
                } else {
                    ""
                };
                Failure::Refused(format!(
                    "the model rejected {} = {v}: {e}{partial}",
                    spec.label()
                ))
            })?;
        }
        Ok(())
    }

    /// Reals; in FMI 3 also the independent variable `time` ([`TIME_VR`]: the communication
    /// time, s).
    pub fn get_reals(&self, vrs: &[ValueRef], out: &mut [f64]) -> Result<(), Failure> {
        if self.standard == Standard::Fmi3 && vrs.contains(&TIME_VR) {
            for (vr, slot) in vrs.iter().zip(out.iter_mut()) {
                if *vr == TIME_VR {
                    *slot = self.time;
                } else {
                    self.get_each(
                        VarType::Real,
                        std::slice::from_ref(vr),
                        std::slice::from_mut(slot),
                        |m, vr| m.get_real(vr),
                    )?;
                }
            }
            return Ok(());
        }
        self.get_each(VarType::Real, vrs, out, |m, vr| m.get_real(vr))
    }
    pub fn get_integers(&self, vrs: &[ValueRef], out: &mut [i32]) -> Result<(), Failure> {
        self.get_each(VarType::Integer, vrs, out, |m, vr| m.get_integer(vr))
    }
    /// Booleans as `fmi2Boolean` (1 / 0).
    pub fn get_booleans(&self, vrs: &[ValueRef], out: &mut [i32]) -> Result<(), Failure> {
        self.get_each(VarType::Boolean, vrs, out, |m, vr| {
            m.get_boolean(vr).map(i32::from)
        })
    }
    /// Booleans as FMI 3 `fmi3Boolean` bytes (1 / 0).
    pub fn get_booleans_u8(&self, vrs: &[ValueRef], out: &mut [u8]) -> Result<(), Failure> {
        self.get_each(VarType::Boolean, vrs, out, |m, vr| {
            m.get_boolean(vr).map(u8::from)
        })
    }
    /// Writes pointers to NUL-terminated copies kept in the instance until the next call.
    pub fn get_strings(
        &mut self,
        vrs: &[ValueRef],
        out: &mut [*const c_char],
    ) -> Result<(), Failure> {
        let mut values = vec![String::new(); vrs.len()];
        self.get_each(VarType::String, vrs, &mut values, |m, vr| m.get_string(vr))?;
        self.strings = values.iter().map(|s| to_c_string(s)).collect();
        for (slot, s) in out.iter_mut().zip(&self.strings) {
            *slot = s.as_ptr();
        }
        Ok(())
    }

    pub fn set_reals(&mut self, vrs: &[ValueRef], values: &[f64]) -> Result<(), Failure> {
        let check = |spec: &VariableSpec, x: f64| {
            if !x.is_finite() {
                return Err("not a finite number".to_string());
            }
            spec.check_range(x)
        };
        self.set_each(VarType::Real, vrs, values, check, |m, vr, x, ph| {
            m.set_real(vr, x, ph)
        })
    }
    pub fn set_integers(&mut self, vrs: &[ValueRef], values: &[i32]) -> Result<(), Failure> {
        let check = |spec: &VariableSpec, i: i32| spec.check_range(f64::from(i));
        self.set_each(VarType::Integer, vrs, values, check, |m, vr, i, ph| {
            m.set_integer(vr, i, ph)
        })
    }
    /// Booleans as `fmi2Boolean` (`i32`) or FMI 3 `fmi3Boolean` bytes (`u8`): non-zero is true.
    pub fn set_booleans<B>(&mut self, vrs: &[ValueRef], values: &[B]) -> Result<(), Failure>
    where
        B: Copy + Default + PartialEq + std::fmt::Display,
    {
        self.set_each(
            VarType::Boolean,
            vrs,
            values,
            |_, _| Ok(()),
            |m, vr, b, ph| m.set_boolean(vr, b != B::default(), ph),
        )
    }
    pub fn set_strings(&mut self, vrs: &[ValueRef], values: &[&str]) -> Result<(), Failure> {
        self.set_each(
            VarType::String,
            vrs,
            values,
            |_, _| Ok(()),
            |m, vr, s, ph| m.set_string(vr, s, ph),
        )
    }

    // ----- stepping ---------------------------------------------------------------------

    /// `fmi2DoStep`: `t` must match the instance's time within
    /// `TIME_REL_TOL * max(|time|, h) + TIME_ABS_TOL`; the model integrates from `t` to
    /// `t + h`, and the next step is expected at `t + h` (the importer's clock, no drift).
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), Failure> {
        if !(h.is_finite() && h > 0.0) {
            return Err(Failure::refused(format!(
                "communicationStepSize must be finite and > 0, got {h}"
            )));
        }
        if !t.is_finite() {
            return Err(Failure::refused(format!(
                "currentCommunicationPoint must be finite, got {t}"
            )));
        }
        let tol = TIME_REL_TOL * self.time.abs().max(h) + TIME_ABS_TOL;
        let diff = t - self.time;
        if diff.abs() > tol {
            return Err(Failure::refused(format!(
                "currentCommunicationPoint = {t} s does not match the FMU time {} s (difference {diff:e} s, \
                 tolerance {tol:e} s); use {} to go back in time",
                self.time,
                self.fname(Function::SetFMUstate)
            )));
        }
        let name = self.fname(Function::DoStep);
        self.logger.trace(|| format!("{name}: t = {t}, h = {h}"));
        self.model.do_step(t, h).map_err(|e| {
            Failure::Failed(format!("step from t = {t} s with h = {h} s failed: {e}"))
        })?;
        self.log_model_warnings(Function::DoStep);
        self.time = t + h;
        self.last_successful_time = self.time;
        Ok(())
    }

    /// For the functions behind capability flags that are false.
    pub fn unsupported(&self, capability: &str) -> Failure {
        Failure::refused(format!(
            "not supported ({capability} = false in modelDescription.xml)"
        ))
    }

    // ----- FMU states -------------------------------------------------------------------

    fn read_all(&self) -> Result<Vec<(ValueRef, Value)>, String> {
        self.index
            .vars()
            .iter()
            .map(|v| {
                let value = match v.var_type {
                    VarType::Real => self.model.get_real(v.vr).map(Value::Real),
                    VarType::Integer => self.model.get_integer(v.vr).map(Value::Integer),
                    VarType::Boolean => self.model.get_boolean(v.vr).map(Value::Boolean),
                    VarType::String => self.model.get_string(v.vr).map(Value::String),
                };
                value
                    .map(|x| (v.vr, x))
                    .map_err(|e| format!("{}: {e}", v.label()))
            })
            .collect()
    }

    /// The current state as bytes (see [`super::state`]).
    pub fn snapshot(&self) -> Result<Vec<u8>, Failure> {
        let values = self
            .read_all()
            .map_err(|e| Failure::refused(format!("cannot record the FMU state: {e}")))?;
        let snap = Snapshot {
            machine: self.machine,
            time: self.time,
            last_successful_time: self.last_successful_time,
            experiment: self.experiment,
            values,
            model: self.model.save_state(),
        };
        Ok(snap.encode(self.model.guid()))
    }

    /// Decodes bytes and checks that they fit this model's table.
    pub fn decode_state(&self, bytes: &[u8]) -> Result<Snapshot, Failure> {
        let snap = Snapshot::decode(bytes, self.model.guid()).map_err(Failure::Refused)?;
        let vars = self.index.vars();
        let fits = snap.values.len() == vars.len()
            && snap
                .values
                .iter()
                .zip(vars)
                .all(|((vr, v), spec)| *vr == spec.vr && v.var_type() == spec.var_type);
        if !fits {
            return Err(Failure::refused(format!(
                "FMU state does not fit the variable table ({} values recorded, the table has {})",
                snap.values.len(),
                vars.len()
            )));
        }
        if matches!(snap.machine, MachineState::Error | MachineState::Fatal) {
            return Err(Failure::refused(format!(
                "FMU state was recorded in state {}",
                snap.machine
            )));
        }
        Ok(snap)
    }

    /// `fmi2SetFMUstate`: all or nothing. The model's bytes are restored, then every variable
    /// is read back and compared bit for bit with the recorded values; on any mismatch the
    /// previous model state is put back (Fatal if even that fails).
    pub fn restore(&mut self, bytes: &[u8]) -> Result<(), Failure> {
        let snap = self.decode_state(bytes)?;
        let backup = self.model.save_state();
        let outcome = self
            .model
            .restore_state(&snap.model)
            .map_err(|e| e.to_string())
            .and_then(|()| {
                let now = self.read_all()?;
                for (((_, was), (_, is)), spec) in
                    snap.values.iter().zip(&now).zip(self.index.vars())
                {
                    if !was.same_bits(is) {
                        return Err(format!(
                        "after restoring, the model reports {} = {is} but the state recorded {was}",
                        spec.label()
                    ));
                    }
                }
                Ok(())
            });
        if let Err(msg) = outcome {
            return match self.model.restore_state(&backup) {
                Ok(()) => Err(Failure::refused(format!("FMU state not restored: {msg}"))),
                Err(e) => Err(Failure::Fatal(format!(
                    "FMU state not restored ({msg}), and the previous state could not be put back: {e}"
                ))),
            };
        }
        self.machine = snap.machine;
        self.time = snap.time;
        self.last_successful_time = snap.last_successful_time;
        self.experiment = snap.experiment;
        let (name, std) = (self.fname(Function::SetFMUstate), self.standard);
        self.logger.trace(|| {
            format!(
                "{name}: state {} at t = {}",
                snap.machine.name_in(std),
                snap.time
            )
        });
        Ok(())
    }
}

#[cfg(test)]
#[path = "instance_tests.rs"]
mod tests;
