"""Walking paths: random walks in the motion-capture room, office corridor networks, real paths.

A generated path is a :class:`HeadingPath`: the heading as a C2 function of arclength (straight
segments joined by turns whose heading follows a quintic smoothstep, so curvature and its
derivative are continuous). The walker takes every turn step by step along it. A real path is a
:class:`TimedPath` (position and speed given over time, e.g. an OxIOD Vicon track).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from walkers.errors import WalkerError

#: OxIOD's Vicon room is about 5 m x 8 m (Chen et al. 2018, arXiv:1809.07491, Sec. IV).
VICON_ROOM_M = (5.0, 8.0)
#: Tightest turn the walker takes: heading rate peak over path length, 1/m.
MAX_CURVATURE_PER_M = 1.0 / 0.35


def smoothstep5(u: np.ndarray) -> np.ndarray:
    """Quintic smoothstep 10u^3 - 15u^4 + 6u^5 on [0, 1] (zero 1st/2nd derivative at both ends)."""
    u = np.clip(u, 0.0, 1.0)
    return u * u * u * (10.0 + u * (-15.0 + 6.0 * u))


@dataclass(frozen=True)
class HeadingPath:
    """A planar path, heading(s) piecewise: straight (dtheta 0) or quintic turn over seg_len."""

    start_xy: np.ndarray
    seg_s0: np.ndarray
    seg_len: np.ndarray
    seg_theta0: np.ndarray
    seg_dtheta: np.ndarray
    name: str = "path"
    bounds_m: tuple[float, float, float, float] | None = None  # xmin, xmax, ymin, ymax

    @property
    def length_m(self) -> float:
        return float(self.seg_s0[-1] + self.seg_len[-1])

    def heading(self, s_m: np.ndarray) -> np.ndarray:
        """Heading (rad, from +x towards +y) at arclengths ``s_m``; constant past the end."""
        s = np.asarray(s_m, dtype=float)
        i = np.clip(np.searchsorted(self.seg_s0, s, side="right") - 1, 0, len(self.seg_s0) - 1)
        u = (s - self.seg_s0[i]) / self.seg_len[i]
        return self.seg_theta0[i] + self.seg_dtheta[i] * smoothstep5(u)

    def xy(self, s_m: np.ndarray, ds_m: float = 0.005) -> np.ndarray:
        """Positions (m) at sorted arclengths ``s_m`` (numerical integration of the heading)."""
        s = np.asarray(s_m, dtype=float)
        grid = np.arange(0.0, float(s.max()) + 2 * ds_m, ds_m)
        th = self.heading(grid)
        d = np.stack([np.cos(th), np.sin(th)], -1)
        cum = np.concatenate([np.zeros((1, 2)), np.cumsum(0.5 * (d[1:] + d[:-1]) * ds_m, axis=0)])
        return self.start_xy + np.stack([np.interp(s, grid, cum[:, 0]), np.interp(s, grid, cum[:, 1])], -1)


@dataclass(frozen=True)
class TimedPath:
    """A path given over time (real recordings): positions, heading and speed at ``time_s``."""

    time_s: np.ndarray
    xy_m: np.ndarray
    heading_rad: np.ndarray
    speed_mps: np.ndarray
    name: str = "real"


def _turn_length(dtheta: float, max_curvature_per_m: float = MAX_CURVATURE_PER_M) -> float:
    # Peak curvature of a quintic-smoothstep turn is 1.875 |dtheta| / length.
    return max(0.5, 1.875 * abs(dtheta) / max_curvature_per_m)


_S5_CACHE: dict[int, np.ndarray] = {}


def _turn_displacement(theta0: float, dtheta: float, length: float, n: int = 64) -> np.ndarray:
    """(dx, dy) m of a quintic turn by ``dtheta`` rad over ``length`` m from heading ``theta0``
    (mid-point rule over ``n`` points)."""
    s5 = _S5_CACHE.get(n)
    if s5 is None:
        s5 = _S5_CACHE[n] = smoothstep5((np.arange(n) + 0.5) / n)
    from walkers.kernels import turn_displacement   # (numba: imported on first use)

    return np.array(turn_displacement(float(theta0), float(dtheta), float(length), s5))


class _Builder:
    def __init__(self, xy: np.ndarray, theta: float, max_curvature_per_m: float = MAX_CURVATURE_PER_M) -> None:
        self.kappa = float(max_curvature_per_m)
        self.xy0 = np.asarray(xy, float)
        self.xy = self.xy0.copy()
        self.theta = float(theta)
        self.s = 0.0
        self.rows: list[tuple[float, float, float, float]] = []
        self.row_xy: list[np.ndarray] = []       # position at the start of each row

    def straight(self, length: float) -> None:
        if length > 1e-6:
            self.rows.append((self.s, length, self.theta, 0.0))
            self.row_xy.append(self.xy)
            self.xy = self.xy + length * np.array([np.cos(self.theta), np.sin(self.theta)])
            self.s += length

    def turn(self, dtheta: float) -> None:
        length = _turn_length(dtheta, self.kappa)
        self.rows.append((self.s, length, self.theta, dtheta))
        self.row_xy.append(self.xy)
        self.xy = self.xy + _turn_displacement(self.theta, dtheta, length)
        self.theta += dtheta
        self.s += length

    def back_points(self, max_back_m: float, step_m: float, first_row: int = 0) -> list[tuple[int, float]]:
        """Points where the path so far could be cut, going back at most ``max_back_m`` from its
        end and not before row ``first_row``: (row, length kept of that row); inside straights
        every ``step_m``, else at the start of a turn."""
        out: list[tuple[int, float]] = [(len(self.rows), 0.0)]
        back = 0.0
        for i in range(len(self.rows) - 1, first_row - 1, -1):
            _, length, _, dth = self.rows[i]
            if dth == 0.0:
                for keep in np.arange(length - step_m, 0.0, -step_m):
                    if back + length - keep > max_back_m:
                        return out
                    out.append((i, float(keep)))
            back += length
            if back > max_back_m:
                break
            out.append((i, 0.0))
        return out

    def cut_at(self, row: int, keep_m: float) -> tuple[np.ndarray, float]:
        """Position and heading where :meth:`back_points` ``(row, keep_m)`` lies (no change)."""
        if row >= len(self.rows):
            return self.xy, self.theta
        th = self.rows[row][2]
        return self.row_xy[row] + keep_m * np.array([math.cos(th), math.sin(th)]), th

    def truncate(self, row: int, keep_m: float) -> None:
        """Drop the path past :meth:`back_points` ``(row, keep_m)``."""
        if row >= len(self.rows):
            return
        self.s, _, self.theta, _ = self.rows[row]
        self.xy = self.row_xy[row]
        del self.rows[row:], self.row_xy[row:]
        self.straight(keep_m)

    def build(self, name: str, bounds) -> HeadingPath:
        a = np.array(self.rows, dtype=float)
        return HeadingPath(self.xy0, a[:, 0], a[:, 1], a[:, 2], a[:, 3], name=name, bounds_m=bounds)


def _arc_points(xy, theta, dtheta, n=16) -> np.ndarray:
    length = _turn_length(dtheta)
    u = (np.arange(n) + 0.5) / n
    th = theta + dtheta * smoothstep5(u)
    step = length / n
    return xy + np.cumsum(np.stack([np.cos(th), np.sin(th)], -1) * step, axis=0)


def _arc_points_many(xy: np.ndarray, theta: float, dthetas: np.ndarray, n: int = 16,
                     max_curvature_per_m: float | np.ndarray = MAX_CURVATURE_PER_M) -> np.ndarray:
    """Points along quintic turns by each of ``dthetas`` (with scalar or per-turn peak curvature)
    from (xy, theta): (len, n, 2)."""
    length = np.maximum(0.5, 1.875 * np.abs(dthetas) / max_curvature_per_m)
    u = (np.arange(n) + 0.5) / n
    th = theta + dthetas[:, None] * smoothstep5(u)[None, :]
    step = (length / n)[:, None]
    return xy + np.stack([np.cumsum(np.cos(th) * step, axis=1), np.cumsum(np.sin(th) * step, axis=1)], -1)


#: smoothstep5 at the 16 mid-points of a turn (the sampling of :func:`_arc_points_many`).
_ARC_S5 = smoothstep5((np.arange(16) + 0.5) / 16)


def _arc_candidates(xy: np.ndarray, theta: float, dthetas: np.ndarray, max_curvature_per_m: np.ndarray,
                    lo: np.ndarray, hi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """For the turns of :func:`_arc_points_many` (n = 16): the least clearance of their points
    inside the box [lo, hi] (negative: outside) and the free run ahead of their end points,
    with the same arithmetic as from the (len, 16, 2) points (a compiled loop:
    :func:`walkers.kernels.arc_candidates`)."""
    from walkers.kernels import arc_candidates   # (numba: imported on first use)

    inside, ahead = np.empty(dthetas.size), np.empty(dthetas.size)
    kap = np.asarray(max_curvature_per_m, float)
    arc_candidates(float(xy[0]), float(xy[1]), float(theta), np.ascontiguousarray(dthetas, float),
                   np.full(dthetas.size, float(kap)) if kap.ndim == 0 else np.ascontiguousarray(kap), _ARC_S5,
                   float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1]), inside, ahead)
    return inside, ahead


def _arcs_from(xy: np.ndarray, theta: np.ndarray, dtheta: float, max_curvature_per_m: float,
               lo: np.ndarray, hi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """:func:`_arc_candidates` for one turn ``dtheta`` from each of the points ``xy`` (len, 2)
    with headings ``theta`` (len,)."""
    length = max(0.5, 1.875 * abs(dtheta) / max_curvature_per_m)
    th = theta[:, None] + dtheta * _ARC_S5[None, :]
    px = xy[:, :1] + np.cumsum(np.cos(th) * (length / 16), axis=1)
    py = xy[:, 1:] + np.cumsum(np.sin(th) * (length / 16), axis=1)
    inside = np.minimum(np.minimum((px - lo[0]).min(axis=1), (py - lo[1]).min(axis=1)),
                        np.minimum((hi[0] - px).min(axis=1), (hi[1] - py).min(axis=1)))
    return inside, _free_run_many(np.stack([px[:, -1], py[:, -1]], -1), theta + dtheta, lo, hi)


def _free_run_many(xy: np.ndarray, theta: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Distance from each point along each heading to the box [lo, hi]: (len,)."""
    u = np.stack([np.cos(theta), np.sin(theta)], -1)
    # the wall ahead along each axis (hi moving up, lo moving down; none when |u| <= 1e-9)
    bound = np.where(u > 0.0, hi, lo) - xy
    t = np.divide(bound, u, out=np.full(u.shape, np.inf), where=np.abs(u) > 1e-9)
    return t.min(axis=1)


