//! Resident memory of the process across many FMU life cycles (in process, through the
//! exported C functions of each standard, the same test code for FMI 2.0 and FMI 3.0 through
//! the framework's driver): after a warm-up, RSS (VmRSS of /proc/self/status) may grow by at
//! most a fixed bound over
//!
//! - 10,000 instantiate / free cycles (no initialisation) — bound 4 MiB, i.e. under 420 bytes
//!   per cycle, while one instance holds about 10 KiB of variable values;
//! - 1,000 cycles on an initialised instance of: get state, serialise, free; deserialise, set
//!   state, free — bound 2 MiB, while one state is 5.4 KiB (a leak of every state would add
//!   5.4 MB);
//! - 200 full cycles: instantiate, initialise (static solution, factorisations), 10 steps,
//!   reset, initialise again, free — bound 16 MiB, while one initialised instance holds
//!   several hundred KiB of matrices.
//!
//! One test function, so that no other test of this binary allocates concurrently.

#![cfg(target_os = "linux")] // reads /proc/self/status

use gearbox::fmi::host::Session;
use gearbox::fmi::types::Status;
use gearbox::fmi::VarType;
use gearbox::fmu::GUID;

#[path = "support/in_process.rs"]
mod in_process;

use in_process::{outputs, STANDARDS};

/// Resident set size of this process, bytes.
fn rss_bytes() -> usize {
    let status = std::fs::read_to_string("/proc/self/status").expect("/proc/self/status");
    let kb: usize = status
        .lines()
        .find_map(|l| l.strip_prefix("VmRSS:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
        .expect("VmRSS line");
    kb * 1024
}

const MIB: usize = 1024 * 1024;

/// Runs `f` `warm` times, then `n` times, and returns the RSS growth over the `n` runs.
fn growth(warm: usize, n: usize, mut f: impl FnMut()) -> (usize, usize, isize) {
    for _ in 0..warm {
        f();
    }
    let before = rss_bytes();
    for _ in 0..n {
        f();
    }
    let after = rss_bytes();
    (before, after, after as isize - before as isize)
}

fn report(what: &str, (before, after, grown): (usize, usize, isize), bound: usize) {
    eprintln!(
        "{what}: RSS {:.1} MiB -> {:.1} MiB ({:+} KiB), bound {} KiB",
        before as f64 / MIB as f64,
        after as f64 / MIB as f64,
        grown / 1024,
        bound / 1024
    );
    assert!(
        grown < bound as isize,
        "{what}: resident memory grew by {grown} bytes (bound {bound})"
    );
}

fn init(s: &mut Session) {
    assert_eq!(s.enter_initialization(0.0, None), Status::OK);
    assert_eq!(s.exit_initialization(), Status::OK);
}

#[test]
fn life_cycles_do_not_grow_resident_memory_through_either_abi() {
    for api in STANDARDS.map(in_process::api) {
        let p = api.standard().prefix();
        // 10,000 instantiate / free
        let g = growth(500, 10_000, || {
            drop(api.instantiate("m", GUID, None).unwrap())
        });
        report(&format!("10000 x instantiate + free ({p})"), g, 4 * MIB);

        // 1,000 get / serialise / deserialise / set / free on an initialised instance
        let mut s = api.instantiate("m", GUID, None).unwrap();
        init(&mut s);
        assert_eq!(s.do_step(0.0, 1e-4), Status::OK);
        let g = growth(100, 1_000, || {
            let bytes = s.save().unwrap();
            assert_eq!(s.restore(&bytes), Status::OK);
        });
        report(
            &format!("1000 x get + serialise + free, deserialise + set + free FMU state ({p})"),
            g,
            2 * MIB,
        );
        drop(s);

        // 200 full life cycles with initialisation, steps, reset
        let reals = outputs(VarType::Real);
        let mut out = vec![0.0; reals.len()];
        let g = growth(20, 200, || {
            let mut s = api.instantiate("m", GUID, None).unwrap();
            init(&mut s);
            let mut t = 0.0;
            for _ in 0..10 {
                assert_eq!(s.do_step(t, 1e-4), Status::OK);
                t += 1e-4;
            }
            assert_eq!(s.reset(), Status::OK);
            init(&mut s);
            assert_eq!(s.get_reals(&reals, &mut out), Status::OK);
            assert!(out.iter().all(|x| x.is_finite()), "re-initialisation");
        });
        report(
            &format!("200 x instantiate + initialise + 10 steps + reset + initialise + free ({p})"),
            g,
            16 * MIB,
        );
    }
}
