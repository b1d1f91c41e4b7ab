"""Netgen peer of bench/peers: mesh the inside of an STL surface with Netgen's own STL pipeline.

    /usr/bin/python3 netgen_stl.py IN.stl OUT.mesh MAXH

Debian's `netgen` executable cannot run headless: even with -batchmode it loads its Tk GUI
(libgui.so) and the Tcl scripts it needs are not packaged, so it stops before meshing. The Python
bindings (Debian package python3-netgen) expose the same mesher without a GUI; this script uses
them with Netgen's default meshing parameters and maxh = MAXH (Netgen's "maximal mesh size").
Netgen remeshes the STL surface itself (it does not keep the input triangles).

The tets are written as Medit .mesh with two vertices swapped: Netgen orders tet vertices with
the opposite orientation to advol's, so every tet would otherwise count as inverted.
"""
import sys
import time

from netgen.stl import LoadSTLGeometry


def main():
    if len(sys.argv) != 4:
        sys.exit("usage: netgen_stl.py IN.stl OUT.mesh MAXH")
    stl_path, out_path, maxh = sys.argv[1], sys.argv[2], float(sys.argv[3])
    t0 = time.time()
    geometry = LoadSTLGeometry(stl_path)
    mesh = geometry.GenerateMesh(maxh=maxh)
    meshed = time.time() - t0
    points = mesh.Points()
    elements = mesh.Elements3D()
    if len(elements) == 0:
        sys.exit(f"netgen_stl: {stl_path}: Netgen produced no tetrahedra")
    with open(out_path, "w") as f:
        f.write(f"MeshVersionFormatted 2\nDimension 3\nVertices\n{len(points)}\n")
        for p in points:
            x, y, z = p.p
            f.write(f"{x!r} {y!r} {z!r} 0\n")
        f.write(f"Tetrahedra\n{len(elements)}\n")
        for e in elements:
            a, b, c, d = (v.nr for v in e.vertices)
            f.write(f"{b} {a} {c} {d} 1\n")  # swapped: see the module comment
        f.write("End\n")
    print(f"netgen_stl: {len(elements)} tets, {len(points)} vertices, meshing {meshed:.2f} s, "
          f"with writing {time.time() - t0:.2f} s", file=sys.stderr)


if __name__ == "__main__":
    main()
