"""L-IONet on the CPU without a graph runtime: compiled (numba) window and streaming kernels.

Why a second runtime. At batch 1 ONNX Runtime charges about 0.5-1 us per operator whatever its
size (``lionet_stream.py``), so a streaming update of 34 tiny block evaluations costs almost as
much as a window of 255. Here each call is one compiled function (about 1 us of call overhead)
whose loops run the same arithmetic as :class:`~train.models.lionet.LIONet.forward`: what a
mobile deployment would hand-write in C. Both entry points share the block kernel, so their
ratio measures what streaming saves when the call overhead is small. Matrix products go to
BLAS (numba's ``np.dot``: sgemm for the window's many-row levels, sgemv per node for the
update's few rows). Measured here (``python -m train bench``): the update is about 3.5x cheaper
than the window, not the 7.5x of the evaluations, because BLAS runs the window's 64-row products
at about 35 GMAC/s and the update's matrix-vector products at about 17.

* :class:`LIONetCPU` (``window(x)``): the binary tree of one (T, C_in) window, exactly as
  ``LIONet.forward`` (left zero padding to 2**layers frames; tree positions before the window
  start are zero).
* :class:`LIONetCPUStream` (``push(frames)``): ``stride`` new frames per call; returns the output
  of the window of the last ``window`` frames. State: one ring buffer per block holding that
  block's *dense* outputs (tree nodes whose receptive field lies inside every window that uses
  them, hence plain functions of the stream), computed once, when their newest frame arrives, for
  the stream offsets some window will use (``q mod stride`` over the tree's dense offsets q);
  and, per window, the few *crossing* nodes (receptive field over the window start, zero padding
  inside) evaluated at the window's end from ring values, earlier crossing values or zeros.
  For window 200, stride 10, 8 blocks: 29 dense + 5 crossing = 34 block evaluations per update
  against 255 for the window (7.5x).

Activations: tanh and sigmoid from a float32 exp(-|a|) with branch-free range reduction
(``_exp_neg``), so the loops vectorise; everything is float32 like PyTorch. Outputs match ``LIONet.forward`` within 1e-5
(tests). Batch 1 (one stream or window per call): the on-device case.
"""
from __future__ import annotations

from dataclasses import dataclass

import numba
import numpy as np

_NJIT = dict(cache=True, nogil=True, error_model="numpy", boundscheck=False)
#: |pre-activation| beyond which tanh and sigmoid are 1 (or 0) in float32.
_CLAMP = 18.0


_LOG2E = np.float32(1.4426950408889634)
_LN2_HI = np.float32(0.693359375)       # ln 2 = _LN2_HI + _LN2_LO (Cody and Waite's split)
_LN2_LO = np.float32(-2.12194440e-4)


@numba.njit(inline="always", **_NJIT)
def _exp_neg(a: np.float32) -> np.float32:
    """exp(-a) for float32 a >= 0, clamped at 18 (exp(-18) = 1.5e-8): 2**n * exp(r), |r| <= ln2/2.

    exp(r) by its Taylor polynomial of degree 7 (truncation < 2e-8 relative); 2**n, n in
    [-26, 0], as a product of five exact powers of two chosen by the bits of -n (selects, so the
    loop vectorises; the integer shift does not). About 1.6e-7 absolute error in tanh * sigmoid.
    """
    x = -min(a, np.float32(_CLAMP))
    n = np.int32(x * _LOG2E - np.float32(0.5))
    fn = np.float32(n)
    r = x - fn * _LN2_HI - fn * _LN2_LO
    p = np.float32(1.0 / 5040.0)
    p = p * r + np.float32(1.0 / 720.0)
    p = p * r + np.float32(1.0 / 120.0)
    p = p * r + np.float32(1.0 / 24.0)
    p = p * r + np.float32(1.0 / 6.0)
    p = p * r + np.float32(0.5)
    p = p * r + np.float32(1.0)
    p = p * r + np.float32(1.0)
    m = -n
    p *= np.float32(0.5) if (m & 1) else np.float32(1.0)
    p *= np.float32(0.25) if (m & 2) else np.float32(1.0)
    p *= np.float32(0.0625) if (m & 4) else np.float32(1.0)
    p *= np.float32(0.00390625) if (m & 8) else np.float32(1.0)
    p *= np.float32(1.52587890625e-05) if (m & 16) else np.float32(1.0)
    return p


