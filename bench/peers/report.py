"""RESULTS.md and results.json of bench/peers, from the cached per-(tool, model) records."""
import datetime
import json
import os
import shlex
import statistics

import tools


def _fmt(value, digits=3, fixed=None):
    if value is None:
        return "—"
    if isinstance(value, int):
        return f"{value:,}"
    if fixed is not None:
        return f"{value:.{fixed}f}"
    return f"{value:.{digits}g}"


def _meshed(r):
    """A run that left an evaluated mesh (converged or not)."""
    return r.get("quality") is not None


def _median(values):
    values = [v for v in values if v is not None]
    return statistics.median(values) if values else None


# A mesh that holds less than this fraction of the input's volume is flagged in the status column:
# a run can end normally (exit 0) with part of the volume left empty.
UNDERFILLED = 0.9


def _underfilled(r):
    q = r.get("quality") or {}
    return q.get("volume_ratio") is not None and q["volume_ratio"] < UNDERFILLED


def _status(r):
    if _underfilled(r):
        return f"{r['status']}, fills only {100 * r['quality']['volume_ratio']:.0f}% of the volume"
    return r["status"]


def _row(r):
    q = r.get("quality") or {}
    edge = r.get("mean_edge")
    vol = q.get("volume_ratio")
    return [r["tool"], _status(r), _fmt(r.get("wall_s"), fixed=2), _fmt(r.get("cpu_s"), fixed=2),
            _fmt((r["peak_kb"] / 1024) if r.get("peak_kb") else None, fixed=0), _fmt(q.get("tets")),
            _fmt(edge / r["l"] if edge else None, fixed=2), _fmt(q.get("min_sj"), fixed=3),
            _fmt(q.get("mean_sj"), fixed=3), _fmt(q.get("min_dihedral"), fixed=2),
            _fmt(q.get("hausdorff_pct")), _fmt(q.get("mean_dist_pct")), _fmt(100 * vol if vol is not None else None, fixed=1)]


MODEL_HEADER = ["tool", "status", "time s", "CPU s", "peak MB", "tets", "mean edge / l", "min SJ", "mean SJ",
                "min dihedral deg", "Hausdorff max %", "mean dist %", "volume %"]


def _command(argv, program_name_only=False):
    """An argv as a shell command line (quoted where needed), optionally with the program's path cut."""
    if program_name_only:
        argv = [os.path.basename(argv[0])] + list(argv[1:])
    return " ".join(shlex.quote(a) for a in argv)


def _table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(lines)


def _summary(records, models, idle):
    by = {(r["tool"], r["model"]): r for r in records}
    present = [t for t in tools.TOOLS if any(r["tool"] == t for r in records)]
    rows = []
    for tool in present:
        runs = [by[(tool, m)] for m in models if (tool, m) in by]
        meshed = [r for r in runs if _meshed(r)]
        ok = [r for r in runs if r["status"] == "ok"]
        q = [r["quality"] for r in meshed]
        kb_per_tet = [r["peak_kb"] / r["quality"]["tets"] for r in meshed if r.get("peak_kb") and r["quality"]["tets"]]
        floor = idle.get(tool)
        kb_per_tet_above = [(r["peak_kb"] - floor) / r["quality"]["tets"] for r in meshed
                            if floor is not None and r.get("peak_kb") and r["quality"]["tets"]]
        ratios, cpu_ratios = [], []  # advol's time / this tool's, on models where both left a mesh
        for r in meshed:
            a = by.get(("advol", r["model"]))
            if a and _meshed(a) and r.get("wall_s"):
                ratios.append(a["wall_s"] / r["wall_s"])
                if a.get("cpu_s") and r.get("cpu_s"):
                    cpu_ratios.append(a["cpu_s"] / r["cpu_s"])
        rows.append([tool, f"{len(ok)}/{len(runs)}", f"{len(meshed)}/{len(runs)}",
                     _fmt(_median([r["wall_s"] for r in meshed]), fixed=2),
                     _fmt(max([r["wall_s"] for r in meshed], default=None), fixed=2),
                     _fmt(_median([r.get("cpu_s") for r in meshed]), fixed=2),
                     _fmt(_median([r["peak_kb"] / 1024 for r in meshed if r.get("peak_kb")]), fixed=0),
                     _fmt(int(round(_median([x["tets"] for x in q]))) if q else None),
                     _fmt(_median(kb_per_tet), fixed=2),
                     _fmt(floor / 1024 if floor is not None else None, fixed=0),
                     _fmt(_median(kb_per_tet_above), fixed=2),
                     _fmt(_median([r["mean_edge"] / r["l"] for r in meshed if r.get("mean_edge")]), fixed=2),
                     _fmt(_median([x["min_sj"] for x in q]), fixed=3),
                     _fmt(_median([x["mean_sj"] for x in q]), fixed=3),
                     _fmt(_median([x["min_dihedral"] for x in q]), fixed=2),
                     _fmt(_median([x["hausdorff_pct"] for x in q])),
                     _fmt(_median([x["mean_dist_pct"] for x in q])),
                     _fmt(_median([100 * x["volume_ratio"] for x in q]), fixed=1),
                     "—" if tool == "advol" or not ratios else f"{_median(ratios):.2f} / {_median(cpu_ratios):.2f} ({len(ratios)})"])
    header = ["tool", "ok", "meshed", "median time s", "max time s", "median CPU s", "median peak MB", "median tets",
              "median KB / tet", "idle MB", "median KB / tet above idle", "median mean edge / l", "median min SJ", "median mean SJ", "median min dihedral",
              "median Hausdorff %", "median mean dist %", "median volume %", "advol / tool: wall, CPU (models)"]
    return _table(header, rows)


