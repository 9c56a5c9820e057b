//! Tests of [`super::Instance`] with a small integrator model (FMI 2 naming).

use super::super::logger::tests::Recorder;
use super::*;
use crate::xml3::TIME_VR;

/// y' = gain * u, exact for constant u; `gain` fixed, `u` input, `y` output.
#[derive(Debug)]
struct Integrator {
    gain: f64,
    u: f64,
    y: f64,
    fail_restore: bool,
}

static VARS: [VariableSpec; 3] = [
    VariableSpec::real(0, "gain", "Gain")
        .parameter()
        .start_real(2.0)
        .min(0.0),
    VariableSpec::real(1, "u", "Input").input().start_real(0.0),
    VariableSpec::real(2, "y", "Output").output(),
];

impl CoSimModel for Integrator {
    const MODEL_IDENTIFIER: &'static str = "Integrator";
    const GUID: &'static str = "{int}";
    fn variables() -> &'static [VariableSpec] {
        &VARS
    }
    fn new(_: Option<&std::path::Path>) -> Result<Self, ModelError> {
        Ok(Integrator {
            gain: 2.0,
            u: 0.0,
            y: 0.0,
            fail_restore: false,
        })
    }
    fn get_real(&self, vr: ValueRef) -> Result<f64, ModelError> {
        Ok([self.gain, self.u, self.y][vr as usize])
    }
    fn set_real(&mut self, vr: ValueRef, x: f64, _: Phase) -> Result<(), ModelError> {
        match vr {
            0 if x == 7.0 => Err(ModelError::invalid_value("gain", x, "7 is unlucky")),
            0 => {
                self.gain = x;
                Ok(())
            }
            1 => {
                self.u = x;
                Ok(())
            }
            _ => Err(ModelError::unknown_vr(VarType::Real, vr)),
        }
    }
    fn do_step(&mut self, _t: f64, h: f64) -> Result<(), ModelError> {
        if self.u > 1e300 {
            return Err(ModelError::new("overflow"));
        }
        self.y += self.gain * self.u * h;
        Ok(())
    }
    fn save_state(&self) -> Vec<u8> {
        [self.gain, self.u, self.y]
            .iter()
            .flat_map(|x| x.to_le_bytes())
            .collect()
    }
    fn restore_state(&mut self, b: &[u8]) -> Result<(), ModelError> {
        if self.fail_restore {
            return Err(ModelError::new("restore refused"));
        }
        let f = |i: usize| f64::from_le_bytes(b[8 * i..8 * i + 8].try_into().unwrap());
        (self.gain, self.u, self.y) = (f(0), f(1), f(2));
        Ok(())
    }
}

fn make(rec: &Recorder) -> Instance<Integrator> {
    let args = InstantiateArgs::fmi2(
        Some("i"),
        types::fmi2CoSimulation,
        Some("{int}"),
        None,
        false,
    );
    Instance::instantiate(args, Some(Box::new(rec.clone()))).unwrap()
}

fn ready(rec: &Recorder) -> Instance<Integrator> {
    let mut i = make(rec);
    i.call(Function::EnterInitializationMode, |i| {
        i.enter_initialization()
    })
    .unwrap();
    i.call(Function::ExitInitializationMode, |i| {
        i.exit_initialization()
    })
    .unwrap();
    i
}

#[test]
fn instantiate_refuses_bad_arguments_with_a_log_line() {
    let rec = Recorder::default();
    let good = InstantiateArgs::fmi2(
        Some("i"),
        types::fmi2CoSimulation,
        Some("{int}"),
        Some("file:///tmp/r%20x"),
        false,
    );
    let sink = || Some(Box::new(rec.clone()) as Box<dyn LogSink>);
    let inst = Instance::<Integrator>::instantiate(good, sink()).unwrap();
    assert_eq!(inst.resource_dir(), Some(std::path::Path::new("/tmp/r x")));
    for (args, needle) in [
        (
            InstantiateArgs {
                guid: Some("{x}"),
                ..good
            },
            "does not match",
        ),
        (InstantiateArgs { guid: None, ..good }, "fmuGUID is NULL"),
        (
            InstantiateArgs {
                instance_name: Some(""),
                ..good
            },
            "empty",
        ),
        (
            InstantiateArgs {
                instance_name: None,
                ..good
            },
            "NULL",
        ),
        (
            InstantiateArgs {
                fmu_type: types::fmi2ModelExchange,
                ..good
            },
            "co-simulation only",
        ),
        (
            InstantiateArgs {
                instance_name: Some("  "),
                ..good
            },
            "white space",
        ),
        (
            InstantiateArgs {
                standard: Standard::Fmi3,
                event_mode_used: true,
                ..good
            },
            "fmi3InstantiateCoSimulation: eventModeUsed = true is not supported",
        ),
        (
            InstantiateArgs {
                standard: Standard::Fmi3,
                required_intermediate: 2,
                ..good
            },
            "nRequiredIntermediateVariables = 2 is not supported",
        ),
        (
            InstantiateArgs {
                standard: Standard::Fmi3,
                guid: Some("{x}"),
                ..good
            },
            "instantiationToken \"{x}\" does not match this FMU's instantiation token",
        ),
    ] {
        assert!(Instance::<Integrator>::instantiate(args, sink()).is_none());
        let last = rec.lines().pop().unwrap();
        assert_eq!(last.0, Status::Error);
        assert!(last.2.contains(needle), "{}", last.2);
    }
}

