"""Paths: the room walk respects the walls, office networks have the stated areas, and the walker
follows real OxIOD paths (shared ground-truth files) within 0.1 m RMSE."""
from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

import walkers
from walkers import paths

ROOT = Path(__file__).resolve().parent.parent
OXIOD = Path(os.environ.get("OXIOD_ROOT", ROOT.parent / "shared" / "data" / "oxiod"))
VI_FILES = sorted(OXIOD.glob("**/syn/vi*.csv")) if OXIOD.is_dir() else []


def test_room_walk_stays_inside_and_turns_at_walls() -> None:
    p = paths.vicon_room(300.0, np.random.default_rng(0))
    s = np.linspace(0, p.length_m, 20000)
    xy = p.xy(s)
    assert xy[:, 0].min() > 0.25 and xy[:, 0].max() < 4.75
    assert xy[:, 1].min() > 0.25 and xy[:, 1].max() < 7.75
    big_turns = np.abs(p.seg_dtheta) > np.pi / 2
    assert big_turns.sum() >= 20                       # turns back at the walls


def test_trolley_room_walk_never_pivots() -> None:
    """A pushed trolley cannot pivot: where no usual turn fits it turns earlier, keeping its
    0.8 m tightest radius (centripetal acceleration ~0.6 m/s^2 at 0.7 m/s), inside the walls."""
    for seed in range(5):
        p = paths.vicon_room(200.0, np.random.default_rng(seed), turn_radius_m=0.8, pivot_radius_m=None)
        xy = p.xy(np.linspace(0, p.length_m, 20000))
        assert xy[:, 0].min() > 0.25 and xy[:, 0].max() < 4.75
        assert xy[:, 1].min() > 0.25 and xy[:, 1].max() < 7.75
        turns = p.seg_dtheta != 0
        peak_curvature = 1.875 * np.abs(p.seg_dtheta[turns]) / p.seg_len[turns]
        assert peak_curvature.max() <= 1.0 / 0.8 + 1e-9
        assert (np.abs(p.seg_dtheta) > np.pi / 2).sum() >= 20


@pytest.mark.parametrize("floor, area", [(1, 1650.0), (2, 2475.0)])
def test_office_networks(floor: int, area: float) -> None:
    net = paths.office_network(floor)
    assert net.area_m2 == area
    p = paths.office_floor(floor, 400.0, np.random.default_rng(floor))
    xy = p.xy(np.linspace(0, 400.0, 8000))
    # distance to the nearest corridor centre line stays inside the 2 m corridor
    a = net.nodes_xy[[e[0] for e in net.edges]]
    b = net.nodes_xy[[e[1] for e in net.edges]]
    ab = b - a
    t = np.clip(np.einsum("pk,ek->pe", xy, ab) - np.einsum("ek,ek->e", a, ab), 0, None) / np.einsum("ek,ek->e", ab, ab)
    t = np.clip(t, 0, 1)
    near = a[None] + t[..., None] * ab[None]
    dist = np.linalg.norm(xy[:, None] - near, axis=2).min(axis=1)
    assert dist.max() < 0.5 * net.width_m


def _read_vi(path: Path) -> np.ndarray:
    return np.loadtxt(path, delimiter=",", ndmin=2)


@pytest.mark.skipif(not VI_FILES, reason="shared OxIOD data not present")
def test_follows_real_paths_within_10cm() -> None:
    user = walkers.load_user(ROOT / "configs" / "users" / "user2.yaml")
    sk = walkers.skeleton_from_model(walkers.build_humanoid(user))
    worst = 0.0
    for f in VI_FILES:
        vi = _read_vi(f)
        t = np.arange(len(vi)) / 100.0
        real = paths.from_xy(t, vi[:, 2:4], name=f.name)
        dur = min(90.0, float(real.time_s[-1]))
        tr = walkers.generate_gait(sk, user, "normal", real, dur, 100.0, np.random.default_rng(0))
        ref = vi[: len(tr.time_s), 2:4]
        # compare with the glitch-free recording (frames implying > 5 m/s are excluded)
        jump = np.linalg.norm(np.diff(vi[:, 2:4], axis=0), axis=1) * 100.0
        ok = np.ones(len(vi), bool)
        ok[1:][jump > 5.0] = False
        ok[:-1][jump > 5.0] = False
        ok = ok[: len(tr.time_s)]
        rmse = float(np.sqrt(np.mean(np.sum((tr.root_pos_m[ok, :2] - ref[ok]) ** 2, axis=1))))
        worst = max(worst, rmse)
    assert worst < 0.1, worst


def test_real_path_rejects_bad_arrays() -> None:
    with pytest.raises(walkers.WalkerError):
        paths.from_xy(np.arange(5.0), np.zeros((5, 2)))


def test_walker_slows_down_through_tight_turns() -> None:
    """generate._slow_in_turns: v²·κ stays under the cap, the speed changes smoothly and only
    around the turn (Hicheur et al. 2005: walking speed falls with path curvature)."""
    import numpy as np

    from walkers.generate import _cumtrapz, _slow_in_turns

    class Turn:  # straight, a 0.3 m-radius half turn at s = 10 m, straight
        def heading(self, s):
            return np.clip((s - 10.0) / 0.3, 0.0, np.pi)

    dt = 1.0 / 200.0
    v0 = np.full(int(40 / dt), 0.75)
    v, s = _slow_in_turns(v0, _cumtrapz(v0, dt), Turn(), 0.8, dt)
    theta = Turn().heading(s)
    a_c = v * np.abs(np.gradient(theta, dt))
    assert a_c.max() <= 0.8 * 1.1
    assert v.min() < 0.55 and np.all(v > 0.3)
    assert np.abs(np.diff(v, 2)).max() / dt**2 < 1.0     # m/s³ per s: no kinks
    far = np.abs(s - 10.0 - 0.15 * np.pi) > 8.0
    np.testing.assert_allclose(v[far], 0.75, atol=1e-6)


def test_turn_candidates_do_not_depend_on_which_are_evaluated_together() -> None:
    """vicon_room tries its candidate turns a few at a time: each candidate's clearance and free
    run are the same numbers (bit for bit) whether evaluated alone, in a chunk or all at once."""
    rng = np.random.default_rng(8)
    lo, hi = np.array([0.7, 0.7]), np.array([4.3, 7.3])
    for _ in range(20):
        xy, th = rng.uniform(lo, hi), float(rng.uniform(-np.pi, np.pi))
        d = rng.uniform(-np.pi, np.pi, 48)
        k = np.full(48, 1 / 0.6) / rng.uniform(1.0, 1.6, 48)
        inside, ahead = paths._arc_candidates(xy, th, d, k, lo, hi)
        for c0, c1 in paths._CANDIDATE_CHUNKS + ((5, 6),):
            i2, a2 = paths._arc_candidates(xy, th, d[c0:c1], k[c0:c1], lo, hi)
            assert np.array_equal(i2, inside[c0:c1]) and np.array_equal(a2, ahead[c0:c1])
        # the same numbers as from the (48, 16, 2) points (to rounding: numpy's and libm's cos, sin)
        pts = paths._arc_points_many(xy, th, d, 16, k)
        ref = np.minimum(np.minimum(pts[..., 0].min(1) - lo[0], pts[..., 1].min(1) - lo[1]),
                         np.minimum(hi[0] - pts[..., 0].max(1), hi[1] - pts[..., 1].max(1)))
        np.testing.assert_allclose(inside, ref, rtol=0, atol=1e-12)
        np.testing.assert_allclose(ahead, paths._free_run_many(pts[:, -1], th + d, lo, hi), rtol=1e-12)
