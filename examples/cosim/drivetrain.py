"""Drive FMU -> gearbox FMU co-simulation: run-up from rest to 500 rpm against 100 N m, and
braking (set-point step down to 100 rpm: the torque reverses through the backlash).

The DC motor drive (DcMotorDrive.fmu, speed PI -> current loop -> armature) feeds its shaft
torque into the gearbox (TwoStageGearbox.fmu, drive = 2, the torque drive: input.torque applied,
output.loadTorque at the output, the rotation integrated) and reads back the gearbox's input
shaft speed. The rotor inertia is counted once, in the gearbox: boundary.motorInertia is set to
the drive's motor.inertia (the drive outputs air-gap torque minus viscous loss).

The load, T = T_n constant or the fan law T = T_n (w / w_n)^2 on the output speed, is evaluated
by the host between communication steps from the last output speed (held over the step), the
same way in both hosts:

- libcosimpy (libcosim's fixed-step algorithm: both FMUs step from t to t + h with the inputs of
  t, then the connections are transferred), the load and set-point written by an override
  manipulator;
- fmu-manipulation-toolbox's fmucontainer: a container FMU (DcMotorDrive + TwoStageGearbox,
  links shaft.torque -> input.torque and shaft.input.speed -> shaft.speed, internal step = the
  communication step, parallel (Jacobi) schedule) stepped by FMPy's FMU2Slave.

The braking scenario (`braking`) continues the constant-load run-up with a set-point step to
100 rpm at 0.4 s: the drive brakes at its torque limit, the teeth of both stages leave their
drive flanks, cross the backlash and hit the back flanks (contact state, impacts, energy
balance with the impact losses; plot braking.png).

`speed_driven` runs the gearbox alone in its speed drive with the co-simulation's measured input
speed (and load) history, for comparison.

Command line (after `bash build/fmu.sh`): see examples/cosim/run.sh, or
    python examples/cosim/drivetrain.py --gearbox G.fmu --drive D.fmu --out out/cosim [--scenario braking]
"""
import argparse
import math
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import time

import numpy as np

RPM = math.pi / 30.0                 # rad/s per rpm
TARGET = 500.0 * RPM                 # rad/s, input speed set-point
RATIO = 90 / 36 * 100 / 29           # overall ratio (8.6207)
T_N = 100.0                          # N m, output load at the target speed
W_N = TARGET / RATIO                 # rad/s, nominal output speed

# recorded per communication point: (fmu, variable)
GEARBOX_OUT = ["shaft.input.speed", "shaft.output.speed", "shaft.input.angle", "stage1.meshForce",
               "stage2.meshForce", "stage1.meshForceStepMax", "stage2.meshForceStepMax",
               "stage1.meshForceStepMean", "stage2.meshForceStepMean", "energy.input", "energy.output", "energy.damping",
               "energy.excitation", "energy.kinetic", "energy.potential", "power.input", "power.output",
               "stage1.separationFraction", "stage2.separationFraction"]
# Integer outputs of the gearbox: contact state (1 drive flanks, 0 free flight, -1 back flanks) at
# the communication point and the cumulative tooth impacts
GEARBOX_INT = ["stage1.contactState", "stage2.contactState", "stage1.impacts", "stage2.impacts"]
DRIVE_OUT = ["shaft.torque", "motor.current", "motor.voltage", "energy.shaft", "energy.electrical", "control.torqueReference"]


def load_torque(law, w_out):
    """Load torque (N m) at output speed w_out (rad/s): 'constant' or 'fan' (T_n (w/w_n)^2)."""
    if law == "constant":
        return T_N
    if law == "fan":
        return T_N * (w_out / W_N) ** 2
    raise ValueError(f"load law {law!r}: must be 'constant' or 'fan'")


# s: the gearbox's internal step in these scenarios, set explicitly: the documented figures and
# the communication-step checks were measured at it, and it runs twice as fast as the FMU's
# default 5e-6 s (whose mesh force maxima are converged to 1 %; at 1e-5 s the stage-2 maximum
# is 1.4 % lower at 500 rpm, see docs/model.md "Time step")
GEARBOX_TIME_STEP = 1e-5


# the gearbox's drive mode is its Integer parameter `drive`: 1 = speed, 2 = torque
TORQUE_DRIVE = 2


def gearbox_start(motor_inertia):
    """Gearbox parameters of the scenario: torque drive, at rest, the rotor inertia of the
    drive, energy accounting on, the internal step GEARBOX_TIME_STEP."""
    return {"drive": TORQUE_DRIVE, "input.speed": 0.0, "boundary.motorInertia": motor_inertia,
            "energy.accounting": True, "solver.timeStep": GEARBOX_TIME_STEP}


def _set(setters, ty, vr, x):
    """Sets x with the setter of the variable's FMI type `ty` ("Real", "Integer", "Boolean" or
    "String"): setters = (real, integer, boolean, string)."""
    real, integer, boolean, string = setters
    {"Real": lambda: real(vr, float(x)), "Integer": lambda: integer(vr, int(x)),
     "Boolean": lambda: boolean(vr, bool(x)), "String": lambda: string(vr, str(x))}[ty]()


def _types(md):
    return {v.name: v.type for v in md.modelVariables}


def _vrs(md):
    return {v.name: v.valueReference for v in md.modelVariables}


