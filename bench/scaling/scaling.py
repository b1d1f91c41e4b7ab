"""Scaling study: advol's wall time and peak memory against output tets, and 1 against 2 threads.

Runs `advol mesh` (configs/default.json) on a few models at several target edge lengths and thread
counts, one run at a time, each under GNU time (bench/peers/measure.py), and writes RESULTS.md and
scaling.png beside this file: per run the wall and CPU time, peak memory, tets and bytes per tet; per
model the fitted exponent of time ~ tets^k and memory ~ tets^k (least squares in log-log) and the
speed-up from 1 to 2 threads. Every figure comes from one run on one machine: quote ratios, not seconds.

  /usr/bin/python3 bench/scaling/scaling.py [--models sphere,duck,bone] [--edges 0.08,0.04,0.02]
      [--threads 1,2] [--advol build/advol] [--work /tmp/advol-scaling] [--timeout 1800] [--report-only]
      [--resume] [--cached-only]

--resume reuses a run whose folder already holds its finished record (same command and timeout), so a long study
can be stopped and taken up again; --cached-only runs nothing and reports the cached runs it finds.
"""
import argparse
import json
import math
import os
import platform
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "bench", "peers"))
from measure import run_measured  # noqa: E402


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--models", default="sphere,duck,bone")
    p.add_argument("--edges", default="0.08,0.04,0.02", help="target edge lengths, fractions of the diagonal")
    p.add_argument("--threads", default="1,2")
    p.add_argument("--advol", default=os.path.join(ROOT, "build", "advol"))
    p.add_argument("--data-dir", default=os.path.join(ROOT, "..", "shared", "data", "meshes"))
    p.add_argument("--work", default="/tmp/advol-scaling", help="run folders (outside the repository)")
    p.add_argument("--timeout", type=float, default=1800)
    p.add_argument("--out", default=HERE, help="where RESULTS.md and scaling.png go")
    p.add_argument("--report-only", action="store_true", help="rewrite RESULTS.md and scaling.png from results.json")
    p.add_argument("--resume", action="store_true", help="reuse runs already finished in --work with the same command")
    p.add_argument("--cached-only", action="store_true", help="run nothing: report the runs finished in --work")
    return p.parse_args(argv)


def run_one(opts, model, edge, threads):
    run_dir = os.path.join(opts.work, model, "l%g_t%d" % (edge, threads))
    os.makedirs(run_dir, exist_ok=True)
    mesh = os.path.join(run_dir, "out.mesh")
    argv = [opts.advol, "mesh", os.path.join(opts.data_dir, model + ".obj"), "-o", mesh,
            "--config", os.path.join(ROOT, "configs", "default.json"), "--quiet",
            "--set", "target_edge_length=%g" % edge, "--set", "limits.threads=%d" % threads,
            "--set", "limits.timeout_seconds=%d" % int(opts.timeout)]
    record_path = os.path.join(run_dir, "record.json")
    if opts.resume or opts.cached_only:
        cached = cached_record(record_path, argv, opts.timeout)
        if cached is not None or opts.cached_only:
            return cached
    if os.path.exists(record_path):
        os.remove(record_path)  # a run stopped half-way must not leave the previous run's record
    record = run_measured(argv, opts.timeout + 60, run_dir, os.path.join(run_dir, "log.txt"))
    record.update({"model": model, "edge": edge, "threads": threads, "argv": argv, "timeout_s": opts.timeout})
    summary_path = os.path.join(run_dir, "out.summary.json")
    if os.path.exists(summary_path):
        with open(summary_path) as f:
            s = json.load(f)
        record.update({"tets": s["tets"], "stop_reason": s["stop_reason"], "converged": s["converged"]})
    with open(record_path + ".tmp", "w") as f:
        json.dump(record, f, indent=1)
    os.replace(record_path + ".tmp", record_path)  # written last: its presence means the run finished
    return record


def cached_record(record_path, argv, timeout_s):
    """The record a finished run of this very command (same argv and timeout) left, or None."""
    if not os.path.exists(record_path):
        return None
    with open(record_path) as f:
        record = json.load(f)
    if record.get("argv") != argv or record.get("timeout_s") != timeout_s:
        return None
    return record


def fit_exponent(xs, ys):
    """k of y ~ x^k by least squares on logs; None with fewer than two distinct points."""
    pts = [(math.log(x), math.log(y)) for x, y in zip(xs, ys) if x and y and x > 0 and y > 0]
    if len({p[0] for p in pts}) < 2:
        return None
    mx = sum(p[0] for p in pts) / len(pts)
    my = sum(p[1] for p in pts) / len(pts)
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    return sum((p[0] - mx) * (p[1] - my) for p in pts) / sxx


def fmt(v, spec):
    return "-" if v is None else format(v, spec)


