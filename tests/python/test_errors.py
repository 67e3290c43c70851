"""Bad input raises sinew.Error naming what was expected; the interpreter survives."""
import numpy as np
import pytest

import sinew


def test_error_is_an_exception():
    assert issubclass(sinew.Error, Exception)


@pytest.mark.parametrize("q, words", [
    (np.zeros((4, 3)), ["q", "expected shape (frames, 2)", "(4, 3)"]),
    (np.zeros((2, 2, 2)), ["expected shape (frames, 2)", "(2, 2, 2)"]),
    (np.zeros(3), ["expected shape", "(3,)"]),
    (np.zeros((4, 2), dtype=np.float32), ["float64", "float32"]),
    (np.zeros((4, 2), dtype=np.int64), ["float64", "int64"]),
    ("r_elbow_flex", ["float64", "str"]),
    (None, ["float64", "NoneType"]),
    ([[0.0, "x"]], ["float64"]),
    ({"r_elbow_flx": np.zeros(3)}, ["unknown coordinate 'r_elbow_flx'", "'r_elbow_flex'"]),
    ({"r_elbow_flex": np.zeros(3), "r_shoulder_elev": np.zeros(4)}, ["frames like the other columns"]),
    ({"r_elbow_flex": np.zeros((3, 1))}, ["1-D array"]),
])
def test_bad_q(arm26, q, words):
    with pytest.raises(sinew.Error) as e:
        arm26.moment_arms(q)
    for w in words:
        assert w in str(e.value), str(e.value)


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_non_finite_q_names_frame_and_coordinate(arm26, bad):
    q = np.zeros((5, 2))
    q[3, 1] = bad
    with pytest.raises(sinew.Error) as e:
        arm26.muscle_lengths(q)
    msg = str(e.value)
    assert "frame 3" in msg and "'r_elbow_flex'" in msg and "expected finite" in msg


def test_list_input_is_converted(arm26):
    np.testing.assert_array_equal(arm26.muscle_lengths([[0.1, 0.2]]), arm26.muscle_lengths(np.array([[0.1, 0.2]])))


def test_strided_and_fortran_arrays(arm26):
    q = np.asfortranarray(np.linspace(0, 1, 10).reshape(5, 2))
    wide = np.zeros((5, 4))
    wide[:, ::2] = q
    np.testing.assert_array_equal(arm26.muscle_lengths(q), arm26.muscle_lengths(np.ascontiguousarray(q)))
    np.testing.assert_array_equal(arm26.muscle_lengths(wide[:, ::2]), arm26.muscle_lengths(q))


def test_mismatched_frames(arm26):
    with pytest.raises(sinew.Error, match="qdot: expected 4 frame"):
        arm26.inverse_dynamics(np.zeros((4, 2)), np.zeros((3, 2)), np.zeros((4, 2)))
    with pytest.raises(sinew.Error, match="qddot"):
        arm26.inverse_dynamics(np.zeros((4, 2)), np.zeros((4, 2)), np.full((4, 2), np.nan))


def test_missing_model_file(tmp_path):
    p = tmp_path / "nope.osim"
    with pytest.raises(sinew.Error) as e:
        sinew.Model(p)
    assert "nope.osim" in str(e.value)


def test_malformed_model_names_element(tmp_path):
    p = tmp_path / "bad.osim"
    p.write_text("<OpenSimDocument Version='40000'><Model name='m'><BodySet><objects>"
                 "<Body name='b'><mass>not-a-number</mass></Body></objects></BodySet></Model></OpenSimDocument>")
    with pytest.raises(sinew.Error) as e:
        sinew.Model(str(p))
    assert "bad.osim" in str(e.value)


def test_model_path_type():
    with pytest.raises(sinew.Error, match="expected a file path"):
        sinew.Model(42)


def test_id_bad_options(arm26, arm26_motion, data):
    with pytest.raises(sinew.Error, match="criterion: expected one of"):
        sinew.id(arm26, arm26_motion, criterion="fast")
    with pytest.raises(sinew.Error, match="exponent"):
        sinew.id(arm26, arm26_motion, exponent=0.5)
    with pytest.raises(sinew.Error, match="lowpass"):
        sinew.id(arm26, arm26_motion, lowpass=-3)
    with pytest.raises(sinew.Error, match="outside the motion"):
        sinew.id(arm26, arm26_motion, start=5.0, end=6.0)
    with pytest.raises(sinew.Error, match="missing.mot"):
        sinew.id(arm26, str(data / "missing.mot"))
    with pytest.raises(sinew.Error, match="reactions_in"):
        sinew.id(arm26, arm26_motion, reactions_in="moon")


def test_id_unknown_joint(arm26, arm26_motion):
    with pytest.raises(sinew.Error) as e:
        sinew.id(arm26, arm26_motion, joints="r_knee")
    assert "r_knee" in str(e.value)


def test_interpreter_survives(arm26):
    for _ in range(3):
        with pytest.raises(sinew.Error):
            arm26.moment_arms(np.full((2, 2), np.nan))
    assert arm26.moment_arms(np.zeros((1, 2))).shape == (1, 2, 6)