def _result(t, rows):
    """Columns as numpy arrays: time plus every recorded variable."""
    out = {"time": np.asarray(t)}
    for k in rows[0]:
        out[k] = np.array([r[k] for r in rows])
    return out


def constant_setpoint(t):
    """The run-up's speed set-point (rad/s) at time t (s): 500 rpm throughout."""
    return TARGET


def run_libcosim(gearbox_fmu, drive_fmu, law="constant", step=1e-3, stop=0.5, motor_inertia=5e-3,
                 drive_params=None, setpoint=constant_setpoint, gearbox_params=None):
    """Runs the loop in libcosim; returns columns 'time', 'setpoint', 'load', 'gb.<var>', 'dr.<var>'.
    `setpoint(t)` is the drive's speed set-point (rad/s) over the step that starts at t (s);
    `gearbox_params` are further gearbox start values (name -> value)."""
    from fmpy import read_model_description
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimManipulator import CosimManipulator
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.ERROR)
    gmd = read_model_description(gearbox_fmu)
    gv, gt, dv = _vrs(gmd), _types(gmd), _vrs(read_model_description(drive_fmu))
    n = round(stop / step)
    assert abs(n * step - stop) < 1e-12 * stop, "stop must be a multiple of step"
    step_ns = round(step * 1e9)
    ex = CosimExecution.from_step_size(step_size=step_ns)
    gb = ex.add_local_slave(local_slave=CosimLocalSlave(fmu_path=str(gearbox_fmu), instance_name="gearbox"))
    dr = ex.add_local_slave(local_slave=CosimLocalSlave(fmu_path=str(drive_fmu), instance_name="drive"))
    setters = (lambda vr, x: ex.real_initial_value(gb, vr, x), lambda vr, x: ex.integer_initial_value(gb, vr, x),
               lambda vr, x: ex.boolean_initial_value(gb, vr, x), lambda vr, x: ex.string_initial_value(gb, vr, x))
    for k, x in {**gearbox_start(motor_inertia), **(gearbox_params or {})}.items():
        _set(setters, gt[k], gv[k], x)
    ex.real_initial_value(gb, gv["output.loadTorque"], load_torque(law, 0.0))
    ex.real_initial_value(dr, dv["speed.setpoint"], setpoint(0.0))
    for k, x in (drive_params or {}).items():
        ex.real_initial_value(dr, dv[k], x)
    ex.connect_real_variables(dr, dv["shaft.torque"], gb, gv["input.torque"])
    ex.connect_real_variables(gb, gv["shaft.input.speed"], dr, dv["shaft.speed"])
    obs = CosimObserver.create_last_value()
    ex.add_observer(observer=obs)
    manip = CosimManipulator.create_override()
    ex.add_manipulator(manipulator=manip)
    g_refs = [gv[k] for k in GEARBOX_OUT]
    g_int_refs = [gv[k] for k in GEARBOX_INT]
    d_refs = [dv[k] for k in DRIVE_OUT]
    t, rows = [], []

    def record(k, load, sp):
        g = obs.last_real_values(slave_index=gb, variable_references=g_refs)
        gi = obs.last_integer_values(slave_index=gb, variable_references=g_int_refs)
        d = obs.last_real_values(slave_index=dr, variable_references=d_refs)
        row = {"setpoint": sp, "load": load}
        row.update({"gb." + name: x for name, x in zip(GEARBOX_OUT, g)})
        row.update({"gb." + name: x for name, x in zip(GEARBOX_INT, gi)})
        row.update({"dr." + name: x for name, x in zip(DRIVE_OUT, d)})
        t.append(k * step)
        rows.append(row)
        return row

    load = load_torque(law, 0.0)
    # the first step initialises the slaves (libcosim steps from t = 0 after initialisation)
    for k in range(n):
        sp = setpoint(k * step)
        manip.slave_real_values(gb, [gv["output.loadTorque"]], [load])
        manip.slave_real_values(dr, [dv["speed.setpoint"]], [sp])
        assert ex.step(step_count=1)
        row = record(k + 1, load, sp)
        load = load_torque(law, row["gb.shaft.output.speed"])
    return _result(t, rows)


def build_container(gearbox_fmu, drive_fmu, step, workdir):
    """Builds drivetrain.fmu with fmucontainer (internal step `step`) in `workdir`; returns its path."""
    workdir = pathlib.Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    for f in (gearbox_fmu, drive_fmu):
        shutil.copy(f, workdir / pathlib.Path(f).name)
    g, d = pathlib.Path(gearbox_fmu).name, pathlib.Path(drive_fmu).name
    lines = ["rule;from_fmu;from_port;to_fmu;to_port", f"FMU;{d};;;", f"FMU;{g};;;",
             f"LINK;{d};shaft.torque;{g};input.torque", f"LINK;{g};shaft.input.speed;{d};shaft.speed",
             f"INPUT;;speed.setpoint;{d};speed.setpoint", f"INPUT;;output.loadTorque;{g};output.loadTorque",
             f"INPUT;;gearbox.initialSpeed;{g};input.speed"]
    lines += [f"OUTPUT;{g};{v};;gb.{v}" for v in GEARBOX_OUT + GEARBOX_INT]
    lines += [f"OUTPUT;{d};{v};;dr.{v}" for v in DRIVE_OUT]
    (workdir / "drivetrain.csv").write_text("\n".join(lines) + "\n")
    exe = pathlib.Path(sys.executable).with_name("fmucontainer")
    r = subprocess.run([str(exe), "-container", f"drivetrain.csv:{step!r}", "-fmu-directory", str(workdir),
                        "-auto-parameter", "-no-auto-input", "-no-auto-output"],
                       capture_output=True, text=True)
    out = workdir / "drivetrain.fmu"
    if r.returncode != 0 or not out.exists():
        raise RuntimeError(f"fmucontainer failed ({r.returncode}):\n{r.stdout}\n{r.stderr}")
    return out


