"""Parameter study of any gearbox FMU (the paper's or one generated from a system file) on Dask:
a grid of input speed (rpm) x load torque (N m) x mesh phase angle (`mesh.phaseAngle`, deg, the
paper's layout only) x any other FMU parameter by name, each point a transient plus a window of
whole cycles of the slowest mesh, reduced to the statistics an engineer looks at (mesh force
max / min / mean / RMS per mesh, dynamic load factor, contact loss, the largest radial bearing
force). The meshes, bearings and the train's gears come from the FMU itself: its model
description's variables and the system file it holds (resources/system.toml). Runs on a `distributed.LocalCluster` (n worker
processes, one thread each) or on any scheduler (`--scheduler tcp://host:port`), or in this
process (`--serial`). Each worker extracts the FMU once and keeps one FMPy `FMU2Slave`,
reused between points with fmi2Reset (parameters are set after the reset, before
fmi2EnterInitializationMode). Writes <out>/study.csv (always), study.parquet (when pyarrow is
installed) and study_max_mesh_force.png, and prints progress on stderr.

    python tools/study.py --speeds 500,1000,2000 --loads 50,100 --phases 90,180 --workers 2
    python tools/study.py --fmu target/fmu/systems/SingleStageReducer.fmu --speeds 500,1000
"""
import argparse
import hashlib
import itertools
import math
import os
import pathlib
import shutil
import sys
import tempfile
import threading
import time
import tomllib
import zipfile
import xml.etree.ElementTree as ET

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
TARGET = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
DEFAULT_FMU = pathlib.Path(os.environ.get("GEARBOX_FMU", TARGET / "fmu" / "TwoStageGearbox.fmu"))
PHASE = "mesh.phaseAngle"  # FMU parameter of the two-stage phase angle (deg)
# Parameters the driver sets itself or that would change what the inputs mean.
RESERVED = {"drive": "the study prescribes the input speed (speed drive)",
            "solver.timeStep": "set by --time-step"}
# The library's automatic internal step (simulation.time_step_s = 0), which the FMU cannot take
# (it does not know its speeds to come) but the study can (each point has one speed), with the
# input end held (the FMU's speed drive allows no other boundary): 5e-6 s, halved until mesh
# harmonic 4 of the fastest mesh has 30 steps per period (docs/model.md).
AUTO_TIME_STEP_MAX_S = 5e-6
AUTO_STEPS_PER_PERIOD = 30.0
AUTO_HARMONIC = 4.0
# The meshes and bearings are the FMU's own: read from its model description (items()).
MESH_FORCE = ".meshForce"
BEARING_FORCE_Y = ".force.y"


# The loggers of every instance made in this process (see Instance._callbacks).
_LOGGERS = []


class StudyError(ValueError):
    """Bad study input: names the parameter, the value and the rule."""


# ----------------------------------------------------------------------------- model description

def parameters(fmu):
    """{name: (type, unit, start)} of the FMU's parameters, from its modelDescription.xml."""
    with zipfile.ZipFile(fmu) as z:
        root = ET.fromstring(z.read("modelDescription.xml"))
    out = {}
    for v in root.iter("ScalarVariable"):
        if v.get("causality") != "parameter":
            continue
        t = next(iter(v))
        out[v.get("name")] = (t.tag, t.get("unit", ""), t.get("start"))
    return out


def items(fmu):
    """(mesh names, bearing names) of the FMU, from the outputs of its modelDescription.xml:
    each `MESH.meshForce` names a mesh, each `BEARING.force.y` a bearing (`bearing[1]` ... in
    the paper's layout, `bearing.NAME` in a system file's FMU), in table order."""
    with zipfile.ZipFile(fmu) as z:
        root = ET.fromstring(z.read("modelDescription.xml"))
    outs = [v.get("name") for v in root.iter("ScalarVariable") if v.get("causality") == "output"]
    meshes = [n[: -len(MESH_FORCE)] for n in outs if n.endswith(MESH_FORCE)]
    bearings = [n[: -len(BEARING_FORCE_Y)] for n in outs
                if n.startswith("bearing") and n.endswith(BEARING_FORCE_Y)]
    if not meshes:
        raise StudyError(f"{fmu}: no output MESH{MESH_FORCE} in its model description: not a gearbox FMU")
    return meshes, bearings


