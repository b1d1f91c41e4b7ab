#!/usr/bin/python3
"""Plots of a sweep's results folder (as written by `advol sweep`), as PNG files plus an index.html.

    make_report.py RESULTS -o DIR [--max-cut-faces N]

Reads RESULTS/sweep.json and, for every cell folder it lists, run.json, metrics.jsonl, summary.json and
mesh.mesh; never runs anything. Draws:
  * per run: active vertices, volume filled, min/mean scaled Jacobian, and the time per phase (advance,
    refine, smooth stacked; the move-guard checks, which run inside advance and smooth, as a line),
    against the iteration;
  * per model with several runs: the same curves overlaid, one line per strategy combination;
  * per final mesh: histograms of the scaled Jacobian and of the minimum dihedral angle of every tet
    (computed here with numpy from the .mesh file, with the definitions of core/quality/tet_quality.h);
  * per final mesh: a cut-away view: the tets whose centroid lies on one side of a plane through the
    centre of the bounding box, their exposed faces coloured by the tet's scaled Jacobian.
Also writes DIR/report.json: the figure files and the recomputed mesh statistics of every cell.
Exit codes: 0 ok, 1 missing dependency or internal error, 2 not a results folder or bad usage.
"""
import argparse
import html
import json
import os
import sys


def fail(code, message):
    print("make_report: error: " + message, file=sys.stderr)
    sys.exit(code)


try:
    import numpy as np
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection
except ImportError as e:  # the one dependency the C++ side cannot check
    fail(1, "%s (install Debian's python3-matplotlib and python3-numpy)" % e)

PHASES = ["advance", "refine", "smooth", "checks"]
MIN_SJ_FLOOR = 1e-12           # min SJ plotted on a log axis; 0 and below are drawn at the floor
SJ_RANGE = (0.0, 1.0)          # kScaledJacobianRange
DIHEDRAL_RANGE = (0.0, 90.0)   # kMinDihedralRange
# Local vertex triples of the face opposite vertex k, and the six edges.
FACES = np.array([[1, 2, 3], [0, 3, 2], [0, 1, 3], [0, 2, 1]])
EDGES = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)]


# ---------------------------------------------------------------- reading the results folder

def read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except FileNotFoundError:
        return None
    except ValueError as e:
        fail(2, "%s: invalid JSON: %s" % (path, e))


def read_metrics(path):
    rows = []
    try:
        with open(path) as f:
            for line in f:
                line = line.strip()
                if line:
                    try:
                        rows.append(json.loads(line))
                    except ValueError:
                        break  # a run killed mid-line: keep the complete rows
    except FileNotFoundError:
        pass
    return rows


def kept_attempt_rows(rows, summary):
    """The rows of the attempt the run kept: a stalled run's retries (retry_on_stall) start again at
    iteration 1, their rows marked "attempt" (none on the first attempt's)."""
    kept = (summary or {}).get("kept_attempt", 0)
    return [r for r in rows if r.get("attempt", 0) == kept]


def label_of(overrides):
    if not overrides:
        return "(base)"
    return ", ".join("%s=%s" % (k, v if isinstance(v, str) else json.dumps(v)) for k, v in sorted(overrides.items()))


def varying_keys(cells):
    """The override keys whose value is not the same in every cell: the ones worth naming in labels."""
    keys = sorted({k for c in cells for k in c["overrides"]})
    return [k for k in keys if len({json.dumps(c["overrides"].get(k), sort_keys=True) for c in cells}) > 1]


def read_cells(results):
    sweep = read_json(os.path.join(results, "sweep.json"))
    if not isinstance(sweep, dict) or not isinstance(sweep.get("cells"), list):
        fail(2, "%s: not a sweep results folder (no valid sweep.json)" % results)
    cells = []
    for c in sweep["cells"]:
        folder = os.path.join(results, c.get("folder", ""))
        run = read_json(os.path.join(folder, "run.json")) or {}
        status = run.get("status", "not run")
        summary = read_json(os.path.join(folder, "summary.json")) if status in ("converged", "not_converged") else None
        model = c.get("model", "")
        cells.append({
            "id": c.get("id", ""),
            "name": os.path.basename(folder),
            "model": os.path.splitext(os.path.basename(model))[0],
            "folder": folder,
            "overrides": c.get("overrides", {}),
            "status": status,
            "run": run,
            "summary": summary,
            "metrics": kept_attempt_rows(read_metrics(os.path.join(folder, "metrics.jsonl")), summary),
            "mesh": os.path.join(folder, "mesh.mesh"),
        })
    # Labels name only what tells cells apart; with a single combination, all of its overrides.
    varying = varying_keys(cells)
    for c in cells:
        shown = {k: v for k, v in c["overrides"].items() if k in varying} if varying else c["overrides"]
        c["label"] = label_of(shown)
    return cells


