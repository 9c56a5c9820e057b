//! The co-simulation state machine (FMI 2.0.5 section 4.2.4, FMI 3.0.2 sections 2.3 and 4.2
//! without Event Mode): the states, the functions that act on an instance, and the one table of
//! which function is legal in which state, per standard.
//!
//! The two standards share the states (FMI 3's Step Mode is FMI 2's step complete; a failure
//! puts an FMI 3 instance into Terminated, which is kept apart here as `Error` so that a state
//! recorded after a failure is still refused for recovery) and differ in a few rows: FMI 3 reads
//! variables also in Instantiated (the start values) and has functions FMI 2 lacks, which this
//! FMU answers but never allows (event mode, configuration mode, clocks, model exchange).

use std::fmt;

use super::description::Standard;

/// State of one instance. `StepInProgress` does not exist here: `fmi2DoStep` is synchronous.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum MachineState {
    Instantiated,
    InitializationMode,
    /// "slaveInitialized" / step complete: ready for `fmi2DoStep`.
    StepComplete,
    /// After `fmi2DoStep` returned fmi2Discard (this layer never discards, kept for the table).
    StepFailed,
    /// After `fmi2CancelStep` (never reached: no asynchronous steps).
    StepCanceled,
    Terminated,
    /// After a function returned fmi2Error for a failure (not for a refused call): only
    /// gets (debugging), `fmi2Reset`, `fmi2SetFMUstate` and `fmi2FreeInstance` remain.
    Error,
    /// After fmi2Fatal: only `fmi2FreeInstance` (and freeing FMU states) remain.
    Fatal,
}

impl MachineState {
    const ALL: [MachineState; 8] = [
        MachineState::Instantiated,
        MachineState::InitializationMode,
        MachineState::StepComplete,
        MachineState::StepFailed,
        MachineState::StepCanceled,
        MachineState::Terminated,
        MachineState::Error,
        MachineState::Fatal,
    ];

    fn bit(self) -> u16 {
        1 << (self as u16)
    }

    /// Stable code for serialised FMU states.
    pub fn code(self) -> u8 {
        self as u8
    }

    pub fn from_code(code: u8) -> Option<MachineState> {
        MachineState::ALL.get(usize::from(code)).copied()
    }
}

impl MachineState {
    /// The state's name in the standard's own words, for log lines.
    pub fn name_in(self, standard: Standard) -> &'static str {
        match (standard, self) {
            (Standard::Fmi3, MachineState::StepComplete) => "StepMode",
            (Standard::Fmi3, MachineState::StepFailed) => "StepDiscarded",
            (Standard::Fmi3, MachineState::Error) => "Terminated (after an error)",
            (_, s) => s.name(),
        }
    }

    fn name(self) -> &'static str {
        match self {
            MachineState::Instantiated => "Instantiated",
            MachineState::InitializationMode => "InitializationMode",
            MachineState::StepComplete => "StepComplete",
            MachineState::StepFailed => "StepFailed",
            MachineState::StepCanceled => "StepCanceled",
            MachineState::Terminated => "Terminated",
            MachineState::Error => "Error",
            MachineState::Fatal => "Fatal",
        }
    }
}

