"""Batched rigid-body kinematics of one body of a MuJoCo model, with exact derivatives.

Given qpos, qvel, qacc time series (T samples) of a model built from hinge, slide, ball and
free joints, :class:`BodyChain` computes for a frame rigidly attached to one body (a phone
site) its world pose, angular velocity and angular acceleration, and the linear velocity and
acceleration of its origin — for all T samples at once with numpy, walking only the joints on
the path from the root to that body. It reproduces what MuJoCo's ``mj_kinematics`` +
``mj_rnePostConstraint`` (the accelerometer and gyro sensors) give, without a per-sample call.

MuJoCo conventions used (mujoco.readthedocs.io, "Computation" and "Modeling > Joints"):
free joint qpos = (x, y, z, qw, qx, qy, qz), qvel = (linear velocity in the world frame,
angular velocity in the body frame); ball joint qvel = angular velocity in the child frame;
a hinge rotates about ``jnt_axis`` through ``jnt_pos`` (both in the body frame) and several
joints of one body are applied in order, each in the frame left by the previous one.

:meth:`BodyChain.pose` gives the poses alone (no rates), and :func:`body_motions` several bodies
at once, walking the stretch of path they share from the root once.

Speed (a 60 s walk at 200 Hz, 12 000 samples, is ~1 ms per hand-chain joint otherwise): the
needed columns of the (T, nq)/(T, nv) inputs are gathered into contiguous rows in one pass (or
read in place when the inputs are component-major, as walkers' GaitTrajectory stores them);
the state is updated in place in (3, T) / (3, 3, T) arrays through a few scratch buffers (no
temporary per product, no full-matrix products for the coordinate-axis hinges, which only mix
two columns of R); cos/sin come from one tan of the half angle and are computed once per
distinct angle column (the walker drives its three trunk segments with identical angles).
Chains of free joints, offsets, fixed rotations and coordinate-axis hinges (every CMU humanoid
chain) run these operations compiled instead, in cache-sized blocks of samples
(:func:`simgen.kernels.chain_motion`, the same arithmetic; ``_COMPILED`` switches it off).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

_HINGE, _SLIDE, _BALL, _FREE = 3, 2, 1, 0  # mjtJoint values


def _quat_to_mat(q: np.ndarray) -> np.ndarray:
    """(…, 4) wxyz unit quaternions -> (…, 3, 3) rotation matrices."""
    w, x, y, z = np.moveaxis(q, -1, 0)
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
        np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], -1),
        np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1),
    ], -2)


# ---------------------------------------------------------------- batched core
# Component-major ("structure of arrays") layout: vectors (3, T), rotations (3, 3, T) with
# R[i, j] the (i, j) entry over time, so that every numpy call runs over long contiguous rows.
# The state of the walk is updated in place through a few scratch buffers: on this kind of
# machine a fresh 100 kB temporary per product costs about as much as the product itself.

#: for a rotation about coordinate axis k: the two columns it mixes, (i, j) with col_i' = c·col_i + s·col_j
_AXIS_COLS = {0: (1, 2), 1: (2, 0), 2: (0, 1)}
_CYCLIC = ((0, 1, 2), (1, 2, 0), (2, 0, 1))
_EYE = np.eye(3)


def _is_zero(x) -> bool:
    return not isinstance(x, np.ndarray) and x == 0.0


def _cross_into(out: np.ndarray, x, y, s: np.ndarray) -> np.ndarray:
    """out = x × y for (3, T) x, y; ``s`` (T,) scratch."""
    for i, j, k in _CYCLIC:
        np.multiply(x[j], y[k], out=out[i])
        np.multiply(x[k], y[j], out=s)
        out[i] -= s
    return out


def _cross_acc(acc: np.ndarray, x, y, s: np.ndarray) -> None:
    """acc += x × y for (3, T) x, y; ``s`` (T,) scratch."""
    for i, j, k in _CYCLIC:
        np.multiply(x[j], y[k], out=s)
        acc[i] += s
        np.multiply(x[k], y[j], out=s)
        acc[i] -= s


def _mv_into(out: np.ndarray, R: np.ndarray, x, tmp: np.ndarray) -> np.ndarray:
    """out (3, T) = R (3, 3, T) · x, with x three constants or (T,) arrays (zeros skipped);
    ``tmp`` (3, T) scratch."""
    first = True
    for j in range(3):
        xj = x[j]
        if _is_zero(xj):
            continue
        if first:
            np.multiply(R[:, j], xj, out=out)
            first = False
        else:
            np.multiply(R[:, j], xj, out=tmp)
            out += tmp
    if first:
        out[...] = 0.0
    return out


def _mm(R: np.ndarray, M, tmp: np.ndarray) -> np.ndarray:
    """R (3, 3, T) · M, M a constant (3, 3) or columns M[j][k] of constants / (T,) arrays."""
    out = np.empty_like(R)
    for j in range(3):
        _mv_into(out[:, j], R, M[:, j] if isinstance(M, np.ndarray) else M[j], tmp)
    return out


def _quat_into(R: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Fill R (3, 3, T) with the rotations of wxyz quaternions q (4, T) (normalised here)."""
    w, x, y, z = q / np.sqrt(np.einsum("it,it->t", q, q))
    xx, yy, zz, xy, xz, yz, wx, wy, wz = x * x, y * y, z * z, x * y, x * z, y * z, w * x, w * y, w * z
    R[0, 0], R[0, 1], R[0, 2] = 1 - 2 * (yy + zz), 2 * (xy - wz), 2 * (xz + wy)
    R[1, 0], R[1, 1], R[1, 2] = 2 * (xy + wz), 1 - 2 * (xx + zz), 2 * (yz - wx)
    R[2, 0], R[2, 1], R[2, 2] = 2 * (xz - wy), 2 * (yz + wx), 1 - 2 * (xx + yy)
    return R