#[test]
fn refused_calls_keep_the_state_failed_ones_enter_error() {
    let rec = Recorder::default();
    let mut i = make(&rec);
    assert_eq!(
        i.call(Function::DoStep, |i| i.do_step(0.0, 0.1)),
        Err(Status::Error)
    );
    assert!(rec
        .lines()
        .last()
        .unwrap()
        .2
        .contains("fmi2DoStep: illegal call sequence (state: Instantiated)"));
    assert_eq!(i.machine(), MachineState::Instantiated);
    let mut i = ready(&rec);
    assert_eq!(
        i.call(Function::SetReal, |i| i.set_reals(&[1], &[f64::NAN])),
        Err(Status::Error)
    );
    assert!(rec
        .lines()
        .last()
        .unwrap()
        .2
        .contains("'u' (Real vr 1) to NaN"));
    assert_eq!(
        i.call(Function::SetReal, |i| i.set_reals(&[0], &[3.0])),
        Err(Status::Error)
    );
    assert!(rec.lines().last().unwrap().2.contains("fixed parameter"));
    assert_eq!(i.machine(), MachineState::StepComplete);
    i.call(Function::SetReal, |i| i.set_reals(&[1], &[2e300]))
        .unwrap();
    assert_eq!(
        i.call(Function::DoStep, |i| i.do_step(0.0, 0.1)),
        Err(Status::Error)
    );
    assert!(rec.lines().last().unwrap().2.contains("overflow"));
    assert_eq!(i.machine(), MachineState::Error);
    // the FMI 2.0 CS table allows fmi2GetFMUstate in Error (such a state is not for recovery)
    assert!(i.call(Function::GetFMUstate, |i| i.snapshot()).is_ok());
    i.call(Function::Reset, |i| i.reset()).unwrap();
    assert_eq!(i.machine(), MachineState::Instantiated);
}

#[test]
fn set_rules_are_checked_before_anything_is_applied() {
    let rec = Recorder::default();
    let mut i = make(&rec);
    let r = i.call(Function::SetReal, |i| i.set_reals(&[1, 0], &[5.0, -1.0]));
    assert_eq!(r, Err(Status::Error));
    assert!(rec.lines().last().unwrap().2.contains("below min"));
    assert_eq!(i.model().u, 0.0, "nothing applied");
    let r = i.call(Function::SetReal, |i| i.set_reals(&[0], &[7.0]));
    assert_eq!(r, Err(Status::Error));
    assert!(rec.lines().last().unwrap().2.contains("7 is unlucky"));
    let r = i.call(Function::SetReal, |i| i.set_reals(&[2], &[1.0]));
    assert!(
        r.is_err()
            && rec
                .lines()
                .last()
                .unwrap()
                .2
                .contains("initial = calculated")
    );
    let r = i.call(Function::SetInteger, |i| i.set_integers(&[0], &[1]));
    assert!(
        r.is_err()
            && rec
                .lines()
                .last()
                .unwrap()
                .2
                .contains("not of type Integer")
    );
}

/// A tunable parameter beside the fixed `gain`: settable between steps, its model rule
/// checked at the set.
#[derive(Debug)]
struct Tuned {
    gain: f64,
    rate: f64,
}

static TUNED_VARS: [VariableSpec; 2] = [
    VariableSpec::real(0, "gain", "Gain")
        .parameter()
        .start_real(2.0),
    VariableSpec::real(1, "rate", "Rate")
        .parameter()
        .tunable()
        .start_real(1.0)
        .min(0.0),
];