# The paper's layout (a system file without [[gears]]): its gears' shafts and its two meshes.
PAPER_GEARS = {"pinion1": "input", "gear1": "intermediate", "pinion2": "intermediate", "gear2": "output"}
PAPER_MESHES = [("stage1", "pinion1", "gear1"), ("stage2", "pinion2", "gear2")]


def train(fmu):
    """The FMU's train as the mesh frequencies need it, from the system file it holds
    (resources/system.toml; the paper's gearbox when there is none or it has no [[gears]]):
    {"meshes": [(name, pinion, gear)], "shaft": {gear: shaft}, "input": driven shaft,
    "couplings": [(shaft, shaft)] of the torsional couplings}."""
    with zipfile.ZipFile(fmu) as z:
        text = z.read("resources/system.toml").decode() if "resources/system.toml" in z.namelist() else ""
    f = tomllib.loads(text)
    if not f.get("gears"):
        return {"meshes": PAPER_MESHES, "shaft": PAPER_GEARS, "input": "input", "couplings": []}
    shafts = [s["name"] for s in f.get("shafts", [])]
    return {"meshes": [(m["name"], m["pinion"], m["gear"]) for m in f.get("meshes", [])],
            "shaft": {g["name"]: g["shaft"] for g in f["gears"]},
            "input": f.get("drive", {}).get("input_shaft", shafts[0] if shafts else ""),
            "couplings": [(c["shaft_a"], c["shaft_b"]) for c in f.get("couplings", [])
                          if c.get("torsional_stiffness_n_m_per_rad", 0.0) > 0.0]}


def convert(name, kind, text):
    """The value of parameter `name` of type `kind` written as `text`."""
    try:
        if kind == "Real":
            x = float(text)
            if not math.isfinite(x):
                raise ValueError
            return x
        if kind in ("Integer", "Enumeration"):
            return int(text)
        if kind == "Boolean":
            if str(text).lower() in ("1", "true"):
                return True
            if str(text).lower() in ("0", "false"):
                return False
            raise ValueError
        return str(text)
    except (TypeError, ValueError):
        raise StudyError(f"{name} = {text!r}: must be a {kind} value") from None


def check_name(name, params):
    if name in RESERVED:
        raise StudyError(f"{name}: cannot be set by the study: {RESERVED[name]}")
    if name not in params:
        near = sorted(p for p in params if p.split(".")[0] == name.split(".")[0])[:8]
        hint = f"; parameters starting with {name.split('.')[0]!r}: {', '.join(near)}" if near else ""
        raise StudyError(f"{name}: not a parameter of the FMU ({len(params)} parameters, e.g. "
                         f"{PHASE}, stage1.mesh.stiffness, bearing.stiffness{hint})")


# ----------------------------------------------------------------------------- the grid

def build_grid(fmu, speeds_rpm, loads_n_m, phases_deg=None, grid=None, fixed=None):
    """The points of the study: a list of dicts {"input_speed_rpm", "load_torque_n_m",
    "params": {name: value}} over the product speed x load x phase x every grid axis (in that
    order). `grid` = {parameter: [values]}, `fixed` = {parameter: value}; names and values are
    checked against the FMU's parameters."""
    params = parameters(fmu)
    for what, xs, rule in [("speed (rpm)", speeds_rpm, lambda x: x >= 0),
                           ("load torque (N m)", loads_n_m, lambda x: True)]:
        if not xs:
            raise StudyError(f"{what}: no value given: at least one is needed")
        for x in xs:
            if not (math.isfinite(x) and rule(x)):
                raise StudyError(f"{what} = {x}: must be finite" + (" and >= 0" if "speed" in what else ""))
    axes = {}
    if phases_deg:
        axes[PHASE] = list(phases_deg)
    for name, values in (grid or {}).items():
        if name in axes:
            raise StudyError(f"{name}: given twice as a grid axis")
        axes[name] = list(values)
    fixed = dict(fixed or {})
    for name in list(axes) + list(fixed):
        check_name(name, params)
    for name in axes:
        if name in fixed:
            raise StudyError(f"{name}: both a grid axis and a fixed value (--set)")
        if not axes[name]:
            raise StudyError(f"{name}: empty grid axis: at least one value is needed")
    axes = {n: [convert(n, params[n][0], v) for v in vs] for n, vs in axes.items()}
    fixed = {n: convert(n, params[n][0], v) for n, v in fixed.items()}
    points = []
    for s, l, *rest in itertools.product(speeds_rpm, loads_n_m, *axes.values()):
        p = dict(fixed)
        p.update(zip(axes, rest))
        points.append({"input_speed_rpm": float(s), "load_torque_n_m": float(l), "params": p})
    return points, {n: params[n][1] for n in axes}