impl fmt::Display for MachineState {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// The FMI functions that take an instance (all but `fmi2GetTypesPlatform`, `fmi2GetVersion`,
/// `fmi2Instantiate`; `fmi2FreeInstance` is legal in every state and not listed).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Function {
    SetDebugLogging,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
    /// An FMI 3 getter of a type the table does not use (`fmi3GetFloat32`, ...): legal where
    /// getters are, an error for any value reference.
    GetUnused(&'static str),
    /// An FMI 3 setter of a type the table does not use.
    SetUnused(&'static str),
    /// An FMI 3 inquiry that is legal in every state but Fatal (`fmi3GetNumberOfContinuousStates`).
    Inquiry(&'static str),
    /// An FMI 3 function this FMU never allows, with the rule why (event mode, configuration
    /// mode, clocks, model exchange, derivatives).
    Unsupported(&'static str, &'static str),
}

const INST: u16 = 1 << 0;
const INIT: u16 = 1 << 1;
const DONE: u16 = 1 << 2;
const FAILED: u16 = 1 << 3;
const CANCELED: u16 = 1 << 4;
const TERM: u16 = 1 << 5;
const ERR: u16 = 1 << 6;
const FATAL: u16 = 1 << 7;
const ALL_BUT_FATAL: u16 = INST | INIT | DONE | FAILED | CANCELED | TERM | ERR;
/// Where variable values may be read (in Error for debugging only).
const READABLE: u16 = INIT | DONE | FAILED | CANCELED | TERM | ERR;
/// Where a state may be taken or restored (fmi2GetFMUstate and fmi2SetFMUstate add Error, as
/// the FMI 2.0 CS table does; only states taken outside Error are meant for recovery).
const STATE_TAKEABLE: u16 = INST | INIT | DONE | FAILED | CANCELED | TERM;

impl Function {
    /// The C name in `standard`, e.g. `"fmi3DoStep"`.
    pub fn name_in(self, standard: Standard) -> &'static str {
        use Function::*;
        if standard == Standard::Fmi2 {
            return self.name();
        }
        match self {
            SetDebugLogging => "fmi3SetDebugLogging",
            // FMI 3 passes the experiment to fmi3EnterInitializationMode.
            SetupExperiment | EnterInitializationMode => "fmi3EnterInitializationMode",
            ExitInitializationMode => "fmi3ExitInitializationMode",
            Terminate => "fmi3Terminate",
            Reset => "fmi3Reset",
            GetReal => "fmi3GetFloat64",
            GetInteger => "fmi3GetInt32",
            GetBoolean => "fmi3GetBoolean",
            GetString => "fmi3GetString",
            SetReal => "fmi3SetFloat64",
            SetInteger => "fmi3SetInt32",
            SetBoolean => "fmi3SetBoolean",
            SetString => "fmi3SetString",
            GetFMUstate => "fmi3GetFMUState",
            SetFMUstate => "fmi3SetFMUState",
            FreeFMUstate => "fmi3FreeFMUState",
            SerializedFMUstateSize => "fmi3SerializedFMUStateSize",
            SerializeFMUstate => "fmi3SerializeFMUState",
            DeSerializeFMUstate => "fmi3DeserializeFMUState",
            GetDirectionalDerivative => "fmi3GetDirectionalDerivative",
            GetRealOutputDerivatives => "fmi3GetOutputDerivatives",
            DoStep => "fmi3DoStep",
            // FMI 2 only (never called through the FMI 3 ABI).
            SetRealInputDerivatives
            | CancelStep
            | GetStatus
            | GetRealStatus
            | GetIntegerStatus
            | GetBooleanStatus
            | GetStringStatus => self.name(),
            GetUnused(n) | SetUnused(n) | Inquiry(n) | Unsupported(n, _) => n,
        }
    }

    /// The FMI 2 C name, e.g. `"fmi2DoStep"` (for the FMI 3 functions: their FMI 3 name).
    pub fn name(self) -> &'static str {
        use Function::*;
        match self {
            SetDebugLogging => "fmi2SetDebugLogging",
            SetupExperiment => "fmi2SetupExperiment",
            EnterInitializationMode => "fmi2EnterInitializationMode",
            ExitInitializationMode => "fmi2ExitInitializationMode",
            Terminate => "fmi2Terminate",
            Reset => "fmi2Reset",
            GetReal => "fmi2GetReal",
            GetInteger => "fmi2GetInteger",
            GetBoolean => "fmi2GetBoolean",
            GetString => "fmi2GetString",
            SetReal => "fmi2SetReal",
            SetInteger => "fmi2SetInteger",
            SetBoolean => "fmi2SetBoolean",
            SetString => "fmi2SetString",
            GetFMUstate => "fmi2GetFMUstate",
            SetFMUstate => "fmi2SetFMUstate",
            FreeFMUstate => "fmi2FreeFMUstate",
            SerializedFMUstateSize => "fmi2SerializedFMUstateSize",
            SerializeFMUstate => "fmi2SerializeFMUstate",
            DeSerializeFMUstate => "fmi2DeSerializeFMUstate",
            GetDirectionalDerivative => "fmi2GetDirectionalDerivative",
            SetRealInputDerivatives => "fmi2SetRealInputDerivatives",
            GetRealOutputDerivatives => "fmi2GetRealOutputDerivatives",
            DoStep => "fmi2DoStep",
            CancelStep => "fmi2CancelStep",
            GetStatus => "fmi2GetStatus",
            GetRealStatus => "fmi2GetRealStatus",
            GetIntegerStatus => "fmi2GetIntegerStatus",
            GetBooleanStatus => "fmi2GetBooleanStatus",
            GetStringStatus => "fmi2GetStringStatus",
            GetUnused(n) | SetUnused(n) | Inquiry(n) | Unsupported(n, _) => n,
        }
    }

    /// The states in which the function may be called in `standard` (bit mask over
    /// [`MachineState`]).
    fn mask_in(self, standard: Standard) -> u16 {
        use Function::*;
        match (standard, self) {
            // FMI 3.0.2 section 2.3.2: the start values may be read in Instantiated.
            (Standard::Fmi3, GetReal | GetInteger | GetBoolean | GetString | GetUnused(_)) => {
                INST | READABLE
            }
            _ => self.mask(),
        }
    }

    /// The states in which the function may be called (FMI 2 table; bit mask over
    /// [`MachineState`]).
    fn mask(self) -> u16 {
        use Function::*;
        match self {
            SetDebugLogging | Reset => ALL_BUT_FATAL,
            SetupExperiment | EnterInitializationMode => INST,
            ExitInitializationMode => INIT,
            Terminate => DONE | FAILED,
            GetReal | GetInteger | GetBoolean | GetString => READABLE,
            SetReal | SetInteger | SetBoolean | SetString => INST | INIT | DONE,
            GetFMUstate => STATE_TAKEABLE | ERR,
            SetFMUstate => STATE_TAKEABLE | ERR,
            FreeFMUstate => ALL_BUT_FATAL | FATAL,
            SerializedFMUstateSize | SerializeFMUstate | DeSerializeFMUstate => ALL_BUT_FATAL,
            GetDirectionalDerivative => READABLE,
            SetRealInputDerivatives => INST | INIT | DONE,
            GetRealOutputDerivatives => DONE | FAILED | CANCELED | TERM | ERR,
            DoStep => DONE,
            // Legal only while a step is in progress, which never happens.
            CancelStep => 0,
            GetStatus | GetRealStatus | GetIntegerStatus | GetBooleanStatus | GetStringStatus => {
                DONE | FAILED | TERM
            }
            GetUnused(_) => READABLE,
            SetUnused(_) => INST | INIT | DONE,
            Inquiry(_) => ALL_BUT_FATAL,
            Unsupported(..) => 0,
        }
    }

    /// Whether the FMI 2 table allows the function in `state`.
    pub fn allowed_in(self, state: MachineState) -> bool {
        self.mask() & state.bit() != 0
    }

    /// Whether the table of `standard` allows the function in `state`.
    pub fn allowed(self, standard: Standard, state: MachineState) -> bool {
        self.mask_in(standard) & state.bit() != 0
    }
}

/// Why a call did not succeed. [`crate::instance::Instance::call`] turns it into the
/// returned status, the log line and the state transition (the one place of escalation).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Failure {
    /// Illegal call sequence or argument, detected before anything changed: fmi2Error, the
    /// instance keeps its state (as the reference FMUs do; FMI 3 says so explicitly).
    Refused(String),
    /// The computation failed (model error, panic): fmi2Error, the instance enters `Error`.
    Failed(String),
    /// The instance cannot be trusted any more: fmi2Fatal, the instance enters `Fatal`.
    Fatal(String),
    /// Requested information is not available: fmi2Discard, no state change.
    Discard(String),
}