#: Fallback turns of :func:`vicon_room`: any heading change, started up to this far (m) back
#: along the path already built, at points this far apart.
_FALLBACK_DTHETAS = np.linspace(-np.pi, np.pi, 73)
_FALLBACK_BACK_M = 8.0
_FALLBACK_STEP_M = 0.15
#: Radius (m) of the last-resort turn when no fallback start fits (rare: ~1 in 20 trolley paths of 100 m).
_LAST_RESORT_RADIUS_M = 0.3


def _arc_fallback(b: _Builder, kappa: float, lo: np.ndarray, hi: np.ndarray, first_row: int,
                  ahead_m: float) -> tuple[np.ndarray, np.ndarray] | None:
    """Cut the path of ``b`` back (not before row ``first_row``) to the latest point from where
    a turn of peak curvature ``kappa`` (1/m) by some angle fits in the box [lo, hi] with
    ``ahead_m`` of free run after it; return the angles and curvatures of the fitting turns,
    best first (None, and ``b`` unchanged, if none fits within _FALLBACK_BACK_M).

    The turn keeps the walker's tightest radius instead of pivoting at full speed: a 0.3 m
    radius at 0.75 m/s is ~1.9 m/s^2 of centripetal acceleration, while walking people keep
    turns gentle by turning earlier or slowing down (walking speed falls as path curvature
    rises: Hicheur et al. 2005, "Velocity and curvature in human locomotion along complex curved
    paths: a comparison with hand movements", Exp Brain Res 162:145-154), and the OxIOD trolley
    turns have a centripetal-acceleration 99th percentile of 0.6-0.75 m/s^2
    (../shared/data/oxiod)."""
    dths = _FALLBACK_DTHETAS
    kap = np.full(dths.size, kappa)
    for row, keep in b.back_points(_FALLBACK_BACK_M, _FALLBACK_STEP_M, first_row):
        xy, th = b.cut_at(row, keep)
        inside, ahead = _arc_candidates(xy, th, dths, kap, lo, hi)
        good = np.flatnonzero((inside >= 0.0) & (ahead > ahead_m))
        if good.size:
            # and the walker can turn back at the next wall (no dead end in a corner)
            end = _arc_points_many(xy, th, dths[good], 16, kappa)[:, -1]
            th1 = th + dths[good]
            at = end + (ahead[good] - ahead_m)[:, None] * np.stack([np.cos(th1), np.sin(th1)], -1)
            ok = np.zeros(good.size, bool)
            for back in (np.pi, -np.pi):
                ins2, ahead2 = _arcs_from(at, th1, back, kappa, lo, hi)
                ok |= (ins2 >= 0.0) & (ahead2 > 1.2)
            good = good[ok]
        if good.size:
            score = np.minimum(ahead, 3.0) - 0.05 * np.abs(dths)
            b.truncate(row, keep)
            return dths[good[np.argsort(-score[good])]], kap[good]
    return None


