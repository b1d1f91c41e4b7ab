"""bench/peers driver: run TetGen, Gmsh, Netgen, CGAL Mesh_3 and advol on the same models at the same
target edge length, one tool at a time, evaluate every output with `advol quality --surface`,
cache one result per (tool, model) and write RESULTS.md and results.json from everything cached.

Called by run_peers.sh (which installs the peers and builds cgal_mesh3 first); run it directly
with /usr/bin/python3 only when the tools are already in place. `--help` lists the options.
"""
import argparse
import datetime
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.dont_write_bytecode = True  # no __pycache__ in the source tree

import measure  # noqa: E402
import report  # noqa: E402
import surface_io  # noqa: E402
import tools  # noqa: E402

REPO = os.path.dirname(os.path.dirname(HERE))


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--models", default="", help="comma-separated model names (NAME.obj in --data-dir) or paths; "
                   "default: the valid developer models of MANIFEST.md")
    p.add_argument("--tools", default=",".join(tools.TOOLS), help="comma-separated subset of " + ",".join(tools.TOOLS))
    p.add_argument("--edge", type=float, default=0.02, help="target edge length as a fraction of the bbox diagonal")
    p.add_argument("--timeout", type=float, default=600, help="hard wall-clock limit per run, seconds")
    p.add_argument("--results-dir", default="/tmp/advol-peers", help="cache of runs and outputs")
    p.add_argument("--data-dir", default="/work/shared/data/meshes")
    p.add_argument("--advol", default=os.path.join(REPO, "build", "advol"))
    p.add_argument("--advol-config", default=os.path.join(REPO, "configs", "default.json"))
    p.add_argument("--advol-timeout", type=float, default=0,
                   help="advol's own limits.timeout_seconds (clean stop, valid mesh, exit 3); 0 keeps the config's")
    p.add_argument("--advol-set", action="append", default=[], help="extra KEY=VALUE for advol --set (repeatable)")
    p.add_argument("--cgal", default=os.path.join("/tmp/advol-peers", "cgal-build", "cgal_mesh3"))
    p.add_argument("--resume", action="store_true", help="skip (tool, model) pairs already cached with the same command")
    p.add_argument("--report-only", action="store_true", help="run nothing; rewrite the report from the cache")
    p.add_argument("--out-dir", default=HERE, help="where RESULTS.md and results.json are written")
    p.add_argument("--note", action="append", default=[], help="a line added to RESULTS.md (repeatable)")
    opts = p.parse_args(argv)
    opts.tools = [t for t in opts.tools.split(",") if t]
    unknown = [t for t in opts.tools if t not in tools.TOOLS]
    if unknown:
        p.error("unknown tool(s): " + ",".join(unknown))
    opts.advol = os.path.abspath(opts.advol)
    opts.advol_config = os.path.abspath(opts.advol_config)
    opts.cgal = os.path.abspath(opts.cgal)
    return opts


def manifest_models(data_dir):
    """Names of the developer-set rows of MANIFEST.md whose checker verdict is OK, in table order."""
    names = []
    with open(os.path.join(data_dir, "MANIFEST.md")) as f:
        in_table = False
        for line in f:
            if line.startswith("## "):
                in_table = line.startswith("## Developer set")
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if in_table and len(cells) > 14 and cells[13] == "OK":
                names.append(cells[0])
    return names


def model_paths(opts):
    names = [m for m in opts.models.split(",") if m] or manifest_models(opts.data_dir)
    out = []
    for m in names:
        path = m if os.path.sep in m or m.endswith(".obj") else os.path.join(opts.data_dir, m + ".obj")
        if not os.path.exists(path):
            sys.exit(f"peers: model {m}: {path} does not exist")
        out.append((os.path.splitext(os.path.basename(path))[0], path))
    return out


def edge_dir(opts):
    return os.path.join(opts.results_dir, f"l{opts.edge:g}")


def machine():
    cpu = "unknown CPU"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    try:
        load = os.getloadavg()[0]
    except OSError:
        load = None
    return {"cpu": cpu, "cores": os.cpu_count(), "load_1min": load}


