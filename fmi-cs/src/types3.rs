//! The C types of the FMI 3.0 API (`fmi3PlatformTypes.h`, `fmi3FunctionTypes.h`) that this
//! FMU's functions take, with the spec's names. The status enum has the values of FMI 2's
//! first five, so [`Status`] serves both.
#![allow(non_camel_case_types)]

use std::os::raw::{c_char, c_void};

pub use super::types::Status;

/// Opaque pointer to one FMU instance (the same boxed instance as FMI 2's component).
pub type fmi3Instance = *mut c_void;
/// Opaque pointer the importer passes to the instantiate function and gets back in callbacks.
pub type fmi3InstanceEnvironment = *mut c_void;
/// Opaque pointer to a saved FMU state (the same object as FMI 2's).
pub type fmi3FMUState = *mut c_void;
pub type fmi3ValueReference = u32;
/// C `bool`, taken as a byte (non-zero is true) so that no byte is an invalid value.
pub type fmi3Boolean = u8;
pub type fmi3String = *const c_char;
pub type fmi3Status = Status;

/// `fmi3LogMessageCallback` (not variadic: the message is plain text).
pub type fmi3LogMessage = unsafe extern "C" fn(
    instance_environment: fmi3InstanceEnvironment,
    status: fmi3Status,
    category: fmi3String,
    message: fmi3String,
);

/// Value of `fmi3GetVersion`.
pub const VERSION3: &std::ffi::CStr = c"3.0";