#: :func:`vicon_room`: the signs of its candidate turns, and the chunks they are tried in
_SIGNS = np.array([-1.0, 1.0])
_CANDIDATE_CHUNKS = ((0, 6), (6, 48))


def vicon_room(length_m: float, rng: np.random.Generator, size_m: tuple[float, float] = VICON_ROOM_M,
               margin_m: float = 0.7, turn_radius_m: float = 1.0 / MAX_CURVATURE_PER_M,
               wander_rad: float = 0.4, pivot_radius_m: float | None = 0.3) -> HeadingPath:
    """Random walk of ``length_m`` in a room ``size_m`` (x, y extent from the origin corner).

    The walker goes straight until close to a wall, then turns (mostly turning back, as in the
    OxIOD recordings) so that the turn and the next straight stay ``margin_m`` inside the walls.
    ``turn_radius_m``: the tightest radius of a turn (a pushed trolley needs wide turns);
    ``wander_rad``: standard deviation of the small heading changes along a straight (0: none).
    Where no usual turn fits (an oblique approach near a corner) a walker pivots: a turn of
    ``pivot_radius_m`` where it stands (people step-turn on the spot); with ``None`` (a pushed
    trolley cannot pivot) the turn keeps ``turn_radius_m`` and starts earlier instead.
    """
    w, d = size_m
    kappa = 1.0 / turn_radius_m
    lo = np.array([margin_m, margin_m])
    hi = np.array([w - margin_m, d - margin_m])
    b = _Builder(rng.uniform(lo + 0.5, hi - 0.5), rng.uniform(-np.pi, np.pi), kappa)

    lo_f, hi_f = [float(x) for x in lo], [float(x) for x in hi]

    def free_run(xy, theta) -> float:
        """Distance from ``xy`` along ``theta`` to the inner box (scalar arithmetic, as numpy's)."""
        best = np.inf
        for i, ui in enumerate((math.cos(theta), math.sin(theta))):
            if ui > 1e-9:
                best = min(best, (hi_f[i] - float(xy[i])) / ui)
            elif ui < -1e-9:
                best = min(best, (lo_f[i] - float(xy[i])) / ui)
        return best

    # forward room a turn needs: a quintic turn's mean radius is 1.875× its tightest radius
    reserve = max(0.6, 1.875 * turn_radius_m * 1.15)
    guard = 0
    fallback_row = 0                       # the path is not cut back before this row
    while b.s < length_m:
        guard += 1
        if guard > 100000:  # pragma: no cover
            raise WalkerError("vicon_room: could not build a path inside the room")
        run = free_run(b.xy, b.theta) - reserve
        if wander_rad > 0 and run > 2.0:
            # people do not walk dead straight: a gentle change of heading every metre or so
            # (OxIOD handheld turn-rate median 0.45–0.5 rad/s while walking; ../shared/data/oxiod)
            b.straight(rng.uniform(0.6, 1.2))
            dth = min(max(float(rng.normal(0.0, wander_rad)), -2 * wander_rad), 2 * wander_rad)
            end = b.xy + _turn_displacement(b.theta, dth, _turn_length(dth, b.kappa))
            e0, e1 = float(end[0]), float(end[1])
            if (min(e0 - lo_f[0], e1 - lo_f[1], hi_f[0] - e0, hi_f[1] - e1) > 0.0
                    and free_run(end, b.theta + dth) > 1.5 + reserve):
                b.turn(dth)  # only a wander that leaves room ahead and stays inside
            continue
        run_len = 0.0
        if run > 0.05:
            run_len = run if run < 2.0 else rng.uniform(0.7, 1.0) * run
        # 48 candidate turns, evaluated together: mostly turning back (as in OxIOD), else 60-120 deg,
        # each with its own tightest radius between turn_radius_m and 1.6 × turn_radius_m.
        sign = _SIGNS[rng.integers(0, 2, size=48)]  # (the draws of rng.choice([-1.0, 1.0], size=48))
        back = rng.random(48) < 0.65
        dths = sign * np.where(back, np.pi + rng.normal(0.0, 0.35, 48), rng.uniform(np.pi / 3, 2 * np.pi / 3, 48))
        kap = kappa / rng.uniform(1.0, 1.6, 48)
        kap[::2] = kappa  # half the candidates at the tightest radius, so a turn that fits always exists
        b.straight(run_len)
        # only the first candidate that fits is taken: try the first few, then the rest
        # (each candidate's numbers do not depend on which others are evaluated with it)
        good = np.empty(0, np.intp)
        for c0, c1 in _CANDIDATE_CHUNKS:
            inside, ahead = _arc_candidates(b.xy, b.theta, dths[c0:c1], kap[c0:c1], lo, hi)  # 16 points along each
            good = c0 + np.flatnonzero((inside >= 0.0) & (ahead > 1.2))
            if good.size:
                break
        if good.size:
            dths, kap = dths[good], kap[good]
        else:
            # Nothing of the usual kind fits (an oblique approach near a corner): turn earlier,
            # by any angle, never tighter than turn_radius_m (see _arc_fallback); the path is
            # never cut back past an earlier such turn (no cycles).
            found = None if pivot_radius_m is not None else _arc_fallback(b, kappa, lo, hi, fallback_row, reserve)
            if found is None and pivot_radius_m is None and b.s < 1.5:
                # at the start, facing a corner: start facing the longest free run instead
                heads = b.rows[0][2] + _FALLBACK_DTHETAS if b.rows else b.theta + _FALLBACK_DTHETAS
                start = b.row_xy[0] if b.rows else b.xy
                b = _Builder(start, float(heads[np.argmax(_free_run_many(
                    np.broadcast_to(start, (heads.size, 2)), heads, lo, hi))]), kappa)
                continue
            if found is not None:
                dths, kap = found
            else:  # a pivot, or (rare for a trolley) no earlier start fits: a tight turn here, walls first
                dths = _FALLBACK_DTHETAS
                kap = np.full(dths.size, max(kappa, 1.0 / (pivot_radius_m or _LAST_RESORT_RADIUS_M)))
                inside, ahead = _arc_candidates(b.xy, b.theta, dths, kap, lo, hi)
                score = np.minimum(inside, 0.0) * 10.0 + np.minimum(ahead, 3.0) - 0.05 * np.abs(dths)
                ok = (inside >= 0.0) & (ahead > 1.2)
                order = np.lexsort((-score, ~ok))
                dths, kap = dths[order], kap[order]
            fallback_row = len(b.rows) + 1
        b.kappa = float(kap[0])
        b.turn(float(dths[0]))
        b.kappa = kappa
    return b.build("vicon-room", (0.0, w, 0.0, d))


