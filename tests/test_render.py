"""`simgen render`: determinism, physics with --noise none, CLI errors, readable output."""
from __future__ import annotations

import os
import subprocess
import sys

import numpy as np
import pytest

from simgen.render import RenderConfig, Renderer
from simgen.schema.errors import ConfigError


@pytest.fixture(scope="module")
def pocket_clean():
    return Renderer(RenderConfig(attachment="pocket", duration_s=20.0, noise="none", seed=5)).render(0)


def test_same_seed_same_bytes():
    a = Renderer(RenderConfig(attachment="handheld", duration_s=6.0, seed=11)).render(2)
    b = Renderer(RenderConfig(attachment="handheld", duration_s=6.0, seed=11)).render(2)
    for k, v in a.arrays().items():
        assert v.tobytes() == b.arrays()[k].tobytes(), k
    c = Renderer(RenderConfig(attachment="handheld", duration_s=6.0, seed=11)).render(3)
    assert not np.array_equal(a.accel_mps2[:500], c.accel_mps2[:500])


def test_sequence_index_not_worker_count():
    """Sequence i is the same whether rendered alone or after others (Ray-ready partitioning)."""
    r = Renderer(RenderConfig(attachment="pocket", duration_s=5.0, seed=2))
    alone = Renderer(RenderConfig(attachment="pocket", duration_s=5.0, seed=2)).render(1)
    r.render(0)
    after = r.render(1)
    assert alone.accel_mps2.tobytes() == after.accel_mps2.tobytes()


def test_accelerometer_is_second_derivative_of_ground_truth(pocket_clean):
    """f = R^T (d²p/dt² - g) within 1 % (relative RMS) on the noise-free render."""
    s = pocket_clean
    from scipy.signal import butter, filtfilt
    from scipy.spatial.transform import Rotation

    from scipy.interpolate import make_interp_spline

    acc = make_interp_spline(s.time_s, s.gt_pos_m, k=7, axis=0).derivative(2)(s.time_s)
    R = Rotation.from_quat(np.c_[s.gt_quat_wxyz[:, 1:], s.gt_quat_wxyz[:, :1]])
    f = R.inv().apply(acc - np.array([0, 0, -9.80665]))
    b, a = butter(4, 15.0 / 50.0)  # compare below 15 Hz: both sides band-limited alike
    fa, fb = filtfilt(b, a, f, axis=0)[100:-100], filtfilt(b, a, s.accel_mps2, axis=0)[100:-100]
    rel = np.sqrt(np.mean(np.sum((fa - fb) ** 2, 1))) / np.sqrt(np.mean(np.sum(fb**2, 1)))
    assert rel < 0.01, rel


def test_noise_free_ground_truth_rate_matches_gyro(pocket_clean):
    s = pocket_clean
    from scipy.spatial.transform import Rotation

    R = Rotation.from_quat(np.c_[s.gt_quat_wxyz[:, 1:], s.gt_quat_wxyz[:, :1]])
    w = (R[:-1].inv() * R[1:]).as_rotvec() * s.meta.rate_hz
    mid = 0.5 * (s.gyro_rads[1:] + s.gyro_rads[:-1])
    from scipy.signal import butter, filtfilt

    b, a = butter(4, 15.0 / 50.0)
    w, mid = filtfilt(b, a, w, axis=0)[100:-100], filtfilt(b, a, mid, axis=0)[100:-100]
    err = np.sqrt(np.mean((w - mid) ** 2)) / np.sqrt(np.mean(mid**2))
    assert err < 0.01, err


