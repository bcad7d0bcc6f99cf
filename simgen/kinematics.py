"""Exact phone-IMU kinematics from a pose trajectory: specific force, angular rate, magnetic field.

A sampled pose (time, position, orientation q_wp) is made continuous by interpolating splines
and differentiated analytically (no finite differences):

- position: one vector-valued interpolating B-spline of degree 5 (``make_interp_spline``,
  not-a-knot ends), so velocity and acceleration are its exact 1st and 2nd derivatives (C4).
- orientation: the quaternion components, sign-unwrapped so that consecutive samples lie in the
  same hemisphere, are interpolated by the same degree-5 spline and normalised,
  q̂(t) = q(t)/|q(t)|. q̂ passes through every sample, is C4, and its derivative is exact:
  q̂' = (q' − q̂ (q̂·q'))/|q|; the body rate follows from q̂' = ½ q̂ ⊗ (0, ω_p):
  ω_p = 2 vec(q̂* ⊗ q̂'). No SQUAD, no Euler angles, fully vectorised.

Sensors (docs/CONVENTIONS.md): specific force f_p = R_wpᵀ (a_w − g_w), g_w = (0, 0, −G0);
gyro ω_p (phone frame, rad/s); magnetometer m_p = R_wpᵀ m_w(p_w) (µT, see :mod:`simgen.magnetic`).

When the caller has exact derivatives (MuJoCo: ``data.cacc``/``cvel`` or the sensor values of a
site), pass ``accel_w_mps2`` / ``omega_p_rads`` and the splines are skipped for those quantities.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.interpolate import BSpline, make_interp_spline

from simgen.schema.conventions import G0
from simgen.schema.errors import UserInputError

#: gravity in the world frame (m/s²), z up
GRAVITY_W_MPS2 = np.array([0.0, 0.0, -G0])

#: default internal (pre-decimation) sample rate of the virtual sensor, Hz (issue 6: ≥ 200 Hz)
INTERNAL_RATE_HZ = 200.0


class KinematicsError(UserInputError):
    """A pose trajectory cannot be differentiated (too short, not increasing in time, bad shapes)."""


# ---------------------------------------------------------------- quaternion helpers (wxyz, vectorised)

def quat_mul(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Hamilton product a ⊗ b of (…, 4) wxyz quaternions."""
    aw, ax, ay, az = np.moveaxis(a, -1, 0)
    bw, bx, by, bz = np.moveaxis(b, -1, 0)
    return np.stack([
        aw * bw - ax * bx - ay * by - az * bz,
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
    ], axis=-1)


def quat_conj(q: np.ndarray) -> np.ndarray:
    """Conjugate (inverse of a unit quaternion), (…, 4) wxyz."""
    return q * np.array([1.0, -1.0, -1.0, -1.0])


#: series at least this long are rotated by :func:`simgen.kernels.quat_rotate_rows` (the same
#: arithmetic); shorter ones and other shapes by numpy
_ROWS_COMPILED = 64


def _rotate(q: np.ndarray, v: np.ndarray, sign: float) -> np.ndarray:
    """v rotated by q (sign +1) or by its inverse (sign −1): v ± w t + u × t, t = 2 u × v (u = vec q)."""
    q = np.asarray(q, dtype=np.float64)
    v = np.asarray(v, dtype=np.float64)
    if q.ndim == 2 and v.ndim == 2 and len(q) == len(v) >= _ROWS_COMPILED:   # one compiled pass
        from simgen.kernels import quat_rotate_rows   # (numba: imported on first use)

        return quat_rotate_rows(np.ascontiguousarray(q), np.ascontiguousarray(v), sign, np.empty((len(q), 3)))
    w, x, y, z = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    if sign < 0:
        w = -w
    vx, vy, vz = v[..., 0], v[..., 1], v[..., 2]
    tx = 2.0 * (y * vz - z * vy)
    ty = 2.0 * (z * vx - x * vz)
    tz = 2.0 * (x * vy - y * vx)
    out = np.empty(np.broadcast_shapes(q.shape[:-1], v.shape[:-1]) + (3,))
    out[..., 0] = vx + w * tx + (y * tz - z * ty)
    out[..., 1] = vy + w * ty + (z * tx - x * tz)
    out[..., 2] = vz + w * tz + (x * ty - y * tx)
    return out


