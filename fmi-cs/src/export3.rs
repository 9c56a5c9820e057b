//! [`export_fmi3!`]: the FMI 3.0 Co-Simulation functions of a [`crate::CoSimModel`], beside
//! (or instead of) the FMI 2.0 ones of [`crate::export_fmi2!`]. The names do not collide, so
//! one shared library may export both; this workspace does, and packs the same library into
//! the FMI 2 and the FMI 3 archive (one build, one machine code path for both standards).

/// The 75 functions of `fmi3Functions.h` an FMI 3.0 binary exports ([`crate::archive`] checks
/// them in the FMI 3 archive's libraries).
pub const EXPORT_NAMES3: [&str; 75] = [
    "fmi3GetVersion",
    "fmi3SetDebugLogging",
    "fmi3InstantiateCoSimulation",
    "fmi3InstantiateModelExchange",
    "fmi3InstantiateScheduledExecution",
    "fmi3FreeInstance",
    "fmi3EnterInitializationMode",
    "fmi3ExitInitializationMode",
    "fmi3Terminate",
    "fmi3Reset",
    "fmi3GetFloat64",
    "fmi3SetFloat64",
    "fmi3GetInt32",
    "fmi3SetInt32",
    "fmi3GetBoolean",
    "fmi3SetBoolean",
    "fmi3GetString",
    "fmi3SetString",
    "fmi3GetFloat32",
    "fmi3SetFloat32",
    "fmi3GetInt8",
    "fmi3SetInt8",
    "fmi3GetUInt8",
    "fmi3SetUInt8",
    "fmi3GetInt16",
    "fmi3SetInt16",
    "fmi3GetUInt16",
    "fmi3SetUInt16",
    "fmi3GetUInt32",
    "fmi3SetUInt32",
    "fmi3GetInt64",
    "fmi3SetInt64",
    "fmi3GetUInt64",
    "fmi3SetUInt64",
    "fmi3GetBinary",
    "fmi3SetBinary",
    "fmi3GetClock",
    "fmi3SetClock",
    "fmi3GetNumberOfContinuousStates",
    "fmi3GetNumberOfEventIndicators",
    "fmi3GetFMUState",
    "fmi3SetFMUState",
    "fmi3FreeFMUState",
    "fmi3SerializedFMUStateSize",
    "fmi3SerializeFMUState",
    "fmi3DeserializeFMUState",
    "fmi3DoStep",
    "fmi3EnterEventMode",
    "fmi3EnterStepMode",
    "fmi3EvaluateDiscreteStates",
    "fmi3UpdateDiscreteStates",
    "fmi3EnterConfigurationMode",
    "fmi3ExitConfigurationMode",
    "fmi3GetNumberOfVariableDependencies",
    "fmi3GetVariableDependencies",
    "fmi3GetDirectionalDerivative",
    "fmi3GetAdjointDerivative",
    "fmi3GetOutputDerivatives",
    "fmi3GetIntervalDecimal",
    "fmi3GetIntervalFraction",
    "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction",
    "fmi3SetIntervalDecimal",
    "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal",
    "fmi3SetShiftFraction",
    "fmi3EnterContinuousTimeMode",
    "fmi3CompletedIntegratorStep",
    "fmi3SetTime",
    "fmi3SetContinuousStates",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetEventIndicators",
    "fmi3GetContinuousStates",
    "fmi3GetNominalsOfContinuousStates",
    "fmi3ActivateModelPartition",
];

/// Exports the FMI 3.0 functions for a [`crate::CoSimModel`]: `export_fmi3!(Model);` with
/// `#[no_mangle]` (the shared library's symbols; once per linked binary), or
/// `export_fmi3!(Model, mod name);` with plain Rust names inside `pub mod name` (tests).
#[macro_export]
macro_rules! export_fmi3 {
    ($model:ty) => {
        $crate::__export_fmi3_items!($model; mangle);
    };
    ($model:ty, mod $name:ident) => {
        #[allow(non_snake_case, dead_code, clippy::missing_safety_doc)]
        pub mod $name {
            use super::*;
            $crate::__export_fmi3_items!($model; plain);
        }
    };
}