impl CoSimModel for Tuned {
    const MODEL_IDENTIFIER: &'static str = "Tuned";
    const GUID: &'static str = "{tuned}";
    fn variables() -> &'static [VariableSpec] {
        &TUNED_VARS
    }
    fn new(_: Option<&std::path::Path>) -> Result<Self, ModelError> {
        Ok(Tuned {
            gain: 2.0,
            rate: 1.0,
        })
    }
    fn get_real(&self, vr: ValueRef) -> Result<f64, ModelError> {
        Ok([self.gain, self.rate][vr as usize])
    }
    fn set_real(&mut self, vr: ValueRef, x: f64, _: Phase) -> Result<(), ModelError> {
        match vr {
            0 => self.gain = x,
            _ if x > 100.0 => return Err(ModelError::invalid_value("rate", x, "must be <= 100")),
            _ => self.rate = x,
        }
        Ok(())
    }
    fn do_step(&mut self, _t: f64, _h: f64) -> Result<(), ModelError> {
        Ok(())
    }
    fn save_state(&self) -> Vec<u8> {
        [self.gain, self.rate]
            .iter()
            .flat_map(|x| x.to_le_bytes())
            .collect()
    }
    fn restore_state(&mut self, b: &[u8]) -> Result<(), ModelError> {
        let f = |i: usize| f64::from_le_bytes(b[8 * i..8 * i + 8].try_into().unwrap());
        (self.gain, self.rate) = (f(0), f(1));
        Ok(())
    }
}

#[test]
fn tunable_parameters_are_settable_between_steps_fixed_ones_are_not() {
    let rec = Recorder::default();
    let args = InstantiateArgs::fmi2(
        Some("t"),
        types::fmi2CoSimulation,
        Some("{tuned}"),
        None,
        false,
    );
    let mut i = Instance::<Tuned>::instantiate(args, Some(Box::new(rec.clone()))).unwrap();
    i.call(Function::EnterInitializationMode, |i| {
        i.enter_initialization()
    })
    .unwrap();
    i.call(Function::ExitInitializationMode, |i| {
        i.exit_initialization()
    })
    .unwrap();
    i.call(Function::DoStep, |i| i.do_step(0.0, 0.1)).unwrap();
    i.call(Function::SetReal, |i| i.set_reals(&[1], &[5.0]))
        .unwrap();
    assert_eq!(i.model().rate, 5.0);
    for (vr, x, needle) in [
        (0, 3.0, "cannot set 'gain' (Real vr 0): a fixed parameter"),
        (1, -1.0, "below min = 0"),
        (1, f64::NAN, "'rate' (Real vr 1) to NaN"),
        (1, 500.0, "rate = 500 rejected: must be <= 100"),
    ] {
        assert_eq!(
            i.call(Function::SetReal, |i| i.set_reals(&[vr], &[x])),
            Err(Status::Error)
        );
        let line = rec.lines().last().unwrap().2.clone();
        assert!(line.contains(needle), "{line}");
        assert_eq!(i.machine(), MachineState::StepComplete, "still usable");
    }
    assert_eq!(
        (i.model().gain, i.model().rate),
        (2.0, 5.0),
        "nothing changed"
    );
    i.call(Function::DoStep, |i| i.do_step(0.1, 0.1)).unwrap();
    let bytes = i.snapshot().unwrap();
    i.call(Function::SetReal, |i| i.set_reals(&[1], &[7.0]))
        .unwrap();
    i.restore(&bytes).unwrap();
    assert_eq!(i.model().rate, 5.0, "the state holds the tunable value");
}

#[test]
fn communication_point_tolerance_and_no_drift() {
    let rec = Recorder::default();
    let mut i = ready(&rec);
    i.call(Function::SetReal, |i| i.set_reals(&[1], &[1.0]))
        .unwrap();
    let h = 0.1;
    for n in 0..10 {
        // The importer's clock: t = n h, with a jitter of one ulp either way.
        let t = n as f64 * h;
        let t = if n % 2 == 0 {
            t.next_up()
        } else {
            t.next_down()
        };
        let t = if n == 0 { 0.0 } else { t };
        i.call(Function::DoStep, |i| i.do_step(t, h)).unwrap();
    }
    assert!((i.model().y - 2.0).abs() < 1e-12);
    assert_eq!(
        i.call(Function::DoStep, |i| i.do_step(0.9, h)),
        Err(Status::Error)
    );
    assert!(rec.lines().last().unwrap().2.contains("does not match"));
    assert_eq!(
        i.call(Function::DoStep, |i| i.do_step(i.time(), 0.0)),
        Err(Status::Error)
    );
    assert_eq!(i.machine(), MachineState::StepComplete);
}