@dataclass(frozen=True)
class CorridorNetwork:
    """Corridor centre lines as a graph: node positions (m) and undirected edges."""

    nodes_xy: np.ndarray
    edges: tuple[tuple[int, int], ...]
    width_m: float
    size_m: tuple[float, float]

    @property
    def area_m2(self) -> float:
        return self.size_m[0] * self.size_m[1]


def office_network(floor: int) -> CorridorNetwork:
    """Floor 1: 55 m x 30 m (1650 m^2); floor 2: 55 m x 45 m (2475 m^2). 2 m wide corridors.

    A ring corridor 3 m inside the outer walls plus cross corridors joining opposite sides.
    """
    if floor not in (1, 2):
        raise WalkerError(f"office floor must be 1 or 2, got {floor!r}")
    w, d = (55.0, 30.0) if floor == 1 else (55.0, 45.0)
    xs = [3.0, 20.0, 35.0, 52.0]
    ys = [3.0, 27.0] if floor == 1 else [3.0, 22.5, 42.0]
    nodes = [(x, y) for y in ys for x in xs]
    idx = {p: i for i, p in enumerate(nodes)}
    edges = []
    for y in ys:
        for a, c in zip(xs[:-1], xs[1:]):
            edges.append((idx[(a, y)], idx[(c, y)]))
    for x in xs:
        for a, c in zip(ys[:-1], ys[1:]):
            edges.append((idx[(x, a)], idx[(x, c)]))
    return CorridorNetwork(np.array(nodes), tuple(edges), 2.0, (w, d))