def run_container(gearbox_fmu, drive_fmu, law="constant", step=1e-3, stop=0.5, motor_inertia=5e-3,
                  drive_params=None, workdir=None, setpoint=constant_setpoint, gearbox_params=None,
                  container=None):
    """Runs the loop as a container FMU in FMPy; same arguments and columns as run_libcosim,
    plus the working directory and optionally a container already built by build_container
    for the same step (built anew when None)."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    workdir = pathlib.Path(workdir or tempfile.mkdtemp(prefix="drivetrain_"))
    fmu = container or build_container(gearbox_fmu, drive_fmu, step, workdir)
    md = read_model_description(str(fmu))
    vr = _vrs(md)
    unzip = extract(str(fmu), unzipdir=tempfile.mkdtemp(prefix="unzipped_", dir=workdir))
    s = FMU2Slave(guid=md.guid, unzipDirectory=unzip, modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName="drivetrain")
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    start = {"twostagegearbox." + k: x for k, x in {**gearbox_start(motor_inertia), **(gearbox_params or {})}.items()
             if k != "input.speed"}
    setters = (lambda v, x: s.setReal([v], [x]), lambda v, x: s.setInteger([v], [x]),
               lambda v, x: s.setBoolean([v], [x]), lambda v, x: s.setString([v], [x]))
    types = _types(md)
    for k, x in start.items():
        _set(setters, types[k], vr[k], x)
    for k, x in (drive_params or {}).items():
        s.setReal([vr["dcmotordrive." + k]], [x])
    s.setReal([vr["gearbox.initialSpeed"], vr["speed.setpoint"], vr["output.loadTorque"]],
              [0.0, setpoint(0.0), load_torque(law, 0.0)])
    s.exitInitializationMode()
    refs = [vr["gb." + v] for v in GEARBOX_OUT] + [vr["dr." + v] for v in DRIVE_OUT]
    names = ["gb." + v for v in GEARBOX_OUT] + ["dr." + v for v in DRIVE_OUT]
    int_refs = [vr["gb." + v] for v in GEARBOX_INT]
    n = round(stop / step)
    t, rows = [], []
    load = load_torque(law, 0.0)
    for k in range(n):
        sp = setpoint(k * step)
        s.setReal([vr["output.loadTorque"], vr["speed.setpoint"]], [load, sp])
        s.doStep(currentCommunicationPoint=k * step, communicationStepSize=step)
        row = {"setpoint": sp, "load": load}
        row.update(dict(zip(names, s.getReal(refs))))
        row.update({"gb." + v: x for v, x in zip(GEARBOX_INT, s.getInteger(int_refs))})
        t.append((k + 1) * step)
        rows.append(row)
        load = load_torque(law, row["gb.shaft.output.speed"])
    s.terminate()
    s.freeInstance()
    return _result(t, rows)


def speed_driven(gearbox_fmu, co, step=1e-3):
    """The gearbox alone in its speed drive (input.speed prescribed, input end held) with the
    co-simulation `co`'s measured input speed and load, held over each step; columns 'time',
    'stageN.meshForce', 'stageN.meshForceStepMax', 'stageN.meshForceStepMean', 'drive.inputTorque'."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(gearbox_fmu)
    vr = _vrs(md)
    unzip = extract(gearbox_fmu)
    s = FMU2Slave(guid=md.guid, unzipDirectory=unzip, modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName="speed_driven")
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.setReal([vr["input.speed"], vr["output.loadTorque"], vr["solver.timeStep"]],
              [0.0, co["load"][0], GEARBOX_TIME_STEP])
    s.exitInitializationMode()
    speed = np.concatenate([[0.0], co["gb.shaft.input.speed"][:-1]])  # value at the step's start
    names = ("stage1.meshForce", "stage2.meshForce", "stage1.meshForceStepMax", "stage2.meshForceStepMax",
             "stage1.meshForceStepMean", "stage2.meshForceStepMean", "drive.inputTorque")
    out = {"time": co["time"], **{k: [] for k in names}}
    refs = [vr[k] for k in names]
    for k, t in enumerate(co["time"]):
        s.setReal([vr["input.speed"], vr["output.loadTorque"]], [speed[k], co["load"][k]])
        s.doStep(currentCommunicationPoint=t - step, communicationStepSize=step)
        for name, x in zip(names, s.getReal(refs)):
            out[name].append(x)
    s.terminate()
    s.freeInstance()
    shutil.rmtree(unzip, ignore_errors=True)
    return {k: np.asarray(v) for k, v in out.items()}


# ----- statistics ---------------------------------------------------------------------------

# moving mean of the input speed for the settling time: 31 ms = 3 stage-2 mesh periods
# (96.7 Hz) = 9.3 stage-1 periods at 500 rpm. The instantaneous pinion speed carries the
# mesh-frequency ripple of the transmission-error and stiffness excitation (about +-1.7 %),
# which a speed loop of 40 rad/s bandwidth neither can nor should remove.
MEAN_WINDOW_S = 0.031