def test_reads_back_as_oxiod_and_store(tmp_path):
    from train.data import load_sequences

    r = subprocess.run([sys.executable, "-m", "simgen", "render", "--attachment", "trolley", "--duration", "8",
                        "--sequences", "2", "--out", str(tmp_path), "--no-quicklook", "--quiet"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "rendered 2 sequence(s)" in r.stdout and "x real time" in r.stdout
    csv = load_sequences(tmp_path)
    store = load_sequences(tmp_path / "store")
    assert [s.meta.name for s in csv] == [s.meta.name for s in store] == ["trolley/data1/imu1", "trolley/data2/imu1"]
    assert all(s.meta.source == "synthetic" for s in store)
    assert all(s.meta.source == "synthetic" for s in csv)
    np.testing.assert_allclose(csv[0].accel_mps2, store[0].accel_mps2, rtol=1e-7, atol=1e-7)
    assert (tmp_path / "trolley" / "data1" / "syn" / "imu1.csv").read_text().count(",") == 15 * csv[0].frames


def test_no_csv_writes_only_the_store(tmp_path):
    """--no-csv: the store (same arrays as with the CSVs), no OxIOD-layout pairs."""
    from train.data import load_sequences

    base = [sys.executable, "-m", "simgen", "render", "--attachment", "pocket", "--duration", "6", "--seed", "2",
            "--no-quicklook", "--quiet"]
    for argv in (["--no-csv", "--out", str(tmp_path / "a")], ["--out", str(tmp_path / "b")]):
        r = subprocess.run(base + argv, capture_output=True, text=True)
        assert r.returncode == 0, r.stderr
    assert not list((tmp_path / "a").rglob("*.csv")) and list((tmp_path / "b").rglob("imu1.csv"))
    a, b = load_sequences(tmp_path / "a" / "store"), load_sequences(tmp_path / "b" / "store")
    np.testing.assert_array_equal(a[0].accel_mps2, b[0].accel_mps2)


def test_first_index_shares_one_output(tmp_path):
    """Renders of two users into one --out with --first: distinct names, sequence i as in one render."""
    from train.data import load_sequences

    base = [sys.executable, "-m", "simgen", "render", "--attachment", "pocket", "--duration", "6", "--seed", "3",
            "--no-quicklook", "--quiet"]
    for argv in (["--user", "1", "--sequences", "1", "--out", str(tmp_path / "a")],
                 ["--user", "2", "--sequences", "1", "--first", "1", "--out", str(tmp_path / "a")],
                 ["--user", "2", "--sequences", "2", "--out", str(tmp_path / "b")]):
        r = subprocess.run(base + argv, capture_output=True, text=True)
        assert r.returncode == 0, r.stderr
    a, b = load_sequences(tmp_path / "a" / "store"), load_sequences(tmp_path / "b" / "store")
    assert [s.meta.name for s in a] == ["pocket/data1/imu1", "pocket/data2/imu1"]
    assert [s.meta.user for s in a] == [1, 2]
    np.testing.assert_array_equal(a[1].accel_mps2, b[1].accel_mps2)
    np.testing.assert_array_equal(a[1].gt_pos_m, b[1].gt_pos_m)


@pytest.mark.parametrize("argv,needle", [
    (["--attachment", "backpack"], "--attachment 'backpack'; allowed"),
    (["--motion", "crawl"], "--motion 'crawl'; allowed"),
    (["--device", "pixel"], "--device 'pixel'; allowed"),
    (["--duration", "-5"], "--duration -5.0: must be a positive"),
    (["--path", "/no/such/vi1.csv"], "not a readable file"),
    (["--noise", "fool"], "fool"),
    (["--user", "9"], "--user 9"),
    (["--first", "-1"], "--first -1: must be >= 0"),
])
def test_bad_input_one_line_exit_2(argv, needle, tmp_path):
    r = subprocess.run([sys.executable, "-m", "simgen", "render", *argv, "--out", str(tmp_path / "o")], capture_output=True, text=True)
    assert r.returncode == 2, r.stderr
    assert needle in r.stderr and len(r.stderr.strip().splitlines()) == 1 and "Traceback" not in r.stderr
    assert not (tmp_path / "o").exists() or not any((tmp_path / "o").rglob("*.csv"))


@pytest.mark.skipif(os.geteuid() == 0, reason="root can write anywhere")
def test_unwritable_output(tmp_path):
    d = tmp_path / "ro"
    d.mkdir()
    d.chmod(0o500)
    r = subprocess.run([sys.executable, "-m", "simgen", "render", "--out", str(d / "x")], capture_output=True, text=True)
    assert r.returncode == 2


def test_unwritable_output_as_root(tmp_path):
    f = tmp_path / "file"
    f.write_text("x")
    r = subprocess.run([sys.executable, "-m", "simgen", "render", "--duration", "5", "--out", str(f / "sub")], capture_output=True, text=True)
    assert r.returncode == 2 and "output directory" in r.stderr and len(r.stderr.strip().splitlines()) == 1


def test_config_validation():
    with pytest.raises(ConfigError):
        RenderConfig(sequences=0)
    with pytest.raises(ConfigError):
        RenderConfig(duration_s=float("nan"))


def test_real_path_is_followed(oxiod_root):
    vi = oxiod_root / "handheld" / "data2" / "syn" / "vi1.csv"
    s = Renderer(RenderConfig(attachment="handheld", path=str(vi), duration_s=20.0, noise="none")).render(0)
    assert s.frames == 2000 and s.meta.extra["walker"]["path"] == "vi1"


@pytest.mark.parametrize("attachment", ["handheld", "pocket", "trolley"])
def test_strapdown_of_rendered_sequence_within_one_percent(attachment):
    """--noise none: integrating the synthetic IMU from the true initial state stays within 1 % of
    the distance walked over 60 s."""
    from scipy.interpolate import make_interp_spline

    from test_sim_kinematics import path_length, strapdown

    s = Renderer(RenderConfig(attachment=attachment, duration_s=60.0, noise="none", seed=1)).render(0)
    v0 = make_interp_spline(s.time_s, s.gt_pos_m, k=5, axis=0).derivative(1)(s.time_s[:1])[0]
    p, _ = strapdown(s.time_s, s.accel_mps2, s.gyro_rads, s.gt_pos_m[0], v0, s.gt_quat_wxyz[0])
    dist = path_length(s.gt_pos_m)
    err = np.linalg.norm(p - s.gt_pos_m, axis=1).max()
    assert dist > 20 and err < 0.01 * dist, (err, dist)
