//! The drive FMU's shared library as an importer of either standard sees it: exactly the 34
//! `fmi2*` and the FMI 3.0 `fmi3*` symbols (`nm -D --defined-only`), `dlopen` through the
//! framework's driver, the committed XML's GUID accepted and another refused, a speed
//! set-point, steps, the torque output, the same bits through both ABIs. Library:
//! `DRIVE_FMU=path/DcMotorDrive.fmu` / `DRIVE_FMU3=path/fmi3/DcMotorDrive.fmu` (tests/run_all.sh
//! sets them; the .so is extracted), else this profile's cdylib.

#![cfg(unix)] // dlopen, nm: a Unix test

use std::path::PathBuf;

use dc_motor_drive::fmu::{GUID, MODEL_IDENTIFIER};
use dc_motor_drive::table::by_name;
use fmi_cs::description::Standard;
use fmi_cs::host::{test_library, Api};
use fmi_cs::types::Status;

fn library(standard: Standard) -> PathBuf {
    let (var, want) = match standard {
        Standard::Fmi2 => (
            "DRIVE_FMU",
            dc_motor_drive::description::model_description(),
        ),
        Standard::Fmi3 => (
            "DRIVE_FMU3",
            dc_motor_drive::description::model_description_fmi3(),
        ),
    };
    test_library(
        var,
        MODEL_IDENTIFIER,
        standard,
        "libdc_motor_drive.so",
        Some(&want),
    )
}

#[test]
fn exports_exactly_the_functions_of_both_standards() {
    for standard in [Standard::Fmi2, Standard::Fmi3] {
        fmi_cs::host::assert_exports_both_standards(&library(standard));
    }
}

/// Output `shaft.torque` (N m) after five 1 ms steps towards a 50 rad/s set-point.
fn torque_after_five_steps(standard: Standard) -> f64 {
    let api = Api::load(&library(standard), standard).unwrap();
    assert!(api
        .instantiate("d", "{00000000-0000-0000-0000-000000000000}", None)
        .is_none());
    let mut s = api.instantiate("d", GUID, None).unwrap();
    assert_eq!(s.enter_initialization(0.0, None), Status::OK);
    let sp = by_name("speed.setpoint").unwrap().spec.vr;
    assert_eq!(s.set_reals(&[sp], &[50.0]), Status::OK);
    assert_eq!(s.exit_initialization(), Status::OK);
    for k in 0..5 {
        assert_eq!(s.do_step(k as f64 * 1e-3, 1e-3), Status::OK);
    }
    let tq = by_name("shaft.torque").unwrap().spec.vr;
    let mut x = [f64::NAN];
    assert_eq!(s.get_reals(&[tq], &mut x), Status::OK);
    x[0]
}

#[test]
fn dlopen_instantiate_set_point_and_step_through_both_abis() {
    let t2 = torque_after_five_steps(Standard::Fmi2);
    // the speed error of 50 rad/s saturates the torque reference: the current has settled at
    // the limit after 5 ms (current loop 0.23 ms)
    assert!((t2 - 30.0).abs() < 0.05, "{t2}");
    let t3 = torque_after_five_steps(Standard::Fmi3);
    assert_eq!(t2.to_bits(), t3.to_bits(), "FMI 2 {t2} N m, FMI 3 {t3} N m");
}
