"""Reads a .vtu with meshio and prints its counts as JSON (used by the baseline tests).

usage: /usr/bin/python3 read_vtu.py FILE.vtu
prints {"points": n, "cells": {"tetra": m, ...}, "cell_data": {"component_id": [ids...]}, "volume": v}
"""
import json
import sys

import meshio
import numpy as np

mesh = meshio.read(sys.argv[1])
cells = {}
volume = 0.0
min_volume = None
for block in mesh.cells:
    cells[block.type] = cells.get(block.type, 0) + len(block.data)
    if block.type == "tetra":
        p = mesh.points[block.data]
        v = np.einsum("ij,ij->i", np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), p[:, 3] - p[:, 0]) / 6.0
        volume += float(v.sum())
        m = float(v.min()) if len(v) else 0.0
        min_volume = m if min_volume is None else min(min_volume, m)
data = {}
for name, blocks in mesh.cell_data.items():
    data[name] = sorted({int(x) for b in blocks for x in np.asarray(b).ravel()})
print(json.dumps({"points": int(len(mesh.points)), "cells": cells, "cell_data": data,
                  "volume": volume, "min_volume": min_volume}))