#[test]
fn state_restores_after_instantiate_and_rolls_back_on_failure() {
    let rec = Recorder::default();
    let mut a = ready(&rec);
    a.call(Function::SetReal, |i| i.set_reals(&[1], &[1.0]))
        .unwrap();
    a.call(Function::DoStep, |i| i.do_step(0.0, 0.5)).unwrap();
    let bytes = a.snapshot().unwrap();
    let mut b = make(&rec);
    b.restore(&bytes).unwrap();
    assert_eq!(b.machine(), MachineState::StepComplete);
    assert_eq!(b.time(), 0.5);
    assert_eq!(b.model().y.to_bits(), a.model().y.to_bits());
    b.call(Function::DoStep, |i| i.do_step(0.5, 0.5)).unwrap();
    assert_eq!(b.model().y, 2.0);
    let mut c = make(&rec);
    c.model.fail_restore = true;
    assert!(
        matches!(c.restore(&bytes), Err(Failure::Fatal(_))),
        "rollback also fails -> fatal"
    );
    let mut d = make(&rec);
    let mut bad = bytes.clone();
    bad[30] ^= 1;
    assert!(matches!(d.restore(&bad), Err(Failure::Refused(_))));
    assert_eq!(d.machine(), MachineState::Instantiated);
}

#[test]
fn status_queries() {
    let rec = Recorder::default();
    let mut i = ready(&rec);
    i.call(Function::DoStep, |i| i.do_step(0.0, 0.25)).unwrap();
    assert_eq!(
        i.call(Function::GetRealStatus, |i| i
            .real_status(types::fmi2LastSuccessfulTime)),
        Ok(0.25)
    );
    assert_eq!(
        i.call(Function::GetBooleanStatus, |i| i
            .boolean_status(types::fmi2Terminated)),
        Ok(false)
    );
    assert_eq!(
        i.call(Function::GetStatus, |i| i.status(types::fmi2DoStepStatus)),
        Err(Status::Discard)
    );
    assert_eq!(
        i.call(Function::GetIntegerStatus, |i| i.integer_status(99)),
        Err(Status::Discard)
    );
    assert_eq!(i.machine(), MachineState::StepComplete);
}

#[test]
fn fmi3_names_functions_and_states_in_its_own_words_and_answers_time() {
    let rec = Recorder::default();
    let args = InstantiateArgs {
        standard: Standard::Fmi3,
        ..InstantiateArgs::fmi2(
            Some("i"),
            types::fmi2CoSimulation,
            Some("{int}"),
            None,
            false,
        )
    };
    let mut i = Instance::<Integrator>::instantiate(args, Some(Box::new(rec.clone()))).unwrap();
    let last = |rec: &Recorder| rec.lines().last().unwrap().2.clone();
    // FMI 3 reads the start values in Instantiated; FMI 2 does not.
    let mut out = [0.0; 2];
    i.call(Function::GetReal, |i| i.get_reals(&[0, TIME_VR], &mut out))
        .unwrap();
    assert_eq!(out, [2.0, 0.0]);
    assert_eq!(
        i.call(Function::DoStep, |i| i.do_step(0.0, 0.1)),
        Err(Status::Error)
    );
    assert_eq!(
        last(&rec),
        "fmi3DoStep: illegal call sequence (state: Instantiated)"
    );
    let rule = "not supported: this FMU has no Event Mode";
    assert_eq!(
        i.call(
            Function::Unsupported("fmi3EnterEventMode", rule),
            |_| Ok(())
        ),
        Err(Status::Error)
    );
    assert_eq!(last(&rec), format!("fmi3EnterEventMode: {rule}"));
    assert_eq!(
        i.machine(),
        MachineState::Instantiated,
        "refusals change nothing"
    );
    i.call(Function::EnterInitializationMode, |i| {
        i.setup_experiment(None, 1.0, None)?;
        i.enter_initialization()
    })
    .unwrap();
    i.call(Function::ExitInitializationMode, |i| {
        i.exit_initialization()
    })
    .unwrap();
    assert_eq!(
        i.call(Function::GetUnused("fmi3GetFloat32"), |_| Ok(())),
        Ok(())
    );
    i.call(Function::DoStep, |i| i.do_step(1.0, 0.5)).unwrap();
    i.call(Function::GetReal, |i| {
        i.get_reals(&[TIME_VR], &mut out[..1])
    })
    .unwrap();
    assert_eq!(out[0], 1.5);
    i.call(Function::SetReal, |i| i.set_reals(&[1], &[2e300]))
        .unwrap();
    assert_eq!(
        i.call(Function::DoStep, |i| i.do_step(1.5, 0.5)),
        Err(Status::Error)
    );
    assert!(
        last(&rec).ends_with("(instance is now in state Terminated (after an error))"),
        "{}",
        last(&rec)
    );
    assert_eq!(
        i.call(Function::DoStep, |i| i.do_step(1.5, 0.5)),
        Err(Status::Error)
    );
    assert_eq!(
        last(&rec),
        "fmi3DoStep: illegal call sequence (state: Terminated (after an error))"
    );
    i.call(Function::Reset, |i| i.reset()).unwrap();
    assert_eq!(i.machine(), MachineState::Instantiated);
}
