"""The Dask parameter-study driver (tools/study.py): a 2 x 2 x 2 grid (speed x load x mesh
phase angle) on a LocalCluster of two worker processes equals the serial loop in this process
bit for bit (the same FMU binary and the same call sequence on every point, fmi2Reset between
points); instances are reused; the table, Parquet file and plot are written; bad parameter
names and values give errors that name them. The same driver on the FMU generated from
systems/reducer.toml (GEARBOX_SYSTEM_FMUS, conftest): its mesh and bearings by their names, its
mean mesh force the output torque over the wheel's base radius."""
import math
import pathlib
import sys
import tomllib
import zipfile

import pytest

from conftest import SYSTEM_FMUS

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "tools"))
import study  # noqa: E402

SHORT = dict(transient_s=0.02, cycles=5.0, step_s=1e-4, time_step_s=1e-5)
PROVENANCE = {"wall_s", "worker", "instance_run"}  # differ between runs by nature
STATIC_N_AT_100_N_M = (457.20, 1418.90)  # static mesh forces at 100 N m (README validation)


@pytest.fixture(scope="module")
def grid(fmu_path):
    points, units = study.build_grid(fmu_path, [500.0, 1000.0], [50.0, 100.0], [90.0, 180.0])
    return points, study._setup(units, **SHORT)


@pytest.fixture(scope="module")
def serial(fmu_path, grid):
    points, setup = grid
    return study.run_serial(fmu_path, points, setup, progress=False)


def science(rows):
    return [{k: v for k, v in r.items() if k not in PROVENANCE} for r in rows]


def test_grid_is_the_product_in_order(grid):
    points, setup = grid
    assert len(points) == 8
    assert [(p["input_speed_rpm"], p["load_torque_n_m"], p["params"]["mesh.phaseAngle"]) for p in points][:3] == [
        (500.0, 50.0, 90.0), (500.0, 50.0, 180.0), (500.0, 100.0, 90.0)]
    assert setup["units"] == {"mesh.phaseAngle": "deg"}


def test_serial_rows_are_physical(serial):
    assert len(serial) == 8
    for r in serial:
        # The window is whole stage-2 mesh cycles: 5 / f_m2, f_m2 = n/60 * 36/90 * 29.
        f2 = r["input_speed_rpm"] / 60 * 36 / 90 * 29
        assert r["stage2_mesh_frequency_hz"] == pytest.approx(f2)
        assert r["window_s"] == pytest.approx(5 / f2, abs=1e-4)
        for i, s in enumerate(("stage1", "stage2")):
            static = STATIC_N_AT_100_N_M[i] * r["load_torque_n_m"] / 100.0
            assert r[f"{s}_mesh_force_mean_n"] == pytest.approx(static, rel=0.02), s
            assert r[f"{s}_mesh_force_min_n"] < r[f"{s}_mesh_force_mean_n"] < r[f"{s}_mesh_force_max_n"]
            assert r[f"{s}_mesh_force_rms_n"] >= abs(r[f"{s}_mesh_force_mean_n"])
            assert r[f"{s}_dynamic_load_factor"] > 1.05
        assert 1 <= r["bearing_radial_force_max_bearing"] <= 6
        assert r["bearing_radial_force_max_n"] > 0
        assert r["contact_loss"] == (min(r["stage1_mesh_force_min_n"], r["stage2_mesh_force_min_n"]) <= 0)
        assert r["time_step_s"] == 1e-5  # the explicit step, kept
    # One instance, reset between points.
    assert [r["instance_run"] for r in serial] == list(range(1, 9))
    # The phase angle changes the response (the grid axis reaches the FMU).
    assert serial[0]["stage1_mesh_force_max_n"] != serial[1]["stage1_mesh_force_max_n"]


def test_two_dask_workers_equal_the_serial_loop_bit_for_bit(fmu_path, grid, serial):
    points, setup = grid
    rows = study.run_dask(fmu_path, points, setup, workers=2, progress=False)
    assert science(rows) == science(serial)
    workers = {r["worker"] for r in rows}
    assert len(workers) == 2, workers
    # Each worker kept its instance: per worker the run counter goes 1, 2, ...
    for w in workers:
        runs = sorted(r["instance_run"] for r in rows if r["worker"] == w)
        assert runs == list(range(1, len(runs) + 1))
    assert max(r["instance_run"] for r in rows) > 1


