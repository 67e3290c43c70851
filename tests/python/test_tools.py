"""sinew.wrap, sinew.simulate, sinew.batch: the CLI's results through the library."""
import filecmp
import json
import os
import subprocess

import numpy as np
import pytest

import sinew


def test_wrap_straight_line():
    r = sinew.wrap({"origin": [0, 0, 0], "insertion": [3, 4, 0], "obstacles": []})
    assert r["length"] == pytest.approx(5.0, abs=1e-14)
    assert r["obstacles"] == []


def test_wrap_cylinder_contact():
    """A path over a cylinder is longer than the straight line and touches it."""
    scene = {"origin": [-1, 0.05, 0], "insertion": [1, 0.05, 0],
             "obstacles": [{"shape": "cylinder", "radius": 0.2, "position": [0, 0, 0], "hint": [0, 1, 0]}]}
    r = sinew.wrap(scene)
    assert r["obstacles"][0]["in_contact"] is True
    assert r["length"] > 2.0 + 1e-3
    P = np.array(r["obstacles"][0]["P"])
    assert np.hypot(P[0], P[1]) == pytest.approx(0.2, abs=1e-9)  # contact point on the surface


def test_wrap_same_as_cli(cli, data):
    scene = str(data.parent / "fuzz" / "corpus" / "wrap_scene" / "two_analytic.json")
    out = subprocess.run([cli, "wrap", scene, "--json"], check=True, capture_output=True, text=True).stdout
    expected = json.loads(out)
    assert sinew.wrap(scene) == expected
    with open(scene) as f:
        assert sinew.wrap(json.load(f)) == expected


def test_wrap_bad_scene_names_field():
    with pytest.raises(sinew.Error) as e:
        sinew.wrap({"origin": [0, 0, 0], "insertion": [1, 0, 0], "obstacles": [{"shape": "cylinder"}]})
    assert "obstacles[0]" in str(e.value) and "radius" in str(e.value)
    with pytest.raises(sinew.Error, match="expected a JSON-serialisable dict"):
        sinew.wrap({"origin": object()})


def test_simulate_scene_same_files_as_cli(cli, data, tmp_path):
    scene = str(data / "scenes" / "pendulum_cylinder.json")
    subprocess.run([cli, "simulate", scene, "--end", "0.1", "--out", str(tmp_path / "cli")], check=True,
                   stdout=subprocess.DEVNULL)
    r = sinew.simulate(scene, out=tmp_path / "py", end=0.1)
    assert r["output_frames"] == 11 and r["wrap"]["failures"] == 0 and not r["interrupted"]
    for n in ["states.sto", "cables.sto", "paths.json"]:
        assert filecmp.cmp(tmp_path / "cli" / n, tmp_path / "py" / n, shallow=False), n
    with open(scene) as f:
        r2 = sinew.simulate(json.load(f), out=str(tmp_path / "py2"), end=0.1)
    assert filecmp.cmp(tmp_path / "py" / "states.sto", tmp_path / "py2" / "states.sto", shallow=False)
    assert r2["output_frames"] == 11


def test_simulate_argument_errors(arm26_path):
    with pytest.raises(sinew.Error, match="needs controls"):
        sinew.simulate(model=arm26_path)
    with pytest.raises(sinew.Error, match="out=directory"):
        sinew.simulate({"bodies": []})
    with pytest.raises(sinew.Error, match="integrator"):
        sinew.simulate(str(sinew.data_path("scenes/pendulum_cylinder.json")), out="/tmp/unused", integrator="euler")


def test_batch_in_process(arm26_path, data, tmp_path):
    mot = str(data / "arm26" / "batch" / "shm10_el010_090_f050.mot")
    r = sinew.batch(model=arm26_path, motions=[mot], out=tmp_path / "b", jobs=1, in_process=True, report=False)
    assert r["failed"] == 0 and len(r["trials"]) == 1
    t = r["trials"][0]
    assert t["status"] == "ok" and t["frames"] > 10
    assert os.path.exists(os.path.join(t["out"], "summary.json"))
    assert os.path.exists(tmp_path / "b" / "summary.csv")
    again = sinew.batch(model=arm26_path, motions=[mot], out=str(tmp_path / "b"), jobs=1, in_process=True,
                        report=False)
    assert again["trials"][0]["status"] == "skipped"
    # Worker processes (forked from this interpreter; they never return into Python).
    mots = [mot, str(data / "arm26" / "batch" / "shm10_el010_090_f075.mot")]
    forked = sinew.batch(model=arm26_path, motions=mots, out=str(tmp_path / "w"), jobs=2, report=False)
    assert [t["status"] for t in forked["trials"]] == ["ok", "ok"]
    with open(os.path.join(t["out"], "inverse_dynamics.sto"), "rb") as a, \
            open(os.path.join(forked["trials"][0]["out"], "inverse_dynamics.sto"), "rb") as b:
        assert a.read() == b.read()  # same trial, in-process or in a worker: same bytes
    with pytest.raises(sinew.Error, match="either manifest"):
        sinew.batch(out=str(tmp_path / "c"))


def test_read_table(arm26_motion):
    t = sinew.read_table(arm26_motion)
    assert t.columns[:2] == ["r_shoulder_elev", "r_elbow_flex"] and len(t) == 121 and t.in_degrees is None
    assert t.data.shape == (121, len(t.columns))
    with pytest.raises(sinew.Error, match="nope.sto"):
        sinew.read_table("nope.sto")


def test_run_tool_same_files_as_cli(cli, data, tmp_path):
    """OpenSim's ID test setup (model and motion beside it), through sinew.run_tool and `sinew run-tool`."""
    import shutil
    stage = tmp_path / "stage"
    stage.mkdir()
    shutil.copy(data / "arm26" / "arm26.osim", stage / "arm26.osim")
    shutil.copy(data / "arm26" / "arm26_InverseKinematics_tutorial.mot", stage / "arm26_InverseKinematics.mot")
    shutil.copy(data / "arm26" / "setups" / "core_ID_tests_arm26_Setup_InverseDynamics.xml", stage / "setup.xml")
    subprocess.run([cli, "run-tool", str(stage / "setup.xml"), "--out", str(tmp_path / "cli")], check=True,
                   stdout=subprocess.DEVNULL)
    r = sinew.run_tool(stage / "setup.xml", out=tmp_path / "py")
    assert r["files"] == ["arm26_InverseDynamics.sto"] and r["frames"] > 100 and r["notes"]
    for n in r["files"]:
        assert filecmp.cmp(tmp_path / "cli" / n, tmp_path / "py" / n, shallow=False), n
    with pytest.raises(sinew.Error, match="nope.xml"):
        sinew.run_tool(str(tmp_path / "nope.xml"))
