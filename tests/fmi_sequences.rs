//! Property test: random sequences of FMI calls with random arguments against the gearbox FMU
//! (in process, through the exported C functions of each standard, the same test code for FMI
//! 2.0 and FMI 3.0). Each case decodes random bytes into up to 40 calls
//! (`tests/support/fmi_ops.rs`, shared with the fuzz target `fmi_calls`) and checks after every
//! call (`tests/support/fmi_driver.rs`) that the status is the one the standard's CS state table
//! and the argument rules give for the modelled state, that nothing panics (no "panic" line in
//! the log), that every error comes with a log line, and that a successful step or
//! initialisation leaves all Real outputs finite; at the end the instance must reset,
//! initialise and step.
//!
//! `PROPTEST_CASES` overrides the number of cases per standard (default 256).

use gearbox::fmi::description::Standard;
use proptest::prelude::*;

#[path = "support/fmi_driver.rs"]
mod fmi_driver;
#[path = "support/fuzz_inputs.rs"]
mod fuzz_inputs;

use fmi_driver::{decode, Driver, Op};

fn cases() -> u32 {
    std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(256)
}

/// One case: the sequence from `bytes` through `standard`.
fn check(standard: Standard, bytes: &[u8]) -> Result<(), TestCaseError> {
    let ops = decode(bytes, 40);
    let mut d = Driver::of(standard);
    let r = d.run(&ops);
    if std::env::var_os("FMI_SEQUENCES_STATS").is_some() {
        eprintln!(
            "{} calls {} inits {} steps {}",
            standard.prefix(),
            d.calls,
            d.inits,
            d.steps
        );
    }
    prop_assert!(r.is_ok(), "{}\nsequence: {:?}", r.unwrap_err(), ops);
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: cases(),
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    #[test]
    fn random_call_sequences_follow_the_fmi2_state_table(bytes in prop::collection::vec(any::<u8>(), 0..600)) {
        check(Standard::Fmi2, &bytes)?;
    }

    #[test]
    fn random_call_sequences_follow_the_fmi3_state_table(bytes in prop::collection::vec(any::<u8>(), 0..600)) {
        check(Standard::Fmi3, &bytes)?;
    }
}

/// `n` bytes that look random, the same for the same `seed`.
fn pseudo_random_bytes(seed: u32, n: u32) -> Vec<u8> {
    (0..n)
        .map(|i| {
            (seed
                .wrapping_mul(2654435761)
                .wrapping_add(i.wrapping_mul(40503))
                >> 11) as u8
        })
        .collect()
}

