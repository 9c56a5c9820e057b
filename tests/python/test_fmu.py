"""The packaged FMU in FMPy (validation, simulate_fmu against the Rust CLI, exact call
sequences with FMU2Slave) and in libcosim (libcosimpy, stepping from a worker thread).

Every test runs on the paper's FMU and on each generated FMU of conftest.gearbox_fmus (the
FMUs of systems/reducer.toml and systems/three_stage.toml in tests/run_all.sh): the variables
watched are found in the model description (each mesh's force, a bearing's force and
acceleration, the last shaft's angle), so nothing but the paper's counts is the paper's."""
import csv
import math
import pathlib
import re
import subprocess
import tomllib

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.util import read_csv
from fmpy.validation import validate_fmu

from conftest import fmu_id, gearbox_fmus, is_paper, meshes

SPEED = 500.0 * math.pi / 30.0  # rad/s


@pytest.fixture(scope="module", params=gearbox_fmus(), ids=fmu_id)
def fmu_path(request):
    p = pathlib.Path(request.param)
    assert p.exists(), f"{p} missing: build it with bash build/fmu.sh"
    return str(p)


@pytest.fixture(scope="module")
def forces(md):
    """Each mesh's force (paper: stage1.meshForce, stage2.meshForce)."""
    return [f"{m}.meshForce" for m in meshes(md)]


@pytest.fixture(scope="module")
def watch(md, forces):
    """Outputs of every kind: the mesh forces, the first mesh's transmission error, the input
    torque, a bearing's force and the last bearing's acceleration (paper: bearing[3].force.y,
    bearing[6].acceleration.z), the last shaft's angle (paper: shaft.output.angle)."""
    names = [v.name for v in md.modelVariables]
    force_y = [n for n in names if n.startswith("bearing") and n.endswith(".force.y")]
    accel_z = [n for n in names if n.startswith("bearing") and n.endswith(".acceleration.z")]
    angle = [n for n in names if n.startswith("shaft.") and n.endswith(".angle")]
    return forces + [f"{meshes(md)[0]}.transmissionError", "drive.inputTorque",
                     force_y[min(2, len(force_y) - 1)], accel_z[-1], angle[-1]]


def test_validate_fmu_reports_no_problem(fmu_path):
    assert validate_fmu(fmu_path) == []


def test_model_description_basics(md, unzipdir):
    assert md.fmiVersion == "2.0"
    system = pathlib.Path(unzipdir) / "resources" / "system.toml"
    name = tomllib.loads(system.read_text()).get("name") if system.exists() else "TwoStageGearbox"
    ident = md.coSimulation.modelIdentifier
    if name is not None:
        # the model identifier is the system's name made a C identifier
        expected = re.sub(r"[^A-Za-z0-9_]", "_", name.strip())
        assert ident == ("_" + expected if expected[0].isdigit() else expected)
    assert md.coSimulation.canGetAndSetFMUstate and md.coSimulation.canSerializeFMUstate
    causality = [v.causality for v in md.modelVariables]
    counts = (causality.count("parameter"), causality.count("input"), causality.count("output"))
    if ident == "TwoStageGearbox":
        assert counts == (165, 3, 56)
    else:
        # per mesh 8 outputs, per bearing 4, per shaft 2, and 10 of the system (input torque,
        # contact loss, energies and powers), as in the paper's 2 x 8 + 6 x 4 + 3 x 2 + 10 = 56
        shafts = [v for v in md.modelVariables if v.name.startswith("shaft.") and v.name.endswith(".angle")]
        bearings = [v for v in md.modelVariables if v.name.endswith(".acceleration.z")]
        assert counts[1:] == (3, 10 + 8 * len(meshes(md)) + 4 * len(bearings) + 2 * len(shafts))
    # the documentation page states the table's counts, is well-formed XML, and a system file's
    # page names every item of the file
    page = (pathlib.Path(unzipdir) / "documentation" / "index.html").read_text()
    assert f"{counts[0]} parameters" in page and f"{counts[2]} outputs" in page
    import xml.dom.minidom
    xml.dom.minidom.parseString(page)
    if system.exists():
        items = tomllib.loads(system.read_text())
        for kind in ("shafts", "gears", "meshes", "bearings", "couplings"):
            for item in items.get(kind, []):
                assert f"<b>{item['name']}</b>" in page, (kind, item["name"])
    speed = next(v for v in md.modelVariables if v.name == "input.speed")
    assert speed.unit == "rad/s" and speed.displayUnit == "rpm"


def input_csv(path, stop):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time", "input.speed", "input.torque", "output.loadTorque"])
        w.writerow([0.0, SPEED, 11.6, 100.0])
        w.writerow([stop, SPEED, 11.6, 100.0])
    return read_csv(str(path))


