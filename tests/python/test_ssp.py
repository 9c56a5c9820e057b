"""The drive + gearbox system as an SSP 1.0 package (build/ssp.py): schema-valid SSD and SSV,
the run-up scenario of examples/cosim/drivetrain.py (constant load), and FMPy's SSP runner
(fmpy.ssp.simulation.simulate_ssp) as it is giving the libcosim run-up.

FMPy 0.3.32's SSP runner sets start values through its own set_value, which knows Real,
Integer and Boolean only (a String stops it with "Unsupported type: String") and takes every
Boolean literal as true; OMSimulator's reader applies Real, Integer and Boolean values only
(ssp_hosts.py). The set therefore holds only those, with the gearbox's drive mode as its Integer
parameter `drive` = 2 (torque), and every Boolean true: a test checks it, so that both hosts
run the file as it is."""
import pathlib
import sys
import zipfile

import numpy as np
import pytest
from lxml import etree

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "examples" / "cosim"))
sys.path.insert(0, str(ROOT / "build"))
import drivetrain as dt  # noqa: E402
import ssp as ssp_writer  # noqa: E402
from ssp_hosts import readable_by_both, ssv_parameters  # noqa: E402

STOP = 0.75  # s simulated, as in test_cosim.py
STEP = 1e-3  # s


@pytest.fixture(scope="module")
def ssp_path(fmu_path, drive_fmu_path, tmp_path_factory):
    return str(ssp_writer.write_ssp(fmu_path, drive_fmu_path, tmp_path_factory.mktemp("ssp") / "Drivetrain.ssp"))


def _schema(name):
    import fmpy.ssp
    return etree.XMLSchema(file=str(pathlib.Path(fmpy.ssp.__file__).parent / "schema" / name))


def test_ssd_and_ssv_validate_against_the_ssp_1_0_schemas(ssp_path):
    with zipfile.ZipFile(ssp_path) as z:
        assert sorted(z.namelist()) == ["SystemStructure.ssd", "resources/DcMotorDrive.fmu",
                                        "resources/RunUp.ssv", "resources/TwoStageGearbox.fmu"]
        ssd = etree.fromstring(z.read("SystemStructure.ssd"))
        ssv = etree.fromstring(z.read("resources/RunUp.ssv"))
    for doc, xsd in ((ssd, "SystemStructureDescription.xsd"), (ssv, "SystemStructureParameterValues.xsd")):
        schema = _schema(xsd)
        assert schema.validate(doc), [str(e) for e in schema.error_log]
    # a broken document is refused by the same schema (the check can fail)
    bad = etree.fromstring(etree.tostring(ssd).replace(b'kind="input"', b'kind="sideways"', 1))
    assert not _schema("SystemStructureDescription.xsd").validate(bad)


def test_connectors_name_real_variables_with_their_units(ssp_path, fmu_path, drive_fmu_path):
    from fmpy import read_model_description
    from fmpy.ssp.ssd import read_ssd
    ssd = read_ssd(ssp_path)  # validates too
    mds = {"gearbox": read_model_description(fmu_path), "drive": read_model_description(drive_fmu_path)}
    comps = {c.name: c for c in ssd.system.elements}
    assert sorted(comps) == ["drive", "gearbox"]
    for name, md in mds.items():
        variables = {v.name: v for v in md.modelVariables}
        table = dict(((n, (k, u)) for n, k, _, u in
                      (ssp_writer.GEARBOX_CONNECTORS if name == "gearbox" else ssp_writer.DRIVE_CONNECTORS)))
        for c in comps[name].connectors:
            v = variables[c.name]
            assert v.causality == c.kind, c.name
            assert v.declaredType is None and v.unit == table[c.name][1], c.name
    pairs = {(c.startElement, c.startConnector, c.endElement, c.endConnector) for c in ssd.system.connections}
    assert pairs == {("drive", "shaft.torque", "gearbox", "input.torque"),
                     ("gearbox", "shaft.input.speed", "drive", "shaft.speed")}
    # every bound parameter names a variable of its component
    ps = ssd.system.parameterBindings[0].parameterValues[0]
    for p in ps.parameters:
        comp, var = p.name.split(".", 1)
        assert var in {v.name for v in mds[comp].modelVariables}, p.name


