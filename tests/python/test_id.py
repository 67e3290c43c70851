"""sinew.id: the sinew id pipeline in memory, the same files as the CLI to the byte."""
import filecmp
import math
import os
import subprocess

import numpy as np
import pytest

import sinew


def same_dirs(a, b):
    names_a, names_b = sorted(os.listdir(a)), sorted(os.listdir(b))
    assert names_a == names_b
    for n in names_a:
        assert filecmp.cmp(os.path.join(a, n), os.path.join(b, n), shallow=False), n
    return names_a


@pytest.mark.parametrize("cli_args, py_kwargs", [
    ([], {}),
    (["--lowpass", "none", "--criterion", "nonphysiological", "--format", "csv", "--joints", "r_elbow",
      "--reactions-in", "child"],
     dict(lowpass=None, criterion="nonphysiological", joints="r_elbow", reactions_in="child", format="csv")),
    (["--reserves", "RESERVES", "--start", "0.2", "--end", "0.6", "--exponent", "3", "--passive", "on"],
     dict(reserves="RESERVES", start=0.2, end=0.6, exponent=3, passive=True)),
    (["--no-so", "--opensim-cylinders"], dict(static_optimization=False, opensim_cylinders=True)),
])
def test_files_identical_to_cli(cli, arm26_path, arm26_motion, data, tmp_path, monkeypatch, cli_args, py_kwargs):
    reserves = str(data / "arm26" / "arm26_Reserve_Actuators.xml")
    cli_args = [reserves if a == "RESERVES" else a for a in cli_args]
    py_kwargs = {k: (reserves if v == "RESERVES" else v) for k, v in py_kwargs.items()}
    fmt = py_kwargs.pop("format", "sto")
    (tmp_path / "cli").mkdir()
    (tmp_path / "py").mkdir()
    subprocess.run([cli, "id", "--model", arm26_path, "--motion", arm26_motion, "--out", "res"] + cli_args,
                   cwd=tmp_path / "cli", check=True, stdout=subprocess.DEVNULL)
    r = sinew.id(arm26_path, arm26_motion, **py_kwargs)
    monkeypatch.chdir(tmp_path / "py")
    written = r.write("res", format=fmt)
    names = same_dirs(tmp_path / "cli" / "res", tmp_path / "py" / "res")
    assert sorted(written) == names and "summary.json" in names
    assert len(names) >= 8


def test_tables(arm26, arm26_motion):
    r = sinew.id(arm26, arm26_motion)
    t = r.tables
    for key in ["inverse_dynamics", "StaticOptimization_activation", "StaticOptimization_force",
                "JointReaction_ReactionLoads", "MuscleAnalysis_Length", "MuscleAnalysis_MomentArm_r_elbow_flex",
                "MuscleAnalysis_MomentArm_r_shoulder_elev", "Wrapping_diagnostics"]:
        assert key in t, key
        assert t[key].data.shape == (len(t[key].time), len(t[key].columns))
        assert t[key].data.dtype == np.float64
    assert r.summary["frames"] == len(t["inverse_dynamics"].time) == 121
    assert t["inverse_dynamics"].columns == ["r_shoulder_elev_moment", "r_elbow_flex_moment"]
    assert t["StaticOptimization_activation"].columns == arm26.muscles
    assert r.summary["static_optimization"]["ran"] is True
    a = t["StaticOptimization_activation"]["BIClong"]
    assert np.all((a >= 0) & (a <= 1)) and a.max() > 0.01
    assert "timing_s" in r.summary
    with pytest.raises(KeyError, match="no column"):
        t["inverse_dynamics"]["nope"]


def test_so_matches_opensim_tutorial(arm26_tutorial_model, arm26_motion, data):
    """Activations vs OpenSim's stored tutorial SO (README target: worst RMS <= 0.025)."""
    arm26 = sinew.Model(arm26_tutorial_model)
    r = sinew.id(arm26, arm26_motion)
    ref = sinew.read_table(data / "arm26" / "reference-opensim-tutorial" / "StaticOptimization" /
                           "PhysiologicalResults" / "arm26_StaticOptimization_activation.sto")
    ours = r.tables["StaticOptimization_activation"]
    np.testing.assert_allclose(ours.time, ref.time, atol=1e-6)
    worst = max(math.sqrt(np.mean((ours[m] - ref[m]) ** 2)) for m in arm26.muscles)
    assert worst <= 0.025


def test_motion_in_memory_equals_file(arm26, arm26_motion):
    mot = sinew.read_table(arm26_motion)
    assert mot.in_degrees is None  # no inDegrees header: the .mot rule (degrees) applies to the file
    from_file = sinew.id(arm26, arm26_motion, static_optimization=False)
    assert from_file.summary["in_degrees"] is True
    from_table = sinew.id(arm26, mot, in_degrees=True, static_optimization=False)
    as_dict = {"time": mot.time, **{c: mot[c] for c in mot.columns}}
    from_dict = sinew.id(arm26, as_dict, in_degrees=True, static_optimization=False)
    for key, tab in from_file.tables.items():
        np.testing.assert_array_equal(tab.data, from_table.tables[key].data, err_msg=key)
        np.testing.assert_array_equal(tab.data, from_dict.tables[key].data, err_msg=key)
    # The same numbers read as radians lie far outside the elbow's range: rejected with the unit hint.
    with pytest.raises(sinew.Error, match="the unit flag is the likely cause"):
        sinew.id(arm26, as_dict, static_optimization=False)


def test_to_pandas(arm26, arm26_motion):
    pandas = pytest.importorskip("pandas")
    df = sinew.id(arm26, arm26_motion, static_optimization=False).tables["inverse_dynamics"].to_pandas()
    assert isinstance(df, pandas.DataFrame) and list(df.columns) == ["r_shoulder_elev_moment", "r_elbow_flex_moment"]


def test_states_file_notice(arm26, tmp_path):
    """A states file (/speed columns) with lowpass='auto' runs unfiltered, with a notice (as the CLI)."""
    t = np.linspace(0, 1, 21)
    text = ["states", "version=1", f"nRows={len(t)}", "nColumns=5", "inDegrees=no", "endheader",
            "time\t/jointset/r_shoulder/r_shoulder_elev/value\t/jointset/r_shoulder/r_shoulder_elev/speed"
            "\t/jointset/r_elbow/r_elbow_flex/value\t/jointset/r_elbow/r_elbow_flex/speed"]
    for ti in t:
        text.append(f"{ti}\t{0.1 * ti}\t0.1\t{0.5 + 0.3 * ti * ti}\t{0.6 * ti}")
    p = tmp_path / "states.sto"
    p.write_text("\n".join(text) + "\n")
    r = sinew.id(arm26, str(p), static_optimization=False)
    assert r.summary["lowpass_hz"] == "none"
    assert any("states file" in n for n in r.notices)
