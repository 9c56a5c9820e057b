//! The drive's physics against closed forms: locked-rotor current V/R, its time constant L/R,
//! no-load speed V/k_t, the PI speed step response of a rotor (second order), the torque
//! limit's constant acceleration and anti-windup, the energy balance, sub-step invariance.
//! The rotor (inertia J, load T_L) is integrated here with the drive's torque held over each
//! communication step h: w_{k+1} = w_k + h (T_k - T_L) / J (exact for the held torque).

use dc_motor_drive::fmu::params_of;
use dc_motor_drive::motor::{Drive, Params};
use dc_motor_drive::table::{by_name, VARS};
use fmi_cs::variables::Value;

/// Runs drive + rotor for `t_end` with steps `h`; returns the speed history (w at k h).
fn run_rotor(d: &mut Drive, j: f64, load: f64, setpoint: f64, h: f64, t_end: f64) -> Vec<f64> {
    let n = (t_end / h).round() as usize;
    let mut w = 0.0;
    let mut out = vec![w];
    d.setpoint_rad_s = setpoint;
    for _ in 0..n {
        d.speed_rad_s = w;
        let t = d.outputs().shaft_torque_n_m;
        d.advance(h);
        w += h * (t - load) / j;
        out.push(w);
    }
    out
}

fn saturating() -> Params {
    Params {
        torque_limit_n_m: 1e6,
        viscous_n_m_s_per_rad: 0.0,
        ..Params::default()
    }
}

#[test]
fn locked_rotor_current_is_v_over_r_with_time_constant_l_over_r() {
    let p = saturating();
    let (v, r, tau) = (
        p.supply_voltage_v,
        p.resistance_ohm,
        p.electrical_time_constant_s(),
    );
    let mut d = Drive::new(p).unwrap();
    d.setpoint_rad_s = 1e4;
    d.speed_rad_s = 0.0;
    // one communication step of exactly tau, then many small ones: the exponential is exact
    d.advance(tau);
    let i1 = d.state.current_a;
    assert!(
        (i1 / (v / r) - (1.0 - (-1.0f64).exp())).abs() < 1e-12,
        "{i1}"
    );
    assert!(d.outputs().voltage_limited);
    for _ in 0..200 {
        d.advance(tau / 10.0);
    }
    // 21 tau: e^-21 = 7.6e-10
    assert!(
        (d.state.current_a / (v / r) - 1.0).abs() < 1e-9,
        "{}",
        d.state.current_a
    );
    // the step count is ceil(h / time_step) per step
    assert_eq!(
        d.state.steps,
        (tau / p.time_step_s).ceil() as u64 + 200 * (tau / 10.0 / p.time_step_s).ceil() as u64
    );
}

#[test]
fn no_load_speed_is_v_over_kt() {
    let p = saturating();
    let mut d = Drive::new(p).unwrap();
    // mechanical time constant J R / k_t^2 = 4 ms; 0.2 s = 50 of them
    let w = run_rotor(&mut d, 5e-3, 0.0, 1e4, 1e-5, 0.2);
    let w_end = *w.last().unwrap();
    let expect = p.supply_voltage_v / p.torque_constant_n_m_per_a;
    eprintln!(
        "no-load speed {w_end} rad/s vs V/k_t = {expect}: {:e}",
        w_end / expect - 1.0
    );
    assert!((w_end / expect - 1.0).abs() < 1e-6, "{w_end} vs {expect}");
}

#[test]
fn pi_step_response_is_the_second_order_closed_form() {
    // fast current loop (tau_c = 2.5e-6 s), no limits reached: the loop is
    // J s w = (K_p + K_i / s)(w_r - w), w/w_r = (a s + c) / (s^2 + a s + c), a = K_p / J,
    // c = K_i / J; step: w = w_r [1 - e^(-a t/2) (cos(w_d t) - (a / 2 w_d) sin(w_d t))]
    let j = 0.0125;
    let p = Params {
        kp_n_m_s_per_rad: 0.25,
        ki_n_m_per_rad: 20.0,
        current_gain_ohm: 200.0,
        supply_voltage_v: 1e6,
        torque_limit_n_m: 1e6,
        viscous_n_m_s_per_rad: 0.0,
        // the closed form is that of the PI on the measured speed itself
        speed_filter_time_constant_s: 0.0,
        ..Params::default()
    };
    let (a, c) = (p.kp_n_m_s_per_rad / j, p.ki_n_m_per_rad / j);
    let (s, wd) = (a / 2.0, (c - a * a / 4.0).sqrt());
    let mut d = Drive::new(p).unwrap();
    let h = 1e-5;
    let w = run_rotor(&mut d, j, 0.0, 1.0, h, 0.4);
    let mut worst: f64 = 0.0;
    for (k, wk) in w.iter().enumerate().step_by(100) {
        let t = k as f64 * h;
        let exact = 1.0 - (-s * t).exp() * ((wd * t).cos() - s / wd * (wd * t).sin());
        worst = worst.max((wk - exact).abs());
    }
    // errors: the torque held over h (about a h / 2 = 1e-4) and the current lag
    eprintln!("PI step response: max deviation from the closed form {worst:e} (step 1 rad/s)");
    assert!(worst < 1e-3, "max deviation from the closed form {worst}");
    // the overshoot is the closed form's, e^(-s t_p) (1 + ...) at t_p: compare the maxima
    let peak = w.iter().cloned().fold(f64::MIN, f64::max);
    assert!(peak > 1.2, "{peak}");
}

