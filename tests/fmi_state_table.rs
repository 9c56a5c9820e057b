//! The Co-Simulation state tables of both standards, cell by cell, through the gearbox FMU's
//! exported C functions in process, from the same test code: FMI 2.0 (FMI 2.0.5 section 4.2.4,
//! "Allowed Function Calls") and FMI 3.0 (FMI 3.0.2 sections 2.3 and 4.2, without Event Mode).
//!
//! For every state S of [`STATES`] and every function F of the standard's table: a fresh
//! instance is driven to S (through the framework's driver, [`Session`]), F is called once with
//! valid arguments, and the status and log are checked against the expected cell; afterwards
//! the instance must still be usable (reset returns OK and puts it back into Instantiated,
//! freeing frees it), except after F = free instance itself.
//!
//! Cells: FMI 2: 31 functions x 5 states = 155 (the 31 of the FMI 2.0 CS API that take a
//! component; `fmi2GetTypesPlatform`, `fmi2GetVersion`, `fmi2Instantiate` take none). FMI 3:
//! 71 functions x 5 states = 355 (every one of the 75 exported functions but the four without
//! an instance: `fmi3GetVersion` and the three `fmi3Instantiate*`). The functions without an
//! instance are checked in every state by the second test.
//!
//! States: Instantiated, InitializationMode, step complete (FMI 2 "StepComplete", FMI 3
//! "StepMode"), Terminated, and the state after a failure (FMI 2 "Error"; FMI 3 has no state of
//! that name: the framework calls it "Terminated (after an error)" — only reads, reset, FMU
//! states and freeing remain). Left out, because the gearbox FMU never reaches them: FMI 2
//! stepInProgress / stepCanceled / stepFailed (`fmi2DoStep` is synchronous and never
//! discards), Fatal (only a panic in reset or in restoring a state); FMI 3 Configuration and
//! Reconfiguration Mode (no structural parameters), Event Mode (`eventModeUsed = true` is
//! refused at instantiation), Intermediate Update Mode (no callback is accepted), Step
//! Discarded. The failure is reached as the framework defines it (a function failing for a
//! model reason, not a refused call): `boundary.torsion = "fast"` makes the exit of initialisation fail.
//!
//! Valid arguments per function: setters write an input where the type has one (Real:
//! `output.loadTorque`); the gearbox has no Integer/Boolean/String inputs, so those write a
//! fixed parameter (`bearing.balls`, `shaft.rigid`, `boundary.torsion`) with its start value, which is
//! legal but refused as "fixed parameter" after initialisation. Getters read an output where
//! the type has one (`stage1.meshForce`, `mesh.contactLoss`), else a parameter
//! (`shaft.input.elements`, `boundary.torsion`). Setting an FMU state and serialisation use a state taken
//! in S (for the failure state: taken in Instantiated before the failure). FMI 3 getters and
//! setters of types the FMU does not use are called with one value reference (5), which is
//! refused as "not a <type> variable" where the table allows the function.
//!
//! Legal cells assert the exact status: OK, Discard (FMI 2 status information the slave cannot
//! provide; its log line is filtered while logging is off, so not asserted), or Error for a
//! documented reason named in the log ("not supported" for the capabilities that are false,
//! "fixed parameter", "not a Float32 variable"); never an "illegal call sequence" line. Illegal
//! cells assert Error and a log line "<function>: illegal call sequence (state: <S>)" - except
//! `fmi2CancelStep`, which the framework words as "no step is in progress" (still naming the
//! function and the state).

use std::ffi::c_void;
use std::ptr;

use gearbox::fmi::description::Standard;
use gearbox::fmi::host::Session;
use gearbox::fmi::types::Status;

#[path = "support/in_process.rs"]
mod in_process;
#[path = "support/state_table_fmi2.rs"]
mod table2;
#[path = "support/state_table_fmi3.rs"]
mod table3;

use in_process::{session, vr, STANDARDS};

// ----- the tables -------------------------------------------------------------------------

/// The states tested, in the column order of the tables.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum St {
    Instantiated,
    InitializationMode,
    /// After one step (FMI 2 slaveInitialized / StepComplete, FMI 3 Step Mode).
    Step,
    Terminated,
    /// After a failure (FMI 2 Error, FMI 3 Terminated after an error).
    Failed,
}

pub const STATES: [St; 5] = [
    St::Instantiated,
    St::InitializationMode,
    St::Step,
    St::Terminated,
    St::Failed,
];

