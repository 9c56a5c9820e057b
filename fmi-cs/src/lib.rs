//! The workspace's FMI framework, for **both FMI 2.0 and FMI 3.0 Co-Simulation** (hence its
//! name, `fmi-cs`): a model implements one trait, [`CoSimModel`] (its variables
//! from one declarative table, `exit_initialization`, `do_step`, state save/restore; reset is a
//! new model), and the framework makes everything else for either standard: the C functions
//! (`export_fmi2!` 34, `export_fmi3!` 75; one shared library may export both, the workspace's
//! FMUs do), the state machine, argument checks, logging, value dispatch, FMU states, the model
//! descriptions and their writers, the GUID / instantiation-token fingerprint of the table,
//! the input-table CSV reader, the packer of both archives, and the importer-side driver the
//! tests and benchmarks use. Every FMU of the workspace (the gearbox, the drive) builds its
//! cdylib on it; the gearbox crate re-exports it as `gearbox::fmi`.
//!
//! ```text
//! importer ──C ABI──> export_fmi2!(Model)   #[no_mangle] extern "C" fn fmi2DoStep ...
//!          ──C ABI──> export_fmi3!(Model)   #[no_mangle] extern "C" fn fmi3DoStep ...
//!                        │  (generated, one line each)
//!                        v
//!                     ffi.rs / ffi3.rs      pointers -> slices/strings, catch_unwind (all unsafe here)
//!                        v
//!                     instance.rs           standard-independent core: state machine
//!                        │                  (machine.rs, one table with a row per standard),
//!                        │                  argument rules, status escalation, time, FMU states
//!                        │                  (state.rs), logging (logger.rs); status2.rs: the
//!                        │                  FMI 2 status queries
//!                        v
//!                     CoSimModel            the model: variable table (variables.rs),
//!                                           get/set by value reference, do_step, save/restore
//!
//! table.rs                          a model's variable table: rows binding a VariableSpec to
//!                                   the model's own binding, numbering, lookups, start values,
//!                                   the get/set rules every model shares
//! description.rs, xml.rs, xml3.rs   modelDescription.xml of either standard from ModelInfo
//! archive.rs                        the .fmu of either standard (packer command line)
//! documents.rs                      ModelInfo built in a const context; the packer of a
//!                                   model's archives from its ModelInfo and documentation
//! input_table.rs                    input signals over time from CSV (CLI runs, drive runs)
//! host/                             the importer side: in-process and dlopen driver, one API
//! ```
//!
//! Usage, in the crate that builds the FMU's shared library:
//!
//! ```ignore
//! fmi_cs::export_fmi2!(MyModel);
//! fmi_cs::export_fmi3!(MyModel);
//! ```
//!
//! Behaviour that importers rely on (tested as docs/reliability.md lists):
//! - `fmi2Instantiate` / `fmi3InstantiateCoSimulation` return NULL (logging why, when there is
//!   a logger) for a NULL/empty instance name, a wrong GUID / token, a model-exchange request,
//!   FMI 3 event mode or intermediate variables, NULL FMI 2 callbacks or logger. They copy all
//!   strings, accept a NULL resource location and any `file:` URI form (FMI 3: a path); they
//!   never call the memory callbacks.
//! - A call the state table forbids, or with bad arguments, returns fmi2Error / fmi3Error with
//!   a log line such as `fmi3DoStep: illegal call sequence (state: Instantiated)` and changes
//!   nothing; a failed computation returns the error and puts the instance in state Error (FMI
//!   3: Terminated); see [`machine::Failure`]. FMI 3 functions of interfaces this FMU does not
//!   have (event mode, clocks, configuration, model exchange, derivatives) answer fmi3Error
//!   with the rule.
//! - A panic never crosses the C boundary: it is logged and the instance enters Error (Fatal
//!   when it happens in a reset or while setting an FMU state).
//! - No globals, no thread-locals: instances are independent and may move between threads.
//! - `DoStep` checks the communication point with a tolerance and never accumulates time; it
//!   never returns Discard or Pending, and `fmi3DoStep` never returns early or asks for events.
//! - FMU states hold the state-machine state, time, experiment, all variable values and the
//!   model's bytes; serialised states carry magic, version, size, GUID and a checksum; the same
//!   bytes serve both standards.
//! - Directional derivatives and input/output derivatives are not supported.

pub mod archive;
pub mod cosim;
pub mod description;
pub mod documents;
pub mod export3;
pub mod ffi;
pub mod ffi3;
pub mod host;
pub mod input_table;
pub mod instance;
pub mod logger;
pub mod machine;
pub mod resources;
pub mod state;
pub mod status2;
pub mod table;
#[cfg(test)]
mod test_vars;
pub mod types;
pub mod types3;
pub mod variables;
pub mod xml;
pub mod xml3;

pub use cosim::{CoSimModel, Experiment, ModelError, Phase};
pub use logger::{LogCategory, LOG_CATEGORIES};
pub use variables::{Causality, Initial, Start, ValueRef, VarType, Variability, VariableSpec};

