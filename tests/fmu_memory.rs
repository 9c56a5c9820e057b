//! Resident memory of the process across many FMU life cycles (in process, through the
//! exported C functions): after a warm-up, RSS (VmRSS of /proc/self/status) may grow by at most
//! a fixed bound over
//!
//! - 10,000 `fmi2Instantiate` / `fmi2FreeInstance` cycles (no initialisation) — bound 4 MiB,
//!   i.e. under 420 bytes per cycle, while one instance holds about 10 KiB of variable values;
//! - 1,000 `fmi2GetFMUstate` / `fmi2FreeFMUstate` cycles on an initialised instance, and 1,000
//!   serialise / deserialise / free cycles — bound 2 MiB each, while one state is 5.4 KiB (a
//!   leak of every state would add 5.4 MB);
//! - 200 full cycles: instantiate, initialise (static solution, factorisations), 10 steps,
//!   reset, initialise again, free — bound 16 MiB, while one initialised instance holds
//!   several hundred KiB of matrices.
//!
//! One test function, so that no other test of this binary allocates concurrently.

#![cfg(target_os = "linux")] // reads /proc/self/status

use std::ptr;

use gearbox::fmi::types::*;
use gearbox::fmu::exports::*;

#[path = "support/fmi_driver.rs"]
mod fmi_driver;

use fmi_driver::Driver;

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

fn init(c: fmi2Component) {
    unsafe {
        assert_eq!(fmi2EnterInitializationMode(c), Status::OK);
        assert_eq!(fmi2ExitInitializationMode(c), Status::OK);
    }
}

#[test]
fn life_cycles_do_not_grow_resident_memory() {
    // 10,000 instantiate / free
    let g = growth(500, 10_000, || drop(Driver::new()));
    report("10000 x fmi2Instantiate + fmi2FreeInstance", g, 4 * MIB);

    // 1,000 get / free FMU state on an initialised instance
    let d = Driver::new();
    let c = d.component();
    init(c);
    unsafe { assert_eq!(fmi2DoStep(c, 0.0, 1e-4, fmi2True), Status::OK) };
    let g = growth(100, 1_000, || unsafe {
        let mut s: fmi2FMUstate = ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut s), Status::OK);
        assert_eq!(fmi2FreeFMUstate(c, &mut s), Status::OK);
    });
    report("1000 x fmi2GetFMUstate + fmi2FreeFMUstate", g, 2 * MIB);

    // 1,000 get / serialise / deserialise / set / free
    let g = growth(100, 1_000, || unsafe {
        let mut s: fmi2FMUstate = ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut s), Status::OK);
        let mut n = 0usize;
        assert_eq!(fmi2SerializedFMUstateSize(c, s, &mut n), Status::OK);
        let mut buf = vec![0 as fmi2Byte; n];
        assert_eq!(fmi2SerializeFMUstate(c, s, buf.as_mut_ptr(), n), Status::OK);
        let mut s2: fmi2FMUstate = ptr::null_mut();
        assert_eq!(
            fmi2DeSerializeFMUstate(c, buf.as_ptr(), n, &mut s2),
            Status::OK
        );
        assert_eq!(fmi2SetFMUstate(c, s2), Status::OK);
        assert_eq!(fmi2FreeFMUstate(c, &mut s), Status::OK);
        assert_eq!(fmi2FreeFMUstate(c, &mut s2), Status::OK);
    });
    report(
        "1000 x get + serialise + deserialise + set + free FMU state",
        g,
        2 * MIB,
    );
    drop(d);

    // 200 full life cycles with initialisation, steps, reset
    let g = growth(20, 200, || {
        let d = Driver::new();
        let c = d.component();
        init(c);
        let mut t = 0.0;
        for _ in 0..10 {
            unsafe { assert_eq!(fmi2DoStep(c, t, 1e-4, fmi2True), Status::OK) };
            t += 1e-4;
        }
        unsafe { assert_eq!(fmi2Reset(c), Status::OK) };
        init(c);
        d.check_outputs("re-initialisation").unwrap();
    });
    report(
        "200 x instantiate + initialise + 10 steps + reset + initialise + free",
        g,
        16 * MIB,
    );
}