def _commands(records, models):
    """One example command per tool (the first model's), as it was run."""
    seen, lines = set(), []
    rank = {m: i for i, m in enumerate(models)}
    for tool in tools.TOOLS:
        for r in sorted(records, key=lambda r: rank.get(r["model"], len(rank))):
            if r["tool"] == tool and tool not in seen:
                seen.add(tool)
                lines.append(f"- {tool} ({r.get('version', '')}), {r['model']}: `{_command(r['argv'])}`")
                if tool == "gmsh" and r["params"].get("geo"):
                    lines.append("  with model.geo: `" + r["params"]["geo"].replace("\n", " ") + "`")
    return "\n".join(lines)


def write(records, opts, manifest_order, idle):
    models = [m for m in manifest_order if any(r["model"] == m for r in records)]
    models += sorted({r["model"] for r in records} - set(models))
    started = sorted(r["started"] for r in records if r.get("started"))
    loads = [r["machine"]["load_1min"] for r in records if r.get("machine", {}).get("load_1min") is not None]
    m = records[0]["machine"] if records else {"cpu": "?", "cores": "?"}
    out = [
        "# advol against TetGen, Gmsh, Netgen and CGAL Mesh_3",
        "",
        "Generated by `bench/peers/run_peers.sh` (bench/peers/README.md says how each tool is run and why); "
        "do not edit by hand.",
        "",
        f"Machine: {m['cpu']}, {m['cores']} cores; runs from {started[0] if started else '?'} to "
        f"{started[-1] if started else '?'}; report written {datetime.datetime.now().isoformat(timespec='seconds')}.",
        f"The machine was **shared** with other builds and runs while these timings were taken (1-minute load "
        f"average at the start of a run: median {_fmt(_median(loads), fixed=1)}, max {_fmt(max(loads, default=None), fixed=1)}"
        f" on {m['cores']} cores), so wall times are inflated and noisy; CPU s is user + system time of the process tree.",
        f"Target edge length l = {opts.edge:g} x the bbox diagonal of each model; every tool on one thread; "
        f"hard timeout {opts.timeout:g} s per run. Quality and distances: `advol quality OUT --surface MODEL --json` "
        "(SJ = scaled Jacobian; Hausdorff = two-sided, % of the diagonal; mean dist = mean of the two one-sided mean "
        "distances, %). mean edge / l: mean length of the output's edges over l, to compare sizes. volume %: "
        "the mesh's volume over the surface's.",
    ]
    out += [""] + list(opts.note)
    out += ["", "## Summary", "",
            "Medians over the models on which a tool left a mesh (\"meshed\"; \"ok\" = finished normally). "
            "advol / tool is the median, over the models where both left a mesh, of advol's wall time (and CPU "
            "time) divided by the tool's. KB / tet = peak memory / output tets. idle MB = the tool's peak memory when "
            "it only loads (its binary and libraries; Netgen: Python and its modules) and exits: "
            + ", ".join(f"`{_command(tools.idle_argv(t, opts), program_name_only=True)}`"
                        for t in tools.TOOLS if t in idle)
            + "; KB / tet above idle = (peak memory - idle) / output tets, what the mesh itself costs.", "",
            _summary(records, models, idle), ""]
    unfinished = [r for r in records if r["tool"] == "advol" and r["status"] != "ok"]
    if unfinished:
        out += [f"**advol did not finish normally on {len(unfinished)} of "
                f"{sum(r['tool'] == 'advol' for r in records)} models** (status column: stopped by its own "
                "time limit, or killed by the hard timeout): its times there are times to the stop, not to a "
                "converged mesh, and its quality figures are those of the unfinished mesh.", ""]
    underfilled = [r for r in records if _underfilled(r)]
    if underfilled:
        names = ", ".join(f"{r['tool']} on {r['model']} ({100 * r['quality']['volume_ratio']:.0f}%)" for r in underfilled)
        out += [f"**{len(underfilled)} meshes fill less than {100 * UNDERFILLED:.0f}% of the input's volume** "
                f"(volume % = mesh volume / surface volume; their Hausdorff distance shows the missing part): {names}.", ""]
    out += [
            "Commands (one model shown; the others differ only in paths and l):", "", _commands(records, models)]
    by = {(r["tool"], r["model"]): r for r in records}
    for model in models:
        first = next(r for r in records if r["model"] == model)
        out += ["", f"## {model}", "", f"diagonal {first['diagonal']:.6g}, l = {first['l']:.6g}", "",
                _table(MODEL_HEADER, [_row(by[(t, model)]) for t in tools.TOOLS if (t, model) in by])]
        errors = [f"- {t}: {by[(t, model)]['error']}" for t in tools.TOOLS
                  if (t, model) in by and by[(t, model)].get("error")]
        if errors:
            out += [""] + errors
    os.makedirs(opts.out_dir, exist_ok=True)
    with open(os.path.join(opts.out_dir, "RESULTS.md"), "w") as f:
        f.write("\n".join(out) + "\n")
    with open(os.path.join(opts.out_dir, "results.json"), "w") as f:
        json.dump({"edge_fraction": opts.edge, "timeout_s": opts.timeout, "runs": records}, f, indent=1)
