//! Random FMI call sequences against the gearbox FMU, in process through its exported C
//! functions of either standard (the framework's driver, [`Session`]), checked against a model
//! of the Co-Simulation state machine of that standard (FMI 2.0.5 section 4.2.4; FMI 3.0.2
//! sections 2.3 and 4.2 without Event Mode).
//!
//! Shared (by `#[path]`) between the property test `tests/fmi_sequences.rs` (proptest, both
//! standards) and the fuzz targets `fuzz/fuzz_targets/fmi_calls.rs` / `fmu_state.rs`
//! (libFuzzer, both standards: the first byte of an input chooses one,
//! `tests/support/fuzz_inputs.rs`): all turn arbitrary bytes into a sequence of [`Op`]s with
//! [`decode`] (`tests/support/fmi_ops.rs`) and run them with [`Driver::run`], which returns the
//! first broken invariant as `Err(description)`.
//!
//! Invariants checked after every call:
//! - the status is the one the state table and the argument rules give for the modelled state
//!   (exactly, wherever the outcome is determined by the state and the arguments; for a step or
//!   an initialisation whose numerics may fail: OK or Error, and the model follows it);
//! - never Fatal, Warning or Pending; every Error comes with a new log line;
//! - every Real read (outputs included) is finite, and after each successful exit of
//!   initialisation / step all Real outputs are read and must be finite;
//! - the FMU time the FMU reports (FMI 2 `fmi2LastSuccessfulTime`, FMI 3 the independent
//!   variable `time` and `lastSuccessfulTime` of `fmi3DoStep`) equals the modelled FMU time.
//!
//! Step sizes are at most 1e-4 s (ten internal steps of the default 1e-5 s) so that a
//! sequence stays cheap; the costly call is the exit of initialisation (static solution and
//! factorisation).

#![allow(dead_code, non_upper_case_globals)]

use std::ffi::c_void;
use std::ptr;

use gearbox::fmi::description::Standard;
use gearbox::fmi::host::{Fns, Session};
use gearbox::fmi::instance::{TIME_ABS_TOL, TIME_REL_TOL};
use gearbox::fmi::types::*;
use gearbox::fmi::xml3::TIME_VR;
use gearbox::fmi::{Causality, VarType, Variability, LOG_CATEGORIES};

#[path = "fmi_driver_calls.rs"]
mod calls;
#[path = "in_process.rs"]
pub mod in_process;
#[path = "fmi_ops.rs"]
mod ops;

#[allow(unused_imports)] // used by the tests of bad arguments
pub use calls::null_component_functions;
pub use ops::*;

/// The rows of the instances' variable table (the system of [`in_process::system`]).
fn vars() -> &'static [gearbox::fmu::table::Var] {
    &in_process::system().table.vars
}

// ----- the state-machine model ----------------------------------------------------------------

/// The states of the CS state machine that the gearbox FMU reaches (FMI 3: StepComplete is
/// Step Mode, Error is Terminated after an error).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum St {
    Instantiated,
    Init,
    StepComplete,
    Terminated,
    Error,
}

/// What the model knows of a function: its kind (one per row of the state tables).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Call {
    SetDebugLogging,
    /// FMI 2 `fmi2SetupExperiment`; FMI 3 `fmi3EnterInitializationMode` with the experiment.
    Setup,
    EnterInit,
    ExitInit,
    Terminate,
    Reset,
    Get,
    Set,
    /// Taking, restoring, freeing and (de)serialising FMU states.
    FmuState,
    /// FMI 2 `fmi2GetDirectionalDerivative` (legal where reads are, never supported); FMI 3
    /// `fmi3GetDirectionalDerivative` (never allowed).
    DirectionalDerivative,
    /// FMI 2 `fmi2CancelStep`; FMI 3 `fmi3EnterEventMode`: never allowed here.
    CancelStep,
    /// FMI 2 `fmi2Get*Status`; FMI 3 reading the independent variable `time` (a Get).
    Status,
    DoStep,
}