def _teeth(gear, params, defaults):
    name = f"gear.{gear}.teeth"
    if name not in defaults:
        raise StudyError(f"{name}: not a parameter of the FMU (the study's mesh frequencies come from "
                         "the teeth of the gears of its system file)")
    return float(params.get(name, defaults[name][2]))


def mesh_frequencies_hz(speed_rpm, params, defaults, gears):
    """{mesh: f_m (Hz)} at input speed n (rpm) with the point's teeth numbers: each shaft's speed
    from the driven one through the meshes (ratio z_p / z_g) and the torsional couplings
    (ratio 1), f_m = n / 60 * (shaft speed ratio of its pinion) * z_p. `gears` is train(fmu)."""
    ratio = {gears["input"]: 1.0}
    for _ in range(len(gears["meshes"]) + len(gears["couplings"]) + 1):
        for _, p, g in gears["meshes"]:
            sp, sg = gears["shaft"][p], gears["shaft"][g]
            zp, zg = _teeth(p, params, defaults), _teeth(g, params, defaults)
            if sp in ratio and sg not in ratio:
                ratio[sg] = ratio[sp] * zp / zg
            elif sg in ratio and sp not in ratio:
                ratio[sp] = ratio[sg] * zg / zp
        for a, b in gears["couplings"]:
            if a in ratio and b not in ratio:
                ratio[b] = ratio[a]
            elif b in ratio and a not in ratio:
                ratio[a] = ratio[b]
    out = {}
    for m, p, _ in gears["meshes"]:
        if gears["shaft"][p] not in ratio:
            raise StudyError(f"mesh {m}: its pinion's shaft {gears['shaft'][p]} is not reached from the "
                             f"driven shaft {gears['input']}")
        out[m] = speed_rpm / 60.0 * ratio[gears["shaft"][p]] * _teeth(p, params, defaults)
    return out


def auto_time_step_s(speed_rpm, params, defaults, gears):
    """The automatic internal step (s) at the point's speed: the largest 5e-6 s / 2^k with at
    least 30 steps per period of mesh harmonic 4 of the fastest mesh (mesh_frequencies_hz with
    the point's teeth numbers)."""
    fm = max(mesh_frequencies_hz(speed_rpm, params, defaults, gears).values())
    limit = 1.0 / (AUTO_STEPS_PER_PERIOD * AUTO_HARMONIC * fm) if fm > 0 else math.inf
    dt = AUTO_TIME_STEP_MAX_S
    for _ in range(40):
        if dt <= limit:
            break
        dt *= 0.5
    return dt


# ----------------------------------------------------------------------------- one point

