"""How each mesher of bench/peers is invoked: one function per tool returning the measured command,
the file it writes and a post-processing step (not timed) that turns that file into one advol reads.

Every tool gets the same absolute target edge length l (a fraction of the model's bbox diagonal)
and runs on one thread. README.md says why each parameter is what it is.
"""
import os
import subprocess

import surface_io

TOOLS = ("tetgen", "gmsh", "netgen", "cgal", "advol")


class Model:
    """One input model and the files the peers read, written once into the results folder."""

    def __init__(self, name, obj_path, inputs_dir):
        self.name = name
        self.obj = os.path.abspath(obj_path)
        vertices, faces = surface_io.read_obj_text(obj_path)
        self.vertices, self.faces = len(vertices), len(faces)
        self.diagonal = surface_io.bbox_diagonal(vertices)
        os.makedirs(inputs_dir, exist_ok=True)
        self.off = os.path.join(inputs_dir, name + ".off")
        self.stl = os.path.join(inputs_dir, name + ".stl")
        # Rewritten when the OBJ is newer, so an edited model is never meshed from a stale copy.
        for path, writer in ((self.off, surface_io.write_off), (self.stl, surface_io.write_ascii_stl)):
            if not os.path.exists(path) or os.path.getmtime(path) < os.path.getmtime(self.obj):
                writer(vertices, faces, path + ".tmp")
                os.replace(path + ".tmp", path)


class Run:
    """What to execute for one (tool, model): argv, the file it writes, and the mesh to evaluate."""

    def __init__(self, argv, produced, evaluated=None, postprocess=None, params=None):
        self.argv = argv
        self.produced = produced
        self.evaluated = evaluated or produced
        self.postprocess = postprocess  # callable() run after a successful run, not timed
        self.params = params or {}


def tetgen(model, l, run_dir, _opts):
    # -p: mesh the PLC (the surface as given); q1.414: radius-edge ratio bound (TetGen's default
    # quality bound); a<V>: maximum tet volume V = volume of the regular tet of edge l; F: no .face
    # file; Q: quiet. TetGen writes .node/.ele next to its input, so the input is linked into run_dir.
    volume = surface_io.regular_tet_volume(l)
    src = os.path.join(run_dir, model.name + ".off")
    if os.path.lexists(src):
        os.remove(src)
    os.symlink(model.off, src)
    stem = os.path.join(run_dir, model.name + ".1")
    out = os.path.join(run_dir, "out.mesh")
    switches = f"-pq1.414a{volume:.6g}FQ"
    return Run(["tetgen", switches, src], stem + ".ele", out,
               lambda: surface_io.tetgen_to_medit(stem + ".node", stem + ".ele", out),
               {"switches": switches, "max_volume": volume})


def gmsh(model, l, run_dir, _opts):
    # The merged STL is a discrete surface: its triangles are kept as the boundary mesh (no
    # classification or reparametrisation) and Gmsh's default 3D Delaunay fills the volume, with
    # tet sizes grown from the boundary and capped at l.
    geo = os.path.join(run_dir, "model.geo")
    with open(geo, "w") as f:
        f.write(f'Merge "{model.stl}";\n'
                "Surface Loop(1) = {1};\n"
                "Volume(1) = {1};\n"
                f"Mesh.CharacteristicLengthMax = {l!r};\n"
                "General.NumThreads = 1;\n"
                "Mesh.MshFileVersion = 4.1;\n")
    out = os.path.join(run_dir, "out.msh")
    return Run(["gmsh", "-3", "-nt", "1", geo, "-o", out], out, params={"geo": open(geo).read()})


def netgen(model, l, run_dir, _opts):
    out = os.path.join(run_dir, "out.mesh")
    script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "netgen_stl.py")
    return Run(["/usr/bin/python3", script, model.stl, out, repr(l)], out, params={"maxh": l})


def cgal(model, l, run_dir, opts):
    out = os.path.join(run_dir, "out.mesh")
    return Run([opts.cgal, model.off, out, repr(l)], out,
               params={"edge_size": l, "facet_size": l, "cell_size": l, "facet_distance": l / 10,
                       "facet_angle": 25, "cell_radius_edge_ratio": 3, "features": "detected, 60 deg"})


def advol(model, l, run_dir, opts):
    # advol's target_edge_length is a fraction of the diagonal (experiments/config/mesh_config.cpp
    # multiplies it by the diagonal), so it gets opts.edge, not l.
    out = os.path.join(run_dir, "out.mesh")
    argv = [opts.advol, "mesh", model.obj, "-o", out, "--config", opts.advol_config, "--quiet",
            "--set", f"target_edge_length={opts.edge!r}", "--set", "limits.threads=1"]
    if opts.advol_timeout > 0:
        argv += ["--set", f"limits.timeout_seconds={opts.advol_timeout:g}"]
    for kv in opts.advol_set:
        argv += ["--set", kv]
    return Run(argv, out, params={"config": opts.advol_config, "advol_timeout": opts.advol_timeout,
                                  "extra_set": list(opts.advol_set)})


BUILDERS = {"tetgen": tetgen, "gmsh": gmsh, "netgen": netgen, "cgal": cgal, "advol": advol}


def idle_argv(tool, opts):
    """A command that loads the tool as a meshing run does (its binary and libraries; for Netgen,
    Python and the netgen modules) and exits before reading a model: its peak RSS is the floor under
    every run of the tool, however small the mesh."""
    if tool == "tetgen":
        return ["tetgen", "-h"]
    if tool == "gmsh":
        return ["gmsh", "--version"]
    if tool == "netgen":
        return ["/usr/bin/python3", "-c", "import netgen.meshing, netgen.stl"]
    if tool == "cgal":
        return [opts.cgal]  # no arguments: prints its usage
    return [opts.advol, "--version"]


def _first_line(argv):
    try:
        out = subprocess.run(argv, capture_output=True, text=True, timeout=30)
        text = (out.stdout + out.stderr).strip().splitlines()
        return text[0].strip() if text else ""
    except (OSError, subprocess.SubprocessError):
        return ""


def _deb_version(package):
    return _first_line(["dpkg-query", "-W", "-f=${Version}", package])


def version(tool, opts):
    if tool == "tetgen":
        return "tetgen " + _deb_version("tetgen")
    if tool == "gmsh":
        return "gmsh " + _first_line(["gmsh", "--version"])
    if tool == "netgen":
        return "netgen (python3-netgen) " + _deb_version("python3-netgen")
    if tool == "cgal":
        return "CGAL Mesh_3 " + _deb_version("libcgal-dev")
    repo = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    commit = _first_line(["git", "-C", repo, "rev-parse", "--short", "HEAD"])
    dirty = _first_line(["sh", "-c", f"git -C '{repo}' status --porcelain --untracked-files=no | head -1"])
    return f"advol {commit}{' (+ uncommitted changes in the tree)' if dirty else ''}"