def test_results_written_as_csv_parquet_and_plot(serial, tmp_path):
    import pandas as pd
    written = study.write_results(serial, tmp_path)
    assert [p.name for p in written] == ["study.csv", "study.parquet", "study_max_mesh_force.png"]
    csv = pd.read_csv(tmp_path / "study.csv")
    assert list(csv["stage2_mesh_force_max_n"]) == [r["stage2_mesh_force_max_n"] for r in serial]
    assert "mesh.phaseAngle [deg]" in csv.columns
    pq = pd.read_parquet(tmp_path / "study.parquet")
    assert pq.equals(pd.DataFrame(serial))
    assert (tmp_path / "study_max_mesh_force.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_bad_parameter_name_is_refused_with_its_name(fmu_path, capsys):
    with pytest.raises(study.StudyError, match=r"stage1\.mesh\.stifness: not a parameter of the FMU"):
        study.build_grid(fmu_path, [500.0], [100.0], grid={"stage1.mesh.stifness": ["3e8"]})
    with pytest.raises(study.StudyError, match=r"stage1\.mesh\.stiffness = 'abc': must be a Real"):
        study.build_grid(fmu_path, [500.0], [100.0], fixed={"stage1.mesh.stiffness": "abc"})
    with pytest.raises(study.StudyError, match=r"drive: cannot be set"):
        study.build_grid(fmu_path, [500.0], [100.0], fixed={"drive": 2})
    rc = study.main(["--fmu", fmu_path, "--serial", "--speeds", "500", "--grid", "no.such.parameter=1,2"])
    assert rc == 2
    assert "no.such.parameter: not a parameter of the FMU" in capsys.readouterr().err


def test_bad_parameter_value_names_the_fmus_rule(fmu_path):
    points, units = study.build_grid(fmu_path, [500.0], [100.0], fixed={"stage1.mesh.stiffness": "-1"})
    with pytest.raises(RuntimeError, match=r"stage1\.mesh\.stiffness.*-1 is below min = 0"):
        study.run_serial(fmu_path, points, study._setup(units, **SHORT), progress=False)


def test_default_time_step_is_the_automatic_step_of_each_point(fmu_path, capsys):
    # The library's rule: 5e-6 s, halved until mesh harmonic 4 of stage 1 (36 teeth: 2.4 Hz per
    # rpm) has 30 steps per period, i.e. 5e-6 s up to 2777 rpm.
    defaults = study.parameters(fmu_path)
    gears = study.train(fmu_path)
    at = lambda rpm, params={}: study.auto_time_step_s(rpm, params, defaults, gears)  # noqa: E731
    assert [at(n) for n in (0.0, 500.0, 2700.0, 2800.0, 5500.0, 5600.0, 10000.0)] == [
        5e-6, 5e-6, 5e-6, 2.5e-6, 2.5e-6, 1.25e-6, 1.25e-6]
    # the faster stage with the point's teeth: 60 pinion teeth move the limit to 1666 rpm
    assert at(1700.0, {"gear.pinion1.teeth": 60}) == 2.5e-6
    with pytest.raises(SystemExit):
        study.main(["--help"])
    assert "default 0: the automatic step" in " ".join(capsys.readouterr().out.split())
    # a point above 2777 rpm runs at 2.5e-6 s without --time-step
    points, units = study.build_grid(fmu_path, [3000.0], [100.0])
    setup = study._setup(units, transient_s=0.002, cycles=2.0, step_s=1e-4)
    assert setup["time_step_s"] == 0.0
    (row,) = study.run_serial(fmu_path, points, setup, progress=False)
    assert row["time_step_s"] == 2.5e-6
    assert row["stage1_mesh_force_mean_n"] > 0
    with pytest.raises(study.StudyError, match=r"--time-step = -1e-05: must be 0 \(automatic\) or > 0"):
        study._setup(units, 0.02, 5.0, 1e-4, -1e-5)


def test_the_study_runs_the_reducer_fmu(tmp_path):
    """The command line on the single-stage reducer's FMU (its own names: mesh "stage", bearings
    bearing.input_a ...; no phase angle axis): 500 and 1000 rpm at 50 N m, 0.05 s + 20 mesh cycles.
    The window is whole cycles of its one mesh (f_m = n / 60 * 23), the mean mesh force the load
    over the wheel's base radius (m z cos(alpha) / 2 from the archive's system file) to 1 %."""
    import pandas as pd
    fmu = next((p for p in SYSTEM_FMUS if pathlib.Path(p).stem == "SingleStageReducer"), None)
    if fmu is None:
        pytest.skip("GEARBOX_SYSTEM_FMUS holds no SingleStageReducer.fmu (tests/run_all.sh packs it)")
    meshes, bearings = study.items(fmu)
    assert meshes == ["stage"]
    assert bearings == [f"bearing.{b}" for b in ("input_a", "input_b", "output_a", "output_b")]
    with zipfile.ZipFile(fmu) as z:
        system = tomllib.loads(z.read("resources/system.toml").decode())
    wheel = next(g for g in system["gears"] if g["name"] == "wheel")
    rb = 0.5 * wheel["module_m"] * wheel["teeth"] * math.cos(math.radians(wheel.get("pressure_angle_deg", 20.0)))
    rc = study.main(["--fmu", fmu, "--serial", "--speeds", "500,1000", "--loads", "50", "--transient", "0.05",
                     "--cycles", "20", "--time-step", "1e-5", "--out", str(tmp_path)])
    assert rc == 0
    rows = pd.read_csv(tmp_path / "study.csv")
    assert len(rows) == 2 and "mesh.phaseAngle [deg]" not in rows.columns
    for _, r in rows.iterrows():
        f = r["input_speed_rpm"] / 60 * 23
        assert r["stage_mesh_frequency_hz"] == pytest.approx(f)
        assert r["window_s"] == pytest.approx(20 / f, abs=1e-4)
        assert r["stage_mesh_force_mean_n"] == pytest.approx(50.0 / rb, rel=0.01)
        assert r["stage_mesh_force_min_n"] < r["stage_mesh_force_mean_n"] < r["stage_mesh_force_max_n"]
        assert r["bearing_radial_force_max_name"] in bearings
    assert (tmp_path / "study_max_mesh_force.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