/// Exports the 34 FMI 2.0 common and co-simulation functions for a [`CoSimModel`].
///
/// - `export_fmi2!(Model);` defines `#[no_mangle] pub unsafe extern "C" fn fmi2GetTypesPlatform`
///   ... `fmi2GetStringStatus` at the call site: the symbols of the FMU's shared library.
///   Use it once per linked binary (the C names are global).
/// - `export_fmi2!(Model, mod name);` defines the same functions, unmangled names but without
///   `#[no_mangle]`, inside `pub mod name`: for calling a second model in-process (tests) in a
///   binary that already exports the C symbols.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        $crate::__export_fmi2_items!($model; mangle);
    };
    ($model:ty, mod $name:ident) => {
        #[allow(non_snake_case, dead_code, clippy::missing_safety_doc)]
        pub mod $name {
            use super::*;
            $crate::__export_fmi2_items!($model; plain);
        }
    };
}

/// Implementation detail of [`export_fmi2!`]: the item, with `#[no_mangle]` for `mangle`.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_fn {
    (mangle; $item:item) => {
        #[unsafe(no_mangle)]
        $item
    };
    (plain; $item:item) => {
        $item
    };
}

/// Implementation detail of [`export_fmi2!`].
#[doc(hidden)]
#[macro_export]
macro_rules! __export_fmi2_items {
    (@simple $model:ty; $mode:ident; $($cname:ident => $fname:ident,)*) => {
        $(
            $crate::__fmi2_fn! { $mode;
            #[allow(non_snake_case, clippy::missing_safety_doc)]
            pub unsafe extern "C" fn $cname(c: $crate::types::fmi2Component) -> $crate::types::fmi2Status {
                // SAFETY: see above.
                unsafe { $crate::ffi::$fname::<$model>(c) }
            } }
        )*
    };

    (@array $model:ty; $mode:ident; $($cname:ident => $fname:ident($vt:ty),)*) => {
        $(
            $crate::__fmi2_fn! { $mode;
            #[allow(non_snake_case, clippy::missing_safety_doc)]
            pub unsafe extern "C" fn $cname(
                c: $crate::types::fmi2Component,
                vr: *const $crate::types::fmi2ValueReference,
                nvr: usize,
                value: $vt,
            ) -> $crate::types::fmi2Status {
                // SAFETY: see above.
                unsafe { $crate::ffi::$fname::<$model>(c, vr, nvr, value) }
            } }
        )*
    };

    (@status $model:ty; $mode:ident; $($cname:ident => $fname:ident($vt:ty),)*) => {
        $(
            $crate::__fmi2_fn! { $mode;
            #[allow(non_snake_case, clippy::missing_safety_doc)]
            pub unsafe extern "C" fn $cname(
                c: $crate::types::fmi2Component,
                kind: $crate::types::fmi2StatusKind,
                value: *mut $vt,
            ) -> $crate::types::fmi2Status {
                // SAFETY: see above.
                unsafe { $crate::ffi::$fname::<$model>(c, kind, value) }
            } }
        )*
    };

    ($model:ty; $mode:ident) => {
        // SAFETY (all functions below): the arguments come from the importer, bound by the FMI
        // 2.0 calling contract; the generic functions in `fmi_cs::ffi` check NULL
        // pointers, counts and the state machine before using anything.

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetTypesPlatform() -> *const ::std::os::raw::c_char {
            $crate::ffi::get_types_platform()
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetVersion() -> *const ::std::os::raw::c_char {
            $crate::ffi::get_version()
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetDebugLogging(
            c: $crate::types::fmi2Component,
            logging_on: $crate::types::fmi2Boolean,
            n_categories: usize,
            categories: *const $crate::types::fmi2String,
        ) -> $crate::types::fmi2Status {
            // SAFETY: see above.
            unsafe { $crate::ffi::set_debug_logging::<$model>(c, logging_on, n_categories, categories) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2Instantiate(
            instance_name: $crate::types::fmi2String,
            fmu_type: $crate::types::fmi2Type,
            guid: $crate::types::fmi2String,
            resource_location: $crate::types::fmi2String,
            functions: *const $crate::types::fmi2CallbackFunctions,
            visible: $crate::types::fmi2Boolean,
            logging_on: $crate::types::fmi2Boolean,
        ) -> $crate::types::fmi2Component {
            if !cfg!(test) {
                $crate::ffi::silence_panic_output();
            }
            // SAFETY: see above.
            unsafe {
                $crate::ffi::instantiate::<$model>(
                    instance_name, fmu_type, guid, resource_location, functions, visible, logging_on,
                )
            }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2FreeInstance(c: $crate::types::fmi2Component) {
            // SAFETY: see above.
            unsafe { $crate::ffi::free_instance::<$model>(c) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetupExperiment(
            c: $crate::types::fmi2Component,
            tolerance_defined: $crate::types::fmi2Boolean,
            tolerance: f64,
            start_time: f64,
            stop_time_defined: $crate::types::fmi2Boolean,
            stop_time: f64,
        ) -> $crate::types::fmi2Status {
            // SAFETY: see above.
            unsafe {
                $crate::ffi::setup_experiment::<$model>(
                    c, tolerance_defined, tolerance, start_time, stop_time_defined, stop_time,
                )
            }
        } }

        $crate::__export_fmi2_items!(@simple $model; $mode;
            fmi2EnterInitializationMode => enter_initialization_mode,
            fmi2ExitInitializationMode => exit_initialization_mode,
            fmi2Terminate => terminate,
            fmi2Reset => reset,
            fmi2CancelStep => cancel_step,
        );

        $crate::__export_fmi2_items!(@array $model; $mode;
            fmi2GetReal => get_real(*mut f64),
            fmi2GetInteger => get_integer(*mut $crate::types::fmi2Integer),
            fmi2GetBoolean => get_boolean(*mut $crate::types::fmi2Boolean),
            fmi2GetString => get_string(*mut $crate::types::fmi2String),
            fmi2SetReal => set_real(*const f64),
            fmi2SetInteger => set_integer(*const $crate::types::fmi2Integer),
            fmi2SetBoolean => set_boolean(*const $crate::types::fmi2Boolean),
            fmi2SetString => set_string(*const $crate::types::fmi2String),
        );

        $crate::__export_fmi2_items!(@status $model; $mode;
            fmi2GetStatus => get_status($crate::types::fmi2Status),
            fmi2GetRealStatus => get_real_status(f64),
            fmi2GetIntegerStatus => get_integer_status($crate::types::fmi2Integer),
            fmi2GetBooleanStatus => get_boolean_status($crate::types::fmi2Boolean),
            fmi2GetStringStatus => get_string_status($crate::types::fmi2String),
        );

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetFMUstate(
            c: $crate::types::fmi2Component,
            state: *mut $crate::types::fmi2FMUstate,
        ) -> $crate::types::fmi2Status {
            // SAFETY: see above.
            unsafe { $crate::ffi::get_fmu_state::<$model>(c, state) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetFMUstate(
            c: $crate::types::fmi2Component,
            state: $crate::types::fmi2FMUstate,
        ) -> $crate::types::fmi2Status {
            // SAFETY: see above.
            unsafe { $crate::ffi::set_fmu_state::<$model>(c, state) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2FreeFMUstate(
            c: $crate::types::fmi2Component,
            state: *mut $crate::types::fmi2FMUstate,
        ) -> $crate::types::fmi2Status {
            // SAFETY: see above.
            unsafe { $crate::ffi::free_fmu_state::<$model>(c, state) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
            c: $crate::types::fmi2Component,
            state: $crate::types::fmi2FMUstate,
            size: *mut usize,
        ) -> $crate::types::fmi2Status {
            // SAFETY: see above.
            unsafe { $crate::ffi::serialized_fmu_state_size::<$model>(c, state, size) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SerializeFMUstate(
            c: $crate::types::fmi2Component,
            state: $crate::types::fmi2FMUstate,
            serialized_state: *mut $crate::types::fmi2Byte,
            size: usize,
        ) -> $crate::types::fmi2Status {
            // SAFETY: see above.
            unsafe { $crate::ffi::serialize_fmu_state::<$model>(c, state, serialized_state, size) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
            c: $crate::types::fmi2Component,
            serialized_state: *const $crate::types::fmi2Byte,
            size: usize,
            state: *mut $crate::types::fmi2FMUstate,
        ) -> $crate::types::fmi2Status {
            // SAFETY: see above.
            unsafe { $crate::ffi::deserialize_fmu_state::<$model>(c, serialized_state, size, state) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
            c: $crate::types::fmi2Component,
            _unknown_refs: *const $crate::types::fmi2ValueReference,
            _n_unknown: usize,
            _known_refs: *const $crate::types::fmi2ValueReference,
            _n_known: usize,
            _dv_known: *const f64,
            _dv_unknown: *mut f64,
        ) -> $crate::types::fmi2Status {
            // SAFETY: see above.
            unsafe { $crate::ffi::get_directional_derivative::<$model>(c) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
            c: $crate::types::fmi2Component,
            _vr: *const $crate::types::fmi2ValueReference,
            _nvr: usize,
            _order: *const $crate::types::fmi2Integer,
            _value: *const f64,
        ) -> $crate::types::fmi2Status {
            // SAFETY: see above.
            unsafe { $crate::ffi::set_real_input_derivatives::<$model>(c) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
            c: $crate::types::fmi2Component,
            _vr: *const $crate::types::fmi2ValueReference,
            _nvr: usize,
            _order: *const $crate::types::fmi2Integer,
            _value: *mut f64,
        ) -> $crate::types::fmi2Status {
            // SAFETY: see above.
            unsafe { $crate::ffi::get_real_output_derivatives::<$model>(c) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2DoStep(
            c: $crate::types::fmi2Component,
            current_communication_point: f64,
            communication_step_size: f64,
            no_set_fmu_state_prior_to_current_point: $crate::types::fmi2Boolean,
        ) -> $crate::types::fmi2Status {
            // SAFETY: see above.
            unsafe {
                $crate::ffi::do_step::<$model>(
                    c, current_communication_point, communication_step_size,
                    no_set_fmu_state_prior_to_current_point,
                )
            }
        } }
    };
}
