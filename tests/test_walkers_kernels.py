"""Fast paths of the gait generator give the same numbers as the plain formulations they replace."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import walkers
import walkers.generate as gen
from walkers.derivatives import PAD, qvel_qacc, qvel_qacc_cm
from walkers.legs import leg_fk_cm, leg_fk_pos_cm
from walkers.rotations import cm_quat_rows_to_mat, cm_quat_to_mat, quat_axis, quat_mul, quat_zxy_rows

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def user():
    return walkers.load_user(ROOT / "configs" / "users" / "user2.yaml")


@pytest.fixture(scope="module")
def skeleton(user):
    return walkers.skeleton_from_model(walkers.build_humanoid(user))


def test_root_quaternion_rows_equal_quaternion_products() -> None:
    rng = np.random.default_rng(0)
    yaw, roll, pitch = rng.uniform(-300, 300, 5000), rng.normal(0, 0.1, 5000), rng.normal(0, 0.1, 5000)
    q_up = np.array([0.5, 0.5, 0.5, 0.5])
    ref = quat_mul(quat_mul(quat_mul(quat_axis(yaw, 2), quat_axis(roll, 0)), quat_axis(pitch, 1)), q_up[None])
    rows = quat_zxy_rows(yaw, roll, pitch, q_up)
    # the same products; the half-angle cosines and sines come from walkers.rotations.cos_sin
    np.testing.assert_allclose(rows, ref.T, rtol=0, atol=2e-15)
    assert np.array_equal(cm_quat_rows_to_mat(rows), cm_quat_to_mat(rows.T))


def test_cos_sin_equals_cos_and_sin() -> None:
    from walkers.rotations import cos_sin
    rng = np.random.default_rng(7)
    a = np.concatenate([rng.uniform(-400.0, 400.0, 20000), [0.0, np.pi, -np.pi, np.pi / 2, 1e-300, 3 * np.pi]])
    c, s = cos_sin(a)
    assert np.isfinite(c).all() and np.isfinite(s).all()
    np.testing.assert_allclose(c, np.cos(a), rtol=0, atol=1e-15)
    np.testing.assert_allclose(s, np.sin(a), rtol=0, atol=1e-15)


def test_component_major_derivatives_equal_row_major() -> None:
    rng = np.random.default_rng(1)
    m, nq, dt = 300, 12, 0.005
    qpos = np.cumsum(rng.normal(0, 0.01, (m, nq)), axis=0)
    quat = rng.normal(0, 1, (m, 4)) * 0.01 + [1.0, 0.0, 0.0, 0.0]
    qpos[:, 3:7] = quat / np.linalg.norm(quat, axis=1, keepdims=True)
    qpos[:, 9] = 0.3                                   # a constant hinge (rate exactly 0)
    v_ref, a_ref = qvel_qacc(qpos, dt)
    cm = np.ascontiguousarray(qpos.T)
    v, a = np.zeros((nq - 1, m - 4)), np.zeros((nq - 1, m - 8))
    qvel_qacc_cm(cm, dt, v, a, hinge_runs=[(7, 9), (10, nq)])
    assert np.array_equal(v[:, PAD - 2:m - PAD - 2].T, v_ref[PAD:-PAD])
    assert np.array_equal(a.T, a_ref[PAD:-PAD])
    out = np.empty((m - 8, nq - 1))
    qvel_qacc_cm(cm, dt, v, np.zeros_like(a), hinge_runs=[(7, 9), (10, nq)], qacc_out=out.T)
    assert np.array_equal(out, a_ref[PAD:-PAD])


def test_foot_position_chain_matches_forward_kinematics(skeleton) -> None:
    rng = np.random.default_rng(2)
    rot = cm_quat_to_mat(rng.normal(0, 1, (400, 4)))
    pos = rng.normal(0, 1, (3, 400))
    q = rng.uniform(-1.0, 1.0, (6, 400))
    for leg in skeleton.legs:
        ref = leg_fk_cm(leg, pos, rot, q, want_rot=False)[0]
        assert np.max(np.abs(leg_fk_pos_cm(leg, pos, rot, q) - ref)) < 1e-12


def test_smooth_noise_where_equals_full_signal() -> None:
    t = np.arange(5000) * 0.01
    idx = np.flatnonzero(np.sin(t) > 0.3)
    full = gen._smooth_noise(t, np.random.default_rng(3), 0.05, 0.6)
    part = gen._smooth_noise(t, np.random.default_rng(3), 0.05, 0.6, where=idx)
    assert np.array_equal(part[idx], full[idx])
    assert not np.any(np.delete(part, idx))
    # on a uniform grid: angle addition, the same signal to rounding, and the same bits at idx
    grid = (0.0, 0.01)
    fast = gen._smooth_noise(t, np.random.default_rng(3), 0.05, 0.6, grid=grid)
    np.testing.assert_allclose(fast, full, rtol=0, atol=1e-13)
    for sub in (idx, idx[::10]):                  # many samples (full grid) or a few (gathered)
        fast_part = gen._smooth_noise(t, np.random.default_rng(3), 0.05, 0.6, where=sub, grid=grid)
        assert np.array_equal(fast_part[sub], fast[sub])
        assert not np.any(np.delete(fast_part, sub))


@pytest.mark.parametrize("motion,path", [("mixed", "vicon-room"), ("running", "office-floor2")])
def test_output_does_not_depend_on_the_block_size(monkeypatch, skeleton, user, motion, path) -> None:
    """The per-sample stage runs in blocks; splitting it differently changes no bit."""
    ref = walkers.generate_gait(skeleton, user, motion, path, 25.0, 200.0, np.random.default_rng(4),
                                arms=("phone", "swing"))
    monkeypatch.setattr(gen, "BLOCK", 777)
    small = walkers.generate_gait(skeleton, user, motion, path, 25.0, 200.0, np.random.default_rng(4),
                                  arms=("phone", "swing"))
    for name in ("qpos", "qvel", "qacc", "foot_pos_m", "in_stance", "reach_error_m"):
        assert np.array_equal(getattr(ref, name), getattr(small, name)), name
    for out in (ref, small):      # component-major: each coordinate's series is contiguous
        for x in (out.qpos, out.qvel, out.qacc):
            assert x.strides[0] == x.itemsize


def test_generation_restores_numpy_hugepage_setting(skeleton, user) -> None:
    from walkers.alloc import _hugepage_switch

    switch = _hugepage_switch()
    if switch is None:
        pytest.skip("this NumPy has no huge-page switch")
    before = switch(True)
    try:
        walkers.generate_gait(skeleton, user, "normal", "vicon-room", 2.0, 100.0, np.random.default_rng(5))
        assert switch(True) is True                    # still on after the call
    finally:
        switch(before)


def test_swing_polynomial_equals_hermite_form() -> None:
    from walkers.swing import swing_angles_cm, swing_angles_poly_cm, swing_poly_cm
    rng = np.random.default_rng(3)
    k, t = 40, 3000
    dur = rng.uniform(0.2, 0.6, k)
    to_s, hs_s = rng.normal(0, 1, (3, 7, k)), rng.normal(0, 1, (3, 7, k))
    amps = rng.uniform(0, 1, (3, k))
    r = rng.integers(0, k, t)
    w = rng.uniform(0, 1, t)
    ref = swing_angles_cm(w, dur[r], to_s[:, :, r], hs_s[:, :, r], amps[0, r], amps[1, r], 0.4, amps[2, r])
    got = swing_angles_poly_cm(w, swing_poly_cm(dur, to_s, hs_s)[:, :, r], amps[0, r], amps[1, r], 0.4, amps[2, r])
    np.testing.assert_allclose(got, ref, rtol=0, atol=1e-12)