#[test]
fn speed_filter_and_integrator_follow_the_closed_form_of_a_speed_step() {
    // filter at rest (w_f = 0), shaft speed held at w from t = 0: w_f = w (1 - e^(-t/tau)),
    // and with K_p = 0 the torque reference is the integrator
    // x_I = K_i int (w_r - w_f) dt = K_i [(w_r - w) t + w tau (1 - e^(-t/tau))]
    let tau = 2e-3;
    let p = Params {
        kp_n_m_s_per_rad: 0.0,
        ki_n_m_per_rad: 0.5,
        speed_filter_time_constant_s: tau,
        ..Params::default()
    };
    let (w_r, w) = (30.0, 10.0);
    let mut d = Drive::new(p).unwrap();
    d.setpoint_rad_s = w_r;
    d.speed_rad_s = w;
    let mut worst: (f64, f64) = (0.0, 0.0);
    // communication steps of 0.7 ms (70 sub-steps each) up to 7 ms = 3.5 tau
    for k in 1..=10 {
        d.advance(7e-4);
        let t = k as f64 * 7e-4;
        let decay = (-t / tau).exp();
        let w_f = w * (1.0 - decay);
        let x_i = p.ki_n_m_per_rad * ((w_r - w) * t + w * tau * (1.0 - decay));
        let o = d.outputs();
        worst.0 = worst.0.max((o.filtered_speed_rad_s - w_f).abs() / w);
        worst.1 = worst.1.max((d.state.integral_n_m - x_i).abs() / x_i);
        assert_eq!(o.speed_error_rad_s, w_r - o.filtered_speed_rad_s);
        assert_eq!(o.torque_reference_n_m, d.state.integral_n_m);
    }
    eprintln!(
        "speed filter step: max |w_f - closed form| / w = {:e}, max |x_I - closed form| / x_I = {:e}",
        worst.0, worst.1
    );
    assert!(worst.0 < 1e-12 && worst.1 < 1e-12, "{worst:?}");
    // a sinusoidal speed at the stage-2 mesh frequency (97 Hz) is attenuated to
    // 1 / sqrt(1 + (w tau)^2) (0.63 at tau = 2 ms); the speed is held per 1e-5 s sub-step
    let f = 96.7;
    let om = 2.0 * std::f64::consts::PI * f;
    let mut d = Drive::new(p).unwrap();
    let h = 1e-5;
    let mut amp: f64 = 0.0;
    for k in 0..20_000 {
        let t = k as f64 * h;
        d.speed_rad_s = (om * (t + h / 2.0)).sin();
        d.advance(h);
        if t > 0.1 {
            amp = amp.max(d.state.filtered_speed_rad_s.abs());
        }
    }
    let expect = 1.0 / (1.0 + (om * tau).powi(2)).sqrt();
    eprintln!("speed filter at {f} Hz: amplitude {amp:.5}, closed form {expect:.5}");
    assert!((amp / expect - 1.0).abs() < 2e-3, "{amp} vs {expect}");
}

#[test]
fn no_speed_filter_is_the_pi_on_the_held_speed() {
    // tau_f = 0: the controller's error is w_r - w at once, the integrator K_i (w_r - w) t
    let p = Params {
        kp_n_m_s_per_rad: 0.0,
        ki_n_m_per_rad: 0.5,
        speed_filter_time_constant_s: 0.0,
        ..Params::default()
    };
    let mut d = Drive::new(p).unwrap();
    d.setpoint_rad_s = 30.0;
    d.speed_rad_s = 10.0;
    assert_eq!(d.outputs().speed_error_rad_s, 20.0);
    d.advance(1e-3);
    assert!((d.state.integral_n_m - 0.5 * 20.0 * 1e-3).abs() < 1e-15);
}