impl St {
    /// The framework's name of the state in `standard`, as written in its log lines.
    pub fn name_in(self, standard: Standard) -> &'static str {
        match (self, standard) {
            (St::Instantiated, _) => "Instantiated",
            (St::InitializationMode, _) => "InitializationMode",
            (St::Step, Standard::Fmi2) => "StepComplete",
            (St::Step, Standard::Fmi3) => "StepMode",
            (St::Terminated, _) => "Terminated",
            (St::Failed, Standard::Fmi2) => "Error",
            (St::Failed, Standard::Fmi3) => "Terminated (after an error)",
        }
    }
}

/// The expected outcome of one cell.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum E {
    /// Legal, OK.
    Ok,
    /// Legal, Discard (status not available).
    Discard,
    /// Legal by the table, but Error for the reason in the log line.
    Refused(&'static str),
    /// Not allowed in this state: Error, "illegal call sequence".
    Illegal,
}

/// One row: a function and its outcome in each of [`STATES`].
pub type Row = (&'static str, [E; 5]);

fn table(standard: Standard) -> &'static [Row] {
    match standard {
        Standard::Fmi2 => &table2::TABLE,
        Standard::Fmi3 => &table3::TABLE,
    }
}

fn expected(standard: Standard, func: &str, s: St) -> E {
    let col = STATES.iter().position(|&x| x == s).unwrap();
    table(standard)
        .iter()
        .find(|(f, _)| *f == func)
        .unwrap_or_else(|| panic!("{func} is not in the table"))
        .1[col]
}

// ----- an instance in a state -------------------------------------------------------------

/// One instance driven to a state, with an FMU state taken in it and its serialised bytes.
pub struct Inst {
    /// `None` once the cell freed the instance.
    pub s: Option<Session<'static>>,
    pub state: *mut c_void,
    pub bytes: Vec<u8>,
    /// The FMU time (where the next step starts), s.
    pub time: f64,
}

impl Inst {
    fn new(standard: Standard) -> Inst {
        Inst {
            s: Some(session(standard, "gearbox")),
            state: ptr::null_mut(),
            bytes: Vec::new(),
            time: 0.0,
        }
    }

    pub fn session(&mut self) -> &mut Session<'static> {
        self.s.as_mut().expect("a live instance")
    }

    /// The raw instance pointer, for the exported functions.
    pub fn c(&self) -> *mut c_void {
        self.s.as_ref().expect("a live instance").raw()
    }

    pub fn standard(&self) -> Standard {
        self.s.as_ref().expect("a live instance").standard()
    }

    pub fn lines(&self) -> Vec<String> {
        self.s.as_ref().map(|s| s.log()).unwrap_or_default()
    }

    pub fn last(&self) -> String {
        self.lines().pop().unwrap_or_default()
    }

    fn ok(&self, st: Status, what: &str) {
        assert_eq!(st, Status::OK, "{what}: {}", self.last());
    }

    /// Takes an FMU state into `self.state` and serialises it into `self.bytes`.
    fn take_state(&mut self) {
        let mut p = ptr::null_mut();
        let st = self.session().get_state(&mut p);
        self.ok(st, "take state");
        self.state = p;
        // SAFETY: `p` is a live state of this instance.
        let bytes = unsafe { self.session().serialize(p) };
        self.bytes = bytes.unwrap_or_else(|st| panic!("serialise: {} {}", st.name(), self.last()));
    }

    fn init(&mut self) {
        let st = self.session().enter_initialization(0.0, None);
        self.ok(st, "enter initialisation");
    }

    /// A fresh instance of `standard` in state `s`.
    fn in_state(standard: Standard, s: St) -> Inst {
        let mut f = Inst::new(standard);
        match s {
            St::Instantiated => {}
            St::InitializationMode => f.init(),
            St::Step | St::Terminated => {
                f.init();
                let st = f.session().exit_initialization();
                f.ok(st, "exit initialisation");
                let st = f.session().do_step(0.0, 1e-3);
                f.ok(st, "step");
                f.time = 1e-3;
                if s == St::Terminated {
                    let st = f.session().terminate();
                    f.ok(st, "terminate");
                }
            }
            St::Failed => {
                // The state for setting / serialising FMU states is taken before the failure.
                f.take_state();
                let st = f
                    .session()
                    .set_strings(&[vr("boundary.torsion")], &["fast"]);
                f.ok(st, "set boundary.torsion");
                f.init();
                let st = f.session().exit_initialization();
                let now = format!("(instance is now in state {})", s.name_in(standard));
                assert_eq!(st, Status::Error, "{}", f.last());
                assert!(f.last().contains(&now), "{} lacks {now}", f.last());
                return f;
            }
        }
        f.take_state();
        f
    }

    /// Frees the FMU state (if any) and then the instance, as a cell's free-instance call
    /// does: FMU states need a live instance to be freed.
    pub fn free_all(&mut self) -> Status {
        let st = self.free_state();
        if let Some(s) = self.s.take() {
            s.free();
        }
        st
    }

    fn free_state(&mut self) -> Status {
        let mut p = self.state;
        self.state = ptr::null_mut();
        // SAFETY: NULL or the live state of this instance.
        unsafe { self.session().free_state(&mut p) }
    }

    /// Still usable: frees the FMU state, resets (OK, back in Instantiated), frees.
    fn check_usable_and_free(mut self) -> Result<(), String> {
        if self.s.is_none() {
            return Ok(()); // the cell freed the instance
        }
        let mut problems = Vec::new();
        let st = self.free_state();
        if st != Status::OK {
            problems.push(format!("freeing the FMU state -> {}", st.name()));
        }
        let st = self.session().reset();
        if st != Status::OK {
            problems.push(format!("reset -> {} ({})", st.name(), self.last()));
        }
        let st = self.session().enter_initialization(0.0, None);
        if st != Status::OK {
            problems.push(format!(
                "not Instantiated after reset: entering initialisation -> {} ({})",
                st.name(),
                self.last()
            ));
        }
        self.free_all();
        if problems.is_empty() {
            Ok(())
        } else {
            Err(problems.join("; "))
        }
    }
}

