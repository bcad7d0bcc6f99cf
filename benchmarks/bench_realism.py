"""Real versus synthetic: per-attachment statistics and a two-sample classifier AUC.

Renders normal-walking sequences in the Vicon room for each attachment with real data
(handheld: user 1, pocket: user 2, trolley: user 1, as recorded in the shared OxIOD subset) and
compares them with the real sequences (train.realism).

Run: .venv/bin/python benchmarks/bench_realism.py [--sequences 6] [--duration 120] [--attachment pocket] [--seed 100] [--no-auc]

Robustness survey over many phones (one draw per seed): ``--survey 0-12 --sequences 4 --duration 90``
prints, per attachment, how many synthetic walks have every statistic inside the widened real
range and which statistics the others miss (high or low).
"""
from __future__ import annotations

import argparse
from pathlib import Path


#: (label, getter) of the compared statistics of train.realism.SequenceStats.
STATS = [("dominant step frequency (Hz)", lambda x: x.step_freq_hz), ("|f| std (m/s²)", lambda x: x.accel_mag_std_mps2)]
STATS += [(f"gyro {a} std (rad/s)", (lambda k: lambda x: x.gyro_std_rads[k])(k)) for k, a in enumerate("xyz")]
ROOT = Path(__file__).resolve().parents[2] / "shared" / "data" / "oxiod"
USERS = {"handheld": 1, "pocket": 2, "trolley": 1}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--sequences", type=int, default=6)
    ap.add_argument("--duration", type=float, default=120.0)
    ap.add_argument("--noise", default="full")
    ap.add_argument("--seed", type=int, default=100, help="render seed (one physical phone per seed)")
    ap.add_argument("--root", default=str(ROOT))
    ap.add_argument("--attachment", action="append", choices=sorted(USERS),
                    help="only this attachment (repeatable; default: all)")
    ap.add_argument("--no-auc", action="store_true", help="skip the classifier AUC (the slow part)")
    ap.add_argument("--survey", metavar="A-B", help="seeds A..B (inclusive): the per-walk survey instead of the table")
    args = ap.parse_args()
    if args.survey:
        a, _, b = args.survey.partition("-")
        survey(range(int(a), int(b or a) + 1), args)
        return
    from simgen.render import RenderConfig, Renderer
    from train.data.oxiod import read_root
    from train.realism import classifier_auc, sequence_stats, widened_range

    real = read_root(args.root)
    print(f"synthetic: {args.sequences} × {args.duration:.0f} s per attachment, motion normal, path vicon-room, noise {args.noise}, seed {args.seed}, one phone per attachment (--same-phone)\n")
    print("| attachment | statistic | real (min–max) | allowed (×0.75–×1.25) | synthetic (min–max) | inside |")
    print("|---|---|---|---|---|---|")
    aucs = {}
    for att, user in USERS.items():
        if args.attachment and att not in args.attachment:
            continue
        rs = [s for s in real if s.meta.attachment == att]
        # one physical phone per attachment, as in OxIOD (each real set comes from one phone)
        r = Renderer(RenderConfig(attachment=att, user=user, duration_s=args.duration, noise=args.noise, seed=args.seed,
                                  same_phone=True))
        syn = [r.render(i) for i in range(args.sequences)]
        st_r, st_s = [sequence_stats(s) for s in rs], [sequence_stats(s) for s in syn]
        for label, get in STATS:
            rv, sv = [get(x) for x in st_r], [get(x) for x in st_s]
            lo, hi = widened_range(rv)
            inside = sum(lo <= v <= hi for v in sv)
            print(f"| {att} | {label} | {min(rv):.3f}–{max(rv):.3f} | {lo:.3f}–{hi:.3f} | {min(sv):.3f}–{max(sv):.3f} | {inside}/{len(sv)} |")
        if not args.no_auc:
            aucs[att] = classifier_auc(rs, syn)
    if not aucs:
        return
    print("\n| attachment | real-vs-synthetic classifier AUC (grouped 3-fold, logistic regression on 2 s window features) |")
    print("|---|---:|")
    for att, a in aucs.items():
        print(f"| {att} | {a:.3f} |")


def survey(seeds: range, args: argparse.Namespace) -> None:
    """Per attachment: synthetic walks (``args.sequences`` per seed, one phone per seed) with every
    statistic inside the widened real range, and the misses per statistic."""
    from simgen.render import RenderConfig, Renderer
    from train.data.oxiod import read_root
    from train.realism import sequence_stats, widened_range

    real = read_root(args.root)
    print(f"survey: seeds {seeds.start}-{seeds.stop - 1}, {args.sequences} × {args.duration:.0f} s per seed, motion normal, "
          f"path vicon-room, noise {args.noise}, one phone per seed (--same-phone)\n")
    print("| attachment | walks | every statistic inside | misses (statistic: too low / too high) |")
    print("|---|---:|---:|---|")
    for att, user in USERS.items():
        if args.attachment and att not in args.attachment:
            continue
        st_r = [sequence_stats(s) for s in real if s.meta.attachment == att]
        ranges = [widened_range([get(x) for x in st_r]) for _, get in STATS]
        walks, good = 0, 0
        misses = {label: [0, 0] for label, _ in STATS}
        for seed in seeds:
            r = Renderer(RenderConfig(attachment=att, user=user, duration_s=args.duration, noise=args.noise, seed=seed,
                                      same_phone=True))
            for i in range(args.sequences):
                x = sequence_stats(r.render(i))
                ok = True
                for (label, get), (lo, hi) in zip(STATS, ranges):
                    v = get(x)
                    if v < lo or v > hi:
                        misses[label][v > hi] += 1
                        ok = False
                walks += 1
                good += ok
        text = ", ".join(f"{k}: {lo} / {hi}" for k, (lo, hi) in misses.items() if lo or hi) or "none"
        print(f"| {att} | {walks} | {good} | {text} |")


if __name__ == "__main__":
    main()