def read_medit(path):
    """Vertices (n,3) and tets (m,4, 0-based) of an ASCII Medit .mesh file."""
    with open(path) as f:
        tokens = f.read().split()
    vertices = tets = None
    i = 0
    while i < len(tokens):
        word = tokens[i]
        if word == "Vertices":
            n = int(tokens[i + 1])
            vertices = np.array(tokens[i + 2:i + 2 + 4 * n], dtype=float).reshape(n, 4)[:, :3]
            i += 2 + 4 * n
        elif word == "Tetrahedra":
            n = int(tokens[i + 1])
            tets = np.array(tokens[i + 2:i + 2 + 5 * n], dtype=np.int64).reshape(n, 5)[:, :4] - 1
            i += 2 + 5 * n
        elif word in ("Triangles", "Edges"):
            n = int(tokens[i + 1])
            i += 2 + (4 if word == "Triangles" else 3) * n
        else:
            i += 1
    if vertices is None or tets is None:
        raise ValueError("%s: no Vertices or Tetrahedra section" % path)
    return vertices, tets


# ---------------------------------------------------------------- tet quality (numpy)

def scaled_jacobian(p):
    """Verdict's scaled Jacobian of tets p (m,4,3)."""
    a, b, c, d = p[:, 0], p[:, 1], p[:, 2], p[:, 3]
    jac = np.einsum("ij,ij->i", b - a, np.cross(c - a, d - a))
    sq = lambda u: np.einsum("ij,ij->i", u, u)
    l01, l02, l03, l12, l13, l23 = sq(b - a), sq(c - a), sq(d - a), sq(c - b), sq(d - b), sq(d - c)
    corner = np.max(np.stack([l01 * l02 * l03, l01 * l12 * l13, l02 * l12 * l23, l03 * l13 * l23]), axis=0)
    den = np.maximum(np.sqrt(corner), np.abs(jac))
    out = np.zeros_like(jac)
    ok = den > 0
    out[ok] = np.sqrt(2.0) * jac[ok] / den[ok]
    return out


def min_dihedral_deg(p):
    """Smallest interior dihedral angle of tets p (m,4,3), in degrees."""
    normals = []
    for k in range(4):
        q = p[:, FACES[k]]
        n = np.cross(q[:, 1] - q[:, 0], q[:, 2] - q[:, 0])
        # Make every normal point away from the opposite vertex (outward), whatever the orientation.
        away = np.einsum("ij,ij->i", n, p[:, k] - q[:, 0]) > 0
        n[away] *= -1
        normals.append(n)
    angles = []
    for i, j in EDGES:
        k, l = [v for v in range(4) if v not in (i, j)]
        nk, nl = normals[k], normals[l]
        between = np.arctan2(np.linalg.norm(np.cross(nk, nl), axis=1), np.einsum("ij,ij->i", nk, nl))
        angles.append(180.0 - np.degrees(between))
    return np.min(np.stack(angles), axis=0)


# ---------------------------------------------------------------- figures

def save(fig, out_dir, name):
    fig.savefig(os.path.join(out_dir, name), dpi=110)
    plt.close(fig)
    return name


def series(metrics, key, sub=None):
    xs = [m.get("iteration", i + 1) for i, m in enumerate(metrics)]
    if sub is None:
        ys = [m.get(key, np.nan) for m in metrics]
    else:
        ys = [m.get(key, {}).get(sub, np.nan) for m in metrics]
    return np.array(xs, dtype=float), np.array(ys, dtype=float)


