//! Bad flank data for the loaded tooth contact analysis, where a user meets it: on the command
//! line (`gearbox lte --set ...`, the same keys as a configuration file) and at the
//! initialisation of the gearbox FMU through its exported C functions of both standards (the
//! framework's driver, in process). Each of the four cases
//! of the specification must give one line naming the key (the FMU variable in the FMU), the
//! value and the rule:
//!
//! - a relief larger than the addendum region (its start below the operating pitch circle);
//! - a relief start outside the path of contact;
//! - an accuracy grade outside 1-12;
//! - a single pitch deviation list whose length is not the tooth count (the FMU has no list
//!   parameter: it offers the grade and a seed, so this case is the CLI's only).

use gearbox::fmi::description::Standard;
use gearbox::fmi::types::Status;

#[path = "support/in_process.rs"]
mod in_process;

use in_process::{session, ByName, STANDARDS};

fn gearbox(args: &[&str]) -> (i32, String) {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_gearbox"))
        .args(args)
        .output()
        .expect("run gearbox");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn cli_refuses_bad_flank_data_in_one_line() {
    let list35 = format!(
        "gear.pinion1.errors.single_pitch_deviations_m=[{}]",
        vec!["1e-6"; 35].join(",")
    );
    let cases: Vec<(Vec<&str>, Vec<&str>)> = vec![
        // stage 1 pinion: operating pitch diameter 54 mm, tip 57 mm; a tip relief starting at
        // 53 mm would reach into the dedendum
        (
            vec![
                "--set",
                "gear.pinion1.tip_relief.amount_m=5e-6",
                "--set",
                "gear.pinion1.tip_relief.start_diameter_m=0.053",
            ],
            vec![
                "gear.pinion1.tip_relief.start_diameter_m = 0.053",
                "addendum region",
            ],
        ),
        // a start beyond the tip: off the path of contact
        (
            vec![
                "--set",
                "gear.pinion1.tip_relief.amount_m=5e-6",
                "--set",
                "gear.pinion1.tip_relief.start_diameter_m=0.06",
            ],
            vec![
                "gear.pinion1.tip_relief.start_diameter_m = 0.06",
                "path of contact",
            ],
        ),
        // a roll angle before the start of the active profile of the wheel
        (
            vec![
                "--set",
                "gear.gear1.root_relief.amount_m=5e-6",
                "--set",
                "gear.gear1.root_relief.start_roll_angle_rad=0.01",
            ],
            vec![
                "gear.gear1.root_relief.start_roll_angle_rad = 0.01",
                "path of contact",
            ],
        ),
        (
            vec!["--set", "gear.gear1.errors.accuracy_grade=13"],
            vec![
                "gear.gear1.errors.accuracy_grade = 13",
                "ISO 1328-1 flank tolerance class 1 to 12",
            ],
        ),
        (
            vec!["--set", &list35],
            vec![
                "gear.pinion1.errors.single_pitch_deviations_m = [35 values]",
                "one value per tooth (36 teeth)",
            ],
        ),
    ];
    for (set, want) in cases {
        let mut args = vec!["lte", "--samples", "20"];
        args.extend(&set);
        let (code, err) = gearbox(&args);
        assert_eq!(code, 2, "{set:?}: {err}");
        for w in &want {
            assert!(err.contains(w), "{set:?}: {err:?} lacks {w:?}");
        }
        assert_eq!(err.trim_end().lines().count(), 1, "{set:?}: {err}");
        println!("{}", err.trim_end());
    }
}

// ----- the FMU in process -------------------------------------------------------------------

/// A parameter value for the FMU.
#[derive(Clone, Copy, Debug)]
enum P {
    R(f64),
    I(i32),
}

/// Instantiates the FMU through `standard` (the framework's driver), sets `values`,
/// initialises; returns the status of the first call that is not OK (or of the
/// initialisation) and the message of the last log line. Frees the instance.
fn initialise_with(standard: Standard, values: &[(&str, P)]) -> (Status, String) {
    let mut s = session(standard, "flanks");
    let mut st = Status::OK;
    for (name, v) in values {
        st = match *v {
            P::R(x) => s.set(name, x),
            P::I(i) => s.set_int(name, i),
        };
        if st != Status::OK {
            break;
        }
    }
    if st == Status::OK {
        st = s.enter_initialization(0.0, None);
        if st == Status::OK {
            st = s.exit_initialization();
        }
    }
    let last = s.last_log();
    let message = last.split_once("] ").map_or(last.as_str(), |(_, m)| m);
    (st, message.to_string())
}

#[test]
fn fmu_initialisation_refuses_bad_flank_data_naming_the_variable() {
    use P::*;
    let cases: Vec<(Vec<(&str, P)>, Vec<&str>)> = vec![
        (
            vec![
                ("gear.pinion1.tipRelief.amount", R(5e-6)),
                ("gear.pinion1.tipRelief.startDiameter", R(0.053)),
            ],
            vec![
                "gear.pinion1.tipRelief.startDiameter = 0.053",
                "addendum region",
            ],
        ),
        (
            vec![
                ("gear.pinion1.tipRelief.amount", R(5e-6)),
                ("gear.pinion1.tipRelief.startDiameter", R(0.06)),
            ],
            vec![
                "gear.pinion1.tipRelief.startDiameter = 0.06",
                "path of contact",
            ],
        ),
        (
            vec![
                ("gear.gear1.rootRelief.amount", R(5e-6)),
                ("gear.gear1.rootRelief.startRollAngle", R(0.01)),
            ],
            vec![
                "gear.gear1.rootRelief.startRollAngle = 0.01",
                "path of contact",
            ],
        ),
        (
            vec![("gear.gear2.pitchError.grade", I(13))],
            vec!["gear.gear2.pitchError.grade", "13", "1 to 12"],
        ),
        (
            vec![("gear.pinion2.pitchError.grade", I(-1))],
            vec!["gear.pinion2.pitchError.grade", "-1"],
        ),
    ];
    for standard in STANDARDS {
        for (values, want) in &cases {
            let (st, last) = initialise_with(standard, values);
            let p = standard.prefix();
            assert_eq!(st, Status::Error, "{p} {values:?}: {} ({last})", st.name());
            for w in want {
                assert!(
                    last.contains(w),
                    "{p} {values:?}: log line {last:?} lacks {w:?}"
                );
            }
            assert!(!last.contains('\n') && !last.contains("panic"), "{last}");
            println!("{p}: {last}");
        }
        // the good neighbours of those values initialise
        let (st, last) = initialise_with(
            standard,
            &[
                ("gear.pinion1.tipRelief.amount", P::R(5e-6)),
                ("gear.pinion1.tipRelief.startDiameter", P::R(0.0555)),
                ("gear.gear2.pitchError.grade", P::I(12)),
            ],
        );
        assert_eq!(st, Status::OK, "{last}");
    }
}