def test_the_parameter_set_holds_only_values_both_readers_apply(ssp_path):
    parameters = ssv_parameters(ssp_path)
    assert parameters["gearbox.drive"] == ("Integer", str(dt.TORQUE_DRIVE))
    assert readable_by_both(parameters) == []
    # the check finds what a reader would drop or misread
    bad = readable_by_both({"gearbox.boundary.torsion": ("String", "inertias"),
                            "gearbox.energy.accounting": ("Boolean", "false"),
                            "gearbox.drive": ("Enumeration", "torque"), "gearbox.input.speed": ("Real", "0.0")})
    assert [b[0] for b in bad] == ["gearbox.boundary.torsion", "gearbox.energy.accounting", "gearbox.drive"], bad


def test_parameter_values_are_the_run_up_scenario():
    values = {n: v for n, _, v, _ in ssp_writer.PARAMETERS}
    for k, x in dt.gearbox_start(5e-3).items():
        assert values["gearbox." + k] == x, k
    assert values["gearbox.output.loadTorque"] == dt.load_torque("constant", 0.0)
    assert values["drive.speed.setpoint"] == pytest.approx(dt.TARGET, rel=1e-15)


def test_fmpy_ssp_run_up_equals_the_libcosim_run_up(ssp_path, fmu_path, drive_fmu_path):
    from fmpy.ssp import simulation
    from fmpy.ssp.ssd import read_ssd
    ps = read_ssd(ssp_path).system.parameterBindings[0].parameterValues[0]
    # FMPy 0.3.32 as it is
    r = simulation.simulate_ssp(ssp_path, stop_time=STOP, step_size=STEP, parameter_set=ps)
    ref = dt.run_libcosim(fmu_path, drive_fmu_path, law="constant", step=STEP, stop=STOP)
    # FMPy labels each row with the step's start time, libcosim with its end time
    n = len(ref["time"])
    assert len(r) >= n, (len(r), n)
    r = r[:n]
    assert np.allclose(r["time"] + STEP, ref["time"], rtol=0, atol=1e-9)
    worst = {}
    for k in ("gearbox.shaft.input.speed", "gearbox.stage1.meshForce", "gearbox.stage2.meshForce",
              "gearbox.stage2.meshForceStepMax", "gearbox.energy.damping", "drive.shaft.torque"):
        ref_k = ref[("dr." if k.startswith("drive.") else "gb.") + k.split(".", 1)[1]]
        worst[k] = np.max(np.abs(r[k] - ref_k)) / np.max(np.abs(ref_k))
    sp = r["gearbox.shaft.input.speed"]
    print(f"SSP run in FMPy, {n} steps of {STEP} s: input speed at {ref['time'][-1]:.3f} s "
          f"{sp[-1] * 30 / np.pi:.2f} rpm, stage-1/2 mesh force mean over t > 0.4 s "
          f"{np.mean(r['gearbox.stage1.meshForceStepMean'][ref['time'] > 0.4]):.2f} / "
          f"{np.mean(r['gearbox.stage2.meshForceStepMean'][ref['time'] > 0.4]):.2f} N; "
          "max |FMPy SSP - libcosim| / max |libcosim|: "
          + ", ".join(f"{k} {v:.2e}" for k, v in worst.items()))
    # the co-simulation tolerance between hosts (test_cosim.py): 1e-9 of the largest value
    for k, v in worst.items():
        assert v <= 1e-9, (k, v)
    assert abs(sp[-1] - dt.TARGET) < 0.03 * dt.TARGET
