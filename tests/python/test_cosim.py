"""The drive FMU and the drive -> gearbox co-simulation (examples/cosim/drivetrain.py):
FMPy validation of the drive; run-up from rest to 500 rpm against 100 N m (constant and fan
law) in libcosim and as an fmucontainer container in FMPy; the hosts agree; the loop settles;
steady-state mesh forces against the speed-driven gearbox; power balance; communication-step
halving (2 -> 1 -> 0.5 -> 0.25 ms); braking (set-point step to 100 rpm at 0.4 s: the torque
reverses through the backlash, back-flank contact in both stages, both hosts, energy balance
over the transient). Runs of 0.55-0.75 s simulated (about 1-2 s wall each; one container build
is shared by the run-up and braking runs); longer runs are in the example script."""
import pathlib
import sys

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "examples" / "cosim"))
import drivetrain as dt  # noqa: E402

STOP = 0.75  # s simulated: T0 + one intermediate-shaft revolution (0.30 s) + margin
T0 = 0.4     # s: steady-state window is t > T0
# s: communication steps from 2 ms (the largest stable one, README "Co-simulation") to 0.25 ms,
# every consecutive halving checked; all are whole multiples of the gearbox's internal step
# (solver.timeStep = 1e-5 s). 0.125 ms is not (12 steps + one of 5e-6 s per communication step,
# a different time grid): its stage-1 statistic moves by ~1 % for that reason (README).
STEPS = (2e-3, 1e-3, 5e-4, 2.5e-4)


def test_drive_fmu_validates_and_simulates_in_fmpy(drive_fmu_path):
    assert validate_fmu(drive_fmu_path) == []
    # locked rotor (shaft.speed = 0), set-point far away: the torque reference sits at the
    # limit and the current at torqueLimit / k_t = 30 / 0.5 = 60 A
    r = simulate_fmu(drive_fmu_path, stop_time=0.02, output_interval=1e-3,
                     start_values={"speed.setpoint": 100.0}, output=["motor.current", "control.torqueLimited"])
    assert r["motor.current"][-1] == pytest.approx(60.0, rel=1e-6)
    assert r["control.torqueLimited"][-1]


def test_drive_speed_filter_through_the_fmu_is_the_first_order_step_response(drive_fmu_path):
    # the shaft speed steps 0 -> 50 rad/s at t = 10 ms (held per 1 ms communication step):
    # control.filteredSpeed = 50 (1 - exp(-(t - 0.01) / tau)) with tau = 2 ms
    tau = 2e-3
    u = np.array([(0.0, 0.0), (0.01, 0.0), (0.01, 50.0), (0.03, 50.0)],
                 dtype=[("time", np.float64), ("shaft.speed", np.float64)])
    r = simulate_fmu(drive_fmu_path, stop_time=0.03, output_interval=1e-3, input=u,
                     start_values={"speed.setpoint": 50.0, "control.speedFilterTimeConstant": tau},
                     output=["control.filteredSpeed", "control.speedError"])
    t, wf = r["time"], r["control.filteredSpeed"]
    expect = np.where(t > 0.01 + 1e-9, 50.0 * (1.0 - np.exp(-(t - 0.01) / tau)), 0.0)
    assert np.max(np.abs(wf - expect)) < 1e-9 * 50.0, np.max(np.abs(wf - expect))
    assert np.allclose(r["control.speedError"], 50.0 - wf, rtol=0, atol=1e-12)


@pytest.fixture(scope="module")
def container_1ms(fmu_path, drive_fmu_path, tmp_path_factory):
    """The drive + gearbox container FMU (1 ms step), built once for the run-up and braking runs."""
    d = tmp_path_factory.mktemp("ctr")
    return d, dt.build_container(fmu_path, drive_fmu_path, 1e-3, d)


@pytest.fixture(scope="module")
def runs(fmu_path, drive_fmu_path, container_1ms):
    out = {}
    for law in ("constant", "fan"):
        out[("libcosim", law, 1e-3)] = dt.run_libcosim(fmu_path, drive_fmu_path, law=law, step=1e-3, stop=STOP)
    out[("container", "constant", 1e-3)] = dt.run_container(
        fmu_path, drive_fmu_path, law="constant", step=1e-3, stop=STOP, workdir=container_1ms[0],
        container=container_1ms[1])
    for h in (h for h in STEPS if h != 1e-3):
        out[("libcosim", "constant", h)] = dt.run_libcosim(fmu_path, drive_fmu_path, step=h, stop=STOP)
    return out