def moving_mean(r, key="gb.shaft.input.speed", span=MEAN_WINDOW_S):
    """(time, moving mean) of r[key] over `span` seconds ending at each time."""
    dt = float(r["time"][1] - r["time"][0])
    n = max(1, round(span / dt))
    m = np.convolve(r[key], np.ones(n) / n, mode="valid")
    return r["time"][n - 1:], m


def settling_time(r, band=0.01):
    """First time (s) after which the moving mean of the input speed stays within
    500 rpm +- band; None if it ends outside."""
    t, m = moving_mean(r)
    outside = np.abs(m - TARGET) > band * TARGET
    if outside[-1]:
        return None
    idx = np.nonzero(outside)[0]
    return float(t[idx[-1] + 1]) if len(idx) else float(t[0])


def ripple(r, t0):
    """Largest |input speed - 500 rpm| / 500 rpm over t > t0 (instantaneous, -)."""
    m = window(r, t0)
    return float(np.max(np.abs(r["gb.shaft.input.speed"][m] - TARGET)) / TARGET)


def window(r, t0):
    return r["time"] > t0 + 1e-12


def mesh_stats(r, t0, prefix="gb."):
    """Per stage (mean, max) of the mesh force (N) over t > t0, from the gearbox's per-step
    statistics (every internal Newmark step counts, not only the communication points): the
    mean of the step means and the largest step maximum."""
    m = window(r, t0)
    return [(float(np.mean(r[f"{prefix}stage{i}.meshForceStepMean"][m])),
             float(np.max(r[f"{prefix}stage{i}.meshForceStepMax"][m]))) for i in (1, 2)]


# One stage-2 mesh cycle in input-shaft angle (rad): a pinion-2 tooth on the intermediate shaft
# (2 pi / 29) times the stage-1 ratio 90 / 36. One intermediate-shaft revolution = 29 stage-2
# cycles = 90 stage-1 cycles is the period after which both meshes repeat the same tooth pairs
# (0.30 s at 500 rpm).
STAGE2_CYCLE_RAD = 2 * math.pi * (90 / 36) / 29
CYCLES_PER_REVOLUTION = 29


def cycle_max_stats(r, t0, cycles=CYCLES_PER_REVOLUTION, prefix="gb.", phase_bins=10):
    """Robust steady-state maximum per stage (N): the mean, over `cycles` whole stage-2 mesh
    cycles from the first one that starts after t0 (default: one intermediate-shaft revolution,
    every tooth pair of both meshes once), of each cycle's largest per-step maximum; also the
    raw largest value over the same cycles.

    Cycles are counted in input-shaft angle from 0 (each step assigned by its mid-step angle),
    so every run covers the same teeth; for each stage their boundaries are put at the phase of
    the stage-2 cycle where that stage's force is lowest (the phase bin, of `phase_bins`, with
    the smallest mean of the per-step maxima over t > t0): a boundary at a peak (the stage-2
    tooth engagement) would split one peak over two cycles and make the statistic depend on the
    step size.

    Returns [(mean of cycle maxima, raw max, (window start, end) s, boundary phase)] per stage;
    raises ValueError if the run is too short."""
    ang = np.concatenate([[0.0], r["gb.shaft.input.angle"]])
    pos = 0.5 * (ang[:-1] + ang[1:]) / STAGE2_CYCLE_RAD  # stage-2 cycles since angle 0
    w = window(r, t0)
    if not np.any(w):
        raise ValueError(f"no step after t0 = {t0} s")
    out = []
    for i in (1, 2):
        x = r[f"{prefix}stage{i}.meshForceStepMax"]
        b = np.minimum((pos[w] % 1.0 * phase_bins).astype(int), phase_bins - 1)
        profile = [np.mean(x[w][b == k]) if np.any(b == k) else np.inf for k in range(phase_bins)]
        phase = (np.argmin(profile) + 0.5) / phase_bins
        c = np.floor(pos - phase).astype(int)
        c0 = c[w][0] + 1
        if c.max() < c0 + cycles:
            raise ValueError(f"run ends before {cycles} stage-2 mesh cycles after t0 = {t0} s")
        m = (c >= c0) & (c < c0 + cycles)
        per = [np.max(x[c == k]) for k in range(c0, c0 + cycles)]
        out.append((float(np.mean(per)), float(np.max(x[m])),
                    (float(r["time"][m][0]), float(r["time"][m][-1])), float(phase)))
    return out