def curves_figure(cell, out_dir):
    m = cell["metrics"]
    if not m:
        return None
    fig, ax = plt.subplots(2, 2, figsize=(10, 7))
    x, active = series(m, "active_vertices")
    _, boundary = series(m, "boundary_vertices")
    ax[0, 0].plot(x, active, label="active")
    ax[0, 0].plot(x, boundary, "--", label="boundary", alpha=0.6)
    ax[0, 0].set_title("boundary vertices of M")
    ax[0, 0].legend()
    _, fill = series(m, "fill_fraction")
    ax[0, 1].plot(x, 100 * fill)
    ax[0, 1].set_ylim(0, 105)
    ax[0, 1].set_title("volume filled (% of T)")
    _, min_sj = series(m, "min_sj")
    _, mean_sj = series(m, "mean_sj")
    ax[1, 0].plot(x, mean_sj, color="tab:blue", label="mean (left)")
    ax[1, 0].set_ylim(0, 1)
    ax[1, 0].set_title("scaled Jacobian: mean, and min on a log scale")
    low = ax[1, 0].twinx()
    low.semilogy(x, np.maximum(min_sj, MIN_SJ_FLOOR), color="tab:red", label="min (right, log)")
    low.set_ylim(MIN_SJ_FLOOR, 1)
    lines = ax[1, 0].get_lines() + low.get_lines()
    ax[1, 0].legend(lines, [l.get_label() for l in lines], loc="lower left", fontsize=8)
    # advance, refine and smooth follow each other; the move-guard checks run inside advance and
    # smooth, so they are drawn as a line over the stack rather than stacked on it.
    stacked = [p for p in PHASES if p != "checks"]
    ax[1, 1].stackplot(x, *[series(m, "time_s", p)[1] for p in stacked], labels=stacked)
    ax[1, 1].plot(x, series(m, "time_s", "checks")[1], "k--", lw=1, label="guard checks (inside advance+smooth)")
    _, elapsed = series(m, "elapsed_s")
    ax[1, 1].plot(x, np.diff(elapsed, prepend=0.0), color="grey", lw=0.8, label="iteration wall time")
    ax[1, 1].set_title("time per iteration by phase (s)")
    ax[1, 1].legend(loc="upper left", fontsize=7)
    for a in ax.flat:
        a.set_xlabel("iteration")
        a.grid(alpha=0.3)
    fig.suptitle("%s  [%s]  %s" % (cell["model"], cell["label"], cell["status"]))
    fig.tight_layout()
    return save(fig, out_dir, "curves-%s.png" % cell["name"])