def office_floor(floor: int, length_m: float, rng: np.random.Generator) -> HeadingPath:
    """Random walk of ``length_m`` along the corridors of office ``floor`` (1 or 2).

    At each junction the walker picks a corridor at random (never straight back) and rounds the
    corner so that its path meets the next corridor's centre line (offset by a lateral lane).
    """
    net = office_network(floor)
    nbr: dict[int, list[int]] = {i: [] for i in range(len(net.nodes_xy))}
    for a, c in net.edges:
        nbr[a].append(c)
        nbr[c].append(a)
    cur = int(rng.integers(len(net.nodes_xy)))
    prev = -1
    seq = [cur]
    total = 0.0
    while total < length_m + 60.0:
        options = [n for n in nbr[cur] if n != prev] or nbr[cur]
        nxt = int(rng.choice(options))
        total += float(np.linalg.norm(net.nodes_xy[nxt] - net.nodes_xy[cur]))
        prev, cur = cur, nxt
        seq.append(cur)
    pts = net.nodes_xy[seq]
    dirs = np.diff(pts, axis=0)
    lens = np.linalg.norm(dirs, axis=1)
    thetas = np.arctan2(dirs[:, 1], dirs[:, 0])
    b = _Builder(pts[0], thetas[0])
    carry = 0.0  # arclength already used at the start of the current corridor
    for i in range(len(lens)):
        if i + 1 < len(lens):
            dth = float(np.angle(np.exp(1j * (thetas[i + 1] - thetas[i]))))
        else:
            dth = 0.0
        if abs(dth) < 1e-6:
            b.straight(lens[i] - carry)
            carry = 0.0
            continue
        length = _turn_length(dth)
        disp = _turn_displacement(thetas[i], dth, length)
        u1 = np.array([np.cos(thetas[i]), np.sin(thetas[i])])
        u2 = np.array([np.cos(thetas[i + 1]), np.sin(thetas[i + 1])])
        c1, c2 = np.linalg.solve(np.stack([u1, u2], 1), disp)  # disp = c1 u1 + c2 u2
        b.straight(lens[i] - carry - c1)
        b.turn(dth)
        carry = c2
    return b.build(f"office-floor{floor}", (0.0, net.size_m[0], 0.0, net.size_m[1]))