class Instance:
    """One extracted FMU and its FMU2Slave, reused between points (fmi2Reset)."""

    def __init__(self, fmu_bytes):
        from fmpy import read_model_description
        from fmpy.fmi2 import FMU2Slave
        self.dir = tempfile.mkdtemp(prefix="gearbox-study-")
        path = pathlib.Path(self.dir) / "model.fmu"
        path.write_bytes(fmu_bytes)
        with zipfile.ZipFile(path) as z:
            z.extractall(pathlib.Path(self.dir) / "x")
        self.md = read_model_description(str(path))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.kind = {v.name: v.type for v in self.md.modelVariables}
        self.defaults = parameters(path)
        self.meshes, self.bearings = items(path)
        self.gears = train(path)
        self.messages = []
        self.callbacks = self._callbacks()
        self.slave = FMU2Slave(guid=self.md.guid, unzipDirectory=str(pathlib.Path(self.dir) / "x"),
                               modelIdentifier=self.md.coSimulation.modelIdentifier,
                               instanceName="study")
        self.slave.instantiate(callbacks=self.callbacks)
        self.used = False
        self.runs = 0
        self.lock = threading.Lock()

    def _callbacks(self):
        from ctypes import byref
        from fmpy import calloc, free
        from fmpy.fmi2 import (fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                               fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)

        def log(_env, _name, status, _category, message):
            self.messages.append(message.decode("utf-8", "replace") if message else "")

        cb = fmi2CallbackFunctions()
        cb.logger = fmi2CallbackLoggerTYPE(log)
        cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        try:
            from fmpy.logging import addLoggerProxy
            addLoggerProxy(byref(cb))
        except Exception:  # the proxy only formats printf arguments
            pass
        self._log = log
        # FMPy's native logger proxy keeps the last logger it was given process-wide: a logger
        # freed with its instance would be called by a later FMU's messages in this process
        # (a segmentation fault at the first refused call), so every logger lives on
        _LOGGERS.append((cb, log))
        return cb

    def set(self, name, value):
        vr, kind, f = [self.vr[name]], self.kind[name], self.slave
        {"Real": lambda: f.setReal(vr, [float(value)]),
         "Integer": lambda: f.setInteger(vr, [int(value)]),
         "Enumeration": lambda: f.setInteger(vr, [int(value)]),
         "Boolean": lambda: f.setBoolean(vr, [bool(value)]),
         "String": lambda: f.setString(vr, [str(value)])}[kind]()

    def close(self):
        try:
            self.slave.terminate()
        except Exception:
            pass
        try:
            self.slave.freeInstance()
        finally:
            shutil.rmtree(self.dir, ignore_errors=True)


def _instances():
    """The instance cache of this worker (a Dask worker's attribute), else of this process."""
    try:
        from distributed import get_worker
        holder = get_worker()
    except (ImportError, ValueError):
        holder = sys.modules[__name__]
    if not hasattr(holder, "_gearbox_study_instances"):
        holder._gearbox_study_instances = {}
    return holder._gearbox_study_instances


def _worker_name():
    try:
        from distributed import get_worker
        return get_worker().address
    except (ImportError, ValueError):
        return "local"


def close_instances():
    """Frees this worker's (or process's) FMU instances and their extracted files."""
    cache = _instances()
    for inst in cache.values():
        inst.close()
    cache.clear()
    return True


def simulate_point(fmu_bytes, digest, point, setup):
    """Runs one grid point on this worker's instance and returns its row of statistics."""
    cache = _instances()
    if digest not in cache:
        cache[digest] = Instance(fmu_bytes)
    inst = cache[digest]
    with inst.lock:
        t0 = time.perf_counter()
        try:
            row = _run(inst, point, setup)
        except Exception as e:
            detail = "; ".join(m for m in inst.messages if m) or str(e)
            inst.close()
            del cache[digest]
            raise RuntimeError(f"point speed {point['input_speed_rpm']} rpm, load "
                               f"{point['load_torque_n_m']} N m, {point['params']}: {detail}") from None
        inst.runs += 1
        row["wall_s"] = time.perf_counter() - t0
        row["worker"] = _worker_name()
        row["instance_run"] = inst.runs
        return row


