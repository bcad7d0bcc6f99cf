"""Compiled (numba) kernels give the numbers of the numpy formulations they stand for."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import walkers
import walkers.generate as gen
from walkers import kernels as kn
from walkers.legs import leg_fk_pos_cm, leg_ik_cm, soft_clip, sole_pose_cm, stance_pitch
from walkers.rotations import cm_quat_to_mat
from walkers.swing import swing_angles_poly_cm

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def skeleton():
    user = walkers.load_user(ROOT / "configs" / "users" / "user2.yaml")
    return walkers.skeleton_from_model(walkers.build_humanoid(user))


def _steps(rng: np.random.Generator, k: int) -> dict:
    return {"duty": rng.uniform(0.55, 0.65, k), "foot_flat": rng.uniform(0.1, 0.2, k),
            "heel_rise": rng.uniform(0.5, 0.7, k), "alpha_hs": rng.uniform(0.1, 0.3, k),
            "alpha_to": rng.uniform(0.2, 0.5, k), "xy": rng.normal(0, 1, (k, 2)), "yaw": rng.uniform(-3, 3, k)}


def test_scalar_soft_clip_equals_soft_clip() -> None:
    x = np.random.default_rng(4).uniform(-2.0, 2.0, 1000)
    m = gen.JOINT_LIMIT_MARGIN_RAD
    for lo, hi in ((-1.0, 1.0), (-0.5, 0.7), (-np.inf, 0.3)):
        ref = soft_clip(x, lo, hi, m)
        got = np.array([kn._soft_clip1(v, lo, hi, m) for v in x])
        assert np.array_equal(got, ref)


def test_stance_ik_equals_leg_ik(skeleton) -> None:
    rng = np.random.default_rng(5)
    n, k = 3000, 30
    steps = _steps(rng, k)
    rows, u = rng.integers(0, k, n), rng.uniform(-0.1, 1.3, n)
    root_r = cm_quat_to_mat(rng.normal(0, 0.05, (n, 4)) + [0.5, 0.5, 0.5, 0.5])
    for leg in skeleton.legs:
        root_p = np.stack([steps["xy"][rows, 0], steps["xy"][rows, 1], np.full(n, 0.9)]) + rng.normal(0, 0.1, (3, n))
        pitch = stance_pitch(steps, rows, u)
        pos, rot = sole_pose_cm(leg, steps["xy"][rows], steps["yaw"][rows], pitch)
        ref = leg_ik_cm(leg, root_p, root_r, pos, rot, want_roll=False)
        q, foot, reach = np.empty((7, n)), np.empty((3, n)), np.empty(n)
        kn.stance_ik(kn.leg_params(leg), root_p, root_r, rows, u, steps["duty"], steps["foot_flat"],
                     steps["heel_rise"], steps["alpha_hs"], steps["alpha_to"], steps["xy"], np.cos(steps["yaw"]),
                     np.sin(steps["yaw"]), q, foot, reach)
        for h, name in enumerate(("femurrz", "femurry", "femurrx", "tibiarx", "footrz", "footrx")):
            np.testing.assert_allclose(q[h], ref[f"{leg.side}{name}"], rtol=0, atol=1e-9, err_msg=name)
        np.testing.assert_allclose(q[6], -np.maximum(pitch, 0.0), rtol=0, atol=1e-15)
        np.testing.assert_allclose(foot, pos + ref["ankle_shift_m"], rtol=0, atol=1e-12)
        np.testing.assert_allclose(reach, ref["reach_error_m"], rtol=0, atol=1e-12)
        assert reach.max() > 0.01 and (reach == 0).any()     # both reachable and out-of-reach samples


def test_swing_foot_equals_forward_kinematics(skeleton) -> None:
    """leg_block in swing: the sole origin of the soft-clipped swing angles (leg_fk_pos_cm)."""
    rng = np.random.default_rng(6)
    m, k = 2000, 40
    steps = _steps(rng, k)
    steps["duty"][:] = 0.1                                   # mostly swing
    t_hs = np.arange(k) * 0.5
    t_to = t_hs + 0.1
    phase = rng.uniform(10.0, 30.0, m)
    t = rng.uniform(0.0, k * 0.5 - 2.0, m)
    poly = rng.normal(0, 0.5, (6, 7, k))
    amp = rng.uniform(0.0, 1.0, (3, k))
    root_r = cm_quat_to_mat(rng.normal(0, 1, (m, 4)))
    root_p = rng.normal(0, 1, (3, m))
    for j, leg in enumerate(skeleton.legs):
        lims = np.array([skeleton.hinge_range[skeleton.index[f"{leg.side}{h}"]] for h in
                         ("femurrz", "femurry", "femurrx", "tibiarx", "footrz", "footrx")])
        q, foot = np.empty((7, m)), np.empty((m, 3))
        stance, reach = np.empty(m, bool), np.empty(m)
        kn.leg_block(kn.leg_params(leg), j, phase, t, root_p, root_r, steps["duty"], steps["foot_flat"],
                     steps["heel_rise"], steps["alpha_hs"], steps["alpha_to"], steps["xy"], np.cos(steps["yaw"]),
                     np.sin(steps["yaw"]), t_to, t_hs, poly, amp, lims, np.ones(6, bool), gen.JOINT_LIMIT_MARGIN_RAD,
                     q, foot, stance, reach)
        sw = ~stance
        assert sw.sum() > m // 2
        q_fk = np.stack([soft_clip(q[h, sw], lims[h, 0], lims[h, 1], gen.JOINT_LIMIT_MARGIN_RAD) for h in range(6)])
        ref = leg_fk_pos_cm(leg, root_p[:, sw], np.ascontiguousarray(root_r[:, :, sw]), q_fk)
        np.testing.assert_allclose(foot[sw].T, ref, rtol=0, atol=1e-12)
        assert not reach[sw].any()
        r = (j + 2 * np.floor((phase[sw] - j) / 2.0)).astype(np.int64) + 2
        w = np.clip((t[sw] - t_to[r]) / (t_hs[r + 2] - t_to[r]), 0.0, 1.0)
        share = leg.shank_m / (leg.thigh_m + leg.shank_m)
        ref_q = swing_angles_poly_cm(w, poly[:, :, r], amp[0, r], amp[1, r], share, amp[2, r])
        np.testing.assert_allclose(q[:, sw], ref_q, rtol=0, atol=1e-12)


def test_integrate_rate_equals_prefix_product_of_increments() -> None:
    from simgen.kinematics import integrate_rate, quat_cumprod, quat_exp

    rng = np.random.default_rng(7)
    w = np.cumsum(rng.normal(0, 0.3, (6000, 3)), axis=0)
    w[100:200] = 0.0                                      # the small-angle series too
    dt = 0.01
    q0 = np.array([0.8, 0.2, -0.4, 0.4])
    q0 /= np.linalg.norm(q0)
    inc = quat_exp(0.5 * dt * (w[1:] + w[:-1]))
    ref = quat_cumprod(np.concatenate([q0[None], inc], axis=0))
    np.testing.assert_allclose(integrate_rate(q0, w, dt), ref, rtol=0, atol=1e-11)


def _flicker_reference(rng: np.random.Generator, n: int, b: float, rate_hz: float, k: int) -> np.ndarray:
    """The flicker bank written plainly: each Gauss-Markov process by scipy's lfilter on its
    knots, linearly interpolated (np.interp) to every sample, summed."""
    import math

    from scipy.signal import lfilter

    from noise_models.processes import FLICKER_KNOTS_PER_TAU, flicker_bank_variance, flicker_taus

    q = flicker_bank_variance(b)
    top = 1 << max(0, int(n - 1).bit_length())
    procs = []
    for tc in flicker_taus():
        c = float(tc) * rate_hz / FLICKER_KNOTS_PER_TAU
        s = 1 << max(0, int(math.floor(math.log2(c)))) if c >= 1.0 else 1
        procs.append((min(s, top), float(tc)))
    out = np.zeros((n, k))
    for s, tc in sorted(procs):
        m = -(-(n - 1) // s) + 1
        phi = math.exp(-1.0 / (tc * rate_hz / s))
        d = rng.standard_normal((k, m + 1))
        x, _ = lfilter([1.0], [1.0, -phi], d[:, :m] * math.sqrt(q * (1 - phi * phi)), axis=-1,
                       zi=phi * math.sqrt(q) * d[:, m:])
        for j in range(k):
            out[:, j] += np.interp(np.arange(n), np.arange(m) * s, x[j])
    return out


@pytest.mark.parametrize("n", [1, 7, 6000])
def test_flicker_bank_equals_plain_gauss_markov_sum(n) -> None:
    from noise_models.processes import flicker_bank

    got = flicker_bank(np.random.default_rng(n), n, 0.01, 100.0, axes=3)
    ref = _flicker_reference(np.random.default_rng(n), n, 0.01, 100.0, 3)
    np.testing.assert_allclose(got, ref, rtol=0, atol=1e-12 * np.abs(ref).max())


@pytest.mark.parametrize("body", ["rhand", "lfemur", "head"])
def test_compiled_chain_equals_numpy_walk(monkeypatch, body) -> None:
    """BodyChain.motion's compiled kernel gives the numpy walk's numbers (unfolded and folded
    chains, component-major and row-major inputs)."""
    import simgen.chain as ch
    from simgen.attachments.base import phone_chain

    user = walkers.load_user(ROOT / "configs" / "users" / "user1.yaml")
    model = walkers.build_humanoid(user)
    gait = walkers.generate_gait(model, user, "normal", "vicon-room", 6.0, 200.0, np.random.default_rng(9),
                                 arms=("swing", "phone"))
    chain = ch.BodyChain(model, body)
    site_rot = cm_quat_to_mat(np.array([[0.9, 0.1, 0.3, -0.2]]))[:, :, 0]
    folded = phone_chain(model, body, gait, np.array([0.01, -0.05, 0.02]), site_rot)
    rows = [np.ascontiguousarray(x) for x in (gait.qpos, gait.qvel, gait.qacc)]
    for c in (chain, folded):
        for args in ((gait.qpos, gait.qvel, gait.qacc), rows):
            got = c.motion(*args)
            monkeypatch.setattr(ch, "_COMPILED", False)
            ref = c.motion(*args)
            monkeypatch.setattr(ch, "_COMPILED", True)
            for name in ("pos_m", "rot", "vel_mps", "acc_mps2", "omega_rads", "alpha_rads2"):
                np.testing.assert_allclose(getattr(got, name), getattr(ref, name), rtol=0, atol=1e-12, err_msg=name)
            pos, rot = c.pose(args[0])                          # the poses alone
            np.testing.assert_allclose(pos, ref.pos_m, rtol=0, atol=1e-12)
            np.testing.assert_allclose(rot, ref.rot, rtol=0, atol=1e-12)
            assert rot.flags.c_contiguous


@pytest.mark.parametrize("attachment", ["pocket", "handheld"])
def test_compiled_damped_equals_numpy_form(monkeypatch, attachment) -> None:
    """simgen.attachments.base.damped: the compiled attitude algebra gives the numpy form's numbers."""
    import simgen.attachments.base as base
    from simgen.render import RenderConfig, Renderer

    r = Renderer(RenderConfig(attachment=attachment, duration_s=8.0))
    gait = r.gait(3)
    got, _ = r.phone(gait, 3)
    monkeypatch.setattr(base, "_COMPILED", False)
    ref, _ = r.phone(gait, 3)
    for name in ("pos_m", "rot", "vel_mps", "acc_mps2", "omega_rads", "quat_wxyz"):
        np.testing.assert_allclose(getattr(got, name), getattr(ref, name), rtol=0, atol=1e-12, err_msg=name)
    assert got.rot.flags.c_contiguous and got.quat_wxyz.flags.c_contiguous


