"""Stochastic processes on a uniform grid, and their theoretical Allan variances.

All generators take an explicit ``np.random.Generator`` and return float64 arrays of shape ``n``
(an int or a shape tuple; :func:`flicker_bank`: one generator per axis, or one for all, (n, k)). The bank's slow processes are simulated on
coarser knots and interpolated (multirate, see :func:`flicker_bank`), which makes bias instability
about 10x cheaper than 16 full-rate processes per axis. References: IEEE Std 952-1997 (Annex C, Allan variance of the noise terms); the flicker (1/f)
approximation by a bank of first-order Gauss-Markov processes with log-spaced correlation times
is the classic sum-of-relaxations construction (e.g. Keshner, Proc. IEEE 70(3), 1982).
"""
from __future__ import annotations

import math
from collections.abc import Sequence
from functools import lru_cache
from typing import Union

import numpy as np
from scipy.signal import lfilter

#: Allan variance of flicker noise with bias instability B is (2 ln2 / pi) B^2 (IEEE 952, C.2).
FLICKER_AVAR_FACTOR = 2.0 * math.log(2.0) / math.pi
#: Correlation-time band of the Gauss-Markov bank that synthesises the flicker floor, s. It covers
#: the tau range of a multi-hour Allan analysis; outside it the floor falls off.
FLICKER_BAND_S = (0.3, 3.0e4)
#: Gauss-Markov processes per decade of correlation time (flatness of the floor: about +-2 %).
FLICKER_PER_DECADE = 3


def white(rng: np.random.Generator, n: int | tuple[int, ...], density: float, rate_hz: float) -> np.ndarray:
    """White noise of one-sided density ``density`` (unit/sqrt(Hz)) sampled at ``rate_hz``.

    Per-sample standard deviation is density * sqrt(rate_hz), so the Allan deviation at tau = 1 s
    equals ``density`` (ideal anti-alias filter at Nyquist / averaging over the sample period).
    """
    return rng.standard_normal(n) * (density * math.sqrt(rate_hz))


def random_walk(rng: np.random.Generator, n: int | tuple[int, ...], k: float, rate_hz: float) -> np.ndarray:
    """Random walk starting at 0 whose Allan variance is k^2 tau / 3 (k in unit/sqrt(s)); along axis 0."""
    return np.cumsum(rng.standard_normal(n), axis=0) * (k / math.sqrt(rate_hz))


def gauss_markov(rng: np.random.Generator, n: int, variance: float, tau_s: float, rate_hz: float) -> np.ndarray:
    """Stationary first-order Gauss-Markov process (exact discretisation), started in steady state."""
    phi = math.exp(-1.0 / (tau_s * rate_hz))
    drive = rng.standard_normal(n) * math.sqrt(variance * (1.0 - phi * phi))
    x0 = rng.standard_normal() * math.sqrt(variance)
    out, _ = lfilter([1.0], [1.0, -phi], drive, zi=[phi * x0])
    return out


#: one generator per axis, or one generator for all axes
Rngs = Union[np.random.Generator, Sequence[np.random.Generator]]


def flicker_taus(band_s: tuple[float, float] = FLICKER_BAND_S, per_decade: int = FLICKER_PER_DECADE) -> np.ndarray:
    """Correlation times (s) of the Gauss-Markov bank, log-spaced over ``band_s``."""
    lo, hi = band_s
    count = int(round(math.log10(hi / lo) * per_decade)) + 1
    return np.logspace(math.log10(lo), math.log10(hi), count)


def gauss_markov_avar(taus: np.ndarray, variance: float, tc_s: float) -> np.ndarray:
    """Allan variance of a first-order Gauss-Markov process (variance q, correlation time T).

    sigma^2(tau) = q (T/tau)^2 (2 tau/T - 3 + 4 e^{-tau/T} - e^{-2 tau/T}); for tau << T it is the
    random walk 2q tau / (3T), for tau >> T white noise 2 q T / tau.
    """
    x = np.asarray(taus, dtype=float) / tc_s
    small = x < 1e-3
    big = (2.0 * x - 3.0 + 4.0 * np.exp(-x) - np.exp(-2.0 * x)) / np.where(small, 1.0, x * x)
    series = (2.0 / 3.0) * x - 0.5 * x * x  # Taylor expansion for tiny x (cancellation)
    return variance * np.where(small, series, big)


@lru_cache(maxsize=8)
def _flicker_unit_variance(band_s: tuple[float, float], per_decade: int) -> float:
    """Per-process variance for B = 1: the bank's mean Allan floor equals FLICKER_AVAR_FACTOR."""
    tcs = flicker_taus(band_s, per_decade)
    lo, hi = band_s
    probe = np.logspace(math.log10(lo * 10.0), math.log10(hi / 10.0), 200)
    avar = sum(gauss_markov_avar(probe, 1.0, tc) for tc in tcs)
    return FLICKER_AVAR_FACTOR / float(np.exp(np.mean(np.log(avar))))


def flicker_bank_variance(b: float, band_s: tuple[float, float] = FLICKER_BAND_S,
                          per_decade: int = FLICKER_PER_DECADE) -> float:
    """Variance of each Gauss-Markov process so that the bank's Allan floor is 0.664 b."""
    return b * b * _flicker_unit_variance(tuple(band_s), per_decade)