def test_libcosim_and_fmucontainer_agree(runs):
    a, b = runs[("libcosim", "constant", 1e-3)], runs[("container", "constant", 1e-3)]
    assert np.array_equal(a["time"], b["time"])
    # both are Jacobi schedules with the same step and the same host-side load law: the same
    # calls in the same order, so the results agree to rounding
    for k in ("gb.shaft.input.speed", "gb.stage1.meshForce", "gb.stage2.meshForce", "dr.shaft.torque",
              "gb.stage2.meshForceStepMax", "gb.energy.damping"):
        scale = np.max(np.abs(a[k]))
        assert np.max(np.abs(a[k] - b[k])) <= 1e-9 * scale, k


@pytest.mark.parametrize("law", ["constant", "fan"])
def test_loop_settles_to_500_rpm_within_1_percent(runs, law):
    r = runs[("libcosim", law, 1e-3)]
    ts = dt.settling_time(r)
    print(f"{law} load: settling time {ts} s (31 ms moving mean within 500 rpm +- 1 %), "
          f"instantaneous ripple {dt.ripple(r, T0):.4f}")
    assert ts is not None and ts < T0, ts
    t, m = dt.moving_mean(r)
    assert np.all(np.abs(m[t > T0] - dt.TARGET) < 0.01 * dt.TARGET)


def test_steady_state_mesh_forces_match_the_speed_driven_gearbox(runs, fmu_path):
    r = runs[("libcosim", "constant", 1e-3)]
    sp = dt.speed_driven(fmu_path, r)
    co, ref = dt.mesh_stats(r, T0), dt.mesh_stats(sp, T0, prefix="")
    print("co-simulation (mean, max) per stage:", co, "speed-driven:", ref)
    for (m_co, _), (m_ref, _), static in zip(co, ref, (457.2, 1418.9)):
        assert m_co == pytest.approx(m_ref, rel=0.02)
        assert m_co == pytest.approx(static, rel=0.01)
    # the maxima differ by more: the speed drive holds the input end (no rotor, no speed loop)
    # and has no load inertia; they are reported, see README "Co-simulation"


def test_power_balance_closes_within_1_percent(runs, fmu_path):
    for law in ("constant", "fan"):
        r = runs[("libcosim", law, 1e-3)]
        b = dt.power_balance(r, dt.initial_stored_energy(fmu_path, law))
        print(law, b)
        assert b["drive_shaft_j"] > 100.0
        assert b["damping_j"] > 0.0
        assert abs(b["residual_drive"]) < 0.01
        assert abs(b["residual_gearbox"]) < 1e-6


def test_halving_the_communication_step_changes_the_steady_state_maxima_below_1_5_percent(runs):
    """Statistic (dt.cycle_max_stats): per stage, the mean over one intermediate-shaft
    revolution after T0 (29 stage-2 mesh cycles = 90 stage-1 cycles: every tooth pair of both
    meshes once, counted in input angle so every run covers the same teeth, cycle boundaries at
    the lowest-force phase) of each stage-2 cycle's largest mesh force. The raw largest value
    over the same cycles is one peak of a beating signal and moves by up to ~5 % between step
    sizes: reported, asserted below 6 % (README "Co-simulation")."""
    stats = {h: dt.cycle_max_stats(runs[("libcosim", "constant", h)], T0) for h in STEPS}
    for h in STEPS:
        print(f"h = {h:g} s, window {stats[h][0][2][0]:.4f}-{stats[h][0][2][1]:.4f} s, "
              f"cycle boundary at phase {stats[h][0][3]:.2f}: "
              + ", ".join(f"stage {i + 1} cycle-max mean {s[0]:.2f} N raw max {s[1]:.2f} N"
                          for i, s in enumerate(stats[h])))
    for h1, h2 in zip(STEPS, STEPS[1:]):
        for i, (a, b) in enumerate(zip(stats[h1], stats[h2])):
            robust, raw = a[0] / b[0] - 1.0, a[1] / b[1] - 1.0
            print(f"{h1:g} -> {h2:g} s, stage {i + 1}: cycle-max mean {100 * robust:+.2f} %, raw max {100 * raw:+.2f} %")
            # 1 % with the linear mesh; with the backlash contact stage 1 separates briefly in
            # every cycle of this steady state and the statistic moves by up to +1.05 % (1 -> 0.5 ms)
            assert abs(robust) < 0.015, (h1, h2, i + 1, robust)
            assert abs(raw) < 0.06, (h1, h2, i + 1, raw)