def evaluate(opts, mesh_path, surface, run_dir):
    """`advol quality --json` of one output, reduced to the figures the tables show."""
    try:
        proc = subprocess.run([opts.advol, "quality", mesh_path, "--surface", surface, "--json"],
                              capture_output=True, text=True, timeout=max(opts.timeout, 600))
    except subprocess.TimeoutExpired:
        return None, "advol quality timed out"
    if proc.returncode != 0:
        return None, (proc.stderr.strip().splitlines() or ["advol quality failed"])[-1][:200]
    q = json.loads(proc.stdout)
    with open(os.path.join(run_dir, "quality.json"), "w") as f:
        f.write(proc.stdout)
    d = q["surface"]["distance"]
    out = {
        "tets": q["tets"], "vertices": q["vertices"], "inverted": q["inverted"], "degenerate": q["degenerate"],
        "near_degenerate": q["near_degenerate"],
        "min_sj": q["scaled_jacobian"]["min"], "mean_sj": q["scaled_jacobian"]["mean"],
        "min_dihedral": q["min_dihedral_deg"]["min"], "max_dihedral": q["max_dihedral_deg"]["max"],
        "hausdorff_pct": d["hausdorff_percent"],
        # The two one-sided means averaged: the mean distance between the two surfaces.
        "mean_dist_pct": 0.5 * (d["mesh_to_target"]["mean_percent"] + d["target_to_mesh"]["mean_percent"]),
        "mesh_to_target_mean_pct": d["mesh_to_target"]["mean_percent"],
        "target_to_mesh_mean_pct": d["target_to_mesh"]["mean_percent"],
        "volume_ratio": q["surface"]["volume"]["ratio"],
    }
    return out, None


def edge_lengths(opts, mesh_path, run_dir):
    """Mean and median edge length of an output (a .msh is converted to .mesh by advol first)."""
    path = mesh_path
    if not mesh_path.endswith(".mesh"):
        path = os.path.join(run_dir, "edges.tmp.mesh")
        if subprocess.run([opts.advol, "convert", mesh_path, path], capture_output=True).returncode != 0:
            return None, None
    try:
        points, tets = surface_io.read_medit_tets(path)
        return surface_io.edge_length_stats(points, tets)
    except (ValueError, OSError, MemoryError):
        return None, None
    finally:
        if path != mesh_path and os.path.exists(path):
            os.remove(path)


def advol_stop(run_dir):
    try:
        with open(os.path.join(run_dir, "out.summary.json")) as f:
            s = json.load(f)
        return s.get("stop_reason"), s.get("iterations")
    except (OSError, ValueError):
        return None, None


def run_one(opts, tool, model, versions):
    run_dir = os.path.join(edge_dir(opts), tool, model.name)
    l = opts.edge * model.diagonal
    os.makedirs(run_dir, exist_ok=True)
    cached_path = os.path.join(run_dir, "result.json")
    run = tools.BUILDERS[tool](model, l, run_dir, opts)
    if opts.resume and os.path.exists(cached_path):
        with open(cached_path) as f:
            cached = json.load(f)
        if cached.get("argv") == run.argv and cached.get("timeout_s") == opts.timeout:
            print(f"  {tool:7s} {model.name}: cached ({cached['status']})", flush=True)
            return cached
    for name in os.listdir(run_dir):  # a rerun never evaluates a previous run's output
        if name.startswith("out") or name.endswith((".node", ".ele", ".smesh", ".json", ".txt")):
            os.remove(os.path.join(run_dir, name))
    run = tools.BUILDERS[tool](model, l, run_dir, opts)  # rewrites the inputs it links or writes
    print(f"  {tool:7s} {model.name}: running (l = {l:.6g}) ...", flush=True)
    log = os.path.join(run_dir, "log.txt")
    record = {"tool": tool, "model": model.name, "surface": model.obj, "edge_fraction": opts.edge,
              "diagonal": model.diagonal, "l": l, "argv": run.argv, "params": run.params,
              "timeout_s": opts.timeout, "version": versions[tool], "evaluated_with": opts.advol,
              "started": datetime.datetime.now().isoformat(timespec="seconds"), "machine": machine()}
    m = measure.run_measured(run.argv, opts.timeout, run_dir, log)
    record.update(m)
    produced = os.path.exists(run.produced) and os.path.getsize(run.produced) > 0
    if m["timed_out"]:
        status = "timeout"
    elif tool == "advol" and m["exit_code"] == 3 and produced:
        reason, iterations = advol_stop(run_dir)
        status = f"not converged ({reason or 'limit'}{f', {iterations} it' if iterations is not None else ''})"
    elif m["exit_code"] == 0 and produced:
        status = "ok"
    else:
        status = f"failed (exit {m['exit_code']})"
    if status == "timeout":
        record["error"] = f"stopped by the {opts.timeout:g} s timeout"
    elif status.startswith("failed"):
        record["error"] = measure.last_error_line(log)
    else:
        record["error"] = ""
    if tool == "advol":
        record["advol_stop_reason"], record["advol_iterations"] = advol_stop(run_dir)
    record["quality"] = None
    if status == "ok" or status.startswith("not converged"):
        try:
            if run.postprocess:
                run.postprocess()
            record["quality"], err = evaluate(opts, run.evaluated, model.obj, run_dir)
            if err:
                status, record["error"] = "output unreadable", err
            else:
                record["mean_edge"], record["median_edge"] = edge_lengths(opts, run.evaluated, run_dir)
                if record["quality"]["inverted"] or record["quality"]["degenerate"]:
                    status += f", {record['quality']['inverted']} inverted + {record['quality']['degenerate']} flat tets"
        except (OSError, ValueError) as e:
            status, record["error"] = "output unreadable", str(e)[:200]
    record["status"] = status
    with open(cached_path + ".tmp", "w") as f:
        json.dump(record, f, indent=1)
    os.replace(cached_path + ".tmp", cached_path)
    q = record["quality"] or {}
    print(f"  {tool:7s} {model.name}: {status}, {record['wall_s']:.1f} s, "
          f"{(record.get('peak_kb') or 0) / 1024:.0f} MB, {q.get('tets', '-')} tets"
          + (f" ({record['error']})" if record["error"] else ""), flush=True)
    return record