def overlay_figure(model, cells, out_dir):
    runs = [c for c in cells if c["metrics"]]
    if len(runs) < 2:
        return None
    fig, ax = plt.subplots(2, 2, figsize=(10, 7))
    for c in runs:
        x, fill = series(c["metrics"], "fill_fraction")
        ax[0, 0].plot(x, 100 * fill, label=c["label"])
        ax[0, 1].plot(*series(c["metrics"], "active_vertices"), label=c["label"])
        ax[1, 0].plot(*series(c["metrics"], "mean_sj"), label=c["label"])
        x, min_sj = series(c["metrics"], "min_sj")
        ax[1, 1].semilogy(x, np.maximum(min_sj, MIN_SJ_FLOOR), label=c["label"])
    ax[1, 1].set_ylim(MIN_SJ_FLOOR, 1)
    for a, title in zip(ax.flat, ["volume filled (%)", "active vertices", "mean scaled Jacobian", "min scaled Jacobian (log)"]):
        a.set_title(title)
        a.set_xlabel("iteration")
        a.grid(alpha=0.3)
    handles, labels = ax[0, 0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=min(3, len(labels)), fontsize=8)
    fig.suptitle("%s: strategies compared" % model)
    fig.tight_layout(rect=(0, 0.04 + 0.03 * ((len(labels) - 1) // 3), 1, 1))
    return save(fig, out_dir, "overlay-%s.png" % model)


def quality_figures(cell, out_dir, max_cut_faces):
    if cell["summary"] is None or not os.path.exists(cell["mesh"]):
        return None, None, None
    vertices, tets = read_medit(cell["mesh"])
    p = vertices[tets]
    sj = scaled_jacobian(p)
    dihedral = min_dihedral_deg(p)
    fig, ax = plt.subplots(1, 2, figsize=(10, 3.8))
    ax[0].hist(np.clip(sj, *SJ_RANGE), bins=50, range=SJ_RANGE, color="tab:blue")
    ax[0].set_title("scaled Jacobian (min %.3g, mean %.3f)" % (sj.min(), sj.mean()))
    ax[1].hist(np.clip(dihedral, *DIHEDRAL_RANGE), bins=45, range=DIHEDRAL_RANGE, color="tab:orange")
    ax[1].set_title("min dihedral angle, deg (min %.2f)" % dihedral.min())
    for a in ax:
        a.set_ylabel("tets")
        a.grid(alpha=0.3)
    fig.suptitle("%s [%s]: %d tets" % (cell["model"], cell["label"], len(tets)))
    fig.tight_layout()
    hist = save(fig, out_dir, "hist-%s.png" % cell["name"])
    cut = cut_figure(cell, vertices, tets, sj, out_dir, max_cut_faces)
    stats = {"tets": int(len(tets)), "sj_min": float(sj.min()), "sj_mean": float(sj.mean()),
             "dihedral_min": float(dihedral.min())}
    return hist, cut, stats


def cut_figure(cell, vertices, tets, sj, out_dir, max_cut_faces):
    lo, hi = vertices.min(axis=0), vertices.max(axis=0)
    centre = 0.5 * (lo + hi)
    # Cut across the smallest extent: the plane then holds the two largest, the widest section.
    axis = int(np.argmin(hi - lo))
    centroids = vertices[tets].mean(axis=1)
    kept = np.nonzero(centroids[:, axis] <= centre[axis])[0]
    if len(kept) == 0:
        return None
    # Faces of the kept tets that no other kept tet shares: the surface of the cut-away solid.
    faces = tets[kept][:, FACES].reshape(-1, 3)
    owner = np.repeat(kept, 4)
    key = np.sort(faces, axis=1)
    _, inverse, counts = np.unique(key, axis=0, return_inverse=True, return_counts=True)
    exposed = counts[inverse.reshape(-1)] == 1
    faces, owner = faces[exposed], owner[exposed]
    # Look at the cut face from the side it faces (+axis), from above and aside.
    elev, azim = {0: (25, 40), 1: (25, 130), 2: (65, -50)}[axis]
    e, a = np.radians(elev), np.radians(azim)
    towards_viewer = np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])
    # Back-face culling: mplot3d sorts polygons only roughly, so faces turned away would show through.
    q = vertices[faces]
    normal = np.cross(q[:, 1] - q[:, 0], q[:, 2] - q[:, 0])
    inward = np.einsum("ij,ij->i", normal, centroids[owner] - q[:, 0]) > 0
    normal[inward] *= -1
    front = normal @ towards_viewer > 0
    faces, owner = faces[front], owner[front]
    if len(faces) > max_cut_faces:  # keep the faces nearest the cut
        order = np.argsort(-vertices[faces].mean(axis=1)[:, axis])
        faces, owner = faces[order[:max_cut_faces]], owner[order[:max_cut_faces]]
    cmap = plt.get_cmap("RdYlGn")
    colours = cmap(np.clip(sj[owner], 0, 1))
    fig = plt.figure(figsize=(8, 7))
    ax = fig.add_axes((-0.08, -0.06, 0.92, 1.0), projection="3d")  # mplot3d leaves wide margins otherwise
    ax.add_collection3d(Poly3DCollection(vertices[faces], facecolors=colours, edgecolors=(0, 0, 0, 0.15), linewidths=0.2))
    span = (hi - lo).max() / 2 * 0.8  # a little zoom: the axes box has empty corners
    for setter, c in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), centre):
        setter(c - span, c + span)
    ax.view_init(elev=elev, azim=azim)
    ax.set_axis_off()
    mappable = plt.cm.ScalarMappable(cmap=cmap, norm=plt.Normalize(0, 1))
    fig.colorbar(mappable, cax=fig.add_axes((0.86, 0.2, 0.03, 0.6)), label="scaled Jacobian of the tet")
    ax.set_title("%s [%s]\ncut-away: the %d of %d tets with centroid %s <= %.3g, faces by SJ"
                 % (cell["model"], cell["label"], len(kept), len(tets), "xyz"[axis], centre[axis]), fontsize=9, y=0.97)
    return save(fig, out_dir, "cut-%s.png" % cell["name"])


# ---------------------------------------------------------------- index.html

def fmt(v, spec):
    return format(v, spec) if isinstance(v, (int, float)) else "-"


