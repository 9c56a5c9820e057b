//! The FMI 2.0 status queries (`fmi2GetStatus`, `fmi2GetRealStatus`, ...), which FMI 3.0 does
//! not have (its `fmi3DoStep` returns the last successful time itself). `fmi2DoStep` is
//! synchronous, so only `fmi2LastSuccessfulTime` and `fmi2Terminated` have values.

use super::cosim::CoSimModel;
use super::instance::Instance;
use super::machine::Failure;
use super::types::{self, Status};

fn status_kind_name(kind: types::fmi2StatusKind) -> String {
    match kind {
        types::fmi2DoStepStatus => "fmi2DoStepStatus".into(),
        types::fmi2PendingStatus => "fmi2PendingStatus".into(),
        types::fmi2LastSuccessfulTime => "fmi2LastSuccessfulTime".into(),
        types::fmi2Terminated => "fmi2Terminated".into(),
        other => format!("status kind {other} (not an fmi2StatusKind)"),
    }
}

impl<M: CoSimModel> Instance<M> {
    fn no_status(kind: types::fmi2StatusKind, typ: &str) -> Failure {
        Failure::Discard(format!(
            "{} is not available as {typ} (fmi2DoStep is synchronous and never returns fmi2Pending or fmi2Discard)",
            status_kind_name(kind)
        ))
    }

    pub fn status(&self, kind: types::fmi2StatusKind) -> Result<Status, Failure> {
        Err(Self::no_status(kind, "an fmi2Status"))
    }
    pub fn real_status(&self, kind: types::fmi2StatusKind) -> Result<f64, Failure> {
        match kind {
            types::fmi2LastSuccessfulTime => Ok(self.last_successful_time()),
            _ => Err(Self::no_status(kind, "a Real")),
        }
    }
    pub fn integer_status(&self, kind: types::fmi2StatusKind) -> Result<i32, Failure> {
        Err(Self::no_status(kind, "an Integer"))
    }
    pub fn boolean_status(&self, kind: types::fmi2StatusKind) -> Result<bool, Failure> {
        match kind {
            // The slave never asks to end the simulation on its own.
            types::fmi2Terminated => Ok(false),
            _ => Err(Self::no_status(kind, "a Boolean")),
        }
    }
    pub fn string_status(&self, kind: types::fmi2StatusKind) -> Result<(), Failure> {
        Err(Self::no_status(kind, "a String"))
    }
}
