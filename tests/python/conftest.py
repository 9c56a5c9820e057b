"""Fixtures: the packaged FMUs (GEARBOX_FMU, else <target>/fmu/TwoStageGearbox.fmu; DRIVE_FMU, else
<target>/fmu/DcMotorDrive.fmu) and the CLI
(GEARBOX_CLI, else the release one build/fmu.sh builds,
<target>/x86_64-unknown-linux-gnu/release/gearbox). tests/run_all.sh sets both. GEARBOX_FMU may be
the FMU of any system file (gearbox fmu --config FILE): the CLI runs that archive's
resources/system.toml (system_config).

GEARBOX_SYSTEM_FMUS (FMI 2.0) and GEARBOX_SYSTEM_FMUS3 (FMI 3.0, the same systems in the same
order) list more generated FMUs, separated by the path separator (tests/run_all.sh packs those of
systems/reducer.toml and systems/three_stage.toml); the tests that hold for any system run on each
of them too (gearbox_fmus). The fixtures derived from fmu_path are per test module, so that a
module may run them for each FMU."""
import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
TARGET = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))


def _paths(var):
    return [p for p in os.environ.get(var, "").split(os.pathsep) if p]


SYSTEM_FMUS = _paths("GEARBOX_SYSTEM_FMUS")
SYSTEM_FMUS3 = _paths("GEARBOX_SYSTEM_FMUS3")


def paper_fmu():
    return pathlib.Path(os.environ.get("GEARBOX_FMU", TARGET / "fmu" / "TwoStageGearbox.fmu"))


def gearbox_fmus():
    """The FMI 2.0 gearbox FMUs to run the system-independent tests on: the paper's, then the
    generated ones (pytest ids: their file names)."""
    return [str(paper_fmu())] + SYSTEM_FMUS


def fmu_id(path):
    return pathlib.Path(path).stem


def meshes(md):
    """The names of the FMU's meshes, in table order (the prefixes of its MESH.meshForce)."""
    return [v.name[: -len(".meshForce")] for v in md.modelVariables if v.name.endswith(".meshForce")]


def is_paper(md):
    return md.coSimulation.modelIdentifier == "TwoStageGearbox"


@pytest.fixture(scope="session")
def fmu_path():
    p = paper_fmu()
    assert p.exists(), f"{p} missing: build it with bash build/fmu.sh"
    return str(p)


@pytest.fixture(scope="session")
def cli_path():
    p = pathlib.Path(os.environ.get("GEARBOX_CLI", TARGET / "x86_64-unknown-linux-gnu" / "release" / "gearbox"))
    assert p.exists(), f"{p} missing: build it with bash build/fmu.sh"
    return str(p)


@pytest.fixture(scope="module")
def md(fmu_path):
    from fmpy import read_model_description
    return read_model_description(fmu_path)


@pytest.fixture(scope="module")
def unzipdir(fmu_path, tmp_path_factory):
    from fmpy import extract
    return extract(fmu_path, unzipdir=str(tmp_path_factory.mktemp("fmu")))


@pytest.fixture(scope="module")
def system_config(unzipdir):
    """The CLI options that run the FMU's system: --config of its resources/system.toml (none for
    an archive without one, the paper's gearbox), with the input end held as the FMU's speed
    drive holds it (a file that writes boundary.torsion keeps its value in the CLI)."""
    p = pathlib.Path(unzipdir) / "resources" / "system.toml"
    return ["--config", str(p), "--set", "boundary.torsion=input_held"] if p.exists() else []


@pytest.fixture(scope="module")
def vr(md):
    return {v.name: v.valueReference for v in md.modelVariables}


@pytest.fixture(scope="session")
def drive_fmu_path():
    p = pathlib.Path(os.environ.get("DRIVE_FMU", TARGET / "fmu" / "DcMotorDrive.fmu"))
    assert p.exists(), f"{p} missing: build it with bash build/fmu.sh"
    return str(p)