@numba.njit(cache=True, nogil=True, error_model="numpy", boundscheck=False, fastmath={"contract", "arcp"})
def _gates(acc: np.ndarray, z: np.ndarray) -> None:
    """z (n, C) = tanh(acc[:, :C]) * sigmoid(acc[:, C:]) (float32; no nnan/ninf assumptions)."""
    n, c = z.shape
    one = np.float32(1.0)
    for r in range(n):
        for o in range(c):
            f = acc[r, o]
            g = acc[r, c + o]
            e = _exp_neg(np.float32(2.0) * abs(f))
            t = (one - e) / (one + e)
            t = t if f >= 0 else -t
            e = _exp_neg(abs(g))
            z[r, o] = t * ((one if g >= 0 else e) / (one + e))


#: Row count from which one matrix-matrix product (BLAS sgemm) beats a matrix-vector product per row.
_GEMM_ROWS = 8


@numba.njit(**_NJIT)
def _affine(x: np.ndarray, w: np.ndarray, b: np.ndarray, out: np.ndarray, tmp: np.ndarray) -> None:
    """out (n, M) += x (n, K) @ w (K, M) + b (M,); ``tmp`` (>= n * M,) is scratch.

    BLAS through numba: sgemm for many rows, sgemv per row for few (sgemm is slow at 1-6 rows).
    """
    n = x.shape[0]
    m = w.shape[1]
    if n >= _GEMM_ROWS:
        t2 = tmp[:n * m].reshape(n, m)
        np.dot(x, w, t2)
        for r in range(n):
            for o in range(m):
                out[r, o] += t2[r, o] + b[o]
    else:
        t1 = tmp[:m]
        for r in range(n):
            np.dot(x[r], w, t1)
            for o in range(m):
                out[r, o] += t1[o] + b[o]


@numba.njit(**_NJIT)
def _block(taps: np.ndarray, w_g: np.ndarray, b_g: np.ndarray, acc: np.ndarray, tmp: np.ndarray,
           z: np.ndarray) -> None:
    """Gated activations z (n, C) of n tree nodes from their taps (n, 2C) = [left (t - d) | right (t)].

    ``w_g`` (2C, 2C): rows 0..C-1 read the left tap, C..2C-1 the right tap; columns 0..C-1 the
    filter, C..2C-1 the gate. ``acc`` (>= n, 2C) and ``tmp`` (>= n * 2C,) are scratch.
    """
    n = taps.shape[0]
    acc[:n] = 0.0
    _affine(taps, w_g, b_g, acc[:n], tmp)
    _gates(acc[:n], z[:n])


@numba.njit(**_NJIT)
def _head(zroot: np.ndarray, w_skip: np.ndarray, b_skip: np.ndarray, w_post: np.ndarray, b_post: np.ndarray,
          w_head: np.ndarray, b_head: np.ndarray, out: np.ndarray) -> None:
    """out = head(relu(post(relu(sum_k skip_k(zroot[k]))))); zroot (L, C), w_skip (L, C, C)."""
    n_layers, c = zroot.shape
    s = np.zeros((1, c), np.float32)
    tmp = np.empty(max(c, w_head.shape[1]), np.float32)
    for k in range(n_layers):
        _affine(zroot[k:k + 1], w_skip[k], b_skip[k], s, tmp)
    s = np.maximum(s, np.float32(0.0))
    p = np.zeros((1, c), np.float32)
    _affine(s, w_post, b_post, p, tmp)
    p = np.maximum(p, np.float32(0.0))
    y = np.zeros((1, w_head.shape[1]), np.float32)
    _affine(p, w_head, b_head, y, tmp)
    out[:] = y[0]


