"""sinew.Model: names, shapes, exact agreement with the id pipeline, and the
physics (finite-difference moment arms, speeds = -R^T qdot, symmetric mass matrix)."""
import threading

import numpy as np
import pytest

import sinew


def sweep(model, frames):
    """Smooth q inside the coordinate ranges (frames, n_coordinates)."""
    lo, hi = model.coordinate_ranges[:, 0], model.coordinate_ranges[:, 1]
    s = np.linspace(0.0, 1.0, frames)[:, None]
    j = np.arange(len(model.coordinates))[None, :]
    return lo + (hi - lo) * (0.5 + 0.4 * np.sin(2 * np.pi * s + j))


def test_names(arm26):
    assert arm26.coordinates == ["r_shoulder_elev", "r_elbow_flex"]
    assert arm26.muscles == ["TRIlong", "TRIlat", "TRImed", "BIClong", "BICshort", "BRA"]
    assert "r_humerus" in arm26.bodies and "r_ulna_radius_hand" in arm26.bodies
    assert arm26.rotational == [True, True]
    assert arm26.default_q.shape == (2,)
    assert "arm26" in repr(arm26)


def test_shapes(arm26):
    q = sweep(arm26, 7)
    assert arm26.muscle_lengths(q).shape == (7, 6)
    assert arm26.moment_arms(q).shape == (7, 2, 6)
    z = np.zeros_like(q)
    assert arm26.inverse_dynamics(q, z, z).shape == (7, 2)
    assert arm26.muscle_lengthening_speeds(q, z).shape == (7, 6)
    # One frame as a 1-D array: no frames axis.
    assert arm26.moment_arms(q[3]).shape == (2, 6)
    np.testing.assert_array_equal(arm26.muscle_lengths(q[0]), arm26.muscle_lengths(q[:1])[0])
    # Zero frames.
    assert arm26.muscle_lengths(np.zeros((0, 2))).shape == (0, 6)


def test_dict_input(arm26):
    q = sweep(arm26, 5)
    by_name = {"r_elbow_flex": q[:, 1], "r_shoulder_elev": q[:, 0]}
    np.testing.assert_array_equal(arm26.muscle_lengths(by_name), arm26.muscle_lengths(q))
    # A missing coordinate takes its default value.
    only_elbow = arm26.muscle_lengths({"r_elbow_flex": q[:, 1]})
    full = np.column_stack([np.full(5, arm26.default_q[0]), q[:, 1]])
    np.testing.assert_array_equal(only_elbow, arm26.muscle_lengths(full))


def test_moment_arms_are_minus_dL_dq(arm26):
    """R = -dL/dq (exact) against central differences of the path lengths."""
    q = sweep(arm26, 4)
    R = arm26.moment_arms(q)
    h = 1e-6
    for j in range(2):
        e = np.zeros(2)
        e[j] = h
        Lp, Lm = arm26.muscle_lengths(q + e), arm26.muscle_lengths(q - e)
        assert np.max(np.abs(Lp - Lm)) > 1e-9  # the perturbation changed the lengths
        fd = -(Lp - Lm) / (2 * h)
        np.testing.assert_allclose(R[:, j, :], fd, atol=1e-7)
    assert np.max(np.abs(R)) > 0.005  # arm26 moment arms are centimetres


def test_lengthening_speed_is_minus_Rt_qdot(arm26):
    q = sweep(arm26, 5)
    qdot = np.column_stack([np.linspace(-1, 1, 5), np.linspace(2, -0.5, 5)])
    Ld = arm26.muscle_lengthening_speeds(q, qdot)
    R = arm26.moment_arms(q)
    np.testing.assert_allclose(Ld, -np.einsum("kjm,kj->km", R, qdot), atol=1e-12)


def test_inverse_dynamics_mass_matrix(arm26):
    """tau(q, 0, a) - tau(q, 0, 0) = M(q) a with M symmetric positive definite."""
    q = sweep(arm26, 3)
    z = np.zeros_like(q)
    g = arm26.inverse_dynamics(q, z, z)
    assert np.max(np.abs(g)) > 0.1  # gravity holds the arm: N m
    for k in range(3):
        M = np.empty((2, 2))
        for j in range(2):
            a = np.zeros((1, 2))
            a[0, j] = 1.0
            M[:, j] = arm26.inverse_dynamics(q[k:k + 1], z[:1], a)[0] - g[k]
        np.testing.assert_allclose(M, M.T, atol=1e-12)
        assert np.all(np.linalg.eigvalsh(M) > 0)


def test_same_bits_as_id_pipeline(arm26, arm26_motion):
    """Model methods at the pipeline's q give its tables exactly (not approximately)."""
    k = sinew.kinematics(arm26, arm26_motion)
    r = sinew.id(arm26, arm26_motion, static_optimization=False)
    t = r.tables
    np.testing.assert_array_equal(k.time, t["inverse_dynamics"].time)
    np.testing.assert_array_equal(arm26.muscle_lengths(k.q), t["MuscleAnalysis_Length"].data)
    np.testing.assert_array_equal(arm26.muscle_lengthening_speeds(k.q, k.qdot),
                                  t["MuscleAnalysis_LengtheningSpeed"].data)
    R = arm26.moment_arms(k.q)
    for j, c in enumerate(arm26.coordinates):
        np.testing.assert_array_equal(R[:, j, :], t["MuscleAnalysis_MomentArm_" + c].data)
    np.testing.assert_array_equal(arm26.inverse_dynamics(k.q, k.qdot, k.qddot), t["inverse_dynamics"].data)


def test_threads_share_one_model(arm26):
    """Several threads on one Model at once: each result equals the sequential one."""
    qs = [sweep(arm26, 60 + 7 * i) for i in range(6)]
    expected = [arm26.moment_arms(q) for q in qs]
    got = [None] * len(qs)
    barrier = threading.Barrier(len(qs))

    def work(i):
        barrier.wait()
        got[i] = arm26.moment_arms(qs[i])

    threads = [threading.Thread(target=work, args=(i,)) for i in range(len(qs))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for e, g in zip(expected, got):
        np.testing.assert_array_equal(e, g)
    assert arm26._workspaces_built() >= 2  # concurrent calls took separate workspaces


def test_call_releases_the_gil(arm26):
    """While one thread is inside moment_arms, Python code in another keeps running."""
    q = sweep(arm26, 1000)
    started, ticks = threading.Event(), []

    def work():
        started.set()
        arm26.moment_arms(q)

    t = threading.Thread(target=work)
    t.start()
    started.wait()
    while t.is_alive():
        ticks.append(1)
    t.join()
    # With the GIL held for the whole call this loop would get at most a few
    # iterations in (switch interval 5 ms); released, it spins throughout.
    assert len(ticks) > 1000


def test_help_reads_as_documentation():
    doc = sinew.Model.__doc__ + sinew.Model.moment_arms.__doc__ + sinew.id.__doc__ + sinew.IdResult.__doc__
    for phrase in ["radians", "frames, n_coordinates, n_muscles", "GIL", "StaticOptimization_activation"]:
        assert phrase in doc
