"""The drive + gearbox SSP (build/ssp.py) in a second host: OMSimulator, OpenModelica's SSP
host, reads the same file with its own reader (oms_importFile, as its command line does) and
runs the run-up as the file says, setting nothing itself; the result is compared with FMPy's SSP
runner (test_ssp.py) within 0.5 %: input shaft speed and the step-mean mesh forces of both
stages at the end of the run (0.75 s) and their means over the settled window t > 0.4 s.

What each host's reader applies from the parameter set: ssp_hosts.py.

OMSimulator is optional. Its PyPI package (3.0.x) is a source archive whose build step
downloads the native library from OpenModelica's build server, which the project's machines
cannot reach, so it is not in requirements.txt; these tests are skipped where `import
OMSimulator` fails. How to build it from its source and run them: docs/cosimulation.md."""
import pathlib
import sys

import numpy as np
import pytest

try:
    import OMSimulator  # noqa: F401
except (ImportError, OSError) as e:
    pytest.skip(f"OMSimulator is not importable ({e}): PyPI has no binary of it (its source package fetches "
                "the library from OpenModelica's server at install); build it from source as "
                "docs/cosimulation.md says", allow_module_level=True)

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "build"))
import ssp as ssp_writer  # noqa: E402
from ssp_hosts import run_fmpy, run_omsimulator, ssv_parameters  # noqa: E402

SETTLED = 0.4  # s: the steady-state window starts here (test_cosim.py)
TOLERANCE = 5e-3  # relative, between the hosts
SIGNALS = ["gearbox.shaft.input.speed", "gearbox.stage1.meshForceStepMean",
           "gearbox.stage2.meshForceStepMean", "gearbox.energy.damping", "gearbox.stage1.meshForce",
           "drive.shaft.torque"]


@pytest.fixture(scope="module")
def ssp_path(fmu_path, drive_fmu_path, tmp_path_factory):
    return str(ssp_writer.write_ssp(fmu_path, drive_fmu_path, tmp_path_factory.mktemp("ssp") / "Drivetrain.ssp"))


def test_omsimulator_reads_the_master_step_and_stop_time_from_the_file(ssp_path, tmp_path):
    r = run_omsimulator(ssp_path, ["gearbox.shaft.input.speed"], tmp_path, until=ssp_writer.STEP)
    assert r["systemType"] == 1, r["systemType"]  # weakly coupled: the fixed-step master
    assert r["stepSize"] == ssp_writer.STEP
    assert r["stopTime"] == ssp_writer.STOP


def test_omsimulator_applies_the_drive_mode_of_the_parameter_set(ssp_path, fmu_path, drive_fmu_path, tmp_path,
                                                                 monkeypatch):
    """OMSimulator's reader sets the gearbox's Integer `drive` = 2 (torque) from the file and the
    drive runs the train up; the same package without that value leaves the default speed drive
    (1), which holds the input at the set's 0 rad/s: the drive never turns."""
    until = 0.1  # s
    assert ssv_parameters(ssp_path)["gearbox.drive"] == ("Integer", str(ssp_writer.TORQUE_DRIVE))
    runs = run_omsimulator(ssp_path, ["gearbox.shaft.input.speed"], tmp_path / "a", until=until,
                           integers=["gearbox.drive"])
    monkeypatch.setattr(ssp_writer, "PARAMETERS", [p for p in ssp_writer.PARAMETERS if p[0] != "gearbox.drive"])
    without = ssp_writer.write_ssp(fmu_path, drive_fmu_path, tmp_path / "NoDrive.ssp")
    assert "gearbox.drive" not in ssv_parameters(without)
    held = run_omsimulator(without, ["gearbox.shaft.input.speed"], tmp_path / "b", until=until,
                           integers=["gearbox.drive"])
    w_run, w_held = runs["gearbox.shaft.input.speed"][-1], held["gearbox.shaft.input.speed"][-1]
    print(f"OMSimulator, input speed at {until} s: {w_run:.2f} rad/s with the file's gearbox.drive = "
          f"{runs['gearbox.drive']}, {w_held:.3g} rad/s without it (gearbox.drive = {held['gearbox.drive']})")
    assert runs["gearbox.drive"] == ssp_writer.TORQUE_DRIVE
    assert w_run > 0.5 * ssp_writer.SETPOINT, w_run
    assert held["gearbox.drive"] == 1 and abs(w_held) < 1e-6, (held["gearbox.drive"], w_held)


def test_omsimulator_run_up_equals_fmpy_within_half_a_percent(ssp_path, tmp_path):
    oms = run_omsimulator(ssp_path, SIGNALS, tmp_path)
    fmpy = run_fmpy(ssp_path, ssp_writer.STOP, ssp_writer.STEP)
    n = len(oms["time"])
    assert n == round(ssp_writer.STOP / ssp_writer.STEP)
    assert len(fmpy["time"]) >= n, (len(fmpy["time"]), n)
    fmpy = {k: v[:n] for k, v in fmpy.items()}
    assert np.allclose(fmpy["time"], oms["time"], rtol=0, atol=1e-9)
    settled = oms["time"] > SETTLED
    rows, worst = [], 0.0
    for k in SIGNALS[:3]:
        for what, a, b in (("at %.2f s" % oms["time"][-1], oms[k][-1], fmpy[k][-1]),
                           (f"mean over t > {SETTLED} s", np.mean(oms[k][settled]), np.mean(fmpy[k][settled]))):
            d = (a - b) / abs(b)
            rows.append(f"{k} {what}: OMSimulator {a:.4f}, FMPy {b:.4f}, difference {d:+.2e}")
            worst = max(worst, abs(d))
            assert abs(d) <= TOLERANCE, rows[-1]
    # the set's Boolean reached the gearbox: energy accounting (off by default) counted the damping
    damping = (oms["gearbox.energy.damping"][-1], fmpy["gearbox.energy.damping"][-1])
    rows.append(f"gearbox.energy.damping at 0.75 s: OMSimulator {damping[0]:.6f} J, FMPy {damping[1]:.6f} J")
    assert damping[1] > 0 and abs(damping[0] - damping[1]) <= TOLERANCE * damping[1], rows[-1]
    trace = {k: np.max(np.abs(oms[k] - fmpy[k])) / np.max(np.abs(fmpy[k])) for k in SIGNALS}
    print("SSP in OMSimulator vs FMPy, %d steps of %g s:\n  " % (n, oms["stepSize"]) + "\n  ".join(rows)
          + "\n  max |OMSimulator - FMPy| / max |FMPy| over the run: "
          + ", ".join(f"{k} {v:.2e}" for k, v in trace.items()))
    # the drive turned: the run-up reached the set-point's band
    assert abs(oms["gearbox.shaft.input.speed"][-1] - ssp_writer.SETPOINT) < 0.03 * ssp_writer.SETPOINT