#: Knot spacing of a slow Gauss-Markov process of the bank: at most 1/FLICKER_KNOTS_PER_TAU of its
#: correlation time (rounded down to a power of two samples); it is simulated exactly on those knots and
#: linearly interpolated between them (see :func:`flicker_bank`).
FLICKER_KNOTS_PER_TAU = 16


def flicker_bank(rngs: Rngs, n: int, b: float, rate_hz: float,
                 band_s: tuple[float, float] = FLICKER_BAND_S, per_decade: int = FLICKER_PER_DECADE,
                 axes: int = 1) -> np.ndarray:
    """Bias instability on ``len(rngs)`` independent axes (column j from ``rngs[j]`` only): (n, k).
    ``rngs`` may also be one Generator drawing all ``axes`` axes together (batched: cheaper).

    Each axis is a sum of Gauss-Markov processes (:func:`flicker_taus`), so its Allan deviation is flat at
    0.664 b over ``band_s``. Multirate: the process of correlation time tau (c = tau rate samples) is
    simulated exactly (:func:`gauss_markov`) on knots every s samples, s the largest power of two
    <= c / FLICKER_KNOTS_PER_TAU (s = 1 for the fastest ones), and interpolated linearly in between.
    That leaves out at most s / (2c) <= 3 % of that process's variance, all of it at frequencies
    above rate/s where the white noise dominates by orders of magnitude, and cuts the random draws
    from 16 n to about 1.5 n per axis. The levels are nested (powers of two), so the bank is summed
    coarse to fine with one interpolation per level.
    """
    k = axes if isinstance(rngs, np.random.Generator) else len(rngs)
    if n <= 0:
        return np.zeros((max(n, 0), k))
    q = flicker_bank_variance(b, band_s, per_decade)
    top = 1 << max(0, int(n - 1).bit_length())  # a step >= n - 1: two knots span the whole record
    steps: dict[int, list[float]] = {}
    for tc in flicker_taus(band_s, per_decade):
        c = float(tc) * rate_hz / FLICKER_KNOTS_PER_TAU
        s = 1 << max(0, int(math.floor(math.log2(c)))) if c >= 1.0 else 1
        steps.setdefault(min(s, top), []).append(float(tc))
    # draw in a fixed order (ascending correlation time), axis by axis from its own generator:
    # process p's draws are its (k, m + 1) block (drive, then the start value), all blocks in one
    # call per generator (the same numbers as one call per process)
    from noise_models.kernels import gauss_markov_add, upsample_add   # (numba: imported on first use)

    procs = [(s, tc, -(-(n - 1) // s) + 1) for s, tcs in sorted(steps.items()) for tc in tcs]
    offs = np.cumsum([0] + [m + 1 for _, _, m in procs])
    if isinstance(rngs, np.random.Generator):
        flat = rngs.standard_normal(k * int(offs[-1]))
        d = np.empty((k, int(offs[-1])))
        for (_, _, m), o in zip(procs, offs):
            d[:, o:o + m + 1] = flat[k * o:k * (o + m + 1)].reshape(k, m + 1)
    else:
        d = np.stack([r.standard_normal(int(offs[-1])) for r in rngs])
    levels: dict[int, np.ndarray] = {}
    for (s, tc, m), o in zip(procs, offs):
        acc = levels.get(s)
        if acc is None:
            acc = levels[s] = np.zeros((m, k))
        phi = math.exp(-1.0 / (tc * (rate_hz / s)))
        gauss_markov_add(d, int(o), m, phi, math.sqrt(q * (1.0 - phi * phi)), math.sqrt(q), acc)
    out: np.ndarray | None = None
    prev = 0
    for s in sorted(levels, reverse=True):  # coarse to fine
        out = levels[s] if out is None else upsample_add(out, prev // s, levels[s])
        prev = s
    assert out is not None
    return out if prev == 1 else upsample_add(out, prev, np.zeros((n, k)))


def flicker(rng: np.random.Generator, n: int, b: float, rate_hz: float,
            band_s: tuple[float, float] = FLICKER_BAND_S, per_decade: int = FLICKER_PER_DECADE) -> np.ndarray:
    """Bias instability: flicker-like noise whose Allan deviation is flat at 0.664 b over ``band_s`` (n,)."""
    return flicker_bank((rng,), n, b, rate_hz, band_s, per_decade)[:, 0]


def theoretical_avar(taus: np.ndarray, noise_density: float, bias_instability: float, random_walk_k: float,
                     quantisation_step: float = 0.0, rate_hz: float = 100.0,
                     band_s: tuple[float, float] = FLICKER_BAND_S,
                     per_decade: int = FLICKER_PER_DECADE) -> np.ndarray:
    """Allan variance of white + flicker bank + random walk (+ white quantisation error).

    Quantisation of each sample with step d adds white noise of variance d^2/12 per sample
    (valid when the noise dithers the quantiser, i.e. std > d/2), i.e. density d/sqrt(12 rate).
    """
    taus = np.asarray(taus, dtype=float)
    n2 = noise_density ** 2 + quantisation_step ** 2 / (12.0 * rate_hz)
    avar = n2 / taus + random_walk_k ** 2 * taus / 3.0
    if bias_instability > 0:
        q = flicker_bank_variance(bias_instability, band_s, per_decade)
        avar = avar + sum(gauss_markov_avar(taus, q, float(tc)) for tc in flicker_taus(band_s, per_decade))
    return avar
