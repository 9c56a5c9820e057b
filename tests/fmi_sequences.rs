//! Property test: random sequences of FMI calls with random arguments against the gearbox FMU
//! (in process, through the exported C functions). Each case decodes random bytes into up to
//! 40 calls (`tests/support/fmi_driver.rs`, shared with the fuzz target `fmi_calls`) and checks
//! after every call that the status is the one the FMI 2.0 CS state table and the argument
//! rules give for the modelled state, that nothing panics (no "panic" line in the log), that
//! every fmi2Error comes with a log line, and that a successful step or initialisation leaves
//! all Real outputs finite; at the end the instance must reset, initialise and step.
//!
//! `PROPTEST_CASES` overrides the number of cases (default 256).

use proptest::prelude::*;

#[path = "support/fmi_driver.rs"]
mod fmi_driver;

use fmi_driver::{decode, Driver, Op};

fn cases() -> u32 {
    std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(256)
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: cases(),
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    #[test]
    fn random_call_sequences_follow_the_state_table(bytes in prop::collection::vec(any::<u8>(), 0..600)) {
        let ops = decode(&bytes, 40);
        let mut d = Driver::new();
        let r = d.run(&ops);
        if std::env::var_os("FMI_SEQUENCES_STATS").is_some() {
            eprintln!("calls {} inits {} steps {}", d.calls, d.inits, d.steps);
        }
        prop_assert!(r.is_ok(), "{}\nsequence: {:?}", r.unwrap_err(), ops);
    }
}

/// The decoder reaches every kind of call, and the driver's model is not vacuous: a sequence
/// that initialises and steps does step, and a sequence of random bytes exercises states.
#[test]
fn the_generator_covers_every_call_and_the_driver_steps() {
    let mut seen = std::collections::BTreeSet::new();
    for seed in 0u32..4000 {
        let bytes: Vec<u8> = (0..64u32)
            .map(|i| {
                (seed
                    .wrapping_mul(2654435761)
                    .wrapping_add(i.wrapping_mul(40503))
                    >> 11) as u8
            })
            .collect();
        for op in decode(&bytes, 40) {
            let name = format!("{op:?}");
            seen.insert(name.split([' ', '(', '{']).next().unwrap().to_string());
        }
    }
    for kind in [
        "SetDebugLogging",
        "SetupExperiment",
        "EnterInit",
        "ExitInit",
        "Terminate",
        "Reset",
        "Next",
        "DoStep",
        "Get",
        "Set",
        "GetState",
        "SetState",
        "FreeState",
        "RoundTrip",
        "Status",
        "CancelStep",
        "DirectionalDerivative",
        "NullComponent",
    ] {
        assert!(
            seen.contains(kind),
            "the decoder never produces {kind}: {seen:?}"
        );
    }
    let mut d = Driver::new();
    let ops = [
        Op::EnterInit,
        Op::ExitInit,
        Op::DoStep {
            t: fmi_driver::TimeArg::Exact,
            h: 1e-4,
        },
        Op::GetState { slot: 0 },
        Op::RoundTrip {
            from: 0,
            to: 1,
            flip: None,
            cut: 0,
        },
        Op::DoStep {
            t: fmi_driver::TimeArg::Exact,
            h: 5e-5,
        },
        Op::SetState { slot: 1 },
        Op::DoStep {
            t: fmi_driver::TimeArg::Exact,
            h: 5e-5,
        },
    ];
    d.run(&ops).unwrap();
    assert_eq!(
        (d.inits, d.steps),
        (2, 4),
        "both initialisations and all steps succeeded"
    );
}

/// Writes the seed corpora of the fuzz targets `fmu_state` (real serialised states taken in
/// Instantiated, after initialisation and after steps, each as given and as a "sealed"
/// body) and `config_toml` (the complete default configuration) into `fuzz/seeds/`.
/// Run by hand: `cargo test --test fmi_sequences write_fuzz_seeds -- --ignored`.
#[test]
#[ignore]
fn write_fuzz_seeds() {
    use gearbox::fmu::exports::*;
    use std::ptr;
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz/seeds");
    std::fs::create_dir_all(dir.join("fmu_state")).unwrap();
    std::fs::create_dir_all(dir.join("config_toml")).unwrap();
    let mut d = Driver::new();
    let c = d.component();
    let mut n = 0;
    let mut save = |tag: &str| {
        let mut s = ptr::null_mut();
        let mut size = 0usize;
        unsafe {
            assert_eq!(fmi2GetFMUstate(c, &mut s), gearbox::fmi::types::Status::OK);
            fmi2SerializedFMUstateSize(c, s, &mut size);
            let mut buf = vec![0u8; size];
            fmi2SerializeFMUstate(c, s, buf.as_mut_ptr().cast(), size);
            fmi2FreeFMUstate(c, &mut s);
            for mode in [0u8, 1] {
                let mut f = vec![mode];
                f.extend_from_slice(&buf);
                std::fs::write(dir.join(format!("fmu_state/{tag}_raw{mode}")), &f).unwrap();
            }
            let mut f = vec![3u8];
            f.extend_from_slice(&buf[..buf.len() - 8]);
            std::fs::write(dir.join(format!("fmu_state/{tag}_sealed")), &f).unwrap();
        }
        n += 1;
    };
    save("instantiated");
    d.apply(&Op::EnterInit).unwrap();
    d.apply(&Op::ExitInit).unwrap();
    save("initialised");
    d.apply(&Op::DoStep {
        t: fmi_driver::TimeArg::Exact,
        h: 1e-4,
    })
    .unwrap();
    save("stepped");
    assert_eq!(n, 3);
    let config = gearbox::config::Config::default().to_documented_toml();
    std::fs::write(dir.join("config_toml/default.toml"), config).unwrap();
}