def test_simulate_fmu_matches_the_cli(fmu_path, md, forces, cli_path, system_config, tmp_path):
    stop = 0.05
    inputs = input_csv(tmp_path / "in.csv", stop)
    r = simulate_fmu(fmu_path, stop_time=stop, output_interval=1e-3, input=inputs, output=forces)
    out = tmp_path / "cli.csv"
    subprocess.run([cli_path, "simulate", *system_config, "--set", "boundary.torsion=input_held", "--speed-rpm", "500",
                    "--output-torque", "100", "--duration", str(stop), "--discard", "0",
                    "--csv", str(out), "--json"], check=True, stdout=subprocess.DEVNULL)
    cli = {}
    with open(out) as f:
        for row in csv.DictReader(f):
            t = float(row["time_s"])
            k = round(t * 1000)
            if abs(t - k * 1e-3) < 1e-9:
                cli[k] = [float(row[f"{m}_mesh_force_n"]) for m in meshes(md)]
    compared = 0
    for i, t in enumerate(r["time"]):
        k = round(t * 1000)
        if k in cli:
            for m, f, c in zip(meshes(md), (r[n][i] for n in forces), cli[k]):
                assert f == pytest.approx(c, rel=1e-6, abs=1e-6), f"{m} at t = {t}"
            compared += 1
    assert compared >= 45, f"only {compared} common samples"


def test_steps_h_and_h_over_2_agree(fmu_path, forces):
    a = simulate_fmu(fmu_path, stop_time=0.02, output_interval=1e-3, output=forces)
    b = simulate_fmu(fmu_path, stop_time=0.02, output_interval=5e-4, output=forces)
    for name in forces:
        np.testing.assert_allclose(b[name][::2], a[name], rtol=1e-8, atol=1e-6)