@numba.njit(**_NJIT)
def _window(x: np.ndarray, w_in: np.ndarray, b_in: np.ndarray, w_g: np.ndarray, b_g: np.ndarray,
            w_res: np.ndarray, b_res: np.ndarray, w_skip: np.ndarray, b_skip: np.ndarray,
            w_post: np.ndarray, b_post: np.ndarray, w_head: np.ndarray, b_head: np.ndarray,
            out: np.ndarray) -> None:
    """One window x (T, C_in) -> out (out_dim,): the tree of ``LIONet.forward``.

    Level k's nodes are adjacent pairs of level k-1's outputs, so the taps of all of them are
    level k-1's (n, C) array read as (n/2, 2C): one sgemm per level while rows are many.
    """
    n_layers = w_g.shape[0]
    c = w_in.shape[1]
    n = 2 ** n_layers
    t = x.shape[0]
    pad = max(n - t, 0)
    h = np.zeros((n, c), np.float32)
    tmp = np.empty(n * 2 * c, np.float32)
    _affine(np.ascontiguousarray(x[max(t - n, 0):]), w_in, b_in, h[pad:], tmp)
    acc = np.empty((n // 2, 2 * c), np.float32)
    z = np.empty((n // 2, c), np.float32)
    zroot = np.empty((n_layers, c), np.float32)
    for k in range(n_layers):
        m = h.shape[0] // 2
        taps = h.reshape(m, 2 * c)
        _block(taps, w_g[k], b_g[k], acc, tmp, z)
        zroot[k] = z[m - 1]
        if k == n_layers - 1:
            break
        hn = np.ascontiguousarray(taps[:, c:])
        _affine(z[:m], w_res[k], b_res[k], hn, tmp)
        hn[:pad // 2 ** (k + 1)] = 0.0
        h = hn
    _head(zroot, w_skip, b_skip, w_post, b_post, w_head, b_head, out)


@numba.njit(**_NJIT)
def _update(frames: np.ndarray, ring: np.ndarray, clock: np.ndarray, w_in: np.ndarray, b_in: np.ndarray,
            w_g: np.ndarray, b_g: np.ndarray, w_res: np.ndarray, b_res: np.ndarray, w_skip: np.ndarray,
            b_skip: np.ndarray, w_post: np.ndarray, b_post: np.ndarray, w_head: np.ndarray, b_head: np.ndarray,
            dense_off: np.ndarray, dense_ptr: np.ndarray, cross: np.ndarray, out: np.ndarray) -> None:
    """Push frames (stride, C_in) into the stream state and write the newest window's output.

    ring (L, R, C): block k's output (k = 0: the input convolution) at stream position p in slot
    p mod R. clock[0]: stream position of the newest frame. dense_off[dense_ptr[k]:dense_ptr[k+1]]:
    offsets (frames back from the newest) of block k+1's dense nodes evaluated this update.
    cross (n, 6) int: block (1-based), window offset q, left source, left index, right source,
    right index (source 0 zero, 1 ring at offset index, 2 crossing node number index).
    """
    n_layers = w_g.shape[0]
    stride = frames.shape[0]
    r_len = ring.shape[1]
    c = w_in.shape[1]
    t = clock[0] + stride
    clock[0] = t
    rows = stride
    for k in range(n_layers):
        rows = max(rows, dense_ptr[k + 1] - dense_ptr[k])
    taps = np.empty((rows, 2 * c), np.float32)
    acc = np.empty((rows, 2 * c), np.float32)
    tmp = np.empty(rows * 2 * c, np.float32)
    z = np.empty((rows, c), np.float32)
    zroot = np.zeros((n_layers, c), np.float32)
    h0 = np.zeros((stride, c), np.float32)
    _affine(frames, w_in, b_in, h0, tmp)
    for i in range(stride):
        ring[0, (t - stride + 1 + i) % r_len] = h0[i]
    for k in range(1, n_layers + 1):
        a, b = dense_ptr[k - 1], dense_ptr[k]
        m = b - a
        if m == 0:
            continue
        d = 2 ** (k - 1)
        for j in range(m):
            p = t - dense_off[a + j]
            taps[j, :c] = ring[k - 1, (p - d) % r_len]
            taps[j, c:] = ring[k - 1, p % r_len]
        _block(taps[:m], w_g[k - 1], b_g[k - 1], acc, tmp, z)
        for j in range(m):
            if dense_off[a + j] == 0:
                zroot[k - 1] = z[j]
        if k < n_layers:
            for j in range(m):
                ring[k, (t - dense_off[a + j]) % r_len] = taps[j, c:]
            for j in range(m):
                slot = ring[k, (t - dense_off[a + j]) % r_len]
                np.dot(z[j], w_res[k - 1], tmp[:c])
                for o in range(c):
                    slot[o] += tmp[o] + b_res[k - 1, o]
    n_cross = cross.shape[0]
    hc = np.zeros((max(n_cross, 1), c), np.float32)
    for i in range(n_cross):
        k = cross[i, 0]
        for side in range(2):
            src, idx = cross[i, 2 + 2 * side], cross[i, 3 + 2 * side]
            lo = side * c
            if src == 0:
                taps[0, lo:lo + c] = 0.0
            elif src == 1:
                taps[0, lo:lo + c] = ring[k - 1, (t - idx) % r_len]
            else:
                taps[0, lo:lo + c] = hc[idx]
        _block(taps[:1], w_g[k - 1], b_g[k - 1], acc, tmp, z)
        if cross[i, 1] == 0:
            zroot[k - 1] = z[0]
        if k < n_layers:
            hc[i] = taps[0, c:]
            _affine(z[:1], w_res[k - 1], b_res[k - 1], hc[i:i + 1], tmp)
    _head(zroot, w_skip, b_skip, w_post, b_post, w_head, b_head, out)


@dataclass(frozen=True)
class StreamPlan:
    """Which tree nodes one streaming update evaluates (window-independent; all ints)."""

    dense_off: np.ndarray   # offsets of the dense nodes, grouped by block
    dense_ptr: np.ndarray   # (L + 1,) group bounds of dense_off
    cross: np.ndarray       # (n, 6) crossing nodes in evaluation order (see ``_update``)
    ring: int               # ring-buffer length R (a power of two >= window + stride)

    @property
    def evaluations(self) -> int:
        """Block evaluations per update."""
        return int(len(self.dense_off) + len(self.cross))


def stream_plan(layers: int, window: int, stride: int) -> StreamPlan:
    """The dense offsets per block and the crossing nodes of a window of ``window`` frames.

    Tree node (k, q): block k at window offset q = j * 2**k (frames back from the window's newest
    frame), receptive field offsets q .. q + 2**k - 1. It is zero when q >= window (before the window
    start), crossing when q < window <= q + 2**k - 1, dense otherwise.
    """
    n = 2 ** layers
    w = min(window, n)

    def kind(k: int, q: int) -> str:
        if q >= w:
            return "zero"
        return "dense" if k == 0 or q + 2 ** k - 1 < w else "cross"

    dense_off, dense_ptr, cross, number = [], [0], [], {}
    for k in range(1, layers + 1):
        qs = [q for q in range(0, n, 2 ** k) if kind(k, q) == "dense"]
        dense_off += sorted({q % stride for q in qs})
        dense_ptr.append(len(dense_off))
    for k in range(1, layers + 1):
        for q in range(0, n, 2 ** k):
            if kind(k, q) != "cross":
                continue
            row = [k, q]
            for qc in (q + 2 ** (k - 1), q):  # left tap, right tap (block k - 1)
                kc = kind(k - 1, qc)
                row += [0, 0] if kc == "zero" else [1, qc] if kc == "dense" else [2, number[(k - 1, qc)]]
            number[(k, q)] = len(cross)
            cross.append(row)
    ring = 1 << int(np.ceil(np.log2(window + stride)))
    return StreamPlan(np.array(dense_off, np.int64), np.array(dense_ptr, np.int64),
                      np.array(cross, np.int64).reshape(-1, 6), ring)


class LIONetCPU:
    """A trained :class:`~train.models.lionet.LIONet` as float32 numpy weights for the kernels."""

    def __init__(self, model) -> None:  # noqa: ANN001 (a LIONet; torch is only needed here)
        import torch

        with torch.no_grad():
            def f32(t: torch.Tensor) -> np.ndarray:
                return np.ascontiguousarray(t.detach().cpu().numpy(), dtype=np.float32)

            c = model.config.filters
            self.config = model.config
            self.w_in = f32(model.inp.weight[:, :, 0].t())
            self.b_in = f32(model.inp.bias)
            # (L, 2C in: left then right taps, 2C out: filter then gate)
            self.w_g = np.stack([f32(torch.cat([b.conv.weight[:, :, 0], b.conv.weight[:, :, 1]], dim=1).t())
                                 for b in model.blocks])
            self.b_g = np.stack([f32(b.conv.bias) for b in model.blocks])
            res = [b for b in model.blocks if not b.last]
            self.w_res = np.stack([f32(b.out.weight[:c, :, 0].t()) for b in res] or [np.zeros((c, c), np.float32)])
            self.b_res = np.stack([f32(b.out.bias[:c]) for b in res] or [np.zeros(c, np.float32)])
            self.w_skip = np.stack([f32(b.out.weight[-c:, :, 0].t()) for b in model.blocks])
            self.b_skip = np.stack([f32(b.out.bias[-c:]) for b in model.blocks])
            self.w_post, self.b_post = f32(model.post.weight.t()), f32(model.post.bias)
            self.w_head, self.b_head = f32(model.head.weight.t()), f32(model.head.bias)

    @property
    def weights(self) -> tuple[np.ndarray, ...]:
        return (self.w_in, self.b_in, self.w_g, self.b_g, self.w_res, self.b_res, self.w_skip, self.b_skip,
                self.w_post, self.b_post, self.w_head, self.b_head)

    def window(self, x: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
        """(T, C_in) float32 window -> (out_dim,) output, as ``LIONet.forward`` on one window."""
        out = np.empty(self.config.out_dim, np.float32) if out is None else out
        _window(np.ascontiguousarray(x, dtype=np.float32), *self.weights, out)
        return out

    def stream(self, window: int = 200, stride: int = 10) -> LIONetCPUStream:
        """A fresh stream (empty past) over windows of ``window`` frames updated every ``stride``."""
        return LIONetCPUStream(self, window, stride)


class LIONetCPUStream:
    """Streaming L-IONet on the CPU: ``push`` ``stride`` frames, get the last window's output.

    Outputs are valid once ``window`` frames have been pushed (``ready``); before that the rings
    hold values of an empty past.
    """

    def __init__(self, net: LIONetCPU, window: int = 200, stride: int = 10) -> None:
        if not 1 <= stride <= window:
            raise ValueError(f"stride {stride} must be between 1 and the window {window}")
        self.net, self.window_frames, self.stride = net, window, stride
        self.plan = stream_plan(net.config.layers, window, stride)
        self.ring = np.zeros((net.config.layers, self.plan.ring, net.config.filters), np.float32)
        self.clock = np.array([-1], np.int64)
        self.out = np.empty(net.config.out_dim, np.float32)
        self._args = (self.ring, self.clock, *net.weights, self.plan.dense_off, self.plan.dense_ptr, self.plan.cross,
                      self.out)

    @property
    def ready(self) -> bool:
        """True once a whole window has been pushed."""
        return int(self.clock[0]) + 1 >= self.window_frames

    def push(self, frames: np.ndarray) -> np.ndarray:
        """frames (stride, C_in) float32 -> (out_dim,) output of the newest window (a view, overwritten next push)."""
        if frames.shape != (self.stride, self.net.config.in_channels) or frames.dtype != np.float32:
            raise ValueError(f"push expects float32 frames of shape ({self.stride}, {self.net.config.in_channels}), "
                             f"got {frames.dtype} {frames.shape}")
        _update(frames, *self._args)
        return self.out