def _run(inst, point, setup):
    f, vr = inst.slave, inst.vr
    inst.messages.clear()
    if inst.used:
        f.reset()
    inst.used = True
    h = setup["step_s"]
    for name, value in point["params"].items():
        inst.set(name, value)
    dt = setup["time_step_s"] or auto_time_step_s(point["input_speed_rpm"], point["params"], inst.defaults,
                                                  inst.gears)
    inst.set("solver.timeStep", dt)
    speed = point["input_speed_rpm"] * math.pi / 30.0
    f.setupExperiment(startTime=0.0)
    f.setReal([vr["input.speed"], vr["output.loadTorque"]], [speed, point["load_torque_n_m"]])
    f.enterInitializationMode()
    f.exitInitializationMode()
    freqs = mesh_frequencies_hz(point["input_speed_rpm"], point["params"], inst.defaults, inst.gears)
    slowest = min(freqs.values())
    n_tr = int(round(setup["transient_s"] / h))
    window = setup["cycles"] / slowest if slowest > 0 else setup["transient_s"]
    n_rec = max(1, int(math.ceil(window / h - 1e-9)))
    meshes = inst.meshes
    names = [f"{s}{MESH_FORCE}" for s in meshes] + [f"{b}.force.{c}" for b in inst.bearings for c in "yz"]
    refs = [vr[n] for n in names]
    loss_ref = [vr["mesh.contactLoss"]]
    rec = np.empty((n_rec, len(refs)))
    loss = np.zeros(n_rec, dtype=bool)
    t = 0.0
    for k in range(n_tr + n_rec):
        t = k * h
        f.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        if k >= n_tr:
            rec[k - n_tr] = f.getReal(refs)
            loss[k - n_tr] = f.getBoolean(loss_ref)[0]
    row = {"input_speed_rpm": point["input_speed_rpm"], "load_torque_n_m": point["load_torque_n_m"]}
    for name, value in point["params"].items():
        row[f"{name} [{setup['units'].get(name, '')}]".replace(" []", "")] = value
    for s in meshes:
        row[f"{s}_mesh_frequency_hz"] = freqs[s]
    row["window_start_s"] = n_tr * h
    row["window_s"] = n_rec * h
    row["samples"] = n_rec
    row["time_step_s"] = dt
    for i, s in enumerate(meshes):
        x = rec[:, i]
        mean = float(np.mean(x))
        row[f"{s}_mesh_force_max_n"] = float(np.max(x))
        row[f"{s}_mesh_force_min_n"] = float(np.min(x))
        row[f"{s}_mesh_force_mean_n"] = mean
        row[f"{s}_mesh_force_rms_n"] = float(np.sqrt(np.mean(x * x)))
        row[f"{s}_dynamic_load_factor"] = float(np.max(x)) / mean if mean != 0 else float("nan")
        # teeth apart: zero force in free flight, negative on the back flanks (or a linear mesh pulling)
        row[f"{s}_contact_loss_fraction"] = float(np.mean(x <= 0.0))
    row["contact_loss"] = bool(loss.any())
    m = len(meshes)
    radial = np.hypot(rec[:, m::2], rec[:, m + 1::2])  # samples x bearings (N)
    peak = radial.max(axis=0)
    row["bearing_radial_force_max_n"] = float(peak.max())
    row["bearing_radial_force_max_bearing"] = int(np.argmax(peak)) + 1
    row["bearing_radial_force_max_name"] = inst.bearings[int(np.argmax(peak))]
    return row


# ----------------------------------------------------------------------------- the study

def _setup(units, transient_s, cycles, step_s, time_step_s=0.0):
    """The run settings; `time_step_s` 0 (the default) is the automatic step of each point."""
    for name, x, ok, rule in [("--transient", transient_s, transient_s >= 0, ">= 0 (s)"),
                              ("--cycles", cycles, cycles > 0, "> 0 (cycles of the slowest mesh)"),
                              ("--step", step_s, step_s > 0, "> 0 (s)"),
                              ("--time-step", time_step_s, time_step_s == 0 or 0 < time_step_s <= step_s,
                               "0 (automatic) or > 0 and <= --step (s)")]:
        if not (math.isfinite(x) and ok):
            raise StudyError(f"{name} = {x}: must be {rule}")
    return {"units": units, "transient_s": transient_s, "cycles": cycles, "step_s": step_s,
            "time_step_s": time_step_s}


class Progress:
    """`study: k/n points, elapsed, ETA` on stderr (one line, redrawn on a terminal)."""

    def __init__(self, n, enabled=True):
        self.n, self.k, self.t0, self.enabled = n, 0, time.perf_counter(), enabled
        self.tty = sys.stderr.isatty()
        self.last = -1

    def tick(self):
        self.k += 1
        if not self.enabled:
            return
        el = time.perf_counter() - self.t0
        eta = el / self.k * (self.n - self.k)
        decile = 10 * self.k // self.n
        if self.tty or decile != self.last or self.k == self.n:
            self.last = decile
            end = "\r" if self.tty and self.k < self.n else "\n"
            print(f"study: {self.k}/{self.n} points, {el:.1f} s elapsed, ETA {eta:.1f} s",
                  end=end, file=sys.stderr, flush=True)


def run_serial(fmu, points, setup, progress=True):
    """The points one after another in this process (one instance, reset between points)."""
    data = pathlib.Path(fmu).read_bytes()
    digest = hashlib.sha256(data).hexdigest()
    bar = Progress(len(points), progress)
    rows = []
    try:
        for p in points:
            rows.append(simulate_point(data, digest, p, setup))
            bar.tick()
    finally:
        close_instances()
    return rows


