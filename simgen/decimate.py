"""Anti-alias low-pass filtering and decimation of the internal-rate sensor signals.

The filter is a linear-phase FIR low-pass designed by the Kaiser-window method
(``scipy.signal.firwin`` with ``kaiserord``): passband edge ``passband_hz`` (default 30 Hz),
stopband from ``stopband_hz`` (default the output Nyquist frequency, 50 Hz at 100 Hz out), ripple
and stopband attenuation ``ripple_db`` (default 80 dB, i.e. gains within 1e-4 of 1 below the
passband edge and below 1e-4 above the stopband edge). Its DC gain is exactly 1.

Phase: real MEMS digital low-pass filters are causal and add a group delay. We apply the FIR
causally and compensate its constant group delay of (N−1)/2 input samples exactly (symmetric taps,
odd N), i.e. the result equals a zero-phase filter: the output sample at time t is aligned with
the ground truth at t, and a signal inside the passband comes out unchanged to 1e-4. Ends are
extended by point reflection about the first and last sample (value and slope continuous), so
constant and linear signals pass exactly up to the ends and smooth ones nearly so.
"""
from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
from scipy.signal import firwin, kaiserord

from simgen.schema.errors import ConfigError

#: default output rate (Hz) and anti-alias passband edge (Hz)
OUTPUT_RATE_HZ = 100.0
PASSBAND_HZ = 30.0
RIPPLE_DB = 80.0


@dataclass(frozen=True)
class AntiAlias:
    """A designed anti-alias FIR: internal rate, integer decimation factor and taps."""

    rate_in_hz: float
    factor: int
    passband_hz: float
    stopband_hz: float
    ripple_db: float
    taps: np.ndarray

    @property
    def rate_out_hz(self) -> float:
        return self.rate_in_hz / self.factor

    @property
    def group_delay_s(self) -> float:
        """Delay of the causal filter that the decimation compensates (s)."""
        return (len(self.taps) - 1) / 2.0 / self.rate_in_hz

    def describe(self) -> dict[str, float | int | str]:
        """JSON-ready description (for SequenceMeta.extra)."""
        return {"kind": "FIR kaiser, linear phase, group delay compensated", "rate_in_hz": self.rate_in_hz,
                "rate_out_hz": self.rate_out_hz, "passband_hz": self.passband_hz, "stopband_hz": self.stopband_hz,
                "ripple_db": self.ripple_db, "taps": int(len(self.taps))}


@functools.lru_cache(maxsize=32)
def design_anti_alias(rate_in_hz: float, rate_out_hz: float = OUTPUT_RATE_HZ, passband_hz: float = PASSBAND_HZ,
                      stopband_hz: float | None = None, ripple_db: float = RIPPLE_DB) -> AntiAlias:
    """Design the anti-alias filter; ConfigError if the rates are not an integer ratio or the band is impossible."""
    ratio = rate_in_hz / rate_out_hz
    factor = int(round(ratio))
    if factor < 1 or abs(ratio - factor) > 1e-9 * ratio:
        raise ConfigError(f"internal rate {rate_in_hz:g} Hz must be an integer multiple of the output rate {rate_out_hz:g} Hz")
    stop = 0.5 * rate_out_hz if stopband_hz is None else float(stopband_hz)
    if not 0 < passband_hz < stop <= 0.5 * rate_in_hz:
        raise ConfigError(f"anti-alias band: need 0 < passband ({passband_hz:g} Hz) < stopband ({stop:g} Hz) <= "
                          f"internal Nyquist ({0.5 * rate_in_hz:g} Hz)")
    nyq = 0.5 * rate_in_hz
    if factor == 1 and stop >= nyq:
        taps = np.array([1.0])
    else:
        n, beta = kaiserord(ripple_db, (stop - passband_hz) / nyq)
        n |= 1  # odd length: integer group delay, symmetric type-I FIR
        taps = firwin(n, 0.5 * (passband_hz + stop), window=("kaiser", beta), fs=rate_in_hz)
        taps = taps / taps.sum()
    taps.setflags(write=False)
    return AntiAlias(float(rate_in_hz), factor, float(passband_hz), stop, float(ripple_db), taps)


def _filter_rows(rows: list[np.ndarray], aa: AntiAlias) -> np.ndarray:
    """Anti-alias and decimate time series given as (C_i, T) row blocks: (sum C_i, ceil(T/M)).

    The rows are copied once into a contiguous padded buffer (leading zeros, point-reflected ends)
    and filtered along it; the FIR is evaluated only at the kept samples (polyphase,
    :func:`simgen.kernels.fir_decimate`).
    """
    M = aa.factor
    T = rows[0].shape[1]
    L = (len(aa.taps) - 1) // 2
    if T <= L:
        raise ConfigError(f"decimate: need more than {L} input samples for this anti-alias filter, got {T}")
    # output i is centred on input i*M, i.e. full-convolution index i*M + 2L (group delay compensated);
    # r leading zeros make that index a multiple of M (a polyphase down-sampling's phase 0)
    r = (-2 * L) % M
    C = sum(len(b) for b in rows)
    buf = np.empty((C, r + T + 2 * L))
    buf[:, :r] = 0.0
    x = buf[:, r + L:r + L + T]
    i = 0
    for b in rows:
        x[i:i + len(b)] = b
        i += len(b)
    # L samples each side by point reflection about the end samples (value and slope continuous); T > L
    head = buf[:, r:r + L]
    head[:] = x[:, L:0:-1]
    np.subtract(2.0 * x[:, :1], head, out=head)
    tail = buf[:, r + L + T:]
    tail[:] = x[:, -2:-L - 2:-1]
    np.subtract(2.0 * x[:, -1:], tail, out=tail)
    from simgen.kernels import fir_decimate   # (numba: imported on first use)

    # output i: the full convolution at index r + 2L + i M (as upfirdn's down-sampling would keep)
    n_out = (T + M - 1) // M
    return fir_decimate(np.asarray(aa.taps, float), buf, r + 2 * L, M, n_out, np.empty((C, n_out)))


def decimate(x: np.ndarray, aa: AntiAlias) -> np.ndarray:
    """Low-pass and keep every ``aa.factor``-th sample along axis 0: outputs at x[0], x[M], … (ceil(T/M) rows)."""
    x = np.asarray(x, dtype=np.float64)
    M = aa.factor
    if len(aa.taps) == 1:
        return x[::M].copy()
    flat = x.reshape(len(x), -1)
    y = _filter_rows([flat.T], aa)
    return np.ascontiguousarray(y.T).reshape((-1,) + x.shape[1:])


def decimate_many(arrays: dict[str, np.ndarray | None], aa: AntiAlias) -> dict[str, np.ndarray | None]:
    """Decimate several (T_in, k) arrays in one filter call (stacked columns); None stays None."""
    present = {k: np.asarray(v, dtype=np.float64) for k, v in arrays.items() if v is not None}
    if not present:
        return dict(arrays)
    res: dict[str, np.ndarray | None] = {k: None for k in arrays}
    if len(aa.taps) == 1:
        for k, v in present.items():
            res[k] = v[::aa.factor].copy()
        return res
    rows = [v.reshape(len(v), -1).T for v in present.values()]
    if len({b.shape[1] for b in rows}) != 1:
        raise ConfigError("decimate: the arrays must have the same number of samples")
    y = _filter_rows(rows, aa)
    i = 0
    for (k, v), b in zip(present.items(), rows):
        res[k] = np.ascontiguousarray(y[i:i + len(b)].T).reshape((y.shape[1],) + v.shape[1:])
        i += len(b)
    return res
