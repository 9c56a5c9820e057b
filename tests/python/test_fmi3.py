"""Both FMUs as FMI 3.0 Co-Simulation archives beside the FMI 2.0 ones (the same shared library,
which exports the functions of both standards):

- the FMI 3 model descriptions are valid against the FMI 3.0 schema kept in the repository
  (fmi-cs/schema/fmi3, v3.0.2), and `fmpy validate` finds nothing in any of the four archives;
- the same table: names, value references, causalities, variabilities, units and start values
  of the FMI 3 description are those of the FMI 2 one (Real -> Float64, Integer -> Int32), plus
  the independent variable `time`;
- FMPy simulates the operating point (the default experiment) through both standards, and the
  results are the same bits;
- the three above for the generated gearbox FMUs too (GEARBOX_SYSTEM_FMUS, GEARBOX_SYSTEM_FMUS3);
- the run-up co-simulation (drive -> gearbox, torque drive, 500 rpm against 100 N m, Jacobi
  steps of 1 ms, host loop below, the same for both standards) gives the same bits through
  FMI 2 (FMPy's FMU2Slave) and FMI 3 (FMU3Slave) for every recorded variable.
"""
import os
import pathlib
import shutil
import sys
import zipfile

import numpy as np
import pytest
from lxml import etree

ROOT = pathlib.Path(__file__).resolve().parents[2]
TARGET = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
sys.path.insert(0, str(ROOT / "examples" / "cosim"))
import drivetrain as dt  # noqa: E402
from conftest import SYSTEM_FMUS, SYSTEM_FMUS3  # noqa: E402

SCHEMA = ROOT / "fmi-cs" / "schema" / "fmi3" / "fmi3ModelDescription.xsd"


def _fmu3(var, name):
    p = pathlib.Path(os.environ.get(var, TARGET / "fmu" / "fmi3" / name))
    assert p.exists(), f"{p} missing: build it with bash build/fmu.sh"
    return str(p)


@pytest.fixture(scope="session")
def fmu3_path():
    return _fmu3("GEARBOX_FMU3", "TwoStageGearbox.fmu")


@pytest.fixture(scope="session")
def drive_fmu3_path():
    return _fmu3("DRIVE_FMU3", "DcMotorDrive.fmu")


@pytest.fixture(scope="session")
def pairs(fmu_path, fmu3_path, drive_fmu_path, drive_fmu3_path):
    """The (FMI 2.0, FMI 3.0) archives: the paper's gearbox, the drive, and the generated
    gearbox FMUs of GEARBOX_SYSTEM_FMUS / GEARBOX_SYSTEM_FMUS3 (conftest)."""
    assert len(SYSTEM_FMUS) == len(SYSTEM_FMUS3), "one FMI 3.0 archive per generated FMI 2.0 one"
    return [(fmu_path, fmu3_path), (drive_fmu_path, drive_fmu3_path)] + list(zip(SYSTEM_FMUS, SYSTEM_FMUS3))


def test_fmi3_descriptions_are_schema_valid_and_fmpy_validates_all_four(pairs):
    from fmpy.validation import validate_fmu
    schema = etree.XMLSchema(file=str(SCHEMA))
    for fmi2, fmi3 in pairs:
        with zipfile.ZipFile(fmi3) as z:
            names = sorted(z.namelist())
            doc = etree.fromstring(z.read("modelDescription.xml"))
        assert any(n.startswith("binaries/x86_64-linux/") for n in names), names
        assert schema.validate(doc), schema.error_log
        assert doc.get("fmiVersion") == "3.0"
        for f in (fmi2, fmi3):
            assert validate_fmu(f) == [], f
    # the schema is not a rubber stamp: a variable without value reference is refused
    bad = etree.fromstring(zipfile.ZipFile(pairs[1][1]).read("modelDescription.xml"))
    del bad.find("ModelVariables/Float64").attrib["valueReference"]
    assert not schema.validate(bad)


def test_the_fmi3_table_is_the_fmi2_table(pairs):
    from fmpy import read_model_description
    types = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean", "String": "String"}
    for fmi2, fmi3 in pairs:
        m2, m3 = read_model_description(fmi2), read_model_description(fmi3)
        assert m3.fmiVersion == "3.0" and m2.fmiVersion == "2.0"
        assert m3.guid == m2.guid, "one instantiation token = the GUID"
        v3 = [v for v in m3.modelVariables if v.causality != "independent"]
        assert [v.name for v in m3.modelVariables if v.causality == "independent"] == ["time"]
        assert len(v3) == len(m2.modelVariables)
        for a, b in zip(m2.modelVariables, v3):
            assert (a.name, a.valueReference, a.causality, a.variability, a.unit, a.start) == \
                   (b.name, b.valueReference, b.causality, b.variability, b.unit, b.start), a.name
            assert types[a.type] == b.type, a.name


def _bits(result):
    return {n: np.ascontiguousarray(result[n]).tobytes() for n in result.dtype.names}