/// The decoder reaches every kind of call, and the driver's model is not vacuous: a sequence
/// that initialises and steps does step, and a sequence of random bytes exercises states.
#[test]
fn the_generator_covers_every_call_and_the_driver_steps() {
    let mut seen = std::collections::BTreeSet::new();
    for seed in 0u32..4000 {
        let bytes = pseudo_random_bytes(seed, 64);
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
    for standard in fmi_driver::in_process::STANDARDS {
        let mut d = Driver::of(standard);
        d.run(&ops).unwrap();
        assert_eq!(
            (d.inits, d.steps),
            (2, 4),
            "{standard:?}: both initialisations and all steps succeeded"
        );
    }
}

/// The fuzz targets' inputs through the code the targets run (`tests/support/fuzz_inputs.rs`),
/// through both standards, no invariant broken: every seed of `fuzz/seeds/fmu_state` as
/// written (bit 2 of the first byte clear: FMI 2.0) and with bit 2 set (FMI 3.0), each whole
/// ("raw") seed also restored as it is by a fresh instance of that standard; and `fmi_calls`
/// inputs with bit 0 of the first byte clear (FMI 2.0) and set (FMI 3.0).
#[test]
fn the_fuzz_inputs_and_seeds_run_through_both_standards() {
    use fuzz_inputs::standard;
    use gearbox::fmi::types::Status;
    assert_eq!(
        [
            standard(0b010, 0),
            standard(0b011, 0),
            standard(0b011, 2),
            standard(0b100, 2)
        ],
        [
            Standard::Fmi2,
            Standard::Fmi3,
            Standard::Fmi2,
            Standard::Fmi3
        ]
    );
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz/seeds/fmu_state");
    let mut seeds: Vec<_> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .collect();
    seeds.sort();
    assert_eq!(seeds.len(), 9, "{seeds:?}");
    // the seeds are states of the paper's gearbox: another system's instance refuses them
    // (through the driver above they still run, as fuzzed bytes)
    let restore_raw = !fmi_driver::in_process::skip_unless_paper(
        "restoring the fuzz seeds as they are",
        "they are FMU states of the paper's gearbox",
    );
    for path in &seeds {
        let seed = std::fs::read(path).unwrap();
        assert_eq!(seed[0] & 4, 0, "{}: written for FMI 2.0", path.display());
        for flags in [seed[0], seed[0] | 4] {
            let standard = standard(flags, 2);
            let mut input = seed.clone();
            input[0] = flags;
            if let Err(e) = fuzz_inputs::state(&input) {
                panic!("{} through {}: {e}", path.display(), standard.prefix());
            }
            if restore_raw && flags & 2 == 0 {
                let mut s = fmi_driver::in_process::session(standard, "seed");
                assert_eq!(
                    s.restore(&input[1..]),
                    Status::OK,
                    "{} through {}: {} (a stale seed? regenerate the seeds: cargo test --test \
                     fmi_sequences write_fuzz_seeds -- --ignored)",
                    path.display(),
                    standard.prefix(),
                    s.last_log()
                );
            }
        }
    }
    for seed in 0u32..8 {
        let mut bytes = pseudo_random_bytes(seed, 200);
        for flags in [0u8, 1] {
            bytes[0] = flags;
            if let Err(e) = fuzz_inputs::calls(&bytes) {
                panic!(
                    "fmi_calls input {seed} through {}: {e}",
                    standard(flags, 0).prefix()
                );
            }
        }
    }
    fuzz_inputs::calls(&[]).expect("the empty input");
    fuzz_inputs::state(&[]).expect("the empty input");
}

/// Writes the seed corpora of the fuzz targets `fmu_state` (real serialised states taken in
/// Instantiated, after initialisation and after steps, each as given and as a "sealed"
/// body) and `config_toml` (the complete default configuration) into `fuzz/seeds/`.
/// Run by hand: `cargo test --test fmi_sequences write_fuzz_seeds -- --ignored`.
#[test]
#[ignore]
fn write_fuzz_seeds() {
    assert!(
        fmi_driver::in_process::is_paper(),
        "the seeds are the paper's FMU states: unset GEARBOX_SYSTEM"
    );
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz/seeds");
    std::fs::create_dir_all(dir.join("fmu_state")).unwrap();
    std::fs::create_dir_all(dir.join("config_toml")).unwrap();
    let mut d = Driver::new();
    let mut n = 0;
    let mut save = |d: &mut Driver, tag: &str| {
        let buf = d.session().save().unwrap();
        for mode in [0u8, 1] {
            let mut f = vec![mode];
            f.extend_from_slice(&buf);
            std::fs::write(dir.join(format!("fmu_state/{tag}_raw{mode}")), &f).unwrap();
        }
        let mut f = vec![3u8];
        f.extend_from_slice(&buf[..buf.len() - 8]);
        std::fs::write(dir.join(format!("fmu_state/{tag}_sealed")), &f).unwrap();
        n += 1;
    };
    save(&mut d, "instantiated");
    d.apply(&Op::EnterInit).unwrap();
    d.apply(&Op::ExitInit).unwrap();
    save(&mut d, "initialised");
    d.apply(&Op::DoStep {
        t: fmi_driver::TimeArg::Exact,
        h: 1e-4,
    })
    .unwrap();
    save(&mut d, "stepped");
    assert_eq!(n, 3);
    let config = gearbox::config::Config::default().to_documented_toml();
    std::fs::write(dir.join("config_toml/default.toml"), config).unwrap();
}