/// Implementation detail of [`export_fmi3!`].
#[doc(hidden)]
#[macro_export]
macro_rules! __export_fmi3_items {
    ($model:ty; $mode:ident) => {
        // SAFETY (all functions below): the arguments come from the importer, bound by the FMI
        // 3.0 calling contract; the generic functions in `fmi_cs::ffi3` check NULL pointers,
        // counts and the state machine before using anything.

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3GetVersion() -> *const ::std::os::raw::c_char {
            $crate::ffi3::get_version()
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetDebugLogging(c: $crate::types3::fmi3Instance, logging_on: u8, n: usize, categories: *const $crate::types3::fmi3String) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::set_debug_logging::<$model>(c, logging_on, n, categories) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
            instance_name: $crate::types3::fmi3String,
            token: $crate::types3::fmi3String,
            resource_path: $crate::types3::fmi3String,
            visible: u8,
            logging_on: u8,
            event_mode_used: u8,
            early_return_allowed: u8,
            required: *const u32,
            n_required: usize,
            env: $crate::types3::fmi3InstanceEnvironment,
            log: ::std::option::Option<$crate::types3::fmi3LogMessage>,
            intermediate_update: *const ::std::os::raw::c_void,
        ) -> $crate::types3::fmi3Instance {
            if !cfg!(test) {
                $crate::ffi::silence_panic_output();
            }
            // SAFETY: see above.
            unsafe {
                $crate::ffi3::instantiate_co_simulation::<$model>(
                    instance_name, token, resource_path, visible, logging_on, event_mode_used,
                    early_return_allowed, required, n_required, env, log, intermediate_update,
                )
            }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3InstantiateModelExchange(_name: $crate::types3::fmi3String, _token: $crate::types3::fmi3String, _path: $crate::types3::fmi3String, _visible: u8, _logging_on: u8, env: $crate::types3::fmi3InstanceEnvironment, log: ::std::option::Option<$crate::types3::fmi3LogMessage>) -> $crate::types3::fmi3Instance {
            // SAFETY: see above.
            unsafe { $crate::ffi3::instantiate_other("fmi3InstantiateModelExchange", "ModelExchange", env, log) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(_name: $crate::types3::fmi3String, _token: $crate::types3::fmi3String, _path: $crate::types3::fmi3String, _visible: u8, _logging_on: u8, env: $crate::types3::fmi3InstanceEnvironment, log: ::std::option::Option<$crate::types3::fmi3LogMessage>, _clock_update: *const ::std::os::raw::c_void, _lock: *const ::std::os::raw::c_void, _unlock: *const ::std::os::raw::c_void) -> $crate::types3::fmi3Instance {
            // SAFETY: see above.
            unsafe { $crate::ffi3::instantiate_other("fmi3InstantiateScheduledExecution", "ScheduledExecution", env, log) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3FreeInstance(c: $crate::types3::fmi3Instance) {
            // SAFETY: see above.
            unsafe { $crate::ffi3::free_instance::<$model>(c) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3EnterInitializationMode(c: $crate::types3::fmi3Instance, tolerance_defined: u8, tolerance: f64, start_time: f64, stop_time_defined: u8, stop_time: f64) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::enter_initialization_mode::<$model>(c, tolerance_defined, tolerance, start_time, stop_time_defined, stop_time) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3ExitInitializationMode(c: $crate::types3::fmi3Instance) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::simple::<$model>(c, $crate::machine::Function::ExitInitializationMode) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3Terminate(c: $crate::types3::fmi3Instance) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::simple::<$model>(c, $crate::machine::Function::Terminate) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3Reset(c: $crate::types3::fmi3Instance) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::simple::<$model>(c, $crate::machine::Function::Reset) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetFloat64(c: $crate::types3::fmi3Instance, vr: *const u32, nvr: usize, values: *mut f64, n_values: usize) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::get_float64::<$model>(c, vr, nvr, values, n_values) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetFloat64(c: $crate::types3::fmi3Instance, vr: *const u32, nvr: usize, values: *const f64, n_values: usize) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::set_float64::<$model>(c, vr, nvr, values, n_values) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetInt32(c: $crate::types3::fmi3Instance, vr: *const u32, nvr: usize, values: *mut i32, n_values: usize) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::get_int32::<$model>(c, vr, nvr, values, n_values) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetInt32(c: $crate::types3::fmi3Instance, vr: *const u32, nvr: usize, values: *const i32, n_values: usize) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::set_int32::<$model>(c, vr, nvr, values, n_values) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetBoolean(c: $crate::types3::fmi3Instance, vr: *const u32, nvr: usize, values: *mut u8, n_values: usize) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::get_boolean::<$model>(c, vr, nvr, values, n_values) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetBoolean(c: $crate::types3::fmi3Instance, vr: *const u32, nvr: usize, values: *const u8, n_values: usize) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::set_boolean::<$model>(c, vr, nvr, values, n_values) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetString(c: $crate::types3::fmi3Instance, vr: *const u32, nvr: usize, values: *mut $crate::types3::fmi3String, n_values: usize) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::get_string::<$model>(c, vr, nvr, values, n_values) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetString(c: $crate::types3::fmi3Instance, vr: *const u32, nvr: usize, values: *const $crate::types3::fmi3String, n_values: usize) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::set_string::<$model>(c, vr, nvr, values, n_values) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetFloat32(c: $crate::types3::fmi3Instance, vr: *const u32, nvr: usize, _values: *mut f32, _n_values: usize) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unused_type::<$model>(c, $crate::machine::Function::GetUnused("fmi3GetFloat32"), vr, nvr) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetFloat32(c: $crate::types3::fmi3Instance, vr: *const u32, nvr: usize, _values: *const f32, _n_values: usize) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unused_type::<$model>(c, $crate::machine::Function::SetUnused("fmi3SetFloat32"), vr, nvr) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetInt8(c: $crate::types3::fmi3Instance, vr: *const u32, nvr: usize, _values: *mut i8, _n_values: usize) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unused_type::<$model>(c, $crate::machine::Function::GetUnused("fmi3GetInt8"), vr, nvr) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetInt8(c: $crate::types3::fmi3Instance, vr: *const u32, nvr: usize, _values: *const i8, _n_values: usize) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unused_type::<$model>(c, $crate::machine::Function::SetUnused("fmi3SetInt8"), vr, nvr) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetUInt8(c: $crate::types3::fmi3Instance, vr: *const u32, nvr: usize, _values: *mut u8, _n_values: usize) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unused_type::<$model>(c, $crate::machine::Function::GetUnused("fmi3GetUInt8"), vr, nvr) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetUInt8(c: $crate::types3::fmi3Instance, vr: *const u32, nvr: usize, _values: *const u8, _n_values: usize) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unused_type::<$model>(c, $crate::machine::Function::SetUnused("fmi3SetUInt8"), vr, nvr) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetInt16(c: $crate::types3::fmi3Instance, vr: *const u32, nvr: usize, _values: *mut i16, _n_values: usize) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unused_type::<$model>(c, $crate::machine::Function::GetUnused("fmi3GetInt16"), vr, nvr) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetInt16(c: $crate::types3::fmi3Instance, vr: *const u32, nvr: usize, _values: *const i16, _n_values: usize) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unused_type::<$model>(c, $crate::machine::Function::SetUnused("fmi3SetInt16"), vr, nvr) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetUInt16(c: $crate::types3::fmi3Instance, vr: *const u32, nvr: usize, _values: *mut u16, _n_values: usize) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unused_type::<$model>(c, $crate::machine::Function::GetUnused("fmi3GetUInt16"), vr, nvr) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetUInt16(c: $crate::types3::fmi3Instance, vr: *const u32, nvr: usize, _values: *const u16, _n_values: usize) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unused_type::<$model>(c, $crate::machine::Function::SetUnused("fmi3SetUInt16"), vr, nvr) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetUInt32(c: $crate::types3::fmi3Instance, vr: *const u32, nvr: usize, _values: *mut u32, _n_values: usize) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unused_type::<$model>(c, $crate::machine::Function::GetUnused("fmi3GetUInt32"), vr, nvr) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetUInt32(c: $crate::types3::fmi3Instance, vr: *const u32, nvr: usize, _values: *const u32, _n_values: usize) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unused_type::<$model>(c, $crate::machine::Function::SetUnused("fmi3SetUInt32"), vr, nvr) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetInt64(c: $crate::types3::fmi3Instance, vr: *const u32, nvr: usize, _values: *mut i64, _n_values: usize) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unused_type::<$model>(c, $crate::machine::Function::GetUnused("fmi3GetInt64"), vr, nvr) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetInt64(c: $crate::types3::fmi3Instance, vr: *const u32, nvr: usize, _values: *const i64, _n_values: usize) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unused_type::<$model>(c, $crate::machine::Function::SetUnused("fmi3SetInt64"), vr, nvr) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetUInt64(c: $crate::types3::fmi3Instance, vr: *const u32, nvr: usize, _values: *mut u64, _n_values: usize) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unused_type::<$model>(c, $crate::machine::Function::GetUnused("fmi3GetUInt64"), vr, nvr) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetUInt64(c: $crate::types3::fmi3Instance, vr: *const u32, nvr: usize, _values: *const u64, _n_values: usize) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unused_type::<$model>(c, $crate::machine::Function::SetUnused("fmi3SetUInt64"), vr, nvr) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetBinary(c: $crate::types3::fmi3Instance, vr: *const u32, nvr: usize, _sizes: *mut usize, _values: *mut *const u8, _n_values: usize) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unused_type::<$model>(c, $crate::machine::Function::GetUnused("fmi3GetBinary"), vr, nvr) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetBinary(c: $crate::types3::fmi3Instance, vr: *const u32, nvr: usize, _sizes: *const usize, _values: *const *const u8, _n_values: usize) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unused_type::<$model>(c, $crate::machine::Function::SetUnused("fmi3SetBinary"), vr, nvr) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetClock(c: $crate::types3::fmi3Instance, _vr: *const u32, _nvr: usize, _values: *mut u8) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unsupported::<$model>(c, $crate::machine::Function::Unsupported("fmi3GetClock", "not supported: this FMU has no clocks, and clocks are read and set only in Event Mode, which it does not have (hasEventMode = false in modelDescription.xml)")) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetClock(c: $crate::types3::fmi3Instance, _vr: *const u32, _nvr: usize, _values: *const u8) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unsupported::<$model>(c, $crate::machine::Function::Unsupported("fmi3SetClock", "not supported: this FMU has no clocks, and clocks are read and set only in Event Mode, which it does not have (hasEventMode = false in modelDescription.xml)")) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(c: $crate::types3::fmi3Instance, n: *mut usize) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::number_of::<$model>(c, $crate::machine::Function::Inquiry("fmi3GetNumberOfContinuousStates"), n) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(c: $crate::types3::fmi3Instance, n: *mut usize) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::number_of::<$model>(c, $crate::machine::Function::Inquiry("fmi3GetNumberOfEventIndicators"), n) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetFMUState(c: $crate::types3::fmi3Instance, state: *mut $crate::types3::fmi3FMUState) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::get_fmu_state::<$model>(c, state) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetFMUState(c: $crate::types3::fmi3Instance, state: $crate::types3::fmi3FMUState) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::set_fmu_state::<$model>(c, state) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3FreeFMUState(c: $crate::types3::fmi3Instance, state: *mut $crate::types3::fmi3FMUState) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::free_fmu_state::<$model>(c, state) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SerializedFMUStateSize(c: $crate::types3::fmi3Instance, state: $crate::types3::fmi3FMUState, size: *mut usize) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::serialized_fmu_state_size::<$model>(c, state, size) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SerializeFMUState(c: $crate::types3::fmi3Instance, state: $crate::types3::fmi3FMUState, buffer: *mut u8, size: usize) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::serialize_fmu_state::<$model>(c, state, buffer, size) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3DeserializeFMUState(c: $crate::types3::fmi3Instance, buffer: *const u8, size: usize, state: *mut $crate::types3::fmi3FMUState) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::deserialize_fmu_state::<$model>(c, buffer, size, state) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3DoStep(c: $crate::types3::fmi3Instance, t: f64, h: f64, no_set_prior: u8, event_handling_needed: *mut u8, terminate_simulation: *mut u8, early_return: *mut u8, last_successful_time: *mut f64) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::do_step::<$model>(c, t, h, no_set_prior, event_handling_needed, terminate_simulation, early_return, last_successful_time) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3EnterEventMode(c: $crate::types3::fmi3Instance) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unsupported::<$model>(c, $crate::machine::Function::Unsupported("fmi3EnterEventMode", "not supported: this FMU has no Event Mode (hasEventMode = false in modelDescription.xml)")) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3EnterStepMode(c: $crate::types3::fmi3Instance) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unsupported::<$model>(c, $crate::machine::Function::Unsupported("fmi3EnterStepMode", "not supported: Step Mode follows fmi3ExitInitializationMode directly, as this FMU has no Event Mode (hasEventMode = false in modelDescription.xml)")) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(c: $crate::types3::fmi3Instance) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unsupported::<$model>(c, $crate::machine::Function::Unsupported("fmi3EvaluateDiscreteStates", "not supported: this FMU has no Event Mode (hasEventMode = false in modelDescription.xml)")) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3UpdateDiscreteStates(c: $crate::types3::fmi3Instance, _a: *mut u8, _b: *mut u8, _c: *mut u8, _d: *mut u8, _e: *mut u8, _f: *mut f64) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unsupported::<$model>(c, $crate::machine::Function::Unsupported("fmi3UpdateDiscreteStates", "not supported: this FMU has no Event Mode (hasEventMode = false in modelDescription.xml)")) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3EnterConfigurationMode(c: $crate::types3::fmi3Instance) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unsupported::<$model>(c, $crate::machine::Function::Unsupported("fmi3EnterConfigurationMode", "not supported: this FMU has no structural parameters")) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3ExitConfigurationMode(c: $crate::types3::fmi3Instance) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unsupported::<$model>(c, $crate::machine::Function::Unsupported("fmi3ExitConfigurationMode", "not supported: this FMU has no structural parameters, so it is never in Configuration Mode")) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(c: $crate::types3::fmi3Instance, _vr: u32, _n: *mut usize) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unsupported::<$model>(c, $crate::machine::Function::Unsupported("fmi3GetNumberOfVariableDependencies", "not supported (providesPerElementDependencies = false in modelDescription.xml)")) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetVariableDependencies(c: $crate::types3::fmi3Instance, _vr: u32, _a: *mut usize, _b: *mut u32, _c: *mut usize, _d: *mut ::std::os::raw::c_int, _n: usize) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unsupported::<$model>(c, $crate::machine::Function::Unsupported("fmi3GetVariableDependencies", "not supported (providesPerElementDependencies = false in modelDescription.xml)")) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetDirectionalDerivative(c: $crate::types3::fmi3Instance, _u: *const u32, _nu: usize, _k: *const u32, _nk: usize, _s: *const f64, _ns: usize, _o: *mut f64, _no: usize) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unsupported::<$model>(c, $crate::machine::Function::Unsupported("fmi3GetDirectionalDerivative", "not supported (providesDirectionalDerivatives = false in modelDescription.xml)")) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetAdjointDerivative(c: $crate::types3::fmi3Instance, _u: *const u32, _nu: usize, _k: *const u32, _nk: usize, _s: *const f64, _ns: usize, _o: *mut f64, _no: usize) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unsupported::<$model>(c, $crate::machine::Function::Unsupported("fmi3GetAdjointDerivative", "not supported (providesAdjointDerivatives = false in modelDescription.xml)")) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetOutputDerivatives(c: $crate::types3::fmi3Instance, _vr: *const u32, _nvr: usize, _o: *const i32, _v: *mut f64, _nv: usize) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unsupported::<$model>(c, $crate::machine::Function::Unsupported("fmi3GetOutputDerivatives", "not supported (maxOutputDerivativeOrder = 0 in modelDescription.xml)")) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetIntervalDecimal(c: $crate::types3::fmi3Instance, _vr: *const u32, _nvr: usize, _a: *mut f64, _q: *mut ::std::os::raw::c_int) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unsupported::<$model>(c, $crate::machine::Function::Unsupported("fmi3GetIntervalDecimal", "not supported: this FMU has no clocks")) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetIntervalFraction(c: $crate::types3::fmi3Instance, _vr: *const u32, _nvr: usize, _a: *mut u64, _b: *mut u64, _q: *mut ::std::os::raw::c_int) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unsupported::<$model>(c, $crate::machine::Function::Unsupported("fmi3GetIntervalFraction", "not supported: this FMU has no clocks")) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetShiftDecimal(c: $crate::types3::fmi3Instance, _vr: *const u32, _nvr: usize, _a: *mut f64) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unsupported::<$model>(c, $crate::machine::Function::Unsupported("fmi3GetShiftDecimal", "not supported: this FMU has no clocks")) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetShiftFraction(c: $crate::types3::fmi3Instance, _vr: *const u32, _nvr: usize, _a: *mut u64, _b: *mut u64) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unsupported::<$model>(c, $crate::machine::Function::Unsupported("fmi3GetShiftFraction", "not supported: this FMU has no clocks")) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetIntervalDecimal(c: $crate::types3::fmi3Instance, _vr: *const u32, _nvr: usize, _a: *const f64) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unsupported::<$model>(c, $crate::machine::Function::Unsupported("fmi3SetIntervalDecimal", "not supported: this FMU has no clocks")) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetIntervalFraction(c: $crate::types3::fmi3Instance, _vr: *const u32, _nvr: usize, _a: *const u64, _b: *const u64) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unsupported::<$model>(c, $crate::machine::Function::Unsupported("fmi3SetIntervalFraction", "not supported: this FMU has no clocks")) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetShiftDecimal(c: $crate::types3::fmi3Instance, _vr: *const u32, _nvr: usize, _a: *const f64) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unsupported::<$model>(c, $crate::machine::Function::Unsupported("fmi3SetShiftDecimal", "not supported: this FMU has no clocks")) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetShiftFraction(c: $crate::types3::fmi3Instance, _vr: *const u32, _nvr: usize, _a: *const u64, _b: *const u64) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unsupported::<$model>(c, $crate::machine::Function::Unsupported("fmi3SetShiftFraction", "not supported: this FMU has no clocks")) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(c: $crate::types3::fmi3Instance) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unsupported::<$model>(c, $crate::machine::Function::Unsupported("fmi3EnterContinuousTimeMode", "not supported: a model-exchange function, and this FMU implements co-simulation only")) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3CompletedIntegratorStep(c: $crate::types3::fmi3Instance, _n: u8, _a: *mut u8, _b: *mut u8) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unsupported::<$model>(c, $crate::machine::Function::Unsupported("fmi3CompletedIntegratorStep", "not supported: a model-exchange function, and this FMU implements co-simulation only")) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetTime(c: $crate::types3::fmi3Instance, _t: f64) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unsupported::<$model>(c, $crate::machine::Function::Unsupported("fmi3SetTime", "not supported: a model-exchange function, and this FMU implements co-simulation only")) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3SetContinuousStates(c: $crate::types3::fmi3Instance, _x: *const f64, _n: usize) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unsupported::<$model>(c, $crate::machine::Function::Unsupported("fmi3SetContinuousStates", "not supported: a model-exchange function, and this FMU implements co-simulation only")) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(c: $crate::types3::fmi3Instance, _x: *mut f64, _n: usize) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unsupported::<$model>(c, $crate::machine::Function::Unsupported("fmi3GetContinuousStateDerivatives", "not supported: a model-exchange function, and this FMU implements co-simulation only")) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetEventIndicators(c: $crate::types3::fmi3Instance, _x: *mut f64, _n: usize) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unsupported::<$model>(c, $crate::machine::Function::Unsupported("fmi3GetEventIndicators", "not supported: a model-exchange function, and this FMU implements co-simulation only")) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetContinuousStates(c: $crate::types3::fmi3Instance, _x: *mut f64, _n: usize) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unsupported::<$model>(c, $crate::machine::Function::Unsupported("fmi3GetContinuousStates", "not supported: a model-exchange function, and this FMU implements co-simulation only")) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(c: $crate::types3::fmi3Instance, _x: *mut f64, _n: usize) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unsupported::<$model>(c, $crate::machine::Function::Unsupported("fmi3GetNominalsOfContinuousStates", "not supported: a model-exchange function, and this FMU implements co-simulation only")) }
        } }

        $crate::__fmi2_fn! { $mode;
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3ActivateModelPartition(c: $crate::types3::fmi3Instance, _clock: u32, _t: f64) -> $crate::types3::fmi3Status {
            // SAFETY: see above.
            unsafe { $crate::ffi3::unsupported::<$model>(c, $crate::machine::Function::Unsupported("fmi3ActivateModelPartition", "not supported: a scheduled-execution function, and this FMU implements co-simulation only")) }
        } }
    };
}