def measure_idle(opts, tool):
    """The tool's peak RSS when it loads and exits at once (tools.idle_argv), cached beside its runs."""
    run_dir = os.path.join(opts.results_dir, "idle", tool)
    os.makedirs(run_dir, exist_ok=True)
    argv = tools.idle_argv(tool, opts)
    m = measure.run_measured(argv, 60, run_dir, os.path.join(run_dir, "log.txt"))
    record = {"tool": tool, "argv": argv, "peak_kb": m.get("peak_kb")}
    with open(os.path.join(run_dir, "idle.json"), "w") as f:
        json.dump(record, f, indent=1)
    return record


def idle_records(opts, tools_present, tools_run):
    """The idle peak RSS of each tool with runs in the report: measured again for the tools that just
    ran, else the cached one (or measured now if there is none), so --report-only keeps the floors of
    the runs it reports."""
    out = {}
    for tool in tools_present:
        path = os.path.join(opts.results_dir, "idle", tool, "idle.json")
        if tool in tools_run or not os.path.exists(path):
            out[tool] = measure_idle(opts, tool)["peak_kb"]
        else:
            with open(path) as f:
                out[tool] = json.load(f).get("peak_kb")
    return out


def cached_records(opts):
    out = []
    root = edge_dir(opts)
    if not os.path.isdir(root):
        return out
    for tool in sorted(os.listdir(root)):
        tool_dir = os.path.join(root, tool)
        if tool not in tools.TOOLS or not os.path.isdir(tool_dir):
            continue
        for name in sorted(os.listdir(tool_dir)):
            path = os.path.join(tool_dir, name, "result.json")
            if os.path.exists(path):
                with open(path) as f:
                    out.append(json.load(f))
    return out


def main(argv):
    opts = parse_args(argv)
    os.makedirs(opts.results_dir, exist_ok=True)
    if not opts.report_only:
        models = model_paths(opts)
        if not os.path.exists(opts.advol):
            sys.exit(f"peers: {opts.advol} does not exist (build advol or pass --advol)")
        versions = {t: tools.version(t, opts) for t in opts.tools}
        inputs = os.path.join(opts.results_dir, "inputs")
        print(f"peers: {len(models)} models x {len(opts.tools)} tools at l = {opts.edge:g} x diagonal, "
              f"timeout {opts.timeout:g} s, results in {edge_dir(opts)}", flush=True)
        for name, path in models:  # model by model, one tool at a time: nothing runs concurrently
            model = tools.Model(name, path, inputs)
            print(f"{name}: {model.faces} faces, diagonal {model.diagonal:.6g}", flush=True)
            for tool in opts.tools:
                run_one(opts, tool, model, versions)
    records = cached_records(opts)
    present = sorted({r["tool"] for r in records})
    idle = idle_records(opts, present, [] if opts.report_only else opts.tools)
    order = manifest_models(opts.data_dir) if os.path.exists(os.path.join(opts.data_dir, "MANIFEST.md")) else []
    report.write(records, opts, order, idle)
    print(f"peers: wrote {os.path.join(opts.out_dir, 'RESULTS.md')} and results.json ({len(records)} runs)")


if __name__ == "__main__":
    main(sys.argv[1:])