/// Whether the CS state table of `standard` allows `call` in `s`.
pub fn allowed(standard: Standard, call: Call, s: St) -> bool {
    use St::*;
    let fmi3 = standard == Standard::Fmi3;
    match call {
        Call::SetDebugLogging | Call::Reset | Call::FmuState => true,
        Call::Setup | Call::EnterInit => s == Instantiated,
        Call::ExitInit => s == Init,
        Call::Terminate | Call::DoStep => s == StepComplete,
        // FMI 3 reads the start values in Instantiated
        Call::Get => fmi3 || s != Instantiated,
        Call::Set => matches!(s, Instantiated | Init | StepComplete),
        Call::DirectionalDerivative => !fmi3 && s != Instantiated,
        Call::CancelStep => false,
        Call::Status if fmi3 => true,
        Call::Status => matches!(s, StepComplete | Terminated),
    }
}

/// A saved FMU state and what the model expects of it.
struct Slot {
    ptr: *mut c_void,
    st: St,
    time: f64,
}

/// One gearbox instance and the model of its state.
pub struct Driver {
    s: Session<'static>,
    st: St,
    time: f64,
    slots: [Option<Slot>; SLOTS],
    /// Calls made, successful steps, initialisations.
    pub calls: usize,
    pub steps: usize,
    pub inits: usize,
}

fn real_outputs() -> Vec<u32> {
    in_process::outputs(VarType::Real)
}

fn var_type(ty: Ty) -> VarType {
    match ty {
        Ty::Real => VarType::Real,
        Ty::Integer => VarType::Integer,
        Ty::Boolean => VarType::Boolean,
        Ty::String => VarType::String,
    }
}

fn ok_if(cond: bool) -> Status {
    if cond {
        Status::OK
    } else {
        Status::Error
    }
}

impl Driver {
    /// A driver of the FMI 2.0 functions.
    pub fn new() -> Driver {
        Driver::of(Standard::Fmi2)
    }

    /// A driver of the functions of `standard`.
    pub fn of(standard: Standard) -> Driver {
        Driver {
            s: in_process::session(standard, "sequence"),
            st: St::Instantiated,
            time: 0.0,
            slots: [None, None, None],
            calls: 0,
            steps: 0,
            inits: 0,
        }
    }

    pub fn standard(&self) -> Standard {
        self.s.standard()
    }