def write_report(opts, records):
    lines = ["# advol scaling study", "",
             "Generated by `bench/scaling/scaling.py` (configs/default.json; one run per row, runs one after",
             "another) on %s, %d cores. Wall and CPU time in seconds, peak resident memory in MB." %
             (platform.node(), os.cpu_count() or 0), "",
             "| model | l | threads | stop | tets | wall s | CPU s | peak MB | bytes/tet |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in records:
        tets = r.get("tets")
        peak = r.get("peak_kb")
        lines.append("| %s | %g | %d | %s | %s | %s | %s | %s | %s |" % (
            r["model"], r["edge"], r["threads"], r.get("stop_reason", "exit %s" % r.get("exit_code")),
            tets if tets is not None else "-", fmt(r.get("wall_s"), ".1f"), fmt(r.get("cpu_s"), ".1f"),
            fmt(peak / 1024 if peak else None, ".0f"), fmt(peak * 1024 / tets if peak and tets else None, ".0f")))
    lines += ["", "Per model (threads = 1): exponent k of wall time ~ tets^k and of peak memory ~ tets^k;",
              "speed-up = wall time with 1 thread / with 2 threads at the finest l run with both.", "",
              "| model | time exponent | memory exponent | speed-up 1 -> 2 threads |", "|---|---|---|---|"]
    for model in opts.models.split(","):
        one = [r for r in records if r["model"] == model and r["threads"] == 1 and r.get("tets")]
        k_time = fit_exponent([r["tets"] for r in one], [r.get("wall_s") for r in one])
        k_mem = fit_exponent([r["tets"] for r in one], [r.get("peak_kb") for r in one])
        speedup = None
        for edge in sorted({r["edge"] for r in records}, reverse=True):  # ends at the finest l
            t1 = [r for r in records if r["model"] == model and r["edge"] == edge and r["threads"] == 1]
            t2 = [r for r in records if r["model"] == model and r["edge"] == edge and r["threads"] == 2]
            if t1 and t2 and t1[0].get("wall_s") and t2[0].get("wall_s"):
                speedup = t1[0]["wall_s"] / t2[0]["wall_s"]
        lines.append("| %s | %s | %s | %s |" % (model, fmt(k_time, ".2f"), fmt(k_mem, ".2f"), fmt(speedup, ".2f")))
    lines += ["", "![time and memory against tets](scaling.png)", ""]
    with open(os.path.join(opts.out, "RESULTS.md"), "w") as f:
        f.write("\n".join(lines))
    with open(os.path.join(opts.out, "results.json"), "w") as f:
        json.dump(records, f, indent=1)


def plot(opts, records):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("scaling: matplotlib not found (python3-matplotlib); no plot", file=sys.stderr)
        return
    fig, (ax_t, ax_m) = plt.subplots(1, 2, figsize=(10, 4))
    for model in opts.models.split(","):
        for threads in sorted({r["threads"] for r in records}):
            rows = sorted((r for r in records if r["model"] == model and r["threads"] == threads and r.get("tets")),
                          key=lambda r: r["tets"])
            if not rows:
                continue
            label = "%s, %d thread%s" % (model, threads, "s" if threads > 1 else "")
            ax_t.loglog([r["tets"] for r in rows], [r["wall_s"] for r in rows], "o-", label=label)
            if threads == 1:
                ax_m.loglog([r["tets"] for r in rows], [r["peak_kb"] / 1024 for r in rows], "o-", label=model)
    tets = [r["tets"] for r in records if r.get("tets")]
    if tets:  # the target of the performance issue: at most 1 KB of peak memory per output tet
        lo, hi = min(tets), max(tets)
        ax_m.loglog([lo, hi], [lo / 1024, hi / 1024], "k--", label="1 KB per tet")
    ax_t.set_xlabel("output tets")
    ax_t.set_ylabel("wall time (s)")
    ax_m.set_xlabel("output tets")
    ax_m.set_ylabel("peak memory (MB)")
    ax_t.legend(fontsize=7)
    ax_m.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(opts.out, "scaling.png"), dpi=110)


def main(argv):
    opts = parse_args(argv)
    if opts.report_only:
        with open(os.path.join(opts.out, "results.json")) as f:
            records = json.load(f)
        write_report(opts, records)
        plot(opts, records)
        return
    if not os.path.exists(opts.advol):
        sys.exit("scaling: %s not found (build advol first: cmake --build build)" % opts.advol)
    records = []
    for model in opts.models.split(","):
        for edge in [float(e) for e in opts.edges.split(",")]:
            for threads in [int(t) for t in opts.threads.split(",")]:
                r = run_one(opts, model, edge, threads)
                if r is None:
                    continue  # --cached-only and not run yet
                print("scaling: %s l=%g threads=%d: %s tets, %.1f s, %s MB" % (
                    model, edge, threads, r.get("tets", "-"), r.get("wall_s") or float("nan"),
                    fmt(r["peak_kb"] / 1024 if r.get("peak_kb") else None, ".0f")), flush=True)
                records.append(r)
    write_report(opts, records)
    plot(opts, records)


if __name__ == "__main__":
    main(sys.argv[1:])