def run_dask(fmu, points, setup, workers=2, scheduler=None, progress=True):
    """The points on Dask: a LocalCluster of `workers` processes (one thread each), or the
    scheduler at `scheduler`. Rows in the order of `points`."""
    from distributed import Client, LocalCluster, as_completed
    import logging
    data = pathlib.Path(fmu).read_bytes()
    digest = hashlib.sha256(data).hexdigest()
    cluster = None
    if scheduler:
        client = Client(scheduler)
    else:
        if not (isinstance(workers, int) and workers >= 1):
            raise StudyError(f"--workers = {workers}: must be an integer >= 1")
        t0 = time.perf_counter()
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                               dashboard_address=None, silence_logs=logging.ERROR)
        client = Client(cluster)
        if progress:
            print(f"study: LocalCluster of {workers} worker(s) up in {time.perf_counter() - t0:.1f} s",
                  file=sys.stderr)
    try:
        if __name__ != "__main__":
            # Imported (not run as a script, whose functions travel by value): the scheduler
            # and the workers import this module to unpickle the tasks, so send it to them.
            client.upload_file(__file__)
        blob = client.scatter(data, broadcast=True)
        futures = [client.submit(simulate_point, blob, digest, p, setup, pure=False) for p in points]
        bar = Progress(len(points), progress)
        for _ in as_completed(futures):
            bar.tick()
        return client.gather(futures)
    finally:
        try:
            client.run(close_instances)
        except Exception:  # a worker gone: its process took its instance along
            pass
        client.close()
        if cluster is not None:
            cluster.close()


def write_results(rows, out):
    """study.csv (always), study.parquet (with pyarrow) and study_max_mesh_force.png in `out`;
    returns the paths written."""
    import pandas as pd
    out = pathlib.Path(out)
    out.mkdir(parents=True, exist_ok=True)
    df = pd.DataFrame(rows)
    written = [out / "study.csv"]
    df.to_csv(written[0], index=False)
    try:
        import pyarrow  # noqa: F401
        df.to_parquet(out / "study.parquet", index=False)
        written.append(out / "study.parquet")
    except ImportError:
        pass
    written.append(plot(df, out / "study_max_mesh_force.png"))
    return written