def _lowpass(x: np.ndarray, rate_hz: float, cutoff_hz: float) -> np.ndarray:
    from scipy.ndimage import gaussian_filter1d

    sigma = rate_hz / (2 * np.pi * cutoff_hz)  # Gaussian with -3 dB near cutoff
    return gaussian_filter1d(x, sigma, axis=0, mode="nearest")


def from_xy(time_s: np.ndarray, xy_m: np.ndarray, name: str = "real", cutoff_hz: float = 0.6,
            max_speed_mps: float = 5.0) -> TimedPath:
    """A :class:`TimedPath` following a recorded horizontal track (e.g. OxIOD Vicon, 100 Hz).

    Samples implying more than ``max_speed_mps`` (single-frame glitches) are replaced by
    interpolation; the track is low-passed at ``cutoff_hz`` to remove the per-step sway of the
    tracked phone; heading comes from the smoothed velocity and is held while standing.
    """
    t = np.asarray(time_s, dtype=float)
    xy = np.asarray(xy_m, dtype=float)
    if t.ndim != 1 or xy.shape != (t.size, 2) or t.size < 20:
        raise WalkerError(f"{name}: a real path needs time (T,) and xy (T, 2) with T >= 20, "
                          f"got {t.shape} and {xy.shape}")
    if not np.all(np.isfinite(xy)) or np.any(np.diff(t) <= 0):
        raise WalkerError(f"{name}: real path has non-finite positions or non-increasing time")
    dt = np.diff(t)
    good = np.ones(t.size, bool)
    for _ in range(3):  # glitches: remove samples whose jump from the last good one is too fast
        idx = np.flatnonzero(good)
        v = np.linalg.norm(np.diff(xy[idx], axis=0), axis=1) / np.diff(t[idx])
        bad = idx[1:][v > max_speed_mps]
        if bad.size == 0:
            break
        good[bad] = False
    idx = np.flatnonzero(good)
    xy = np.stack([np.interp(t, t[idx], xy[idx, 0]), np.interp(t, t[idx], xy[idx, 1])], -1)
    rate = 1.0 / float(np.median(dt))
    xy_s = _lowpass(xy, rate, cutoff_hz)
    vel = np.gradient(xy_s, t, axis=0)
    speed = np.linalg.norm(vel, axis=1)
    # Heading from the velocity smoothed further, weighted so that standing holds the heading.
    vel_h = _lowpass(vel, rate, cutoff_hz * 0.5)
    moving = np.linalg.norm(vel_h, axis=1) > 0.15
    heading = np.unwrap(np.arctan2(vel_h[:, 1], vel_h[:, 0]))
    if moving.sum() >= 2 and not moving.all():
        heading = np.interp(t, t[moving], np.unwrap(heading[moving]))
    heading = _lowpass(heading, rate, cutoff_hz)
    return TimedPath(t - t[0], xy_s, heading, speed, name=name)