def initial_stored_energy(gearbox_fmu, law="constant", motor_inertia=5e-3):
    """Kinetic + potential energy (J) of the gearbox at t = 0 of the scenario (at rest, the
    static deflection under the initial load), read from an initialised, unstepped instance."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(gearbox_fmu)
    vr = _vrs(md)
    unzip = extract(gearbox_fmu)
    s = FMU2Slave(guid=md.guid, unzipDirectory=unzip, modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName="t0")
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    setters = (lambda v, x: s.setReal([v], [x]), lambda v, x: s.setInteger([v], [x]),
               lambda v, x: s.setBoolean([v], [x]), lambda v, x: s.setString([v], [x]))
    types = _types(md)
    for k, x in gearbox_start(motor_inertia).items():
        _set(setters, types[k], vr[k], x)
    s.setReal([vr["output.loadTorque"], vr["input.torque"]], [load_torque(law, 0.0), 0.0])
    s.exitInitializationMode()
    e = sum(s.getReal([vr["energy.kinetic"], vr["energy.potential"]]))
    s.terminate()
    s.freeInstance()
    shutil.rmtree(unzip, ignore_errors=True)
    return e


def power_balance(r, stored0):
    """Energies (J) over the run. Drive side: sum of the held drive torque times the input shaft
    rotation of each step (what the gearbox receives). Gearbox side: output work + damping loss
    - excitation work + change of kinetic and potential energy. Returns a dict with both, the
    gearbox's own input work and the relative residuals."""
    torque = np.concatenate([[0.0], r["dr.shaft.torque"][:-1]])  # torque held over each step
    angle = np.concatenate([[0.0], r["gb.shaft.input.angle"]])
    drive = float(np.sum(torque * np.diff(angle)))
    e = {k: r["gb.energy." + k] for k in ("input", "output", "damping", "excitation", "kinetic", "potential")}
    stored = e["kinetic"][-1] + e["potential"][-1] - stored0
    sink = float(e["output"][-1] + e["damping"][-1] - e["excitation"][-1] + stored)
    return {"drive_shaft_j": drive, "gearbox_input_j": float(e["input"][-1]), "output_j": float(e["output"][-1]),
            "damping_j": float(e["damping"][-1]), "excitation_j": float(e["excitation"][-1]),
            "stored_change_j": float(stored), "sinks_j": sink,
            "residual_drive": (drive - sink) / drive, "residual_gearbox": (float(e["input"][-1]) - sink) / drive}


# ----- braking: torque reversal through the backlash -----------------------------------------

# Braking scenario: the run-up above (500 rpm against the constant 100 N m) until BRAKE_TIME,
# then the set-point steps down to 100 rpm. The speed PI's output (K_p = 1 N m s/rad times the
# error plus the integrator's +11.4 N m) reaches its negative torque limit, -30 N m, for the
# first communication steps (a step to 200 rpm would give only -20 N m); the drive brakes the
# rotor harder than the load brakes the output inertia, so the torque through both meshes
# reverses, the teeth leave their drive flanks, cross the backlash and hit the back flanks;
# when the speed nears 100 rpm the drive torque turns positive again and the teeth return to
# their drive flanks (rattling between the flanks on the way).
BRAKE_TIME = 0.4            # s: set-point step (the run-up has settled, README "Co-simulation")
BRAKE_TARGET = 100.0 * RPM  # rad/s: set-point after the step
BRAKE_STOP = 0.55           # s: end of the braking run (the teeth are back on their drive flanks)


def braking_setpoint(t):
    """Speed set-point (rad/s) of the braking scenario over the step starting at t (s)."""
    return TARGET if t < BRAKE_TIME - 1e-12 else BRAKE_TARGET


def run_braking(host, gearbox_fmu, drive_fmu, step=1e-3, stop=BRAKE_STOP, workdir=None, gearbox_params=None,
                container=None):
    """The braking scenario (constant load) in host 'libcosim' or 'container' (`workdir` and
    `container` as in run_container)."""
    if host == "libcosim":
        return run_libcosim(gearbox_fmu, drive_fmu, step=step, stop=stop, setpoint=braking_setpoint,
                            gearbox_params=gearbox_params)
    if host == "container":
        return run_container(gearbox_fmu, drive_fmu, step=step, stop=stop, setpoint=braking_setpoint,
                             workdir=workdir, gearbox_params=gearbox_params, container=container)
    raise ValueError(f"host {host!r}: must be 'libcosim' or 'container'")


def contact_events(r, t0=BRAKE_TIME):
    """Per stage, from the communication points after t0 (s): the end time (s) of the first step
    with any separation from the drive flanks (separationFraction > 0) and of the first step with
    an impact, the first time the contact state is -1 (back flanks) and 0 (free flight), the
    last time it is not 1, the
    impacts counted before t0 and after it, the number of steps that end on the back flanks,
    and the most negative step mean of the mesh force (N). Times are None when never reached."""
    w = window(r, t0)
    t = r["time"][w]

    def first(mask):
        return float(t[mask][0]) if np.any(mask) else None

    out = []
    for i in (1, 2):
        state = r[f"gb.stage{i}.contactState"][w]
        impacts = r[f"gb.stage{i}.impacts"]
        before = impacts[~w][-1] if np.any(~w) else 0
        out.append({"first_separation_s": first(r[f"gb.stage{i}.separationFraction"][w] > 0.0),
                    "first_impact_s": first(impacts[w] > before),
                    "first_free_s": first(state == 0), "first_back_flank_s": first(state == -1),
                    "last_off_drive_flank_s": float(t[state != 1][-1]) if np.any(state != 1) else None,
                    "impacts_before": int(before), "impacts_after": int(impacts[-1] - before),
                    "back_flank_steps": int(np.sum(state == -1)),
                    "min_step_mean_n": float(np.min(r[f"gb.stage{i}.meshForceStepMean"][w]))})
    return out