def write_index(results, out_dir, cells, entries, overlays):
    rows = []
    for c in cells:
        s = c["summary"] or {}
        d = s.get("distance_percent_of_diagonal", {})
        rows.append("<tr><td><a href='#%s'>%s</a></td><td>%s</td><td>%s</td><td>%s</td><td>%s</td><td>%s</td>"
                    "<td>%s</td><td>%s</td><td>%s</td></tr>" % (
                        c["name"], html.escape(c["model"]), html.escape(c["label"]), c["status"],
                        fmt(s.get("iterations"), "d"), fmt(s.get("seconds"), ".2f"),
                        fmt(s.get("scaled_jacobian", {}).get("min"), ".3g"),
                        fmt(s.get("scaled_jacobian", {}).get("mean"), ".3f"),
                        fmt(100 * s["fill_fraction"] if "fill_fraction" in s else None, ".1f"),
                        fmt(d.get("hausdorff"), ".3g")))
    parts = ["<!doctype html><html><head><meta charset='utf-8'><title>advol report</title>",
             "<style>body{font-family:sans-serif;margin:2em}td,th{padding:2px 8px;border-bottom:1px solid #ddd}"
             "img{max-width:100%;border:1px solid #eee}</style></head><body>",
             "<h1>advol sweep report</h1><p>Results: <code>%s</code>, %d cells.</p>" % (html.escape(results), len(cells)),
             "<table><tr><th>cell</th><th>model</th><th>strategies</th><th>status</th><th>iterations</th><th>time (s)</th>"
             "<th>min SJ</th><th>mean SJ</th><th>fill %</th><th>Hausdorff % diag</th></tr>", *rows, "</table>"]
    if overlays:
        parts.append("<h2>Strategies compared per model</h2>")
        parts += ["<p><img src='%s'></p>" % o for o in overlays]
    parts.append("<h2>Runs</h2>")
    for c, e in zip(cells, entries):
        parts.append("<h3 id='%s'>%s [%s]: %s</h3>" % (c["name"], html.escape(c["model"]), html.escape(c["label"]), c["status"]))
        if e.get("stats"):
            st = e["stats"]
            parts.append("<p>%d tets; recomputed from mesh.mesh: min SJ %.3g, mean SJ %.3f, min dihedral %.2f deg.</p>"
                         % (st["tets"], st["sj_min"], st["sj_mean"], st["dihedral_min"]))
        for key in ("curves", "hist", "cut"):
            if e.get(key):
                parts.append("<p><img src='%s'></p>" % e[key])
        if not any(e.get(k) for k in ("curves", "hist", "cut")):
            parts.append("<p>No data (the cell has not produced metrics).</p>")
    parts.append("</body></html>")
    with open(os.path.join(out_dir, "index.html"), "w") as f:
        f.write("\n".join(parts) + "\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("results")
    parser.add_argument("-o", "--output", required=True)
    parser.add_argument("--max-cut-faces", type=int, default=60000,
                        help="draw at most this many faces in a cut-away view (the ones nearest the cut)")
    args = parser.parse_args()
    results = os.path.abspath(args.results)
    cells = read_cells(results)
    os.makedirs(args.output, exist_ok=True)
    entries = []
    for c in cells:
        e = {"curves": curves_figure(c, args.output)}
        try:
            e["hist"], e["cut"], e["stats"] = quality_figures(c, args.output, args.max_cut_faces)
        except (ValueError, IndexError) as err:
            print("make_report: %s: cannot read the mesh: %s" % (c["name"], err), file=sys.stderr)
        entries.append(e)
        print("make_report: %s done" % c["name"], flush=True)
    overlays = []
    for model in dict.fromkeys(c["model"] for c in cells):
        o = overlay_figure(model, [c for c in cells if c["model"] == model], args.output)
        if o:
            overlays.append(o)
    write_index(results, args.output, cells, entries, overlays)
    # The numbers behind the pictures, for scripts and tests: figures per cell, stats recomputed here.
    with open(os.path.join(args.output, "report.json"), "w") as f:
        json.dump({"results": results, "overlays": overlays,
                   "cells": [dict(name=c["name"], model=c["model"], label=c["label"], status=c["status"], **e)
                             for c, e in zip(cells, entries)]}, f, indent=2)
    print("make_report: wrote %s" % os.path.join(args.output, "index.html"))


if __name__ == "__main__":
    main()
