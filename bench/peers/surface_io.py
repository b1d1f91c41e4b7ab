"""Small mesh file helpers for bench/peers (numpy only; run with Debian's /usr/bin/python3).

`advol convert` writes surfaces only as .obj, and the peers need other formats (TetGen and CGAL read
.off, Gmsh and Netgen read .stl), so the inputs are rewritten here. Coordinates are copied as the
decimal strings of the OBJ file, so every peer sees exactly the model's coordinates. TetGen's
.node/.ele output is turned into Medit .mesh here too, because TetGen 1.5's own -g writer puts a
wrong triangle count in its header (advol's reader rightly refuses such a file).
"""
import math

import numpy as np


def read_obj_text(path):
    """Vertices (as the file's coordinate strings) and 0-based triangles of an OBJ file."""
    vertices, faces = [], []
    with open(path) as f:
        for line in f:
            parts = line.split()
            if not parts:
                continue
            if parts[0] == "v":
                vertices.append(parts[1:4])
            elif parts[0] == "f":
                idx = [int(p.split("/")[0]) for p in parts[1:]]
                idx = [i - 1 if i > 0 else len(vertices) + i for i in idx]
                for k in range(1, len(idx) - 1):  # fan-triangulate polygons
                    faces.append((idx[0], idx[k], idx[k + 1]))
    if not vertices or not faces:
        raise ValueError(f"{path}: no vertices or no faces")
    return vertices, faces


def bbox_diagonal(vertices):
    pts = np.array(vertices, dtype=float)
    return float(np.linalg.norm(pts.max(axis=0) - pts.min(axis=0)))


def write_off(vertices, faces, path):
    with open(path, "w") as f:
        f.write(f"OFF\n{len(vertices)} {len(faces)} 0\n")
        f.writelines(" ".join(v) + "\n" for v in vertices)
        f.writelines(f"3 {a} {b} {c}\n" for a, b, c in faces)


def write_ascii_stl(vertices, faces, path):
    """ASCII, not binary: binary STL stores float32 and would move every vertex."""
    pts = np.array(vertices, dtype=float)
    with open(path, "w") as f:
        f.write("solid model\n")
        for a, b, c in faces:
            n = np.cross(pts[b] - pts[a], pts[c] - pts[a])
            norm = np.linalg.norm(n)
            n = n / norm if norm > 0 else n
            f.write(f" facet normal {n[0]:.9g} {n[1]:.9g} {n[2]:.9g}\n  outer loop\n")
            for i in (a, b, c):
                f.write("   vertex " + " ".join(vertices[i]) + "\n")
            f.write("  endloop\n endfacet\n")
        f.write("endsolid model\n")


def _table(path, columns):
    """Rows of a TetGen .node/.ele file (comments '#' dropped), header row first."""
    rows = []
    with open(path) as f:
        for line in f:
            line = line.split("#", 1)[0].split()
            if line:
                rows.append(line)
    header, body = rows[0], rows[1 : 1 + int(rows[0][0])]
    return header, np.array([r[:columns] for r in body], dtype=float)


def tetgen_to_medit(node_path, ele_path, mesh_path):
    """TetGen .node + .ele -> Medit .mesh (1-based); returns the number of tets.

    TetGen numbers from the input's first index (0 for OFF input); the offset is read from the
    first node's index. Tets are written in TetGen's vertex order, which is positively oriented in
    advol's convention (`advol quality` counts any inverted tet, so a wrong guess would show)."""
    _, nodes = _table(node_path, 4)
    header, eles = _table(ele_path, 5)
    if int(header[1]) != 4:
        raise ValueError(f"{ele_path}: {header[1]} nodes per tet (only linear tets are supported)")
    first = int(nodes[0, 0])
    tets = eles[:, 1:5].astype(np.int64) - first + 1
    with open(mesh_path, "w") as f:
        f.write(f"MeshVersionFormatted 2\nDimension 3\nVertices\n{len(nodes)}\n")
        np.savetxt(f, np.column_stack([nodes[:, 1:4], np.zeros(len(nodes))]), fmt="%.17g %.17g %.17g %d")
        f.write(f"Tetrahedra\n{len(tets)}\n")
        np.savetxt(f, np.column_stack([tets, np.ones(len(tets), dtype=np.int64)]), fmt="%d")
        f.write("End\n")
    return len(tets)


def read_medit_tets(path):
    """Vertices (n,3) and 0-based tets (m,4) of a Medit .mesh file; other sections are skipped."""
    with open(path) as f:
        tokens = f.read().split()
    pos, points, tets = 0, None, None
    sizes = {"Vertices": 4, "Tetrahedra": 5, "Triangles": 4, "Edges": 3, "Corners": 1, "RequiredVertices": 1,
             "Ridges": 1, "RequiredEdges": 1, "RequiredTriangles": 1, "Quadrilaterals": 5, "Hexahedra": 9,
             "Normals": 3, "Tangents": 3, "NormalAtVertices": 2, "TangentAtEdges": 3}
    while pos < len(tokens):
        key = tokens[pos]
        pos += 1
        if key in ("MeshVersionFormatted", "Dimension"):
            pos += 1
        elif key == "End":
            break
        elif key in sizes:
            count = int(tokens[pos])
            pos += 1
            block = np.array(tokens[pos : pos + count * sizes[key]], dtype=float).reshape(count, sizes[key])
            pos += count * sizes[key]
            if key == "Vertices":
                points = block[:, :3]
            elif key == "Tetrahedra":
                tets = block[:, :4].astype(np.int64) - 1
        elif key.startswith("#"):
            continue
        else:
            raise ValueError(f"{path}: unknown Medit section {key}")
    if points is None or tets is None:
        raise ValueError(f"{path}: no Vertices or no Tetrahedra")
    return points, tets


def edge_length_stats(points, tets):
    """Mean and median length of the unique edges of a tet mesh."""
    pairs = np.concatenate([tets[:, [i, j]] for i, j in ((0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3))])
    pairs.sort(axis=1)
    pairs = np.unique(pairs, axis=0)
    lengths = np.linalg.norm(points[pairs[:, 0]] - points[pairs[:, 1]], axis=1)
    return float(lengths.mean()), float(np.median(lengths))


def regular_tet_volume(edge):
    """Volume of the regular tetrahedron of edge length `edge`: edge^3 / (6 sqrt 2)."""
    return edge ** 3 / (6.0 * math.sqrt(2.0))