impl Drop for Inst {
    fn drop(&mut self) {
        if self.s.is_some() {
            self.free_all();
        }
    }
}

/// Calls `func` once with valid arguments on the instance (OK for the void free-instance).
fn call(f: &mut Inst, func: &str) -> Status {
    match f.standard() {
        Standard::Fmi2 => table2::call(f, func),
        Standard::Fmi3 => table3::call(f, func),
    }
}

/// What an illegal call's log line says (the function, the reason, the state).
fn illegal_line(standard: Standard, func: &str, s: St) -> String {
    let why = if func == "fmi2CancelStep" {
        // The framework's wording for the one function that is illegal in every reachable state.
        "no step is in progress (fmi2DoStep never returns fmi2Pending)"
    } else {
        "illegal call sequence"
    };
    format!("{func}: {why} (state: {})", s.name_in(standard))
}

/// Runs one cell; `Err` describes the mismatch.
fn run_cell(standard: Standard, func: &str, s: St) -> Result<(), String> {
    let want = expected(standard, func, s);
    let mut f = Inst::in_state(standard, s);
    let log_before = f.lines();
    let got = call(&mut f, func);
    // a freed instance's log is gone with it: nothing new was expected there
    let new: Vec<String> = f.lines().get(log_before.len()..).unwrap_or(&[]).to_vec();
    let has = |needle: &str| new.iter().any(|l| l.contains(needle));
    let ctx = || format!("got {}, log {new:?}", got.name());
    let illegal = illegal_line(standard, func, s);
    let error_line = new.iter().all(|l| l.starts_with("Error [logStatusError] "));
    let verdict = match want {
        E::Ok | E::Discard | E::Refused(_) if has("illegal call sequence") => {
            Err(format!("legal, but refused as illegal: {}", ctx()))
        }
        E::Ok if got != Status::OK => Err(format!("expected OK: {}", ctx())),
        // Discard lines are filtered by the log categories (logging is off here).
        E::Discard if got != Status::Discard => Err(format!("expected Discard: {}", ctx())),
        E::Refused(why) if got != Status::Error || !has(func) || !has(why) || !error_line => Err(
            format!("expected Error naming {func} and {why:?}: {}", ctx()),
        ),
        E::Illegal if got != Status::Error || !has(&illegal) || !error_line => {
            Err(format!("expected Error with {illegal:?}: {}", ctx()))
        }
        _ => Ok(()),
    };
    let usable = f
        .check_usable_and_free()
        .map_err(|e| format!("not usable afterwards: {e}"));
    verdict.and(usable)
}

