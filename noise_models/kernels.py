"""Compiled per-sample loops of the noise processes (numba, one thread, no fastmath).

Imported lazily by :mod:`noise_models.processes` (numba's import costs ~0.3 s). Arrays are
float64; a (m, k) array holds k axes in its columns.
"""
from __future__ import annotations

import numba
import numpy as np


@numba.njit(cache=True)
def gauss_markov_add(d: np.ndarray, off: int, m: int, phi: float, sd_drive: float, sd0: float, acc: np.ndarray
                     ) -> None:
    """acc (m, k) += first-order Gauss-Markov processes x_i = phi x_{i-1} + sd_drive d_i, one per
    axis j, driven by d[j, off:off + m] and started (x_{-1}) at sd0 d[j, off + m] (steady state):
    :func:`scipy.signal.lfilter` ([1], [1, -phi]) of the scaled drive with zi = phi x_{-1}."""
    k = acc.shape[1]
    for j in range(k):
        y = (phi * sd0) * d[j, off + m]      # x_{-1} phi: lfilter's initial state
        for i in range(m):
            if i:
                y = d[j, off + i] * sd_drive + phi * y
            else:
                y = d[j, off] * sd_drive + y
            acc[i, j] += y


@numba.njit(cache=True)
def upsample_add(x: np.ndarray, factor: int, lev: np.ndarray) -> np.ndarray:
    """lev (m, k) + the linear interpolation of knots ``x`` (M, k) spaced ``factor`` samples
    apart, at samples 0 .. m - 1 (written into ``lev``, which is returned)."""
    m, k = lev.shape
    M = x.shape[0]
    for i in range(m):
        h = i // factor
        f = (i - h * factor) / factor
        for j in range(k):
            if h + 1 < M:
                lev[i, j] += x[h, j] + (x[h + 1, j] - x[h, j]) * f
            else:
                lev[i, j] += x[h, j]
    return lev


@numba.njit(cache=True)
def interp_weights(time_s: np.ndarray, new_t: np.ndarray, idx: np.ndarray, w: np.ndarray) -> None:
    """Interval ``idx`` (T',) and weight ``w`` (T',) of linear interpolation from the increasing
    ``time_s`` (T,) to ``new_t`` (noise_models.imu._resample_all's: searchsorted(time_s, t,
    'right') − 1 clipped to [0, T − 2], weight clipped to [0, 1]); the interval found by walking
    on from the previous one (new_t nearly sorted), by bisection where t goes back."""
    T = time_s.size
    j = 0
    for i in range(new_t.size):
        t = new_t[i]
        if t < time_s[j]:                        # back: bisect for the last time_s <= t
            lo, hi = 0, j                        # time_s[hi] > t
            while lo < hi:
                mid = (lo + hi) // 2
                if time_s[mid] <= t:
                    lo = mid + 1
                else:
                    hi = mid
            j = lo - 1 if lo > 0 else 0
        while j + 1 < T and time_s[j + 1] <= t:
            j += 1
        k = min(max(j, 0), T - 2)
        idx[i] = k
        w[i] = min(max((t - time_s[k]) / (time_s[k + 1] - time_s[k]), 0.0), 1.0)


@numba.njit(cache=True)
def interp_rows(x: np.ndarray, idx: np.ndarray, w: np.ndarray, out: np.ndarray) -> np.ndarray:
    """out (T', k) = x[idx] + w (x[idx + 1] − x[idx]) for x (T, k) (see :func:`interp_weights`)."""
    for i in range(idx.size):
        j, wi = idx[i], w[i]
        for c in range(x.shape[1]):
            lo = x[j, c]
            out[i, c] = lo + wi * (x[j + 1, c] - lo)
    return out