def quat_rotate(q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Rotate (…, 3) vectors by unit quaternions q (…, 4): q ⊗ v ⊗ q*."""
    return _rotate(q, v, 1.0)


def quat_rotate_inv(q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Rotate (…, 3) vectors by the inverse of unit quaternions q: q* ⊗ v ⊗ q (world -> phone for q_wp)."""
    return _rotate(q, v, -1.0)


def quat_from_matrix(rot: np.ndarray) -> np.ndarray:
    """Unit wxyz quaternions (…, 4) of rotation matrices (…, 3, 3) (frame -> world), w >= 0.

    Shepperd's method (J. Guidance and Control 1(3), 1978): per matrix, the largest of 4w², 4x²,
    4y², 4z² is computed from the diagonal and the other components from off-diagonal sums and
    differences, which keeps the result accurate for every rotation (180° turns included);
    vectorised by selecting each component among the four candidates with ``np.choose``.
    """
    R = np.asarray(rot, dtype=np.float64)
    shape = R.shape[:-2]
    R = R.reshape(-1, 9).T  # (9, N): rows r00 r01 r02 r10 r11 r12 r20 r21 r22
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = R
    d21, d02, d10 = r21 - r12, r02 - r20, r10 - r01
    s21, s02, s10 = r21 + r12, r02 + r20, r10 + r01
    c0 = 1.0 + r00 + r11 + r22
    c1 = 1.0 + r00 - r11 - r22
    c2 = 1.0 - r00 + r11 - r22
    c3 = 1.0 - r00 - r11 + r22
    pick = np.argmax(np.stack([c0, c1, c2, c3]), axis=0)
    q = np.stack([np.choose(pick, (c0, d21, d02, d10)), np.choose(pick, (d21, c1, s10, s02)),
                  np.choose(pick, (d02, s10, c2, s21)), np.choose(pick, (d10, s02, s21, c3))])
    q *= np.where(q[0] < 0.0, -1.0, 1.0) / np.sqrt(np.einsum("ij,ij->j", q, q))
    return np.ascontiguousarray(q.T).reshape(shape + (4,))


def quat_exp(rotvec: np.ndarray) -> np.ndarray:
    """Unit quaternion of rotation vectors (…, 3) (rad)."""
    ang = np.linalg.norm(rotvec, axis=-1, keepdims=True)
    half = 0.5 * ang
    # sin(x)/x with its series near 0
    s = np.where(ang > 1e-8, np.sin(half) / np.where(ang > 1e-8, ang, 1.0), 0.5 - ang * ang / 48.0)
    return np.concatenate([np.cos(half), s * rotvec], axis=-1)


def unwrap_quat_signs(q: np.ndarray) -> np.ndarray:
    """Flip signs so that consecutive quaternions have a non-negative dot product (same rotation)."""
    q = np.asarray(q, dtype=np.float64)
    flips = np.sum(q[1:] * q[:-1], axis=1) < 0.0
    sign = np.concatenate([[1.0], np.where(np.cumsum(flips) % 2 == 1, -1.0, 1.0)])
    return q * sign[:, None]


def _quat_mul_soa(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Hamilton product of component-major (4, N) quaternion arrays (contiguous rows: fast ufuncs)."""
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    out = np.empty(np.broadcast_shapes(a.shape, b.shape))
    out[0] = aw * bw - ax * bx - ay * by - az * bz
    out[1] = aw * bx + ax * bw + ay * bz - az * by
    out[2] = aw * by - ax * bz + ay * bw + az * bx
    out[3] = aw * bz + ax * by - ay * bx + az * bw
    return out


def _scan_soa(x: np.ndarray) -> np.ndarray:
    """Prefix products of (4, N) quaternions: pairwise (work-efficient) recursion, log-depth at the bottom."""
    n = x.shape[1]
    if n <= 64:  # Hillis-Steele: log2(n) full-length products
        out = x.copy()
        shift = 1
        while shift < n:
            out[:, shift:] = _quat_mul_soa(out[:, :-shift], out[:, shift:])
            shift *= 2
        return out
    half = n // 2
    pairs = _scan_soa(_quat_mul_soa(x[:, 0:2 * half:2], x[:, 1:2 * half:2]))  # P_{2i+1}
    out = np.empty_like(x)
    out[:, 0] = x[:, 0]
    out[:, 1::2] = pairs
    out[:, 2::2] = _quat_mul_soa(pairs[:, :(n - 1) // 2], x[:, 2::2])  # P_{2i} = P_{2i-1} ⊗ x_{2i}
    return out


def integrate_rate(q0_wxyz: np.ndarray, omega_p_rads: np.ndarray, dt_s: float) -> np.ndarray:
    """Strapdown attitude q_k = q0 ⊗ Π_{i<k} exp(½(ω_i + ω_{i+1}) dt) (trapezoidal body rate), (T, 4) wxyz.

    ``omega_p_rads`` (T, 3) body-frame rate (rad/s) on a uniform clock of step ``dt_s`` (s). A
    sequential product in a compiled loop (:func:`simgen.kernels.integrate_rate`).
    """
    from simgen.kernels import integrate_rate as kernel   # (numba: imported on first use)

    w = np.ascontiguousarray(omega_p_rads, dtype=np.float64)
    return kernel(np.asarray(q0_wxyz, dtype=np.float64), w, float(dt_s))


def quat_cumprod(dq: np.ndarray) -> np.ndarray:
    """Prefix products P_k = dq_0 ⊗ … ⊗ dq_k of (T, 4) quaternions (log-depth, about 2T products, vectorised)."""
    x = np.array(np.asarray(dq, dtype=np.float64).T, order="C")  # (4, T): component-major
    if x.shape[1] == 0:
        return x.T.copy()
    out = _scan_soa(x)
    out /= np.sqrt(np.einsum("ij,ij->j", out, out))
    return np.ascontiguousarray(out.T)


# ---------------------------------------------------------------- splines

@dataclass(frozen=True)
class KinematicState:
    """Pose and its exact derivatives on ``time_s``: world frame positions, phone-frame rate."""

    time_s: np.ndarray        # (T,)
    pos_w_m: np.ndarray       # (T, 3)
    vel_w_mps: np.ndarray     # (T, 3)
    accel_w_mps2: np.ndarray  # (T, 3) physical acceleration (no gravity)
    quat_wp: np.ndarray       # (T, 4) phone -> world, wxyz, unit
    omega_p_rads: np.ndarray  # (T, 3) angular rate, phone frame


@dataclass(frozen=True)
class PoseSpline:
    """C4 interpolant of a pose: position and sign-unwrapped quaternion components (degree 5)."""

    spline: BSpline  # vector valued, 7 columns: x y z, qw qx qy qz
    t0_s: float
    t1_s: float

    def evaluate(self, time_s: np.ndarray) -> KinematicState:
        """Pose, velocity, acceleration, attitude and body rate at ``time_s`` (s; inside [t0, t1])."""
        t = np.asarray(time_s, dtype=np.float64)
        y0 = self.spline(t)
        y1 = self.spline(t, nu=1)
        y2 = self.spline(t, nu=2)
        q, dq = y0[:, 3:], y1[:, 3:]
        n = np.sqrt(np.einsum("ij,ij->i", q, q))[:, None]
        qh = q / n
        dqh = (dq - qh * np.einsum("ij,ij->i", qh, dq)[:, None]) / n
        # ω = 2 vec(q̂* ⊗ q̂') = 2 (w v' − w' v − v × v'), q̂ = (w, v), q̂' = (w', v')
        w, v, dw, dv = qh[:, 0:1], qh[:, 1:], dqh[:, 0:1], dqh[:, 1:]
        omega = w * dv - dw * v
        omega[:, 0] -= v[:, 1] * dv[:, 2] - v[:, 2] * dv[:, 1]
        omega[:, 1] -= v[:, 2] * dv[:, 0] - v[:, 0] * dv[:, 2]
        omega[:, 2] -= v[:, 0] * dv[:, 1] - v[:, 1] * dv[:, 0]
        omega *= 2.0
        return KinematicState(t, np.ascontiguousarray(y0[:, :3]), np.ascontiguousarray(y1[:, :3]),
                              np.ascontiguousarray(y2[:, :3]), qh, omega)


def _check_pose(time_s: np.ndarray, pos_w_m: np.ndarray, quat_wp: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    t = np.asarray(time_s, dtype=np.float64)
    p = np.asarray(pos_w_m, dtype=np.float64)
    q = np.asarray(quat_wp, dtype=np.float64)
    if t.ndim != 1 or len(t) < 6:
        raise KinematicsError(f"time_s: need a 1-D array of at least 6 samples, got shape {t.shape}")
    if p.shape != (len(t), 3):
        raise KinematicsError(f"pos_w_m: shape must be ({len(t)}, 3) like time_s, got {p.shape}")
    if q.shape != (len(t), 4):
        raise KinematicsError(f"quat_wp: shape must be ({len(t)}, 4) like time_s, got {q.shape}")
    if not (np.diff(t) > 0).all():
        raise KinematicsError("time_s: must be strictly increasing")
    if not (np.isfinite(p).all() and np.isfinite(q).all()):
        raise KinematicsError("pos_w_m / quat_wp: hold NaN or inf")
    n = np.sqrt(np.einsum("ij,ij->i", q, q))[:, None]
    if (n < 1e-6).any():
        raise KinematicsError(f"quat_wp: zero-norm quaternion at sample {int(np.argmax(n < 1e-6))}")
    return t, p, q / n


def fit_pose_spline(time_s: np.ndarray, pos_w_m: np.ndarray, quat_wp: np.ndarray, degree: int = 5) -> PoseSpline:
    """Interpolating spline of a sampled pose (s, m, wxyz phone->world); see the module doc."""
    t, p, q = _check_pose(time_s, pos_w_m, quat_wp)
    y = np.concatenate([p, unwrap_quat_signs(q)], axis=1)
    spl = make_interp_spline(t, y, k=degree, axis=0)
    return PoseSpline(spl, float(t[0]), float(t[-1]))


def lowpass_pose(time_s: np.ndarray, pos_w_m: np.ndarray, quat_wp: np.ndarray, cutoff_hz: float) -> tuple[np.ndarray, np.ndarray]:
    """Zero-phase low-pass of a measured pose (4th-order Butterworth, ``filtfilt``): (pos, unit quat).

    For motion-capture input: its millimetre noise, differentiated twice, would swamp the
    accelerometer (≈ 15 m/s² RMS from OxIOD Vicon at 100 Hz; about 1 m/s² after an 8 Hz low-pass).
    Quaternion components are sign-unwrapped, filtered and renormalised. Uniform time_s expected.
    """
    from scipy.signal import butter, filtfilt

    t, p, q = _check_pose(time_s, pos_w_m, quat_wp)
    rate = 1.0 / float(np.median(np.diff(t)))
    if not 0 < cutoff_hz < 0.5 * rate:
        raise KinematicsError(f"pose low-pass cutoff {cutoff_hz:g} Hz: must be in (0, {0.5 * rate:g}) Hz")
    b, a = butter(4, cutoff_hz / (0.5 * rate))
    p = filtfilt(b, a, p, axis=0)
    q = filtfilt(b, a, unwrap_quat_signs(q), axis=0)
    return p, q / np.linalg.norm(q, axis=1, keepdims=True)


def uniform_grid(t0_s: float, t1_s: float, rate_hz: float) -> np.ndarray:
    """Times t0 + k / rate for k = 0 … while ≤ t1 (s)."""
    n = int(np.floor((t1_s - t0_s) * rate_hz + 1e-9)) + 1
    return t0_s + np.arange(n) / rate_hz


# ---------------------------------------------------------------- the virtual IMU

@dataclass(frozen=True)
class KinematicImu:
    """Noise-free phone sensors on a uniform clock, with the pose they were computed from."""

    time_s: np.ndarray        # (T,) s, uniform at rate_hz
    rate_hz: float
    accel_mps2: np.ndarray    # (T, 3) specific force, phone frame
    gyro_rads: np.ndarray     # (T, 3) angular rate, phone frame
    mag_uT: np.ndarray | None  # (T, 3) magnetic field, phone frame
    pos_w_m: np.ndarray       # (T, 3)
    quat_wp: np.ndarray       # (T, 4)
    accel_w_mps2: np.ndarray  # (T, 3) physical acceleration, world


def specific_force_p(quat_wp: np.ndarray, accel_w_mps2: np.ndarray) -> np.ndarray:
    """f_p = R_wpᵀ (a_w − g_w) (m/s², phone frame) from unit q_wp (T, 4) and a_w (T, 3)."""
    return quat_rotate_inv(quat_wp, np.asarray(accel_w_mps2, dtype=np.float64) - GRAVITY_W_MPS2)


def imu_from_pose(
    time_s: np.ndarray,
    pos_w_m: np.ndarray,
    quat_wp: np.ndarray,
    rate_hz: float = INTERNAL_RATE_HZ,
    *,
    accel_w_mps2: np.ndarray | None = None,
    omega_p_rads: np.ndarray | None = None,
    magnetic_field: object | None = None,
) -> KinematicImu:
    """Exact noise-free phone sensors along a pose trajectory.

    time_s (T,) s; pos_w_m (T, 3) m, world; quat_wp (T, 4) wxyz phone->world.
    Without exact derivatives the pose is splined (module doc) and the sensors are sampled on a
    uniform grid at ``rate_hz`` from time_s[0] to time_s[-1]. With ``accel_w_mps2`` (T, 3,
    physical acceleration, world) and/or ``omega_p_rads`` (T, 3, phone frame), the input clock is
    kept (it must then be uniform) and those arrays are used as given; what is missing comes
    from the spline at the same instants. ``magnetic_field`` is any object with
    ``field_w_uT(pos_w_m) -> (T, 3)`` (:class:`simgen.magnetic.MagneticField`; its
    ``field_along_w_uT(pos_w_m, rate_hz)`` is used where present); None: no magnetometer.
    """
    t, p, q = _check_pose(time_s, pos_w_m, quat_wp)
    exact = accel_w_mps2 is not None or omega_p_rads is not None
    if exact:
        steps = np.diff(t)
        if np.max(np.abs(steps - steps.mean())) > 1e-6 * steps.mean():
            raise KinematicsError("time_s: exact accel/omega arrays need a uniform clock")
        rate = 1.0 / float(steps.mean())
        grid = t
        need_spline = accel_w_mps2 is None or omega_p_rads is None
        state = fit_pose_spline(t, p, q).evaluate(t) if need_spline else None
        a_w = np.asarray(accel_w_mps2, dtype=np.float64) if accel_w_mps2 is not None else state.accel_w_mps2  # type: ignore[union-attr]
        w_p = np.asarray(omega_p_rads, dtype=np.float64) if omega_p_rads is not None else state.omega_p_rads  # type: ignore[union-attr]
        for name, arr in (("accel_w_mps2", a_w), ("omega_p_rads", w_p)):
            if arr.shape != (len(t), 3):
                raise KinematicsError(f"{name}: shape must be ({len(t)}, 3) like time_s, got {arr.shape}")
        pos, quat = p, q
    else:
        if not rate_hz > 0:
            raise KinematicsError(f"rate_hz: must be positive, got {rate_hz}")
        rate = float(rate_hz)
        grid = uniform_grid(float(t[0]), float(t[-1]), rate)
        st = fit_pose_spline(t, p, q).evaluate(grid)
        pos, quat, a_w, w_p = st.pos_w_m, st.quat_wp, st.accel_w_mps2, st.omega_p_rads
    f_p = specific_force_p(quat, a_w)
    mag = None
    if magnetic_field is not None:
        along = getattr(magnetic_field, "field_along_w_uT", None)  # smooth along the path: cheaper
        b_w = along(pos, rate) if along is not None else magnetic_field.field_w_uT(pos)  # type: ignore[attr-defined]
        mag = quat_rotate_inv(quat, b_w)
    return KinematicImu(grid, rate, f_p, w_p, mag, pos, quat, a_w)