def plot(df, path):
    """Max mesh force (N) per mesh against input speed (rpm), one line per combination of the
    other grid columns (load, phase, ...)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    meshes = mesh_columns(df.columns)
    axes_cols = [c for c in df.columns if not is_result(c) and c != "input_speed_rpm"]
    fig, axs = plt.subplots(1, len(meshes), figsize=(5.5 * len(meshes), 4.2), sharex=True, squeeze=False)
    axs = axs[0]
    groups = df.groupby(axes_cols, sort=True) if axes_cols else [((), df)]
    for key, g in groups:
        key = key if isinstance(key, tuple) else (key,)
        label = ", ".join(f"{c.replace('load_torque_n_m', 'load (N m)')} = {v:g}"
                          if isinstance(v, (int, float)) else f"{c} = {v}" for c, v in zip(axes_cols, key))
        g = g.sort_values("input_speed_rpm")
        for ax, s in zip(axs, meshes):
            ax.plot(g["input_speed_rpm"], g[f"{s}_mesh_force_max_n"], marker="o", ms=3, label=label)
    for ax, s in zip(axs, meshes):
        ax.set_title(f"{s}: maximum dynamic mesh force")
        ax.set_xlabel("input speed (rpm)")
        ax.set_ylabel("max mesh force (N)")
        ax.grid(alpha=0.3)
    axs[-1].legend(fontsize=7, loc="best")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


RESULT_COLUMNS = {"window_start_s", "window_s", "samples", "contact_loss", "time_step_s",
                  "bearing_radial_force_max_n", "bearing_radial_force_max_bearing",
                  "bearing_radial_force_max_name", "wall_s", "worker", "instance_run"}
# per mesh: MESH_<suffix>
MESH_RESULTS = ("mesh_frequency_hz", "mesh_force_max_n", "mesh_force_min_n", "mesh_force_mean_n",
                "mesh_force_rms_n", "dynamic_load_factor", "contact_loss_fraction")


def mesh_columns(columns):
    """The meshes of a result table, in column order."""
    return [c[: -len("_mesh_force_max_n")] for c in columns if c.endswith("_mesh_force_max_n")]


def is_result(column):
    """A column the runs computed (not a grid column)."""
    return column in RESULT_COLUMNS or any(column.endswith("_" + k) for k in MESH_RESULTS)


# ----------------------------------------------------------------------------- CLI

def floats(text, what):
    try:
        return [float(x) for x in text.split(",") if x.strip()]
    except ValueError:
        raise StudyError(f"{what} = {text!r}: must be comma-separated numbers") from None


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--fmu", default=str(DEFAULT_FMU), help="the gearbox FMU (default: %(default)s)")
    p.add_argument("--speeds", default="500,1000,1500,2000", help="input speeds (rpm), comma-separated")
    p.add_argument("--loads", default="100", help="load (output) torques (N m), comma-separated")
    p.add_argument("--phases", default="",
                   help=f"mesh phase angles {PHASE} (deg), comma-separated (a two-stage FMU in the paper's layout; "
                        "default: the FMU's own)")
    p.add_argument("--grid", action="append", default=[], metavar="NAME=V1,V2,...",
                   help="one more grid axis: any FMU parameter by name (repeatable)")
    p.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                   help="a fixed FMU parameter value for every point (repeatable)")
    p.add_argument("--transient", type=float, default=0.2, help="transient before the window (s)")
    p.add_argument("--cycles", type=float, default=20.0, help="window length (cycles of the slowest mesh)")
    p.add_argument("--step", type=float, default=1e-4,
                   help="communication step (s): outputs sampled for the statistics at this interval")
    p.add_argument("--time-step", type=float, default=0.0,
                   help="FMU internal Newmark step solver.timeStep (s); default 0: the automatic step at "
                        "each point's speed, 5e-6 s halved until mesh harmonic 4 of the fastest mesh has "
                        "30 steps per period (5e-6 s up to 2777 rpm in the default gearbox, 2.5e-6 s up "
                        "to 5555 rpm); give a step to fix it for every point")
    p.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes")
    p.add_argument("--scheduler", help="address of a running Dask scheduler, e.g. tcp://host:8786")
    p.add_argument("--serial", action="store_true", help="run in this process, without Dask")
    p.add_argument("--out", default=str(ROOT / "out" / "study"), help="output directory")
    a = p.parse_args(argv)
    try:
        if not pathlib.Path(a.fmu).is_file():
            raise StudyError(f"--fmu = {a.fmu}: no such file (build it: bash build/fmu.sh)")
        grid = {}
        for item in a.grid:
            name, sep, vals = item.partition("=")
            if not sep:
                raise StudyError(f"--grid {item!r}: must be NAME=V1,V2,...")
            grid[name.strip()] = [v.strip() for v in vals.split(",") if v.strip()]
        fixed = {}
        for item in a.set:
            name, sep, val = item.partition("=")
            if not sep:
                raise StudyError(f"--set {item!r}: must be NAME=VALUE")
            fixed[name.strip()] = val.strip()
        points, units = build_grid(a.fmu, floats(a.speeds, "--speeds"), floats(a.loads, "--loads"),
                                   floats(a.phases, "--phases"), grid, fixed)
        units.update({n: parameters(a.fmu)[n][1] for n in fixed})
        setup = _setup(units, a.transient, a.cycles, a.step, a.time_step)
        print(f"study: {len(points)} points on "
              f"{'this process' if a.serial else a.scheduler or f'a LocalCluster of {a.workers} workers'}",
              file=sys.stderr)
        t0 = time.perf_counter()
        rows = (run_serial(a.fmu, points, setup) if a.serial
                else run_dask(a.fmu, points, setup, a.workers, a.scheduler))
        wall = time.perf_counter() - t0
    except (StudyError, RuntimeError) as e:
        print(f"study: {e}", file=sys.stderr)
        return 2
    written = write_results(rows, a.out)
    last = mesh_columns(rows[0].keys())[-1]
    worst = max(rows, key=lambda r: r[f"{last}_mesh_force_max_n"])
    print(f"{len(rows)} points in {wall:.1f} s wall time "
          f"({sum(r['wall_s'] for r in rows):.1f} s of point runs)")
    print(f"largest {last} mesh force {worst[f'{last}_mesh_force_max_n']:.1f} N at "
          f"{worst['input_speed_rpm']:g} rpm, {worst['load_torque_n_m']:g} N m")
    for w in written:
        print(f"written: {w}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