    /// The instance's session.
    pub fn session(&mut self) -> &mut Session<'static> {
        &mut self.s
    }

    /// The raw instance.
    pub fn component(&self) -> *mut c_void {
        self.s.raw()
    }

    /// Every log message so far (without the status and category prefix).
    pub fn log_lines(&self) -> Vec<String> {
        self.s
            .log()
            .into_iter()
            .map(|l| match l.split_once("] ") {
                Some((_, m)) => m.to_string(),
                None => l,
            })
            .collect()
    }

    /// All Real outputs finite (`Err` names the first that is not); call only where the
    /// state table allows reading.
    pub fn check_outputs(&mut self, after: &str) -> Result<(), String> {
        self.outputs_finite(after)
    }

    fn name(&self, suffix: &str) -> String {
        in_process::fname(self.standard(), suffix)
    }

    fn lines(&self) -> usize {
        self.s.log().len()
    }

    fn last(&self) -> String {
        self.s.last_log()
    }

    /// Checks `got` against `want`, and the log line an Error must bring.
    fn expect(
        &self,
        what: &str,
        got: Status,
        want: Status,
        lines_before: usize,
    ) -> Result<(), String> {
        if got != want {
            return Err(format!(
                "{what} ({}): status {} but the model expects {} (state {:?}, t = {}); last log: {}",
                self.standard().prefix(),
                got.name(),
                want.name(),
                self.st,
                self.time,
                self.last()
            ));
        }
        self.no_silent_error(what, got, lines_before)
    }

    fn no_silent_error(&self, what: &str, got: Status, lines_before: usize) -> Result<(), String> {
        if matches!(got, Status::Fatal | Status::Warning | Status::Pending) {
            return Err(format!(
                "{what}: unexpected status {} ({})",
                got.name(),
                self.last()
            ));
        }
        let log = self.s.log();
        if got == Status::Error && log.len() == lines_before {
            return Err(format!("{what}: Error without a log message"));
        }
        if let Some(l) = log[lines_before.min(log.len())..]
            .iter()
            .find(|l| l.contains("panic"))
        {
            return Err(format!("{what}: a panic was caught at the boundary: {l}"));
        }
        Ok(())
    }

    /// All Real outputs must be finite.
    fn outputs_finite(&mut self, after: &str) -> Result<(), String> {
        let vrs = real_outputs();
        let mut out = vec![0.0; vrs.len()];
        let st = self.s.get_reals(&vrs, &mut out);
        if st != Status::OK {
            return Err(format!(
                "reading the outputs after {after}: {} ({})",
                st.name(),
                self.last()
            ));
        }
        for (vr, x) in vrs.iter().zip(&out) {
            if !x.is_finite() {
                return Err(format!(
                    "after {after}: output {} = {x} (t = {})",
                    vars()[*vr as usize].spec.name,
                    self.time
                ));
            }
        }
        Ok(())
    }

    /// Whether a set of `vrs` sets a tunable parameter between steps: the table's rules
    /// passed, the model's own (the rules of the whole configuration) may still refuse it.
    fn sets_tunable_in_step(&self, vrs: &[u32]) -> bool {
        self.st == St::StepComplete
            && vrs.iter().any(|&vr| {
                vars().get(vr as usize).is_some_and(|v| {
                    v.spec.causality == Causality::Parameter
                        && v.spec.variability == Variability::Tunable
                })
            })
    }

    /// Whether a set of `vrs` to `values` passes the table's rules in the current state.
    fn set_ok(&self, ty: Ty, vrs: &[u32], values: &[Val]) -> bool {
        vrs.iter().zip(values).all(|(&vr, val)| {
            let Some(var) = vars().get(vr as usize) else {
                return false;
            };
            let s = &var.spec;
            if s.var_type != var_type(ty) {
                return false;
            }
            let settable = match s.causality {
                Causality::Input => true,
                Causality::Parameter if s.variability == Variability::Tunable => {
                    matches!(self.st, St::Instantiated | St::Init | St::StepComplete)
                }
                Causality::Parameter => matches!(self.st, St::Instantiated | St::Init),
                _ => false,
            };
            let in_range =
                |x: f64| s.min.is_none_or(|lo| x >= lo) && s.max.is_none_or(|hi| x <= hi);
            let value_ok = match val {
                Val::Real(x) => x.is_finite() && in_range(*x),
                Val::Integer(i) => in_range(f64::from(*i)),
                _ => true,
            };
            settable && value_ok
        })
    }

    /// Whether `vr` is a variable of type `ty` (FMI 3 adds the independent variable `time`).
    fn is_of_type(&self, vr: u32, ty: Ty) -> bool {
        if self.standard() == Standard::Fmi3 && vr == TIME_VR {
            return ty == Ty::Real;
        }
        vars()
            .get(vr as usize)
            .is_some_and(|v| v.spec.var_type == var_type(ty))
    }

    fn free_slot(&mut self, i: usize) -> Result<(), String> {
        if let Some(mut s) = self.slots[i].take() {
            let n = self.lines();
            // SAFETY: a live state of this instance.
            let st = unsafe { self.s.free_state(&mut s.ptr) };
            self.expect("free FMU state", st, Status::OK, n)?;
            if !s.ptr.is_null() {
                return Err("freeing the FMU state left the pointer set".into());
            }
        }
        Ok(())
    }

    /// The FMI 3 step: the flags and `lastSuccessfulTime` checked when it succeeds.
    fn do_step3(&mut self, t: f64, h: f64) -> Result<Status, String> {
        let Fns::Fmi3(f) = self.s.fns() else {
            unreachable!()
        };
        let (mut ev, mut term, mut early, mut last) = (9u8, 9u8, 9u8, f64::NAN);
        // SAFETY: a live instance, writable outputs.
        let st = unsafe {
            (f.do_step)(
                self.s.raw(),
                t,
                h,
                1,
                &mut ev,
                &mut term,
                &mut early,
                &mut last,
            )
        };
        if st == Status::OK {
            if (ev, term, early) != (0, 0, 0) {
                return Err(format!("fmi3DoStep flags {:?}", (ev, term, early)));
            }
            if last.to_bits() != (t + h).to_bits() {
                return Err(format!(
                    "fmi3DoStep lastSuccessfulTime {last}, not {}",
                    t + h
                ));
            }
        } else if !last.is_nan() {
            return Err(format!(
                "a failed fmi3DoStep wrote lastSuccessfulTime {last}"
            ));
        }
        Ok(st)
    }

    /// Runs one operation and checks it against the model.
    pub fn apply(&mut self, op: &Op) -> Result<(), String> {
        self.calls += 1;
        let standard = self.standard();
        let fmi3 = standard == Standard::Fmi3;
        let c = self.s.raw();
        let n = self.lines();
        match op {
            Op::Next { h } => {
                self.calls -= 1;
                let next = match self.st {
                    St::Instantiated => Op::EnterInit,
                    St::Init => Op::ExitInit,
                    St::StepComplete => Op::DoStep {
                        t: TimeArg::Exact,
                        h: *h,
                    },
                    St::Terminated | St::Error => Op::Reset,
                };
                self.apply(&next)
            }
            Op::SetDebugLogging { on, categories } => {
                let cats: Vec<&str> = categories.iter().map(String::as_str).collect();
                let st = self.s.set_debug_logging(*on, &cats);
                let known = categories
                    .iter()
                    .all(|n| LOG_CATEGORIES.iter().any(|c| c.name == n));
                self.expect(&self.name("SetDebugLogging"), st, ok_if(known), n)
            }
            Op::SetupExperiment {
                tolerance,
                start,
                stop,
            } => {
                let (td, tol) = (tolerance.is_some(), tolerance.unwrap_or(0.0));
                let (sd, end) = (stop.is_some(), stop.unwrap_or(0.0));
                // SAFETY: a live instance.
                let (name, st) = unsafe {
                    match self.s.fns() {
                        Fns::Fmi2(f) => (
                            "fmi2SetupExperiment",
                            (f.setup)(c, td.into(), tol, *start, sd.into(), end),
                        ),
                        Fns::Fmi3(f) => (
                            "fmi3EnterInitializationMode",
                            (f.enter)(c, td.into(), tol, *start, sd.into(), end),
                        ),
                    }
                };
                let args_ok = start.is_finite()
                    && tolerance.is_none_or(|t| t.is_finite() && t > 0.0)
                    && stop.is_none_or(|s| s.is_finite() && s >= *start);
                let legal = allowed(standard, Call::Setup, self.st);
                self.expect(name, st, ok_if(legal && args_ok), n)?;
                if st == Status::OK {
                    self.time = *start;
                    if fmi3 {
                        self.st = St::Init;
                    }
                }
                Ok(())
            }
            Op::EnterInit => {
                // SAFETY: a live instance.
                let st = unsafe {
                    match self.s.fns() {
                        Fns::Fmi2(f) => (f.enter)(c),
                        // the experiment starts at the modelled time
                        Fns::Fmi3(f) => (f.enter)(c, 0, 0.0, self.time, 0, 0.0),
                    }
                };
                let legal = allowed(standard, Call::EnterInit, self.st);
                self.expect(&self.name("EnterInitializationMode"), st, ok_if(legal), n)?;
                if legal {
                    self.st = St::Init;
                }
                Ok(())
            }
            Op::ExitInit => {
                let st = self.s.exit_initialization();
                let name = self.name("ExitInitializationMode");
                if !allowed(standard, Call::ExitInit, self.st) {
                    return self.expect(&name, st, Status::Error, n);
                }
                // the parameters decide: built (OK) or rejected / singular (Error)
                self.no_silent_error(&name, st, n)?;
                if st == Status::OK {
                    self.st = St::StepComplete;
                    self.inits += 1;
                    self.outputs_finite(&name)
                } else {
                    self.st = St::Error;
                    Ok(())
                }
            }
            Op::Terminate => {
                let st = self.s.terminate();
                let legal = allowed(standard, Call::Terminate, self.st);
                self.expect(&self.name("Terminate"), st, ok_if(legal), n)?;
                if legal {
                    self.st = St::Terminated;
                }
                Ok(())
            }
            Op::Reset => {
                let st = self.s.reset();
                self.expect(&self.name("Reset"), st, Status::OK, n)?;
                self.st = St::Instantiated;
                self.time = 0.0;
                Ok(())
            }
            Op::DoStep { t, h } => {
                let t = match *t {
                    TimeArg::Exact => self.time,
                    TimeArg::Offset(d) => self.time + d,
                    TimeArg::Absolute(a) => a,
                };
                let st = if fmi3 {
                    self.do_step3(t, *h)?
                } else {
                    // SAFETY: a live instance.
                    unsafe {
                        match self.s.fns() {
                            Fns::Fmi2(f) => (f.do_step)(c, t, *h, fmi2True),
                            Fns::Fmi3(_) => unreachable!(),
                        }
                    }
                };
                let name = self.name("DoStep");
                let tol = TIME_REL_TOL * self.time.abs().max(*h) + TIME_ABS_TOL;
                let args_ok =
                    h.is_finite() && *h > 0.0 && t.is_finite() && (t - self.time).abs() <= tol;
                if !(allowed(standard, Call::DoStep, self.st) && args_ok) {
                    return self.expect(&name, st, Status::Error, n);
                }
                self.no_silent_error(&name, st, n)?;
                if st == Status::OK {
                    self.time = t + h;
                    self.steps += 1;
                    self.outputs_finite(&name)
                } else {
                    // a numerical failure: the log says so, the instance is in Error
                    self.st = St::Error;
                    Ok(())
                }
            }
            Op::Get { ty, vrs, null } => self.get(*ty, vrs, *null, n),
            Op::Set {
                ty,
                vrs,
                values,
                null,
            } => self.set(*ty, vrs, values, *null, n),
            Op::GetState { slot } => {
                // half of the time into a fresh pointer, else over the slot's state in place
                let mut p = self.slots[*slot]
                    .as_ref()
                    .map_or(ptr::null_mut(), |s| s.ptr);
                let st = self.s.get_state(&mut p);
                self.expect(&self.name("GetFMUstate"), st, Status::OK, n)?;
                if p.is_null() {
                    return Err("getting the FMU state gave NULL".into());
                }
                self.slots[*slot] = Some(Slot {
                    ptr: p,
                    st: self.st,
                    time: self.time,
                });
                Ok(())
            }
            Op::SetState { slot } => match &self.slots[*slot] {
                None => {
                    // SAFETY: NULL is refused.
                    let st = unsafe { self.s.set_state(ptr::null_mut()) };
                    self.expect("set FMU state (NULL)", st, Status::Error, n)
                }
                Some(s) => {
                    let (sst, stime, sp) = (s.st, s.time, s.ptr);
                    // SAFETY: a live state of this instance.
                    let st = unsafe { self.s.set_state(sp) };
                    // a state recorded in Error is not for recovery
                    self.expect("set FMU state", st, ok_if(sst != St::Error), n)?;
                    if st == Status::OK {
                        self.st = sst;
                        self.time = stime;
                        if matches!(sst, St::StepComplete | St::Terminated) {
                            self.outputs_finite("setting the FMU state")?;
                        }
                    }
                    Ok(())
                }
            },
            Op::FreeState { slot } => {
                if self.slots[*slot].is_none() {
                    let mut p = ptr::null_mut();
                    // SAFETY: freeing NULL is a no-op.
                    let st = unsafe { self.s.free_state(&mut p) };
                    return self.expect("free FMU state (NULL)", st, Status::OK, n);
                }
                self.free_slot(*slot)
            }
            Op::RoundTrip {
                from,
                to,
                flip,
                cut,
            } => self.round_trip(*from, *to, *flip, *cut, n),
            Op::Status { which, kind } => self.status(*which, *kind, n),
            Op::CancelStep => {
                // SAFETY: a live instance.
                let (name, st) = unsafe {
                    match self.s.fns() {
                        Fns::Fmi2(f) => ("fmi2CancelStep", (f.cancel_step)(c)),
                        Fns::Fmi3(f) => ("fmi3EnterEventMode", (f.enter_event_mode)(c)),
                    }
                };
                self.expect(name, st, Status::Error, n)
            }
            Op::DirectionalDerivative => {
                let (u, k, dv) = (0u32, 1u32, 1.0f64);
                let mut out = 0.0;
                // SAFETY: a live instance, arrays of one element.
                let st = unsafe {
                    match self.s.fns() {
                        Fns::Fmi2(f) => {
                            (f.get_directional_derivative)(c, &u, 1, &k, 1, &dv, &mut out)
                        }
                        Fns::Fmi3(f) => {
                            (f.get_directional_derivative)(c, &u, 1, &k, 1, &dv, 1, &mut out, 1)
                        }
                    }
                };
                self.expect(&self.name("GetDirectionalDerivative"), st, Status::Error, n)
            }
            Op::NullComponent(i) => self.null_component(*i),
        }
    }

    /// Runs `ops` in order; the first broken invariant, with the call index, as `Err`.
    pub fn run(&mut self, ops: &[Op]) -> Result<(), String> {
        for (i, op) in ops.iter().enumerate() {
            self.apply(op)
                .map_err(|e| format!("call {i} ({op:?}): {e}"))?;
        }
        // the instance must still be usable: reset, initialise with the start values, one step
        self.apply(&Op::Reset)?;
        for op in [Op::EnterInit, Op::ExitInit] {
            self.apply(&op).map_err(|e| format!("final {op:?}: {e}"))?;
        }
        if self.st != St::StepComplete {
            return Err(format!(
                "initialisation with the start values failed: {}",
                self.last()
            ));
        }
        self.apply(&Op::DoStep {
            t: TimeArg::Exact,
            h: 1e-4,
        })
        .map_err(|e| format!("final step: {e}"))?;
        if self.st != St::StepComplete {
            return Err(format!(
                "a step with the start values failed: {}",
                self.last()
            ));
        }
        Ok(())
    }
}

impl Default for Driver {
    fn default() -> Self {
        Driver::new()
    }
}

impl Drop for Driver {
    fn drop(&mut self) {
        for s in self.slots.iter_mut() {
            if let Some(mut s) = s.take() {
                // SAFETY: a live state of this instance, freed once.
                unsafe { self.s.free_state(&mut s.ptr) };
            }
        }
        // the session frees the instance
    }
}

/// Prints panics (the FMU silences the hook on its first instantiation; a fuzz target wants
/// to see them). Idempotent.
pub fn print_panics() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        drop(Driver::new());
        std::panic::set_hook(Box::new(|info| eprintln!("{info}")));
    });
}

/// FNV-1a 64, the checksum of serialised FMU states (`src/fmi/state.rs`).
pub fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

/// Makes `body` (a serialised FMU state without its checksum, or any bytes) pass the
/// envelope checks: the size field (bytes 12..20) is set and the checksum appended.
pub fn seal_state(body: &mut Vec<u8>) {
    if body.len() >= 20 {
        let total = (body.len() + 8) as u64;
        body[12..20].copy_from_slice(&total.to_le_bytes());
    }
    let sum = fnv1a(body);
    body.extend_from_slice(&sum.to_le_bytes());
}