def energy_balance_window(r, t_a, t_b):
    """Energy balance (J) over the communication points t_a < t <= t_b (t_a, t_b on the grid).

    Drive side: the host's drive work, held drive torque times input-shaft rotation per step
    (what the gearbox receives), and the drive's own shaft energy (its torque times the speed it
    was given, held over the step: the co-simulation's coupling error is the difference).
    Gearbox side, from its energy outputs: input - output - damping + excitation = change of
    kinetic + potential energy; the tooth impacts are inside damping (mesh dashpots) and
    excitation (the mesh springs' switching). The residuals are relative to the energy moved:
    half the sum of the magnitudes of all the terms (= the total of the sources when balanced)."""
    i_a = int(np.argmin(np.abs(r["time"] - t_a)))
    i_b = int(np.argmin(np.abs(r["time"] - t_b)))
    assert abs(r["time"][i_a] - t_a) < 1e-9 and abs(r["time"][i_b] - t_b) < 1e-9, (t_a, t_b)
    torque = np.concatenate([[0.0], r["dr.shaft.torque"][:-1]])  # torque held over each step
    angle = np.concatenate([[0.0], r["gb.shaft.input.angle"]])
    host = float(np.sum((torque * np.diff(angle))[i_a + 1:i_b + 1]))
    d = {k: float(r["gb.energy." + k][i_b] - r["gb.energy." + k][i_a])
         for k in ("input", "output", "damping", "excitation", "kinetic", "potential")}
    drive_own = float(r["dr.energy.shaft"][i_b] - r["dr.energy.shaft"][i_a])
    stored = d["kinetic"] + d["potential"]
    sinks = d["output"] + d["damping"] - d["excitation"] + stored  # what the input work must equal
    moved = 0.5 * sum(abs(x) for x in d.values())
    return {"window_s": (float(r["time"][i_a]), float(r["time"][i_b])), "host_drive_work_j": host,
            "drive_shaft_energy_j": drive_own, **{k + "_j": x for k, x in d.items()},
            "stored_change_j": stored, "moved_j": moved,
            "residual_gearbox": (d["input"] - sinks) / moved, "residual_host_drive": (host - sinks) / moved,
            "coupling_error": (drive_own - d["input"]) / moved}


