//! Real-time factor of the gearbox FMU through its C API: `fmi2DoStep` with 1 ms
//! communication steps and the default 1e-5 s internal step, in process (the same functions
//! the cdylib exports). `cargo bench --bench fmu_rtf` prints the median of 5 runs of 1 s
//! simulated time and a JSON line; under `cargo test` (no `--bench` argument) it does nothing.

use std::ffi::c_void;
use std::ptr;
use std::time::Instant;

use gearbox::fmi::types::*;
use gearbox::fmu::exports::*;
use gearbox::fmu::GUID;

/// Logger without the C-variadic tail (the layer passes no variadic arguments; see
/// tests/fmi_layer.rs for why this is ABI-compatible on x86_64 and AArch64).
unsafe extern "C" fn quiet(_: *mut c_void, _: fmi2String, _: Status, _: fmi2String, _: fmi2String) {
}

type VariadicLogger =
    unsafe extern "C" fn(*mut c_void, fmi2String, Status, fmi2String, fmi2String, ...);
type FixedLogger = unsafe extern "C" fn(*mut c_void, fmi2String, Status, fmi2String, fmi2String);

/// Wall time (s) of `simulated` seconds in steps of `h`.
fn one_run(simulated: f64, h: f64) -> f64 {
    let fixed: FixedLogger = quiet;
    // SAFETY: see `quiet`.
    let logger = unsafe { std::mem::transmute::<FixedLogger, VariadicLogger>(fixed) };
    let cb = fmi2CallbackFunctions {
        logger: Some(logger),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: ptr::null_mut(),
    };
    let guid = std::ffi::CString::new(GUID).unwrap();
    // SAFETY: valid arguments per the FMI 2.0 API; the instance is freed below.
    unsafe {
        let c = fmi2Instantiate(
            c"bench".as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            ptr::null(),
            &cb,
            fmi2False,
            fmi2False,
        );
        assert!(!c.is_null());
        assert_eq!(
            fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0),
            Status::OK
        );
        assert_eq!(fmi2EnterInitializationMode(c), Status::OK);
        assert_eq!(fmi2ExitInitializationMode(c), Status::OK);
        let n = (simulated / h).round() as usize;
        let t0 = Instant::now();
        for i in 0..n {
            assert_eq!(fmi2DoStep(c, i as f64 * h, h, fmi2True), Status::OK);
        }
        let wall = t0.elapsed().as_secs_f64();
        fmi2FreeInstance(c);
        wall
    }
}

fn main() {
    if !std::env::args().any(|a| a == "--bench") {
        return;
    }
    let (simulated, h) = (1.0, 1e-3);
    let mut walls: Vec<f64> = (0..5).map(|_| one_run(simulated, h)).collect();
    walls.sort_by(f64::total_cmp);
    let median = walls[walls.len() / 2];
    println!(
        "fmi2DoStep, h = {h} s, internal dt = 1e-5 s, {simulated} s simulated: median wall {median:.4} s over 5 runs -> real-time factor {:.2}",
        simulated / median
    );
    println!(
        "{{\"communication_step_s\": {h}, \"simulated_s\": {simulated}, \"wall_s_median\": {median}, \"real_time_factor\": {}}}",
        simulated / median
    );
}
