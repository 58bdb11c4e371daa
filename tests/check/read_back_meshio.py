"""Reads a hex mesh with meshio (an independent reader) and prints a canonical JSON summary:
every hexahedron as its 8 corner coordinates (in the file's node order) with its ids, and, per hex,
the volume and the minimum corner Jacobian determinant computed here in the VTK node order.
usage: read_back_meshio.py MESH [COMPONENT_NAME...]   (names map Abaqus ELSETs to component ids)"""
import json
import sys

import meshio
import numpy as np

path = sys.argv[1]
names = sys.argv[2:]
m = meshio.read(path)
hexes = []
comp = []
cell = []
kind = []
for b, block in enumerate(m.cells):
    if block.type != "hexahedron":
        raise SystemExit(f"unexpected cell block {block.type}")
    n = len(block.data)
    hexes.append(block.data)

    def data(key, offset=0):
        if key in m.cell_data:
            return [int(x) - offset for x in m.cell_data[key][b]]
        return [-1] * n

    if "component_id" in m.cell_data:
        comp += data("component_id")
    elif "gmsh:physical" in m.cell_data:
        comp += data("gmsh:physical", 1)
    else:
        c = [-1] * n
        for name, sets in m.cell_sets.items():
            if name.startswith("gmsh:"):
                continue
            ids = sets[b] if b < len(sets) else []
            idx = names.index(name) if name in names else -2
            for i in ids:
                c[int(i)] = idx
        comp += c
    cell += data("cell_id")
    kind += data("kind_id")
hexes = np.concatenate(hexes) if hexes else np.zeros((0, 8), dtype=int)
pts = np.asarray(m.points, dtype=float)

g = [0.5 - 0.5 / np.sqrt(3), 0.5 + 0.5 / np.sqrt(3)]
neighbours = [(1, 3, 4), (2, 0, 5), (3, 1, 6), (0, 2, 7), (7, 5, 0), (4, 6, 1), (5, 7, 2), (6, 4, 3)]
ref = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]], float)


def shape_derivatives(u, v, w):
    d = np.zeros((8, 3))
    for i, (a, b, c) in enumerate(ref):
        fu = (u if a else 1 - u); fv = (v if b else 1 - v); fw = (w if c else 1 - w)
        su = 1 if a else -1; sv = 1 if b else -1; sw = 1 if c else -1
        d[i] = [su * fv * fw, fu * sv * fw, fu * fv * sw]
    return d


dN = [shape_derivatives(u, v, w) for u in g for v in g for w in g]
out = []
for k, h in enumerate(hexes):
    x = pts[h]
    vol = sum(np.linalg.det(x.T @ d) for d in dN) / 8.0
    dets = [np.linalg.det(np.array([x[a] - x[i], x[b] - x[i], x[c] - x[i]])) for i, (a, b, c) in enumerate(neighbours)]
    out.append({"corners": x.tolist(), "component": comp[k], "cell": cell[k], "kind": kind[k],
                "volume": float(vol), "min_corner_det": float(min(dets))})
print(json.dumps({"points": len(pts), "hexahedra": out}))
