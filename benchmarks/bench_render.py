"""End-to-end render throughput per attachment (one worker, start-up excluded), and the
kinematics choice: batched chain kinematics vs MuJoCo's mj_inverse per sample.

Run: .venv/bin/python benchmarks/bench_render.py [--duration 60] [--repeats 3] [--attachment trolley]

The per-sample loops of walkers, noise_models and simgen are numba kernels (``*/kernels.py``),
compiled on first use and cached on disk (``__pycache__``; a cold cache costs about 30 s of
compilation once); the warm-up sequence of each attachment loads them, so the timed sequences
exclude start-up as the other imports and caches are.
"""
from __future__ import annotations

import argparse
import statistics
import tempfile
import time

import numpy as np


def stage_times(renderer, index: int, out: str) -> dict[str, float]:
    """Seconds spent in each stage of one sequence (the Renderer's own stages)."""
    from simgen.schema.oxiod_csv import write_oxiod_pair
    from simgen.schema.store import save_sequence

    t = [time.perf_counter()]
    gait = renderer.gait(index)
    t.append(time.perf_counter())
    fm, info = renderer.phone(gait, index)
    t.append(time.perf_counter())
    seq = renderer.synthesize(gait, fm, info, index)
    t.append(time.perf_counter())
    save_sequence(seq, f"{out}/store/{index}")
    t.append(time.perf_counter())
    write_oxiod_pair(seq, f"{out}/imu{index}.csv", f"{out}/vi{index}.csv")
    t.append(time.perf_counter())
    names = ("walker", "phone motion", "sensors+noise+OS", "store", "OxIOD CSV")
    return dict(zip(names, np.diff(t)))


def kinematics_choice() -> str:
    """Chain kinematics vs mj_inverse on the pocket phone: speed and agreement."""
    import mujoco

    from simgen.chain import BodyChain
    from simgen.render import RenderConfig, Renderer

    r = Renderer(RenderConfig(attachment="pocket", duration_s=10.0, noise="none"))
    gait = r.gait(0)
    m = r.model
    pl = r.attachment.placement(m, np.random.default_rng(0))
    import walkers
    from scipy.spatial.transform import Rotation

    s = walkers.build_spec(r.user, floor=False)
    x = Rotation.from_matrix(pl.rot).as_quat()
    s.body(pl.body).add_site(name="phone", pos=pl.pos_m, quat=[x[3], x[0], x[1], x[2]])
    s.add_sensor(name="acc", type=mujoco.mjtSensor.mjSENS_ACCELEROMETER, objtype=mujoco.mjtObj.mjOBJ_SITE, objname="phone")
    s.add_sensor(name="gyro", type=mujoco.mjtSensor.mjSENS_GYRO, objtype=mujoco.mjtObj.mjOBJ_SITE, objname="phone")
    mm = s.compile()
    mm.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONTACT | mujoco.mjtDisableBit.mjDSBL_CONSTRAINT
    d = mujoco.MjData(mm)
    T = len(gait.time_s)
    ref = np.empty((T, 6))
    t0 = time.perf_counter()
    for k in range(T):
        d.qpos[:], d.qvel[:], d.qacc[:] = gait.qpos[k], gait.qvel[k], gait.qacc[k]
        mujoco.mj_inverse(mm, d)
        ref[k] = d.sensordata[-6:]
    t_inv = (time.perf_counter() - t0) / T
    ch = BodyChain(mm, pl.body)
    t0 = time.perf_counter()
    f, w = ch.motion(gait.qpos, gait.qvel, gait.qacc).shifted(pl.pos_m, pl.rot).imu(np.array(mm.opt.gravity))
    t_chain = (time.perf_counter() - t0) / T
    err = max(np.abs(f - ref[:, :3]).max(), np.abs(w - ref[:, 3:]).max())
    return (f"| mj_inverse per sample (contacts and constraints off) | {t_inv * 1e6:.1f} µs |\n"
            f"| batched chain kinematics per sample | {t_chain * 1e6:.2f} µs |\n"
            f"| max difference (m/s², rad/s) | {err:.1e} |")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--duration", type=float, default=60.0)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--attachment", action="append", choices=["handheld", "pocket", "handbag", "trolley"],
                    help="only this attachment (repeatable; default: all, and the kinematics table)")
    args = ap.parse_args()
    from simgen.render import RenderConfig, Renderer

    print(f"{args.duration:.0f} s sequences, noise 'full', one process; median (min) of {args.repeats} after one warm-up\n")
    print("| attachment | walker | phone motion | sensors+noise+OS | store write | × real time (to store) | OxIOD CSV write | × real time (store + CSV) |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    for att in args.attachment or ("handheld", "pocket", "handbag", "trolley"):
        r = Renderer(RenderConfig(attachment=att, duration_s=args.duration, noise="full"))
        with tempfile.TemporaryDirectory() as out:
            stage_times(r, 0, out)  # warm-up (imports, caches)
            runs = [stage_times(r, i + 1, out) for i in range(args.repeats)]
        med = {k: statistics.median(x[k] for x in runs) for k in runs[0]}
        low = {k: min(x[k] for x in runs) for k in runs[0]}
        to_store = sum(v for k, v in med.items() if k != "OxIOD CSV")
        total = to_store + med["OxIOD CSV"]
        ms = {k: f"{v * 1e3:.0f} ms ({low[k] * 1e3:.0f})" for k, v in med.items()}
        print(f"| {att} | {ms['walker']} | {ms['phone motion']} | {ms['sensors+noise+OS']} | {ms['store']} | "
              f"{args.duration / to_store:.0f}× | {ms['OxIOD CSV']} | {args.duration / total:.0f}× |")
    if args.attachment:
        return
    print("\n| kinematics of the phone site (pocket, 10 s at 200 Hz) | |\n|---|---:|")
    print(kinematics_choice())


if __name__ == "__main__":
    main()