def _component_major(x: np.ndarray) -> bool:
    """Whether a (T, n) array has its columns contiguous (the transpose of a row-major (n, T)
    array, or a view of one's rows: walkers' GaitTrajectory qpos, qvel, qacc)."""
    return x.ndim == 2 and x.strides[0] == x.itemsize


class _Columns:
    """Contiguous copies of the columns ``cols`` of a (T, n) array, gathered in one pass (a
    strided column of a row-major (T, n) array costs a cache line per sample each time it is
    read). :meth:`canon` names one column for each set of identical ones (the walker drives
    e.g. its three trunk segments alike)."""

    def __init__(self, x: np.ndarray, cols: set[int] | None) -> None:
        """``cols`` may be None for a component-major ``x`` (:func:`_component_major`): its
        columns are contiguous rows of x.T already and are read in place, all of them."""
        if _component_major(x):
            self.block = x.T
            self.row = None
        else:
            cols = sorted(cols)
            self.block = x.T[cols]
            self.row = {c: r for r, c in enumerate(cols)}
        T = x.shape[0]
        self._probe = np.unique(np.array([0, T // 3, T // 2, (2 * T) // 3, T - 1]))
        self._canon: dict[int, int] = {}
        self._seen: dict[tuple, list[int]] = {}

    def __getitem__(self, c: int) -> np.ndarray:
        return self.block[c if self.row is None else self.row[c]]

    def rows(self, c: int, n: int) -> np.ndarray:
        """Columns c … c + n - 1 as an (n, T) view."""
        r = c if self.row is None else self.row[c]
        return self.block[r:r + n]

    def canon(self, c: int) -> int:
        """The first column seen whose values equal column ``c``'s exactly."""
        if c not in self._canon:
            col = self[c]
            same = self._seen.setdefault(tuple(col[self._probe].tolist()), [])
            self._canon[c] = next((o for o in same if np.array_equal(self[o], col)), c)
            if self._canon[c] == c:
                same.append(c)
        return self._canon[c]


class _Trig:
    """cos/sin of hinge angle columns, computed once per distinct column."""

    def __init__(self, qpos: _Columns) -> None:
        self.qpos, self.done = qpos, {}

    def __call__(self, qa: int) -> tuple[np.ndarray, np.ndarray]:
        key = self.qpos.canon(qa)
        if key not in self.done:
            # half-angle form: one tan instead of a cos and a sin (numpy's float64 tan is several
            # times faster than either); |error| ≤ a few 1e-16, also as the angle nears ±π
            t = np.tan(0.5 * self.qpos[key])
            inv = 2.0 / (1.0 + t * t)
            self.done[key] = (inv - 1.0, t * inv)
        return self.done[key]


def _cols_of_quat(q: list) -> list:
    """Columns of the rotations of wxyz quaternions given as four (T,) arrays (normalised here)."""
    w, x, y, z = q
    n = np.sqrt(w * w + x * x + y * y + z * z)
    w, x, y, z = w / n, x / n, y / n, z / n
    xx, yy, zz, xy, xz, yz, wx, wy, wz = x * x, y * y, z * z, x * y, x * z, y * z, w * x, w * y, w * z
    return [[1 - 2 * (yy + zz), 2 * (xy + wz), 2 * (xz - wy)],
            [2 * (xy - wz), 1 - 2 * (xx + zz), 2 * (yz + wx)],
            [2 * (xz + wy), 2 * (yz - wx), 1 - 2 * (xx + yy)]]


@dataclass
class FrameMotion:
    """Motion of a body-fixed frame over T samples (world frame unless stated). Poses-only results
    (:meth:`BodyChain.pose`, :func:`body_motions` without rates) leave the rate fields None."""

    pos_m: np.ndarray           # (T, 3) origin position
    rot: np.ndarray             # (T, 3, 3) frame -> world
    vel_mps: np.ndarray         # (T, 3) origin velocity
    acc_mps2: np.ndarray        # (T, 3) origin acceleration
    omega_rads: np.ndarray      # (T, 3) angular velocity, world frame
    alpha_rads2: np.ndarray     # (T, 3) angular acceleration, world frame
    time_s: np.ndarray | None = None  # (T,) when the samples are not those of the driving trajectory

    def shifted(self, offset_pos: np.ndarray, offset_rot: np.ndarray | None = None) -> FrameMotion:
        """The motion of a frame fixed to this one at ``offset_pos`` (3,), rotated by ``offset_rot`` (3, 3)."""
        r = self.rot @ np.asarray(offset_pos, float)
        w = self.omega_rads
        return FrameMotion(
            pos_m=self.pos_m + r,
            rot=self.rot if offset_rot is None else self.rot @ offset_rot,
            vel_mps=self.vel_mps + np.cross(w, r),
            acc_mps2=self.acc_mps2 + np.cross(self.alpha_rads2, r) + np.cross(w, np.cross(w, r)),
            omega_rads=w,
            alpha_rads2=self.alpha_rads2,
            time_s=self.time_s,
        )

    def imu(self, gravity_w: np.ndarray = np.array([0.0, 0.0, -9.80665])) -> tuple[np.ndarray, np.ndarray]:
        """(specific force, angular rate) in this frame: R^T (a - g), R^T ω (m/s², rad/s)."""
        f = np.einsum("tji,tj->ti", self.rot, self.acc_mps2 - gravity_w)
        return f, np.einsum("tji,tj->ti", self.rot, self.omega_rads)


def _coordinate_axis(axis: np.ndarray) -> tuple[int, float] | None:
    """(k, ±1) if ``axis`` is ±e_k exactly, else None."""
    nz = np.flatnonzero(axis)
    if nz.size == 1 and abs(abs(axis[nz[0]]) - 1.0) < 1e-12:
        return int(nz[0]), float(np.sign(axis[nz[0]]))
    return None


def _axis_angle_cols(axis: np.ndarray, c: np.ndarray, s: np.ndarray) -> list:
    """Columns of the rotations about a fixed unit ``axis`` (3,) with cos/sin (T,) (Rodrigues)."""
    K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    K2, omc = K @ K, 1.0 - c
    return [[_EYE[i, j] + K[i, j] * s + K2[i, j] * omc for i in range(3)] for j in range(3)]


class _State:
    """World pose and motion of the current frame over T samples, updated in place: position p,
    velocity v, acceleration a, angular velocity w, angular acceleration al (3, T); rotation R
    (3, 3, T). With ``poses_only`` only p and R are kept."""

    def __init__(self, T: int, poses_only: bool, blank: bool = False) -> None:
        """At rest at the world origin, or ``blank`` (uninitialised: a free joint comes first)."""
        new = np.empty if blank else np.zeros
        self.poses_only = poses_only
        self.R = new((3, 3, T))
        self.p = new((3, T))
        if not blank:
            self.R[0, 0] = self.R[1, 1] = self.R[2, 2] = 1.0
        self.v = self.a = self.w = self.al = None
        if not poses_only:
            self.v, self.a, self.w, self.al = new((4, 3, T))
        self.t = [np.empty((3, T)) for _ in range(3)]  # scratch
        self.s = np.empty(T)

    def copy(self) -> _State:
        out = _State.__new__(_State)
        out.poses_only, out.t, out.s = self.poses_only, self.t, self.s
        for name in ("R", "p", "v", "a", "w", "al"):
            x = getattr(self, name)
            setattr(out, name, None if x is None else x.copy())
        return out

    def offset(self, r: np.ndarray) -> None:
        """Move the origin by a constant ``r`` (3,) given in the current frame."""
        t0, t1, _ = self.t
        rw = _mv_into(t0, self.R, r, t1)
        self.p += rw
        if not self.poses_only:
            c1 = _cross_into(t1, self.w, rw, self.s)
            self.v += c1
            _cross_acc(self.a, self.al, rw, self.s)
            _cross_acc(self.a, self.w, c1, self.s)

    def turn(self, dw: np.ndarray, dal: np.ndarray) -> None:
        """Add a joint's angular velocity ``dw`` and acceleration ``dal`` (3, T), world frame."""
        self.al += dal
        _cross_acc(self.al, self.w, dw, self.s)
        self.w += dw

    def hinge(self, k: int, c: np.ndarray, s: np.ndarray, qd: np.ndarray | None, qdd: np.ndarray | None) -> None:
        """A hinge about the frame's own axis e_k: rates from the unchanged column k, then R mixes two columns."""
        R, (t0, t1, t2) = self.R, self.t
        u = R[:, k]
        if not self.poses_only:
            np.multiply(u, qd, out=t0)
            np.multiply(u, qdd, out=t1)
            self.turn(t0, t1)
        i, j = _AXIS_COLS[k]
        Ri, Rj = R[:, i], R[:, j]
        np.multiply(Ri, s, out=t1)
        np.multiply(Rj, s, out=t2)
        Ri *= c
        Ri += t2
        Rj *= c
        Rj -= t1

    def frame_motion(self, contiguous: bool = True) -> FrameMotion:
        """The state as a FrameMotion; ``contiguous=False`` leaves ``rot`` a (T, 3, 3) view of R."""
        rot = self.R.transpose(2, 0, 1)
        rot = np.ascontiguousarray(rot) if contiguous else rot
        if self.poses_only:
            return FrameMotion(self.p.T, rot, None, None, None, None)
        return FrameMotion(self.p.T, rot, self.v.T, self.a.T, self.w.T, self.al.T)


#: columns of qpos and of qvel/qacc each joint type reads, relative to its addresses
_QPOS_COLS = {_FREE: 7, _BALL: 4, _HINGE: 1, _SLIDE: 1}
_DOF_COLS = {_FREE: 6, _BALL: 3, _HINGE: 1, _SLIDE: 1}


def _compile(step: tuple) -> list[tuple]:
    """One body step as a list of elementary operations, decided once per chain:
    ('offset', r), ('rotate', Q), ('free', qa, da), ('slide', qa, da, axis),
    ('axis_hinge', qa, da, k, sign), ('hinge', qa, da, axis), ('ball', qa, da)."""
    body_pos, body_rot, joints = step
    ops: list[tuple] = []
    if np.any(body_pos):
        ops.append(("offset", np.array(body_pos, float)))
    if not np.array_equal(body_rot, _EYE):
        ops.append(("rotate", np.array(body_rot, float)))
    for jtype, qa, da, jpos, jaxis in joints:
        if jtype == _FREE:
            ops.append(("free", qa, da))
            continue
        if jtype == _SLIDE:
            ops.append(("slide", qa, da, np.array(jaxis, float)))
            continue
        anchor = np.array(jpos, float) if np.any(jpos) else None
        if anchor is not None:  # rotate about the anchor: move there, rotate, move back
            ops.append(("offset", anchor))
        if jtype == _BALL:
            ops.append(("ball", qa, da))
        elif (ca := _coordinate_axis(jaxis)) is not None:  # all CMU humanoid joints
            ops.append(("axis_hinge", qa, da) + ca)
        else:
            ops.append(("hinge", qa, da, np.array(jaxis, float)))
        if anchor is not None:
            ops.append(("offset", -anchor))
    return ops


def _plan(steps: list) -> list[list[tuple]]:
    """``steps`` compiled; what comes before a free joint (which sets the whole state) is dropped."""
    return _from_free([_compile(s) for s in steps])


def compile_step(step: tuple) -> list[tuple]:
    """One (body_pos, body_rot, joints) step of :attr:`BodyChain.steps` compiled (see
    :meth:`BodyChain.set_plan`)."""
    return _compile(step)


def _from_free(plan: list[list[tuple]]) -> list[list[tuple]]:
    """Compiled steps with what comes before the last free joint dropped (as :func:`_plan`)."""
    for n in range(len(plan) - 1, -1, -1):
        kinds = [op[0] for op in plan[n]]
        if "free" in kinds:
            last = len(kinds) - 1 - kinds[::-1].index("free")
            return [[] for _ in plan[:n]] + [plan[n][last:]] + plan[n + 1:]
    return plan


def _starts_free(plan: list[list[tuple]]) -> bool:
    first = next((ops for ops in plan if ops), [])
    return bool(first) and first[0][0] == "free"


def _gather(plan: list[list[tuple]], qpos: np.ndarray, qvel: np.ndarray | None, qacc: np.ndarray | None):
    """The columns of qpos, qvel, qacc that ``plan`` reads."""
    kinds = {"free": _FREE, "slide": _SLIDE, "axis_hinge": _HINGE, "hinge": _HINGE, "ball": _BALL}
    pc, dc = set(), set()
    for ops in plan:
        for op in ops:
            if op[0] in kinds:
                pc.update(range(op[1], op[1] + _QPOS_COLS[kinds[op[0]]]))
                dc.update(range(op[2], op[2] + _DOF_COLS[kinds[op[0]]]))
    qp = _Columns(qpos, pc)  # (pc, dc unused for component-major inputs)
    if qvel is None:
        return qp, None, None
    return qp, _Columns(qvel, dc), _Columns(qacc, dc)


def _apply(st: _State, ops: list[tuple], qpos: _Columns, qvel: _Columns | None, qacc: _Columns | None,
           trig: _Trig) -> None:
    """Advance ``st`` through one body's compiled operations."""
    moving = not st.poses_only
    for op in ops:
        kind = op[0]
        if kind == "axis_hinge":
            _, qa, da, k, sg = op
            c, s = trig(qa)
            qd, qdd = (qvel[da], qacc[da]) if moving else (None, None)
            if sg < 0:
                s = -s
                qd, qdd = (-qd, -qdd) if moving else (None, None)
            st.hinge(k, c, s, qd, qdd)
        elif kind == "offset":
            st.offset(op[1])
        elif kind == "rotate":
            st.R = _mm(st.R, op[1], st.t[0])
        elif kind == "free":
            _, qa, da = op
            st.p[...] = qpos.rows(qa, 3)
            _quat_into(st.R, qpos.rows(qa + 3, 4))
            if moving:
                st.v[...], st.a[...] = qvel.rows(da, 3), qacc.rows(da, 3)
                _mv_into(st.w, st.R, qvel.rows(da + 3, 3), st.t[0])
                _mv_into(st.al, st.R, qacc.rows(da + 3, 3), st.t[0])
        elif kind == "slide":
            _, qa, da, axis = op
            u = _mv_into(np.empty_like(st.p), st.R, axis, st.t[0])
            qs = qpos[qa]
            st.p += u * qs
            if moving:
                qd, qdd = qvel[da], qacc[da]
                wu = _cross_into(np.empty_like(u), st.w, u, st.s)  # u turns with the frame
                st.v += u * qd + wu * qs
                st.a += u * qdd + wu * (2 * qd)
                st.a += (_cross_into(np.empty_like(u), st.al, u, st.s) + _cross_into(np.empty_like(u), st.w, wu, st.s)) * qs
        elif kind == "hinge":
            _, qa, da, axis = op
            c, s = trig(qa)
            if moving:
                u = _mv_into(np.empty_like(st.p), st.R, axis, st.t[0])
                st.turn(u * qvel[da], u * qacc[da])
            st.R = _mm(st.R, _axis_angle_cols(axis, c, s), st.t[0])
        else:  # ball: qvel is the angular velocity in the child frame
            _, qa, da = op
            st.R = _mm(st.R, _cols_of_quat([qpos[qa], qpos[qa + 1], qpos[qa + 2], qpos[qa + 3]]), st.t[0])
            if moving:
                dw = _mv_into(np.empty_like(st.p), st.R, qvel.rows(da, 3), st.t[0])
                st.turn(dw, _mv_into(np.empty_like(st.p), st.R, qacc.rows(da, 3), st.t[0]))


def _walk(plan: list[list[tuple]], st: _State, qp: _Columns, qv: _Columns | None, qa: _Columns | None,
          trig: _Trig) -> None:
    """Advance ``st`` through the compiled steps ``plan``."""
    for ops in plan:
        _apply(st, ops, qp, qv, qa, trig)


#: operations :func:`_compiled_motion` runs (all a CMU humanoid chain needs); others: the numpy walk
_KERNEL_OPS = {"free": 0, "offset": 1, "rotate": 2, "axis_hinge": 3}
#: whether :meth:`BodyChain.motion` uses the compiled kernel where it can (tests switch it off
#: to compare with the numpy walk)
_COMPILED = True


def _compiled_motion(plan: list[list[tuple]], qp: _Columns, qv: _Columns | None, qa: _Columns | None, T: int,
                     contiguous: bool) -> FrameMotion:
    """:meth:`BodyChain.motion` by :func:`simgen.kernels.chain_motion` (in cache-sized blocks
    of samples); cos/sin of the hinge angles from one tan of the half angle per distinct angle
    column, as :class:`_Trig`. Without ``qv``, ``qa``: the poses only (as :meth:`BodyChain.pose`;
    the rate fields None)."""
    rates = qv is not None and qa is not None
    from simgen.kernels import chain_motion, half_angle_cos_sin   # (numba: imported on first use)

    ops = [op for step in plan for op in step]
    kinds = np.array([_KERNEL_OPS[op[0]] for op in ops], np.int64)
    iargs = np.zeros((len(ops), 4), np.int64)
    fargs = np.zeros((len(ops), 9))
    keys: dict[int, int] = {}
    for n, op in enumerate(ops):
        if op[0] == "axis_hinge":
            key = qp.canon(op[1])
            iargs[n] = (keys.setdefault(key, len(keys)), _row(qv, op[2]) if rates else 0, op[3], int(op[4]))
        elif op[0] == "free":
            iargs[n, :2] = (_row(qp, op[1]), _row(qv, op[2]) if rates else 0)
        elif op[0] == "offset":
            fargs[n, :3] = op[1]
        else:
            fargs[n] = np.asarray(op[1], float).ravel()
    cos, sin = np.empty((max(len(keys), 1), T)), np.empty((max(len(keys), 1), T))
    half_angle_cos_sin(qp.block, np.array([_row(qp, k) for k in keys], np.int64), cos, sin)
    R = np.empty((3, 3, T))
    p, v, a, w, al = np.empty((5, 3, T)) if rates else (np.empty((3, T)), *[np.empty((3, 0))] * 4)
    chain_motion(kinds, iargs, fargs, qp.block, qv.block if rates else qp.block, qa.block if rates else qp.block,
                 cos, sin, rates, R, p, v, a, w, al)
    rot = R.transpose(2, 0, 1)
    rot = np.ascontiguousarray(rot) if contiguous else rot
    if not rates:
        return FrameMotion(p.T, rot, None, None, None, None)
    return FrameMotion(p.T, rot, v.T, a.T, w.T, al.T)


def _row(cols: _Columns, c: int) -> int:
    """The row of ``cols.block`` holding column ``c``."""
    return c if cols.row is None else cols.row[c]


def _body_path(model, body: str | int) -> list[int]:
    """Body ids from the root's child down to ``body``."""
    import mujoco

    bid = body if isinstance(body, int) else mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, body)
    if bid < 0:
        raise KeyError(f"no body named {body!r} in the model")
    parent = model.body_parentid  # one wrapper for the walk (MjModel fields are views built per access)
    path = []
    while bid > 0:
        path.append(bid)
        bid = int(parent[bid])
    return path[::-1]


class BodyChain:
    """Exact batched kinematics of body ``body`` of ``model`` (an ``mujoco.MjModel``).

    ``steps`` holds one (body_pos (3,), body_rot (3, 3), joints) per body from the root down;
    callers may replace it by an equivalent list (simgen.attachments.base.phone_chain folds held
    joints and a fixed site offset into it).
    """

    def __init__(self, model, body: str | int) -> None:
        path = _body_path(model, body)
        self.path = path
        self.steps = []
        # each MjModel field read once (every access builds a new array view)
        jtype, jqadr, jdadr = model.jnt_type.tolist(), model.jnt_qposadr.tolist(), model.jnt_dofadr.tolist()
        jpos, jaxis = np.array(model.jnt_pos), np.array(model.jnt_axis)
        jadr, jnum = model.body_jntadr.tolist(), model.body_jntnum.tolist()
        bpos, bquat = np.array(model.body_pos), np.array(model.body_quat)
        for b in path:
            joints = [(jtype[j], jqadr[j], jdadr[j], jpos[j].copy(), jaxis[j].copy())
                      for j in range(jadr[b], jadr[b] + jnum[b])] if jnum[b] > 0 else []
            self.steps.append((bpos[b].copy(), _quat_to_mat(bquat[b].copy()), joints))
        self.body_id = path[-1] if path else 0

    @property
    def plan(self) -> list[list[tuple]]:
        """``steps`` compiled to elementary operations (recompiled when ``steps`` is replaced)."""
        cached = getattr(self, "_plan", None)
        if cached is None or cached[0] is not self.steps or cached[1] != len(self.steps):
            cached = self._plan = (self.steps, len(self.steps), _plan(self.steps))
        return cached[2]

    def columns(self, qpos: np.ndarray, qvel: np.ndarray, qacc: np.ndarray) -> tuple:
        """The columns of qpos, qvel, qacc (T, n) that the joints of ``steps`` read, gathered once
        as contiguous rows, for :meth:`motion` (also of a chain with fewer joints: a folded one).
        Component-major inputs (walkers' GaitTrajectory) are read in place: nothing to gather."""
        if all(_component_major(x) for x in (qpos, qvel, qacc)):
            return _Columns(qpos, None), _Columns(qvel, None), _Columns(qacc, None)
        return _gather(_plan(self.steps), qpos, qvel, qacc)

    def set_plan(self, compiled: list[list[tuple]]) -> None:
        """Give the current ``steps`` compiled one by one (:func:`compile_step`), when the
        caller has them already (e.g. those of a chain it extends by a step)."""
        self._plan = (self.steps, len(self.steps), _from_free(compiled))

    def motion(self, qpos: np.ndarray, qvel: np.ndarray, qacc: np.ndarray, columns: tuple | None = None,
               contiguous: bool = True) -> FrameMotion:
        """Motion of the body frame for (T, nq), (T, nv), (T, nv) trajectories; ``columns``: their
        columns already gathered by :meth:`columns` (of this chain or of one with more joints);
        ``contiguous=False``: ``rot`` may be a strided view (saves a copy for a caller that only reads it)."""
        plan = self.plan
        qp, qv, qa = _gather(plan, qpos, qvel, qacc) if columns is None else columns
        if _COMPILED and all(op[0] in _KERNEL_OPS for ops in plan for op in ops):
            return _compiled_motion(plan, qp, qv, qa, qpos.shape[0], contiguous)
        st = _State(qpos.shape[0], False, _starts_free(plan))
        _walk(plan, st, qp, qv, qa, _Trig(qp))
        return st.frame_motion(contiguous)

    def pose(self, qpos: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(position (T, 3) m, rotation (T, 3, 3) body -> world) for a (T, nq) trajectory: the
        poses of :meth:`motion`, without computing velocities and accelerations."""
        plan = self.plan
        qp, _, _ = _gather(plan, qpos, None, None)
        if _COMPILED and all(op[0] in _KERNEL_OPS for ops in plan for op in ops):
            fm = _compiled_motion(plan, qp, None, None, qpos.shape[0], True)
            return fm.pos_m, fm.rot
        st = _State(qpos.shape[0], True, _starts_free(plan))
        _walk(plan, st, qp, None, None, _Trig(qp))
        fm = st.frame_motion()
        return fm.pos_m, fm.rot

    def site_motion(self, model, site: str, qpos: np.ndarray, qvel: np.ndarray, qacc: np.ndarray) -> FrameMotion:
        """Motion of a site of this body (its offset read from ``model``)."""
        import mujoco

        sid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, site)
        if sid < 0 or int(model.site_bodyid[sid]) != self.body_id:
            raise KeyError(f"site {site!r} is not on body {self.body_id}")
        return self.motion(qpos, qvel, qacc).shifted(model.site_pos[sid], _quat_to_mat(np.array(model.site_quat[sid])))


def body_motions(model, bodies: list[str], qpos: np.ndarray, qvel: np.ndarray | None = None,
                 qacc: np.ndarray | None = None) -> dict[str, FrameMotion]:
    """:meth:`BodyChain.motion` of several bodies of ``model`` at once, each stretch of path from
    the root that they share walked once. Without ``qvel`` and ``qacc`` only the poses are
    computed (``pos_m``, ``rot``; the other fields are None), as by :meth:`BodyChain.pose`."""
    poses_only = qvel is None or qacc is None
    chains = [BodyChain(model, name) for name in bodies]
    qp, qv, qa = _gather([ops for c in chains for ops in c.plan], qpos, None if poses_only else qvel, qacc)
    trig = _Trig(qp)

    def common(x: list[int], y: list[int]) -> int:
        n = 0
        while n < min(len(x), len(y)) and x[n] == y[n]:
            n += 1
        return n

    saved: dict[tuple[int, ...], _State] = {}
    out = {}
    for i, (name, chain) in enumerate(zip(bodies, chains)):
        path = chain.path
        n = max((k for k in range(len(path) + 1) if tuple(path[:k]) in saved), default=0)
        st = saved[tuple(path[:n])].copy() if n else _State(qpos.shape[0], poses_only, _starts_free(chain.plan))
        keep = max((common(path, c.path) for c in chains[i + 1:]), default=0)  # shared with a later body
        if keep > n:
            _walk(chain.plan[n:keep], st, qp, qv, qa, trig)
            saved[tuple(path[:keep])] = st.copy()
            n = keep
        _walk(chain.plan[n:], st, qp, qv, qa, trig)
        out[name] = st.frame_motion()
    return out
