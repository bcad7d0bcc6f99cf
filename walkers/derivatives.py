"""Time derivatives in MuJoCo's convention, by 4th-order central differences.

The generator evaluates qpos on a grid padded by :data:`PAD` samples at each end, so every output
sample gets the central stencil. Free-joint angular velocity is expressed in the body frame, as
``mj_differentiatePos`` does: omega_body = 2 vec(conj(q) dq/dt).
"""
from __future__ import annotations

import numpy as np

#: Samples of padding needed on each side for qvel and then qacc.
PAD = 4


def central_diff(x: np.ndarray, dt: float, out: np.ndarray | None = None) -> np.ndarray:
    """4th-order central derivative along axis 0; the first/last 2 rows are 2nd-order/one-sided."""
    out = np.empty_like(x) if out is None else out
    mid = out[2:-2]
    np.subtract(x[3:-1], x[1:-3], out=mid)
    mid *= 8.0
    mid += x[:-4]
    mid -= x[4:]
    mid *= 1.0 / (12.0 * dt)
    out[1] = (x[2] - x[0]) / (2 * dt)
    out[-2] = (x[-1] - x[-3]) / (2 * dt)
    out[0] = (x[1] - x[0]) / dt
    out[-1] = (x[-1] - x[-2]) / dt
    return out


def quat_body_rate(quat: np.ndarray, dt: float) -> np.ndarray:
    """Body-frame angular velocity (rad/s) of a continuous unit-quaternion series (T, 4)."""
    dq = central_diff(quat, dt)
    w, x, y, z = quat.T
    dw, dx, dy, dz = dq.T
    # 2 * conj(q) * dq, vector part
    ox = w * dx - x * dw - y * dz + z * dy
    oy = w * dy + x * dz - y * dw - z * dx
    oz = w * dz - x * dy + y * dx - z * dw
    return 2.0 * np.stack([ox, oy, oz], axis=-1)


def qvel_qacc(qpos: np.ndarray, dt: float, free_joint: bool = True,
              varying: np.ndarray | None = None, out: tuple[np.ndarray, np.ndarray] | None = None
              ) -> tuple[np.ndarray, np.ndarray]:
    """(qvel, qacc) of a qpos series whose first 7 columns are a free joint (pos, quat).

    ``varying``: optional boolean mask over qvel columns; the others are known constant (0 rate).
    ``out``: optional (qvel, qacc) buffers to fill.
    """
    nq = qpos.shape[1]
    nv = nq - 1 if free_joint else nq
    if out is None:
        qvel = np.zeros((qpos.shape[0], nv))
        qacc = np.zeros_like(qvel)
    else:
        qvel, qacc = out
    # Whole contiguous column ranges (no gathers); the columns known constant are zeroed after.
    if free_joint:
        central_diff(qpos[:, :3], dt, out=qvel[:, :3])
        qvel[:, 3:6] = quat_body_rate(qpos[:, 3:7], dt)
        central_diff(qpos[:, 7:], dt, out=qvel[:, 6:])
    else:
        central_diff(qpos, dt, out=qvel)
    central_diff(qvel, dt, out=qacc)
    if varying is not None:
        const = np.flatnonzero(~np.asarray(varying, bool))
        qvel[:, const] = 0.0
        qacc[:, const] = 0.0
    return qvel, qacc


def central_diff_inner(x: np.ndarray, dt: float, out: np.ndarray, scale: bool = True) -> np.ndarray:
    """4th-order central derivative along the last axis at samples 2 .. -3 of ``x`` (``out`` has
    4 fewer samples); the same arithmetic as the interior of :func:`central_diff`.
    ``scale=False`` leaves out the final factor 1 / (12 dt)."""
    np.subtract(x[..., 3:-1], x[..., 1:-3], out=out)
    out *= 8.0
    out += x[..., :-4]
    out -= x[..., 4:]
    if scale:
        out *= 1.0 / (12.0 * dt)
    return out


def qvel_qacc_cm(qpos: np.ndarray, dt: float, qvel: np.ndarray, qacc: np.ndarray,
                 const_rows: np.ndarray | None = None,
                 hinge_runs: list[tuple[int, int]] | None = None,
                 qacc_out: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """:func:`qvel_qacc` on a component-major (nq, m) block with a free joint in rows 0-6.

    Fills ``qvel`` (nv, m - 4), the rates at samples 2 .. m-3, and ``qacc`` (nv, m - 8) at
    samples 4 .. m-5 (both central stencils only), equal to :func:`qvel_qacc` there.
    ``const_rows``: qvel rows known constant (set to 0). ``hinge_runs``: optional (start, stop)
    ranges of qpos rows (>= 7) to differentiate; the other hinge rows of ``qvel`` and ``qacc``
    are left as they are (the caller keeps them 0: constant rows have exactly 0 rates).
    ``qacc_out``: optional (nv, m - 8) view (e.g. the transpose of the caller's output rows)
    that receives the accelerations instead; ``qacc`` is then scratch space.
    """
    from walkers.kernels import qvel_qacc_rows    # (numba: imported on first use)

    nq = qpos.shape[0]
    runs = [(7, nq)] if hinge_runs is None else list(hinge_runs)
    rows = np.array([r for a, b in runs for r in range(a, b)], np.int64)
    qvel_qacc_rows(qpos, float(dt), rows, qvel, qacc, qacc_out is None)
    if const_rows is not None and len(const_rows):
        qvel[const_rows] = 0.0
        qacc[const_rows] = 0.0
    if qacc_out is not None:                 # the last factor, written straight to the output
        np.multiply(qacc, 1.0 / (12.0 * dt), out=qacc_out)
        return qvel, qacc_out
    return qvel, qacc