/// Every cell of `standard`'s table, on two workers (the machine has two cores; instances are
/// independent); the failures, one line each.
fn run_table(standard: Standard) -> (usize, Vec<String>) {
    let rows = table(standard);
    for (i, (f, _)) in rows.iter().enumerate() {
        assert!(!rows[..i].iter().any(|(g, _)| g == f), "{f} twice");
    }
    let cells: Vec<(&'static str, St)> = rows
        .iter()
        .flat_map(|(f, _)| STATES.iter().map(move |&s| (*f, s)))
        .collect();
    let (a, b) = cells.split_at(cells.len() / 2);
    let run = |part: Vec<(&'static str, St)>| {
        move || {
            part.into_iter()
                .filter_map(|(f, s)| {
                    run_cell(standard, f, s)
                        .err()
                        .map(|e| format!("{f} in {s:?}: {e}"))
                })
                .collect::<Vec<String>>()
        }
    };
    let ha = std::thread::spawn(run(a.to_vec()));
    let hb = std::thread::spawn(run(b.to_vec()));
    let mut failures = ha.join().unwrap();
    failures.extend(hb.join().unwrap());
    (cells.len(), failures)
}

#[test]
fn every_function_in_every_state_follows_the_state_table_of_both_standards() {
    // FMI 3: the table covers every exported function that takes an instance.
    let no_instance = table3::NO_INSTANCE;
    for name in gearbox::fmi::export3::EXPORT_NAMES3 {
        assert!(
            no_instance.contains(&name) || table3::TABLE.iter().any(|(f, _)| *f == name),
            "{name} is not in the FMI 3 table"
        );
    }
    assert_eq!(
        table3::TABLE.len() + no_instance.len(),
        gearbox::fmi::export3::EXPORT_NAMES3.len()
    );
    let mut all = Vec::new();
    for standard in STANDARDS {
        let (n, failures) = run_table(standard);
        let want = match standard {
            Standard::Fmi2 => 155,
            Standard::Fmi3 => 355,
        };
        assert_eq!(n, want, "{standard:?} cells");
        eprintln!(
            "{}: {n} cells, {} disagree",
            standard.prefix(),
            failures.len()
        );
        all.extend(failures);
    }
    assert!(
        all.is_empty(),
        "{} cells disagree:\n{}",
        all.len(),
        all.join("\n")
    );
}

/// The functions that take no instance (FMI 2: `fmi2GetTypesPlatform`, `fmi2GetVersion`,
/// `fmi2Instantiate`; FMI 3: `fmi3GetVersion` and the three `fmi3Instantiate*`) are legal
/// whatever state the other instances are in, and leave those instances in their state: in
/// each of the 5 states they answer their constant, a new independent instance, and NULL with a
/// logged reason for a wrong GUID / token or an interface the FMU lacks; afterwards the
/// instance in state S still answers a state-dependent call as the table says for S and is
/// usable.
#[test]
fn functions_without_an_instance_work_in_every_state_and_change_none() {
    for standard in STANDARDS {
        let mut cells = 0;
        for s in STATES {
            let mut f = Inst::in_state(standard, s);
            cells += match standard {
                Standard::Fmi2 => table2::no_instance_calls(),
                Standard::Fmi3 => table3::no_instance_calls(),
            };
            // another instance, independent of this one
            let mut other = Inst::new(standard);
            assert_eq!(other.session().enter_initialization(0.0, None), Status::OK);
            let refused = in_process::api(standard).try_instantiate("x", "{wrong}", None);
            let lines = refused.err().expect("a wrong GUID / token is refused");
            assert!(
                lines.iter().any(|l| l.contains("does not match")),
                "{standard:?} {s:?}: {lines:?}"
            );
            assert!(in_process::guid() != "{wrong}");
            cells += 1;
            // the instance in state s is untouched: stepping is legal exactly in Step
            let func = in_process::fname(standard, "DoStep");
            let got = call(&mut f, &func);
            match expected(standard, &func, s) {
                E::Ok => assert_eq!(got, Status::OK, "{s:?}: {}", f.last()),
                _ => assert!(
                    got == Status::Error && f.last().contains(&illegal_line(standard, &func, s)),
                    "{s:?}: {}",
                    f.last()
                ),
            }
            f.check_usable_and_free().unwrap();
            drop(other);
        }
        let want = match standard {
            Standard::Fmi2 => 15,
            Standard::Fmi3 => 20,
        };
        assert_eq!(cells, want, "{standard:?}");
    }
}