def test_fmpy_simulates_the_operating_point_with_the_same_bits_through_both_standards(pairs):
    from fmpy import simulate_fmu
    for fmi2, fmi3 in pairs:
        r2 = simulate_fmu(fmi2, output_interval=1e-3)
        r3 = simulate_fmu(fmi3, output_interval=1e-3)
        assert r2.dtype.names == r3.dtype.names
        assert len(r2) == len(r3) > 100
        b2, b3 = _bits(r2), _bits(r3)
        assert [n for n in b2 if b2[n] != b3[n]] == [], fmi2
        assert all(np.all(np.isfinite(r2[n])) for n in r2.dtype.names if r2[n].dtype.kind == "f")


class _Slave:
    """One FMU through FMPy's slave of its standard, with the calls the run-up needs."""

    def __init__(self, path, name, tmp):
        from fmpy import extract, read_model_description
        self.md = read_model_description(path)
        self.fmi3 = self.md.fmiVersion.startswith("3")
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.type = {v.name: v.type for v in self.md.modelVariables}
        unzip = extract(path, unzipdir=str(tmp / name))
        if self.fmi3:
            from fmpy.fmi3 import FMU3Slave as Slave
        else:
            from fmpy.fmi2 import FMU2Slave as Slave
        self.s = Slave(guid=self.md.guid, unzipDirectory=unzip,
                       modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        self.s.instantiate()

    def init(self, start_values):
        s = self.s
        if not self.fmi3:
            s.setupExperiment(startTime=0.0)
        for k, x in start_values.items():
            self.set(k, x)
        s.enterInitializationMode(startTime=0.0) if self.fmi3 else s.enterInitializationMode()
        s.exitInitializationMode()

    def set(self, name, x):
        s, vr, ty = self.s, [self.vr[name]], self.type[name]
        if ty == "Boolean":
            s.setBoolean(vr, [bool(x)])
        elif ty == "String":
            s.setString(vr, [str(x)])
        elif ty in ("Integer", "Int32"):
            (s.setInt32 if self.fmi3 else s.setInteger)(vr, [int(x)])
        elif self.fmi3:
            s.setFloat64(vr, [float(x)])
        else:
            s.setReal(vr, [float(x)])

    def reals(self, names):
        vr = [self.vr[n] for n in names]
        return self.s.getFloat64(vr) if self.fmi3 else self.s.getReal(vr)

    def ints(self, names):
        vr = [self.vr[n] for n in names]
        return self.s.getInt32(vr) if self.fmi3 else self.s.getInteger(vr)

    def step(self, t, h):
        if self.fmi3:
            event, terminate, early, last = self.s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            assert (event, terminate, early, last) == (False, False, False, t + h)
        else:
            self.s.doStep(currentCommunicationPoint=t, communicationStepSize=h)

    def close(self):
        self.s.terminate()
        self.s.freeInstance()


def _run_up(gearbox, drive, tmp, stop=0.3, h=1e-3):
    """The run-up as libcosim's fixed-step algorithm runs it (examples/cosim/drivetrain.py):
    both FMUs step from t to t + h with the inputs of t, then the connections are transferred;
    the constant load and the set-point are written before each step."""
    gb, dr = _Slave(gearbox, "gearbox", tmp), _Slave(drive, "drive", tmp)
    gb.init({**dt.gearbox_start(5e-3), "output.loadTorque": dt.load_torque("constant", 0.0)})
    dr.init({"speed.setpoint": dt.constant_setpoint(0.0)})
    rows = []
    for k in range(round(stop / h)):
        torque = dr.reals(["shaft.torque"])[0]
        speed = gb.reals(["shaft.input.speed"])[0]
        gb.set("input.torque", torque)
        dr.set("shaft.speed", speed)
        gb.set("output.loadTorque", dt.load_torque("constant", 0.0))
        dr.set("speed.setpoint", dt.constant_setpoint(k * h))
        gb.step(k * h, h)
        dr.step(k * h, h)
        rows.append(list(gb.reals(dt.GEARBOX_OUT)) + list(gb.ints(dt.GEARBOX_INT)) + list(dr.reals(dt.DRIVE_OUT)))
    gb.close()
    dr.close()
    return np.array(rows, dtype=float)


def test_the_run_up_cosimulation_is_the_same_bits_through_both_standards(
        fmu_path, fmu3_path, drive_fmu_path, drive_fmu3_path, tmp_path):
    r2 = _run_up(fmu_path, drive_fmu_path, tmp_path / "fmi2")
    r3 = _run_up(fmu3_path, drive_fmu3_path, tmp_path / "fmi3")
    assert r2.shape == r3.shape == (300, len(dt.GEARBOX_OUT) + len(dt.GEARBOX_INT) + len(dt.DRIVE_OUT))
    assert r2.tobytes() == r3.tobytes()
    speed = r2[:, dt.GEARBOX_OUT.index("shaft.input.speed")]
    assert np.all(np.isfinite(r2)) and speed[-1] > 0.5 * dt.TARGET, "the drive runs the gearbox up"
    shutil.rmtree(tmp_path, ignore_errors=True)