def plot_braking(results, out_dir, t_from=BRAKE_TIME - 0.03):
    """Braking plot: input speed and set-point, drive torque, both mesh forces (communication
    point, step mean, step max) and both contact states against time, from t_from (s)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(5, 1, figsize=(9, 12), sharex=True)
    styles = {"libcosim": dict(lw=1.2), "fmucontainer+FMPy": dict(lw=0.8, ls="--")}
    for label, r in results.items():
        m = r["time"] >= t_from
        t = r["time"][m]
        st = styles.get(label, {})
        ax[0].plot(t, r["gb.shaft.input.speed"][m] / RPM, label=f"{label}: input speed", **st)
        ax[1].plot(t, r["dr.shaft.torque"][m], label=label, **st)
        if label == "libcosim":
            ax[0].step(t, r["setpoint"][m] / RPM, where="pre", color="k", lw=0.6, label="set-point")
            for i in (1, 2):
                a = ax[1 + i]
                a.plot(t, r[f"gb.stage{i}.meshForceStepMean"][m], lw=1.2, label="step mean")
                a.plot(t, r[f"gb.stage{i}.meshForceStepMax"][m], lw=0.6, alpha=0.7,
                       label="step max (the least negative on the back flanks)")
                a.plot(t, r[f"gb.stage{i}.meshForce"][m], ".", ms=2.5, label="at the communication point")
        for i, off in ((1, 0.04), (2, -0.04)):
            ax[4].step(t, r[f"gb.stage{i}.contactState"][m] + off, where="post",
                       label=f"{label}: stage {i}", **st)
    ax[0].set_ylabel("input speed (rpm)")
    ax[1].set_ylabel("drive shaft torque (N m)")
    ax[2].set_ylabel("stage 1 mesh force (N)")
    ax[3].set_ylabel("stage 2 mesh force (N)")
    ax[4].set_ylabel("contact state")
    ax[4].set_yticks([-1, 0, 1], ["back flanks", "free", "drive flanks"])
    ax[4].set_xlabel("time (s)")
    for a in ax:
        a.grid(True, alpha=0.3)
        a.axvline(BRAKE_TIME, color="k", lw=0.5, ls=":")
        a.legend(fontsize=7)
    for a in ax[1:4]:
        a.axhline(0.0, color="k", lw=0.5)
    ax[0].set_title(f"set-point step 500 -> {BRAKE_TARGET / RPM:.0f} rpm at {BRAKE_TIME} s, 100 N m constant load, "
                    "1 ms communication step; mesh forces from libcosim (fmucontainer identical)", fontsize=8)
    fig.tight_layout()
    path = pathlib.Path(out_dir) / "braking.png"
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def braking(gearbox_fmu, drive_fmu, out_dir, step=1e-3):
    """Runs the braking scenario in both hosts, prints the figures, plots; returns the plot."""
    results = {}
    for label, host in (("libcosim", "libcosim"), ("fmucontainer+FMPy", "container")):
        t = time.perf_counter()
        print(f"{label}, braking: {BRAKE_STOP} s in steps of {step} s ...", flush=True)
        results[label] = run_braking(host, gearbox_fmu, drive_fmu, step=step)
        print(f"  {time.perf_counter() - t:.1f} s wall", flush=True)
    a, b = results["libcosim"], results["fmucontainer+FMPy"]
    for k in ("gb.shaft.input.speed", "gb.stage1.meshForce", "gb.stage2.meshForce", "dr.shaft.torque",
              "gb.energy.damping"):
        d = np.max(np.abs(a[k] - b[k])) / np.max(np.abs(a[k]))
        print(f"hosts: max |libcosim - container| / max |libcosim| of {k}: {d:.2e}")
    same = all(np.array_equal(a["gb." + k], b["gb." + k]) for k in GEARBOX_INT)
    print(f"hosts: contact states and impact counts identical: {same}")
    for label, r in results.items():
        for i, ev in enumerate(contact_events(r)):
            print(f"{label}, stage {i + 1}: " + ", ".join(f"{k} {v}" for k, v in ev.items()))
    ev = contact_events(a)
    t_b = max(e["last_off_drive_flank_s"] or BRAKE_TIME for e in ev) + 0.01
    t_b = min(round(t_b / step) * step, float(a["time"][-1]))
    # the same run with the linear contact (no backlash, the spring also pulls): the difference
    # in damping is the loss the impacts and the rattle add
    linear = run_braking("libcosim", gearbox_fmu, drive_fmu, step=step,
                         gearbox_params={"stage1.mesh.contact": "linear", "stage2.mesh.contact": "linear"})
    for t_end in (t_b, float(a["time"][-1])):
        for label, r in (("backlash contact", a), ("linear contact", linear)):
            e = energy_balance_window(r, BRAKE_TIME, t_end)
            print(f"energy balance, {label}, {e['window_s'][0]:.3f}-{e['window_s'][1]:.3f} s: "
                  + ", ".join(f"{k} {v:.6g}" for k, v in e.items() if k != "window_s"))
    return plot_braking(results, out_dir)


# ----- plots --------------------------------------------------------------------------------

def plot(results, speed_run, out_dir, t0):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out_dir = pathlib.Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    files = []
    fig, ax = plt.subplots(3, 1, figsize=(9, 9), sharex=True)
    for label, r in results.items():
        ax[0].plot(r["time"], r["gb.shaft.input.speed"] / RPM, label=label)
        ax[1].plot(r["time"], r["dr.shaft.torque"], label=label)
        ax[2].plot(r["time"], r["load"], label=label)
    ax[0].axhline(500, color="k", lw=0.5)
    ax[0].axhspan(495, 505, color="0.9")
    ax[0].set_ylabel("input speed (rpm)")
    ax[1].set_ylabel("drive shaft torque (N m)")
    ax[2].set_ylabel("load torque (N m)")
    ax[2].set_xlabel("time (s)")
    for a in ax:
        a.grid(True, alpha=0.3)
        a.legend(fontsize=7)
    fig.tight_layout()
    files.append(out_dir / "runup_speed_torque.png")
    fig.savefig(files[-1], dpi=110)
    plt.close(fig)
    fig, ax = plt.subplots(2, 1, figsize=(9, 7), sharex=True)
    # per communication step: the mean and the largest value over its internal Newmark steps
    # (communication-point samples alone alias the 97 / 300 Hz mesh-frequency content)
    curves = [(label, r, "gb.") for label, r in results.items() if label.startswith("libcosim")]
    curves.append(("speed-driven gearbox", speed_run, ""))
    for i in (1, 2):
        a = ax[i - 1]
        for label, r, p in curves:
            line, = a.plot(r["time"], r[f"{p}stage{i}.meshForceStepMean"], lw=1.0, label=f"{label}: step mean")
            a.plot(r["time"], r[f"{p}stage{i}.meshForceStepMax"], lw=0.4, color=line.get_color(), alpha=0.6,
                   label=f"{label}: step max")
        a.axvline(t0, color="k", lw=0.5, ls="--")
        a.set_ylabel(f"stage {i} mesh force (N)")
        a.grid(True, alpha=0.3)
        a.legend(fontsize=6, ncol=3)
    ax[0].set_title("fmucontainer + FMPy runs coincide with libcosim (not drawn)", fontsize=8)
    ax[1].set_xlabel("time (s)")
    fig.tight_layout()
    files.append(out_dir / "runup_mesh_forces.png")
    fig.savefig(files[-1], dpi=110)
    plt.close(fig)
    return files


def main(argv=None):
    root = pathlib.Path(__file__).resolve().parents[2]
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", root / "target"))
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--gearbox", default=str(target / "fmu" / "TwoStageGearbox.fmu"))
    p.add_argument("--drive", default=str(target / "fmu" / "DcMotorDrive.fmu"))
    p.add_argument("--stop", type=float, default=1.0, help="simulated time (s)")
    p.add_argument("--step", type=float, default=1e-3, help="communication step (s)")
    p.add_argument("--window", type=float, default=0.35,
                   help="steady-state window at the end (s); >= 0.31 s: the step study's statistic needs one "
                        "intermediate-shaft revolution (0.30 s at 500 rpm) plus a cycle")
    p.add_argument("--out", default=str(root / "out" / "cosim"))
    p.add_argument("--speed-filter", type=float, default=None, metavar="TAU",
                   help="drive parameter control.speedFilterTimeConstant (s) for every run (default: the FMU's, 0 = off)")
    p.add_argument("--scenario", choices=("all", "runup", "braking"), default="all",
                   help="run-up scenarios and step study, the braking scenario, or all (default)")
    a = p.parse_args(argv)
    if a.scenario == "braking":
        print("plots:", braking(a.gearbox, a.drive, a.out, step=a.step))
        return
    if a.window < 0.31 or a.window >= a.stop:
        p.error(f"--window {a.window}: must be >= 0.31 s (one intermediate-shaft revolution at 500 rpm plus a cycle) "
                f"and < --stop {a.stop}")
    params = None if a.speed_filter is None else {"control.speedFilterTimeConstant": a.speed_filter}
    t0 = a.stop - a.window
    results = {}
    for law in ("constant", "fan"):
        for host, fn in (("libcosim", run_libcosim), ("fmucontainer+FMPy", run_container)):
            t = time.perf_counter()
            print(f"{host}, {law} load: {a.stop} s in steps of {a.step} s ...", flush=True)
            results[f"{host}, {law} load"] = fn(a.gearbox, a.drive, law=law, step=a.step, stop=a.stop,
                                                drive_params=params)
            print(f"  {time.perf_counter() - t:.1f} s wall", flush=True)
    ref = results["libcosim, constant load"]
    speed_run = speed_driven(a.gearbox, ref, step=a.step)
    for label, r in results.items():
        st = settling_time(r)
        print(f"{label}: settles to 500 rpm +- 1% at {st} s; final {r['gb.shaft.input.speed'][-1] / RPM:.3f} rpm")
    cm = results["fmucontainer+FMPy, constant load"]
    for k in ("gb.shaft.input.speed", "gb.stage1.meshForce", "gb.stage2.meshForce", "dr.shaft.torque"):
        d = np.max(np.abs(ref[k] - cm[k])) / np.max(np.abs(ref[k]))
        print(f"hosts: max |libcosim - container| / max |libcosim| of {k}: {d:.2e}")
    a_stats = mesh_stats(ref, t0)
    s_stats = mesh_stats(speed_run, t0, prefix="")
    for i in range(2):
        print(f"stage {i + 1}, t > {t0:g} s: co-simulation mean {a_stats[i][0]:.2f} N max {a_stats[i][1]:.2f} N; "
              f"speed-driven mean {s_stats[i][0]:.2f} N max {s_stats[i][1]:.2f} N")
    for law in ("constant", "fan"):
        b = power_balance(results[f"libcosim, {law} load"], initial_stored_energy(a.gearbox, law))
        print(f"power balance, {law} load: " + ", ".join(f"{k} {v:.6g}" for k, v in b.items()))
    files = plot(results, speed_run, a.out, t0)
    files.append(step_study(a.gearbox, a.drive, a.stop, t0, a.out, drive_params=params))
    if a.scenario == "all":
        files.append(braking(a.gearbox, a.drive, a.out, step=a.step))
    print("plots:", *map(str, files))


def step_study(gearbox_fmu, drive_fmu, stop, t0, out_dir, steps=(1e-2, 5e-3, 2e-3, 1e-3, 5e-4, 2.5e-4, 1.25e-4),
               drive_params=None):
    """Communication-step study (libcosim, constant load): settling, steady-state mesh-force
    maxima per step size (the mean of the stage-2-cycle maxima over one intermediate-shaft
    revolution after t0, `cycle_max_stats`, and the raw largest value over the same cycles);
    'stable' = settled and raw maxima below 3x the static force. Plot."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = []
    print("communication step study (libcosim, constant load):")
    for h in steps:
        r = run_libcosim(gearbox_fmu, drive_fmu, step=h, stop=round(stop / h) * h, drive_params=drive_params)
        ts = settling_time(r)
        try:
            st = cycle_max_stats(r, t0)
        except ValueError:  # diverged or too short: the raw maxima only
            st = [(float("nan"), mx, None) for _, mx in mesh_stats(r, t0)]
        stable = ts is not None and st[0][1] < 3 * 457.2 and st[1][1] < 3 * 1418.9
        rows.append((h, ts, st, stable))
        print(f"  h = {h:g} s: {'stable' if stable else 'UNSTABLE'}, settling {ts} s, "
              f"mean of the stage-2-cycle maxima over one intermediate revolution: stage 1 {st[0][0]:.2f} N, "
              f"stage 2 {st[1][0]:.2f} N; raw max stage 1 {st[0][1]:.2f} N, stage 2 {st[1][1]:.2f} N")
    for (h1, _, s1, ok1), (h2, _, s2, ok2) in zip(rows, rows[1:]):
        if ok1 and ok2:
            print(f"  halving {h1:g} -> {h2:g} s changes the cycle-max means by "
                  f"{100 * (s1[0][0] / s2[0][0] - 1):+.2f} % / {100 * (s1[1][0] / s2[1][0] - 1):+.2f} %, "
                  f"the raw maxima by {100 * (s1[0][1] / s2[0][1] - 1):+.2f} % / {100 * (s1[1][1] / s2[1][1] - 1):+.2f} %")
    fig, ax = plt.subplots(figsize=(7, 4))
    ok = [r for r in rows if r[3]]
    for i in (0, 1):
        line, = ax.semilogx([r[0] for r in ok], [r[2][i][0] for r in ok], "o-",
                            label=f"stage {i + 1}: mean of stage-2-cycle maxima")
        ax.semilogx([r[0] for r in ok], [r[2][i][1] for r in ok], "s--", color=line.get_color(),
                    label=f"stage {i + 1}: raw max")
    ax.set_xlabel("communication step (s)")
    ax.set_ylabel(f"mesh force over one intermediate revolution after {t0} s (N)")
    ax.grid(True, alpha=0.3)
    ax.legend()
    bad = [f"{r[0]:g}" for r in rows if not r[3]]
    ax.set_title("unstable: " + ", ".join(bad) + " s" if bad else "all stable")
    fig.tight_layout()
    path = pathlib.Path(out_dir) / "communication_step.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


if __name__ == "__main__":
    main()