impl Failure {
    pub fn refused(msg: impl Into<String>) -> Self {
        Failure::Refused(msg.into())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use MachineState as S;

    #[test]
    fn codes_round_trip() {
        for s in MachineState::ALL {
            assert_eq!(MachineState::from_code(s.code()), Some(s));
        }
        assert_eq!(MachineState::from_code(8), None);
    }

    #[test]
    fn table_matches_the_spec_for_the_main_path() {
        assert!(Function::SetupExperiment.allowed_in(S::Instantiated));
        assert!(!Function::SetupExperiment.allowed_in(S::InitializationMode));
        assert!(Function::EnterInitializationMode.allowed_in(S::Instantiated));
        assert!(Function::ExitInitializationMode.allowed_in(S::InitializationMode));
        assert!(Function::DoStep.allowed_in(S::StepComplete));
        for s in [
            S::Instantiated,
            S::InitializationMode,
            S::Terminated,
            S::Error,
            S::Fatal,
        ] {
            assert!(!Function::DoStep.allowed_in(s), "{s}");
        }
        assert!(!Function::GetReal.allowed_in(S::Instantiated));
        assert!(Function::GetReal.allowed_in(S::Error));
        assert!(
            Function::GetFMUstate.allowed_in(S::Error),
            "FMI 2.0 CS table: allowed in error"
        );
        assert!(Function::SetFMUstate.allowed_in(S::Error));
        assert!(Function::Reset.allowed_in(S::Error) && !Function::Reset.allowed_in(S::Fatal));
        assert!(Function::FreeFMUstate.allowed_in(S::Fatal));
        for s in MachineState::ALL {
            assert!(!Function::CancelStep.allowed_in(s));
        }
    }
}
