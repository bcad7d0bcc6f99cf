"""The compiled CPU runtime of L-IONet (train/models/lionet_cpu.py) against the PyTorch model."""
from __future__ import annotations

import numpy as np
import pytest
import torch

from train.models.lionet import LIONet, LIONetConfig
from train.models.lionet_cpu import LIONetCPU, stream_plan


def _model(seed: int, **cfg: int) -> LIONet:
    torch.manual_seed(seed)
    m = LIONet(LIONetConfig(**cfg)).eval()
    with torch.no_grad():  # larger weights: saturated gates and large activations are exercised too
        for p in m.parameters():
            p.mul_(2.0)
    return m


def _ref(m: LIONet, x: np.ndarray) -> np.ndarray:
    with torch.no_grad():
        return m(torch.from_numpy(x[None]))[0].numpy()


@pytest.mark.parametrize("cfg,lengths", [({}, (200, 256, 300, 150, 1)), ({"filters": 16, "layers": 4, "out_dim": 3}, (16, 10, 40)),
                                         ({"filters": 64, "layers": 3, "in_channels": 9}, (8, 5, 30)), ({"layers": 1}, (2, 1, 7))])
def test_window_matches_torch(cfg: dict, lengths: tuple) -> None:
    m = _model(0, **cfg)
    net = LIONetCPU(m)
    x = np.random.default_rng(1).standard_normal((400, m.config.in_channels)).astype(np.float32)
    for t in lengths:
        np.testing.assert_allclose(net.window(x[:t]), _ref(m, x[:t]), rtol=0, atol=1e-5)


@pytest.mark.parametrize("window,stride,cfg", [(200, 10, {}), (200, 1, {"layers": 8}), (50, 5, {"layers": 6, "filters": 16}),
                                              (64, 64, {"layers": 6}), (100, 7, {}), (8, 2, {"layers": 3, "filters": 64}),
                                              (2, 1, {"layers": 1})])
def test_stream_matches_window(window: int, stride: int, cfg: dict) -> None:
    m = _model(2, **cfg)
    net = LIONetCPU(m)
    x = np.random.default_rng(3).standard_normal((window + 40 * stride, m.config.in_channels)).astype(np.float32)
    st = net.stream(window, stride)
    checked = 0
    for i in range(len(x) // stride):
        y = st.push(x[i * stride:(i + 1) * stride])
        end = (i + 1) * stride
        assert st.ready == (end >= window)
        if st.ready:
            np.testing.assert_allclose(y, _ref(m, x[end - window:end]), rtol=0, atol=1e-5)
            checked += 1
    assert checked >= 30


def test_plan_counts_default() -> None:
    """Window 200, stride 10, 8 blocks: 29 dense + 5 crossing evaluations against 255 for the tree."""
    p = stream_plan(8, 200, 10)
    assert (len(p.dense_off), len(p.cross), p.evaluations) == (29, 5, 34)
    assert p.ring >= 210 and p.ring & (p.ring - 1) == 0


def test_push_accepts_strided_frames() -> None:
    """A non-contiguous view is copied before the kernels (they index by shape)."""
    m = _model(6)
    a, b = LIONetCPU(m).stream(200, 10), LIONetCPU(m).stream(200, 10)
    x = np.random.default_rng(7).standard_normal((210, 12)).astype(np.float32)
    for i in range(21):
        ya = a.push(np.ascontiguousarray(x[10 * i:10 * i + 10, ::2])).copy()
        yb = b.push(x[10 * i:10 * i + 10, ::2])
    np.testing.assert_array_equal(ya, yb)


def test_push_rejects_bad_frames() -> None:
    st = LIONetCPU(_model(0)).stream(200, 10)
    with pytest.raises(ValueError, match="float32 frames of shape"):
        st.push(np.zeros((5, 6), np.float32))
    with pytest.raises(ValueError, match="float32"):
        st.push(np.zeros((10, 6), np.float64))
    with pytest.raises(ValueError, match="stride"):
        LIONetCPU(_model(0)).stream(200, 0)


def test_from_checkpoint(tmp_path) -> None:  # noqa: ANN001
    from simgen.schema.errors import ConfigError
    from train.models import build_model
    from train.models.checkpoint import save_checkpoint

    m = _model(4)
    save_checkpoint(tmp_path / "l.pt", m, "lionet", {"filters": 32})
    net, meta = LIONetCPU.from_checkpoint(str(tmp_path / "l.pt"))
    x = np.random.default_rng(5).standard_normal((200, 6)).astype(np.float32)
    np.testing.assert_allclose(net.window(x), _ref(m, x), rtol=0, atol=1e-5)
    save_checkpoint(tmp_path / "i.pt", build_model("ionet", {}), "ionet", {})
    with pytest.raises(ConfigError, match="not an L-IONet"):
        LIONetCPU.from_checkpoint(str(tmp_path / "i.pt"))