# ----- braking: set-point step 500 -> 100 rpm at 0.4 s, the torque reverses through the backlash

@pytest.fixture(scope="module")
def braking(fmu_path, drive_fmu_path, container_1ms):
    return {host: dt.run_braking(host, fmu_path, drive_fmu_path, step=1e-3, workdir=container_1ms[0],
                                 container=container_1ms[1])
            for host in ("libcosim", "container")}


def test_braking_libcosim_and_fmucontainer_agree(braking):
    a, b = braking["libcosim"], braking["container"]
    assert np.array_equal(a["time"], b["time"])
    assert np.array_equal(a["setpoint"], b["setpoint"])
    for k in ("gb.shaft.input.speed", "gb.stage1.meshForce", "gb.stage2.meshForce", "dr.shaft.torque",
              "gb.stage1.meshForceStepMean", "gb.stage2.meshForceStepMax", "gb.energy.damping",
              "gb.stage1.separationFraction", "gb.stage2.separationFraction"):
        scale = np.max(np.abs(a[k]))
        assert np.max(np.abs(a[k] - b[k])) <= 1e-9 * scale, k
    for k in dt.GEARBOX_INT:
        assert np.array_equal(a["gb." + k], b["gb." + k]), k


@pytest.mark.parametrize("host", ["libcosim", "container"])
def test_braking_reaches_the_back_flanks_in_both_stages(braking, host):
    r = braking[host]
    before = r["time"] <= dt.BRAKE_TIME + 1e-12
    after = ~before
    # the speed PI saturates at its negative torque limit (-30 N m) after the set-point step
    assert np.min(r["dr.control.torqueReference"][after]) == pytest.approx(-30.0, abs=1e-12)
    assert np.min(r["dr.shaft.torque"][after]) < -0.9 * 30.0
    events = dt.contact_events(r)
    for i, ev in enumerate(events, start=1):
        print(host, f"stage {i}", ev)
        state = r[f"gb.stage{i}.contactState"]
        # the run-up (positive torque) keeps the drive flanks in contact at every communication point
        assert np.all(state[before & (r["time"] > 0.1)] == 1), i
        assert ev["first_back_flank_s"] is not None, i
        # the teeth leave the drive flanks after the step and before (or in the step of) the back-flank hit
        assert dt.BRAKE_TIME < ev["first_separation_s"] <= ev["first_back_flank_s"] < dt.BRAKE_TIME + 0.03, (i, ev)
        assert ev["first_separation_s"] <= ev["first_impact_s"] <= ev["first_back_flank_s"], (i, ev)
        assert ev["impacts_after"] >= 2, (i, ev)  # the back-flank hit and the return to the drive flanks
        assert ev["min_step_mean_n"] < 0.0, (i, ev)  # the mesh force is negative on the back flanks
        # back on the drive flanks (positive torque towards 100 rpm) before the end of the run
        assert state[-1] == 1 and ev["last_off_drive_flank_s"] < r["time"][-1] - 0.01, (i, ev)


def test_braking_energy_balance_closes_within_1_percent(braking):
    """Over the braking transient (set-point step to the end of the run): the gearbox's input,
    output, damping and excitation work against the change of its kinetic and potential energy,
    with the tooth impacts inside damping and excitation; and the host's drive work (held drive
    torque times input rotation) against the gearbox's input work. Residuals relative to the
    energy moved (half the sum of the magnitudes of the terms)."""
    r = braking["libcosim"]
    e = dt.energy_balance_window(r, dt.BRAKE_TIME, float(r["time"][-1]))
    print(e)
    assert e["kinetic_j"] < -10.0       # 500 -> 100 rpm releases about 16 J of rotor and gear kinetic energy
    assert e["damping_j"] > 0.0
    assert e["moved_j"] > 10.0
    assert abs(e["residual_gearbox"]) < 0.01
    assert abs(e["residual_host_drive"]) < 0.01