@pytest.mark.parametrize("n", [60, 1001, 12000])
def test_fir_decimation_equals_upfirdn(n) -> None:
    from scipy.signal import upfirdn

    from simgen.decimate import decimate_many, design_anti_alias

    aa = design_anti_alias(200.0, 100.0)
    rng = np.random.default_rng(n)
    x = {"a": rng.normal(0, 1, (n, 3)), "b": rng.normal(0, 1, (n, 6))}
    got = decimate_many(x, aa)
    L = (len(aa.taps) - 1) // 2
    for k, v in x.items():                     # the same filter by scipy (ends point-reflected)
        pad = np.concatenate([2 * v[:1] - v[L:0:-1], v, 2 * v[-1:] - v[-2:-L - 2:-1]])
        ref = upfirdn(aa.taps, pad, up=1, down=1, axis=0)[2 * L:2 * L + n:2]
        np.testing.assert_allclose(got[k], ref, rtol=0, atol=1e-14)


def test_compiled_quaternion_rotation_equals_numpy(monkeypatch) -> None:
    import simgen.kinematics as kin

    rng = np.random.default_rng(11)
    q = rng.normal(0, 1, (500, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    v = rng.normal(0, 1, (500, 3))
    g = np.broadcast_to([0, 0, 9.8], v.shape)
    got = kin.quat_rotate(q, v), kin.quat_rotate_inv(q, v), kin.quat_rotate_inv(q, g)
    monkeypatch.setattr(kin, "_ROWS_COMPILED", 10**9)
    ref = kin.quat_rotate(q, v), kin.quat_rotate_inv(q, v), kin.quat_rotate_inv(q, g)
    for a, b in zip(got, ref):
        assert np.array_equal(a, b)


def test_resampling_equals_np_interp() -> None:
    from noise_models.imu import _resample_all

    rng = np.random.default_rng(12)
    t = np.arange(3000) * 0.01
    new_t = np.sort(t + rng.uniform(-0.0045, 0.0045, t.size))
    new_t[0], new_t[-1] = -0.003, t[-1] + 0.004           # beyond both ends: held
    x, y = rng.normal(0, 1, (t.size, 3)), rng.normal(0, 1, (t.size, 3))
    for nt in (new_t, rng.permutation(new_t)):              # (also unsorted instants)
        a, none, b = _resample_all(t, nt, x, None, y)
        assert none is None
        for got, src in ((a, x), (b, y)):
            ref = np.stack([np.interp(nt, t, src[:, c]) for c in range(3)], 1)
            np.testing.assert_allclose(got, ref, rtol=0, atol=1e-14)


def test_level_then_equals_quaternion_product() -> None:
    from simgen.kernels import level_then
    from simgen.kinematics import quat_mul
    from simgen.os_emulation import _level

    rng = np.random.default_rng(13)
    u = rng.normal(0, 1, (400, 3))
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    u[7] = [0.0, 0.0, -1.0]                                   # the half-turn case
    q = rng.normal(0, 1, (400, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    ref = quat_mul(_level(u), q)
    ref *= np.where(ref[:, :1] < 0, -1.0, 1.0)
    np.testing.assert_allclose(level_then(u, q, np.empty((400, 4))), ref, rtol=0, atol=1e-15)


def test_root_pose_equals_quaternion_rows() -> None:
    from walkers.rotations import cm_quat_rows_to_mat, quat_zxy_rows

    rng = np.random.default_rng(14)
    n = 3000
    sig = {"theta": rng.uniform(-20, 20, n), "yaw_p": rng.normal(0, 0.1, n), "roll_p": rng.normal(0, 0.1, n),
           "pitch_p": rng.normal(0, 0.1, n), "root_pos": rng.normal(0, 1, (n, 3))}
    for idx in (slice(None), rng.integers(0, n, 500)):
        q_ref = quat_zxy_rows(sig["theta"][idx] + sig["yaw_p"][idx], sig["roll_p"][idx], sig["pitch_p"][idx], gen.Q_UP)
        pos, q, rot = gen._root_pose(sig, idx)
        np.testing.assert_allclose(q, q_ref, rtol=0, atol=1e-15)
        np.testing.assert_allclose(rot, cm_quat_rows_to_mat(q_ref), rtol=0, atol=1e-15)
        assert np.array_equal(pos, sig["root_pos"][idx].T) and pos.flags.c_contiguous


def test_second_order_lfilter_equals_scipy() -> None:
    from scipy.signal import lfilter

    from simgen.kernels import lfilter2

    rng = np.random.default_rng(15)
    x = rng.normal(0, 1, (3, 5000))
    b, a = np.array([0.00145109, -0.00145004, 0.0]), np.array([1.0, -1.99854785, 0.99854891])
    zi = rng.normal(0, 1, (3, 2))
    ref = lfilter(b, a, x, axis=-1, zi=zi)[0]
    np.testing.assert_allclose(lfilter2(b, a, x, zi, np.empty_like(x)), ref, rtol=0, atol=1e-12 * np.abs(ref).max())


def test_sosfiltfilt_equals_scipy() -> None:
    from scipy.signal import butter, sosfiltfilt

    from simgen.attachments.base import _sosfiltfilt0

    sos = butter(2, 0.1, output="sos")
    x = np.random.default_rng(16).normal(0, 1, (700, 7))
    np.testing.assert_allclose(_sosfiltfilt0(sos, x), sosfiltfilt(sos, x, axis=0), rtol=0, atol=1e-13)
    assert np.array_equal(_sosfiltfilt0(butter(4, 0.2, output="sos"), x[:, 0]),
                          sosfiltfilt(butter(4, 0.2, output="sos"), x[:, 0], axis=0))    # 1-D: scipy's own


def test_add_bumps_equals_slice_sums() -> None:
    rng = np.random.default_rng(17)
    bump = (1.0 - np.linspace(-1, 1, 71) ** 2) ** 3
    centre, height = rng.integers(-40, 540, 60), rng.uniform(-1e-3, 1e-2, 60)
    ref = np.zeros(500)
    for c, h in zip(centre, height):
        if h > 1e-4:
            a0 = c - 35
            lo, hi = max(a0, 0), min(a0 + 71, 500)
            if lo < hi:
                ref[lo:hi] += h * bump[lo - a0:hi - a0]
    got = np.zeros(500)
    kn.add_bumps(got, centre, height, bump, 1e-4)
    assert np.array_equal(got, ref)


@pytest.mark.parametrize("m,n", [(9, 1000), (20, 12000), (1, 50)])
def test_bspline_sampling_equals_window_product(m, n) -> None:
    from numpy.lib.stride_tricks import sliding_window_view

    from simgen.attachments.base import _bspline5_weights, bspline_curve

    rng = np.random.default_rng(m)
    ctrl = rng.normal(0, 1, (-(-n // m) + 6, 4))
    got = bspline_curve(ctrl, m, 200.0, n, 4)
    W, h, J = _bspline5_weights(m, 4), m / 200.0, -(-n // m)
    win = sliding_window_view(ctrl.T, 6, axis=1)[:, :J].reshape(4 * J, 6)
    for k in range(4):
        ref = (win @ (W[k * m:(k + 1) * m] / h**k).T).reshape(4, J * m)[:, :n].T
        np.testing.assert_allclose(got[k], ref, rtol=1e-12, atol=1e-12 * np.abs(ref).max())
