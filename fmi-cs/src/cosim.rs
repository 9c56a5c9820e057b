//! The interface a co-simulation model implements; the layer turns it into an FMU.

use std::fmt;
use std::path::Path;

pub use super::variables::Phase;
use super::variables::{ValueRef, VarType, VariableSpec};

/// What `fmi2SetupExperiment` told the FMU (defaults if it was not called).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Experiment {
    /// Start time, s (default 0).
    pub start_time: f64,
    /// Stop time, s, if the importer defined one. Never required.
    pub stop_time: Option<f64>,
    /// Relative tolerance, if the importer defined one.
    pub tolerance: Option<f64>,
}

impl Default for Experiment {
    fn default() -> Self {
        Experiment {
            start_time: 0.0,
            stop_time: None,
            tolerance: None,
        }
    }
}

/// A failure reported by the model. The message should name the variable, the value and the
/// rule, e.g. `"stage1.backlash = -0.1 mm rejected: must be >= 0"`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ModelError {
    message: String,
}

impl ModelError {
    pub fn new(message: impl Into<String>) -> Self {
        ModelError {
            message: message.into(),
        }
    }

    /// `"<name> = <value> rejected: <rule>"`.
    pub fn invalid_value(name: &str, value: impl fmt::Display, rule: &str) -> Self {
        ModelError::new(format!("{name} = {value} rejected: {rule}"))
    }

    /// For a value reference the model does not serve (the layer never passes one that is not
    /// in the table, so this means table and model disagree).
    pub fn unknown_vr(ty: VarType, vr: ValueRef) -> Self {
        ModelError::new(format!(
            "the model has no {} variable with value reference {vr}",
            ty.name()
        ))
    }

    pub fn message(&self) -> &str {
        &self.message
    }
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for ModelError {}

/// A co-simulation model. The layer (state machine, argument checks, logging, FMU states)
/// calls these methods only in legal situations:
///
/// - `get_*` / `set_*` only with value references that the table lists with that type;
/// - `set_*` only when [`VariableSpec::check_settable`] allows it in `phase`, with finite Reals
///   inside the table's `[min, max]` (the model adds its own rules and reports them);
/// - `do_step(t, h)` with `h > 0` finite and `t` the communication point of the importer.
///
/// The model must be `Send` (importers such as libcosim instantiate on one thread and step on
/// another) and must keep all its state in `self` (no globals): instances are independent.
pub trait CoSimModel: Sized + Send + 'static {
    /// `modelIdentifier` (also the shared-library name inside the FMU).
    const MODEL_IDENTIFIER: &'static str;
    /// `guid` of a model without resources ([`Self::guid`]): `fmi2Instantiate` refuses any
    /// other.
    const GUID: &'static str;

    /// The one variable table (see [`VariableSpec`]) of a model without resources; an
    /// instance may have its own ([`Self::table`]).
    fn variables() -> &'static [VariableSpec];

    /// The variable table of this instance: by default [`Self::variables`]. A model whose
    /// table follows from its resources (a system file packed in the archive) returns that
    /// one; the layer checks it and indexes it after [`Self::new`].
    fn table(&self) -> &'static [VariableSpec] {
        Self::variables()
    }

    /// The GUID (FMI 2) / instantiation token (FMI 3) of this instance: by default
    /// [`Self::GUID`]; a model whose table follows from its resources returns the one its
    /// model description was written with. `fmi2Instantiate` refuses any other, and FMU
    /// states carry it.
    fn guid(&self) -> &str {
        Self::GUID
    }

    /// A fresh instance holding the start values of the table. `resources` is the FMU's
    /// `resources/` directory when the importer gave a usable `file:` URI.
    fn new(resources: Option<&Path>) -> Result<Self, ModelError>;

    fn get_real(&self, vr: ValueRef) -> Result<f64, ModelError>;
    fn set_real(&mut self, vr: ValueRef, value: f64, phase: Phase) -> Result<(), ModelError>;

    fn get_integer(&self, vr: ValueRef) -> Result<i32, ModelError> {
        Err(ModelError::unknown_vr(VarType::Integer, vr))
    }
    fn set_integer(&mut self, vr: ValueRef, _value: i32, _phase: Phase) -> Result<(), ModelError> {
        Err(ModelError::unknown_vr(VarType::Integer, vr))
    }
    fn get_boolean(&self, vr: ValueRef) -> Result<bool, ModelError> {
        Err(ModelError::unknown_vr(VarType::Boolean, vr))
    }
    fn set_boolean(&mut self, vr: ValueRef, _value: bool, _phase: Phase) -> Result<(), ModelError> {
        Err(ModelError::unknown_vr(VarType::Boolean, vr))
    }
    fn get_string(&self, vr: ValueRef) -> Result<String, ModelError> {
        Err(ModelError::unknown_vr(VarType::String, vr))
    }
    fn set_string(&mut self, vr: ValueRef, _value: &str, _phase: Phase) -> Result<(), ModelError> {
        Err(ModelError::unknown_vr(VarType::String, vr))
    }

    /// `fmi2EnterInitializationMode`: parameters are final from here on (except tunable ones).
    fn enter_initialization(&mut self, _experiment: &Experiment) -> Result<(), ModelError> {
        Ok(())
    }
    /// `fmi2ExitInitializationMode`: compute the consistent initial state and outputs.
    fn exit_initialization(&mut self) -> Result<(), ModelError> {
        Ok(())
    }

    /// Advance the model from `t` to exactly `t + h`, s, with the current inputs.
    /// A numerical failure is an `Err` saying what failed (the FMU then returns fmi2Error).
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), ModelError>;

    /// Warnings the model raised in the last call (each one line), taken by the layer after
    /// `fmi2ExitInitializationMode` and every `fmi2DoStep` and logged with status fmi2Warning
    /// in category `logStatusWarning` (the call itself still returns fmi2OK).
    fn take_warnings(&mut self) -> Vec<String> {
        Vec::new()
    }

    /// Information the model gave in the last call (each one line), taken by the layer like
    /// [`Self::take_warnings`] and logged with status fmi2OK in category `logCalls`, so only
    /// when the importer has debug logging on for it.
    fn take_infos(&mut self) -> Vec<String> {
        Vec::new()
    }

    /// Everything needed to continue bit-for-bit later (parameters, inputs, internal state).
    fn save_state(&self) -> Vec<u8>;
    /// Inverse of [`Self::save_state`]. On `Err` the layer puts the previous state back.
    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), ModelError>;
}