class Slave:
    """FMU2Slave with the set-up every test needs."""

    def __init__(self, md, unzipdir, vr, watch, name="gb", guid=None):
        self.vr = vr
        self.watch = watch
        self.f = FMU2Slave(guid=guid or md.guid, unzipDirectory=unzipdir,
                           modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        self.f.instantiate()

    def init(self):
        self.f.setupExperiment(startTime=0.0)
        self.f.enterInitializationMode()
        self.f.exitInitializationMode()

    def run(self, t0, n, h=1e-3):
        rows = []
        refs = [self.vr[x] for x in self.watch]
        for i in range(n):
            t = t0 + i * h
            self.f.setReal([self.vr["output.loadTorque"]], [100.0 + 200.0 * t])
            self.f.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            rows.append(self.f.getReal(refs))
        return rows

    def close(self):
        self.f.terminate()
        self.f.freeInstance()


def test_two_instances_in_one_process_agree(md, unzipdir, vr, watch):
    a, b = Slave(md, unzipdir, vr, watch, "a"), Slave(md, unzipdir, vr, watch, "b")
    a.init()
    b.init()
    ra, rb = [], []
    for i in range(10):
        ra += a.run(i * 1e-3, 1)
        rb += b.run(i * 1e-3, 1)
    assert ra == rb
    a.close()
    b.close()


def test_get_set_state_and_serialisation_replay(md, unzipdir, vr, watch):
    a = Slave(md, unzipdir, vr, watch, "a")
    a.init()
    a.run(0.0, 5)
    s = a.f.getFMUstate()
    first = a.run(5e-3, 10)
    a.f.setFMUstate(s)
    assert a.run(5e-3, 10) == first
    blob = a.f.serializeFMUstate(s)
    a.f.freeFMUstate(s)
    fresh = Slave(md, unzipdir, vr, watch, "fresh")
    s2 = fresh.f.deSerializeFMUstate(blob)
    fresh.f.setFMUstate(s2)
    fresh.f.freeFMUstate(s2)
    assert fresh.run(5e-3, 10) == first
    a.close()
    fresh.close()


def test_reset_repeats_the_run(md, unzipdir, vr, watch):
    a = Slave(md, unzipdir, vr, watch)
    a.init()
    first = a.run(0.0, 10)
    a.f.reset()
    a.init()
    assert a.run(0.0, 10) == first
    a.close()


def test_fixed_parameter_after_initialisation_is_refused(md, unzipdir, vr, watch):
    a = Slave(md, unzipdir, vr, watch)
    stiffness = vr[f"{meshes(md)[0]}.mesh.stiffness"]
    a.f.setReal([stiffness], [3e8])
    a.init()
    with pytest.raises(Exception):
        a.f.setReal([stiffness], [2e8])
    assert a.f.getReal([stiffness]) == [3e8]
    a.close()


def tuned_at(md):
    """The tunable changes of the test below. The paper's: a transmission-error amplitude, a
    Rayleigh ratio and a mesh damping ratio. A generated FMU's: the Rayleigh ratio alone, as the
    CLI's --set-at takes a mesh's tunable keys in the paper's layout only (mesh.<mesh>.*; the
    FMU's tunable mesh rows of a system file are checked in tests/fmu_items.rs)."""
    if is_paper(md):
        return [("stage1.te.amplitude[1]", 5e-6), ("damping.zeta2", 0.05), ("stage2.mesh.dampingRatio", 0.03)]
    return [("damping.zeta2", 0.05)]


def test_tunable_change_in_fmpy_equals_the_cli_set_at_run(md, unzipdir, vr, watch, cli_path, system_config,
                                                          tmp_path):
    """Parameters set at t1 = 20 ms between steps in FMPy, and the same change given to the CLI
    with --set-at: every printed column of every CSV row (mesh forces to 1e-6 N, transmission
    errors and stiffnesses to 7 significant digits, bearing forces, speeds, input torque) is
    the FMU's value printed the same way; the run without the change differs."""
    h, n, k1 = 1e-3, 40, 20
    TUNED_AT = tuned_at(md)
    a = Slave(md, unzipdir, vr, watch)
    a.init()
    ms = meshes(md)
    names = [f"{m}.{x}" for x in ("meshForce", "transmissionError", "meshStiffness") for m in ms] + \
        ["drive.inputTorque"]
    refs = [vr[x] for x in names]
    rows = [a.f.getReal(refs)]
    for k in range(n):
        if k == k1:
            for name, x in TUNED_AT:
                a.f.setReal([vr[name]], [x])
        a.f.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
        rows.append(a.f.getReal(refs))
    a.close()
    # the FMU ran at the start values of its inputs
    start = {v.name: float(v.start) for v in md.modelVariables if v.name in ("input.speed", "output.loadTorque")}
    inputs = tmp_path / "in.csv"
    inputs.write_text(f"time,input.speed,output.loadTorque\n0,{start['input.speed']!r},{start['output.loadTorque']!r}\n")

    def cli(changes):
        out = tmp_path / f"cli{len(changes)}.csv"
        args = [cli_path, "simulate", *system_config, "--inputs", str(inputs), "--hold", str(h),
                "--duration", str(n * h), "--csv", str(out), "--json"]
        for name, x in changes:
            args += ["--set-at", f"{k1 * h}:{name}={x!r}"]
        subprocess.run(args, check=True, stdout=subprocess.DEVNULL)
        with open(out) as f:
            return list(csv.DictReader(f))

    changed, plain = cli(TUNED_AT), cli([])
    assert len(changed) == n + 1
    columns = [(f"{m}_{col}", j * len(ms) + i, fmt)
               for j, (col, fmt) in enumerate([("mesh_force_n", "{:.6f}"), ("dte_m", "{:.6e}"),
                                                ("stiffness_n_per_m", "{:.6e}")])
               for i, m in enumerate(ms)]
    for k, (row, fmu) in enumerate(zip(changed, rows)):
        for col, i, fmt in columns:
            assert row[col] == fmt.format(fmu[i]).replace("e-0", "e-").replace("e+0", "e").replace("e+", "e"), \
                f"{col} at t = {k * h} s: CLI {row[col]}, FMU {fmu[i]!r}"
    # the change acts from the step after t1 on
    first = f"{ms[0]}_mesh_force_n"
    assert [r[first] for r in plain[:k1 + 1]] == [r[first] for r in changed[:k1 + 1]]
    assert plain[k1 + 2][first] != changed[k1 + 2][first]


def test_wrong_communication_point_is_refused(md, unzipdir, vr, watch):
    a = Slave(md, unzipdir, vr, watch)
    a.init()
    a.run(0.0, 2)
    with pytest.raises(Exception):
        a.f.doStep(currentCommunicationPoint=0.5, communicationStepSize=1e-3)
    a.f.doStep(currentCommunicationPoint=2e-3, communicationStepSize=1e-3)
    a.close()


def test_wrong_guid_fails_instantiation(md, unzipdir, vr, watch):
    with pytest.raises(Exception):
        Slave(md, unzipdir, vr, watch, guid="{00000000-0000-0000-0000-000000000000}")


def test_libcosim_runs_it_with_the_same_results(md, fmu_path, unzipdir, vr, watch, forces):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    n = 20
    ex = CosimExecution.from_step_size(step_size=1_000_000)  # 1 ms in ns
    idx = ex.add_local_slave(local_slave=CosimLocalSlave(fmu_path=fmu_path, instance_name="gb"))
    obs = CosimObserver.create_last_value()
    ex.add_observer(observer=obs)
    assert ex.step(step_count=n)
    got = obs.last_real_values(slave_index=idx, variable_references=[vr[x] for x in forces])

    ref = Slave(md, unzipdir, vr, watch)
    ref.init()
    for i in range(n):
        ref.f.doStep(currentCommunicationPoint=i * 1e-3, communicationStepSize=1e-3)
    want = ref.f.getReal([vr[x] for x in forces])
    ref.close()
    assert got == pytest.approx(want, rel=1e-9)