#[test]
fn torque_limit_gives_constant_acceleration_and_anti_windup_limits_overshoot() {
    let j = 0.0125;
    let base = Params {
        torque_limit_n_m: 2.0,
        viscous_n_m_s_per_rad: 0.0,
        ..Params::default()
    };
    let target = 50.0;
    let mut d = Drive::new(base).unwrap();
    let w_on = run_rotor(&mut d, j, 0.0, target, 1e-4, 1.5);
    // saturated run-up: w = T_max t / J after the current build-up (~1 ms)
    let t = 0.2;
    let w_t = w_on[(t / 1e-4) as usize];
    assert!(
        (w_t / (2.0 * t / j) - 1.0).abs() < 0.01,
        "{w_t} vs {}",
        2.0 * t / j
    );
    let mut d = Drive::new(Params {
        anti_windup: false,
        ..base
    })
    .unwrap();
    let w_off = run_rotor(&mut d, j, 0.0, target, 1e-4, 1.5);
    let over = |w: &[f64]| w.iter().cloned().fold(f64::MIN, f64::max) / target - 1.0;
    let (o_on, o_off) = (over(&w_on), over(&w_off));
    eprintln!(
        "torque-limited run-up: w(0.2 s) / (T_max t / J) - 1 = {:e}; overshoot with anti-windup {o_on:.4}, without {o_off:.4}",
        w_t / (2.0 * t / j) - 1.0
    );
    assert!(o_on < 0.05, "overshoot with anti-windup {o_on}");
    assert!(
        o_off > 4.0 * o_on.max(0.01),
        "overshoot without {o_off}, with {o_on}"
    );
    // both settle to the set-point
    assert!((w_on.last().unwrap() / target - 1.0).abs() < 1e-3);
}

#[test]
fn energy_balance_closes() {
    // electrical = shaft + copper + viscous + magnetic (L i^2 / 2), to rounding
    let mut d = Drive::new(Params::default()).unwrap();
    run_rotor(&mut d, 0.0125, 5.0, 40.0, 1e-3, 0.5);
    let s = d.state;
    let l = d.params.inductance_h;
    let rhs =
        s.shaft_energy_j + s.copper_loss_j + s.viscous_loss_j + 0.5 * l * s.current_a * s.current_a;
    assert!(s.electrical_energy_j > 10.0, "{}", s.electrical_energy_j);
    assert!(
        (s.electrical_energy_j - rhs).abs() < 1e-9 * s.electrical_energy_j,
        "{} vs {rhs}",
        s.electrical_energy_j
    );
}

#[test]
fn one_long_step_equals_the_same_sub_steps_in_short_steps() {
    let mut a = Drive::new(Params::default()).unwrap();
    let mut b = a.clone();
    for d in [&mut a, &mut b] {
        d.setpoint_rad_s = 30.0;
        d.speed_rad_s = 10.0;
    }
    a.advance(1e-3);
    for _ in 0..10 {
        b.advance(1e-4);
    }
    assert_eq!(a.state.steps, 100);
    assert_eq!(b.state.steps, 100);
    assert!((a.state.current_a - b.state.current_a).abs() < 1e-12 * a.state.current_a.abs());
    assert!((a.state.integral_n_m - b.state.integral_n_m).abs() < 1e-12);
}

#[test]
fn bad_parameters_name_variable_value_and_rule() {
    let mut values: Vec<Value> = VARS
        .iter()
        .map(|v| match v.spec.start {
            Some(fmi_cs::Start::Real(x)) => Value::Real(x),
            Some(fmi_cs::Start::Boolean(b)) => Value::Boolean(b),
            _ => Value::Real(0.0),
        })
        .collect();
    assert_eq!(params_of(&values).unwrap(), Params::default());
    values[by_name("motor.inductance").unwrap().spec.vr as usize] = Value::Real(0.0);
    let e = params_of(&values).unwrap_err().to_string();
    assert_eq!(e, "motor.inductance = 0 rejected: must be finite and > 0");
}

#[test]
fn negative_speed_filter_time_constant_is_named() {
    let mut values: Vec<Value> = VARS
        .iter()
        .map(|v| match v.spec.start {
            Some(fmi_cs::Start::Real(x)) => Value::Real(x),
            Some(fmi_cs::Start::Boolean(b)) => Value::Boolean(b),
            _ => Value::Real(0.0),
        })
        .collect();
    values[by_name("control.speedFilterTimeConstant").unwrap().spec.vr as usize] =
        Value::Real(-1e-3);
    let e = params_of(&values).unwrap_err().to_string();
    assert_eq!(
        e,
        "control.speedFilterTimeConstant = -0.001 rejected: must be finite and >= 0 (0 = no filter)"
    );
}
