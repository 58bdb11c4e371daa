#!/usr/bin/python3
"""symhex benchmark suite: hex counts against the peers, side by side in one invocation.

For each model and each size H it runs, on the same input:
  symhex      `symhex mesh --size H --intent I` for each intent I (default fine and coarse),
              with the share of elements generated directly, the share of the input volume
              meshed (cells left out are counted in `unmeshed_cells`) and seconds per stage
  tetgen      `symhex baseline --size H` (TetGen per component, pq1.414a<H^3/6sqrt2>Q)
  tetgen@hex  `symhex baseline --size <the intent's hex mesh's measured mean edge length>`,
              one row per intent (run once when both intents give the same mean edge)
  gmsh-tet    Gmsh -3 (surfaces re-meshed from the STL: ClassifySurfaces + CreateGeometry,
              Mesh.MeshSizeMax = H), one Gmsh run per component, counts summed
  gmsh-tet@hex  Gmsh -3 at H x (hex mean edge / gmsh-tet's mean edge), per intent, and one
              more such step when its mean edge misses the hex mesh's by more than 5 %
              (the closer run is kept; Gmsh's mean edge follows H only roughly)
  gmsh-hex    the same as gmsh-tet with Mesh.SubdivisionAlgorithm = 2 (every tet split
              into 4 hexes)
and prints a CSV (stdout, and OUT/results.csv; with --json the JSON instead), writes
OUT/results.json and a Markdown file OUT/results.md (also printed after the CSV) with three
tables: every row; the ratios at matched mean edge length (hex/tet elements and nodes
against tetgen@hex, the whole `symhex mesh` time against TetGen's at H and at the mean
edge); symhex's seconds per stage. When matplotlib is installed for /usr/bin/python3 it
also draws element count and time against size (OUT/elements_vs_size.png,
OUT/seconds_vs_size.png).

A model symhex (or a peer) cannot mesh keeps its rows: `status` says why (the error's last
line, the stage it was in, or `timeout`). Times are wall-clock seconds of the whole command
(reading to writing); peak memory is the command's maximum resident set (GNU /usr/bin/time
%M), summed runs take the maximum.

Ratio columns (symhex rows): tet_elements_at_mel, tet_nodes_at_mel, tet_mean_edge_at_mel
(the tetgen@hex row of the intent), hex_per_tet_elements, hex_per_tet_nodes (measured
counts), hex_per_tet_elements_mel3 (TetGen's count rescaled to the hex mean edge by
(tet mean edge / hex mean edge)^3: TetGen keeps the input facets, so its mean edge misses
the requested one), hex_per_gmsh_tet_elements (Gmsh -3 at the same H: Gmsh re-meshes and
lands near H), gmsh_tet_elements_at_mel, gmsh_tet_mean_edge_at_mel,
hex_per_gmsh_tet_elements_at_mel, hex_per_gmsh_tet_nodes_at_mel (the gmsh-tet@hex row of
the intent: a tet mesh whose measured mean edge is matched), tetgen_seconds (TetGen at H), mesh_per_tetgen_seconds (symhex mesh wall time
/ TetGen's at H), mesh_per_tetgen_seconds_at_mel (/ TetGen's at the hex mean edge).

usage: /usr/bin/python3 benchmarks/run_benchmarks.py [--quick] [--build BUILD] [--out DIR]
           [--model NAME|PATH ...] [--size-rel F ...] [--size H ...] [--tools LIST]
           [--timeout S] [--budget S] [--intent fine|coarse ...] [--json] [--repair]
  --quick     a few minutes: the bundled hub_casing only (unless --model), H = L/20,
              timeout 120 s per run
  --build     the build folder (default: build next to this script's parent)
  --model     a bundled example name (stack, hub_casing, ...), a shared-data folder name
              (pump_topcover, ...), or a path to an .obj/.stl/.off; repeatable.
              Default: every bundled example and every shared-data model.
  --size-rel  H as a fraction of the model's bounding-box diagonal (default 0.025 = L/40,
              symhex baseline's default; 0.05 with --quick); repeatable, for the plots
  --size      an absolute H (model units), used for every model; repeatable
  --tools     comma list out of symhex,tetgen,tetgen@hex,gmsh-tet,gmsh-tet@hex,gmsh-hex
              (default: all)
  --timeout   seconds per run before it is stopped and reported as 'timeout' (default 120;
              a Gmsh row's component runs share it)
  --budget    seconds for the whole suite: rows after it are reported as skipped
  --intent    simulation intents of the symhex rows (repeatable; default fine and coarse)
  --json      print the rows as JSON on stdout instead of the CSV and Markdown
  --repair    pass --repair to symhex mesh and symhex baseline (locally flipped triangles
              are re-oriented on reading; Gmsh gets the input as it is)
"""
import argparse
import csv
import io
import json
import math
import os
import re
import shutil
import signal
import struct
import subprocess
import tempfile
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
SHARED = os.path.normpath(os.path.join(ROOT, "..", "shared", "data"))
TOOLS = ["symhex", "tetgen", "tetgen@hex", "gmsh-tet", "gmsh-tet@hex", "gmsh-hex"]
COLUMNS = ["model", "tool", "intent", "size", "elements", "nodes", "direct_share", "volume_share",
           "mean_edge_length", "seconds", "peak_memory_mb", "min_scaled_jacobian", "mean_scaled_jacobian",
           # ratios, on the symhex rows only (see RATIO_COLUMNS)
           "tet_elements_at_mel", "tet_nodes_at_mel", "tet_mean_edge_at_mel", "hex_per_tet_elements",
           "hex_per_tet_nodes", "hex_per_tet_elements_mel3", "hex_per_gmsh_tet_elements",
           "gmsh_tet_elements_at_mel", "gmsh_tet_mean_edge_at_mel", "hex_per_gmsh_tet_elements_at_mel",
           "hex_per_gmsh_tet_nodes_at_mel", "tetgen_seconds",
           "mesh_per_tetgen_seconds", "mesh_per_tetgen_seconds_at_mel",
           "stage_seconds", "unmeshed_cells", "status"]
RATIO_COLUMNS = COLUMNS[COLUMNS.index("tet_elements_at_mel"):COLUMNS.index("stage_seconds")]
MATCH_REL = 0.05  # gmsh-tet@hex: a mean edge within 5 % of the hex mesh's is matched
REPAIR = []  # ["--repair"] with --repair: symhex repairs flipped triangles on reading
QUICK_MODEL = "hub_casing"  # the smallest bundled assembly TetGen meshes in seconds (its facets are wide)
QUICK_SIZE_REL = 0.05       # L/20


# ----------------------------------------------------------------------------- inputs

def read_obj(path):
    """Components of an OBJ: one per o/g group (as symhex reads it)."""
    verts, comps, current = [], [], None
    with open(path, errors="replace") as f:
        for line in f:
            parts = line.split()
            if not parts:
                continue
            if parts[0] == "v":
                verts.append([float(x) for x in parts[1:4]])
            elif parts[0] in ("o", "g"):
                current = {"name": " ".join(parts[1:]) or "unnamed", "faces": []}
                comps.append(current)
            elif parts[0] == "f":
                if current is None:
                    current = {"name": os.path.splitext(os.path.basename(path))[0], "faces": []}
                    comps.append(current)
                idx = []
                for p in parts[1:]:
                    i = int(p.split("/")[0])
                    idx.append(i - 1 if i > 0 else len(verts) + i)
                for k in range(1, len(idx) - 1):
                    current["faces"].append((idx[0], idx[k], idx[k + 1]))
    v = np.array(verts, dtype=float)
    out = []
    for c in comps:
        if c["faces"]:
            out.append((c["name"], v[np.array(c["faces"], dtype=np.int64)]))
    return out


def read_stl(path):
    """Components of an STL: one per `solid` block (ASCII) or the whole file (binary)."""
    with open(path, "rb") as f:
        data = f.read()
    stem = os.path.splitext(os.path.basename(path))[0]
    if len(data) >= 84:
        n = struct.unpack_from("<I", data, 80)[0]
        if 84 + 50 * n == len(data):
            rec = np.frombuffer(data, dtype=np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")]),
                                count=n, offset=84)
            return [(stem, rec["v"].astype(float))]
    comps, tri, name = [], [], stem
    for line in data.decode(errors="replace").splitlines():
        parts = line.split()
        if not parts:
            continue
        if parts[0] == "solid":
            name, tri = (" ".join(parts[1:]) or stem), []
        elif parts[0] == "vertex":
            tri.append([float(x) for x in parts[1:4]])
        elif parts[0] == "endsolid":
            comps.append((name, np.array(tri, dtype=float).reshape(-1, 3, 3)))
            tri = []
    if tri:
        comps.append((name, np.array(tri, dtype=float).reshape(-1, 3, 3)))
    return comps


def read_off(path):
    with open(path) as f:
        tokens = [t for line in f for t in line.split("#")[0].split()]
    assert tokens[0].upper().endswith("OFF")
    nv, nf = int(tokens[1]), int(tokens[2])
    pos = 4
    v = np.array(tokens[pos:pos + 3 * nv], dtype=float).reshape(nv, 3)
    pos += 3 * nv
    faces = []
    for _ in range(nf):
        k = int(tokens[pos])
        idx = [int(x) for x in tokens[pos + 1:pos + 1 + k]]
        pos += 1 + k
        faces += [(idx[0], idx[j], idx[j + 1]) for j in range(1, k - 1)]
    return [(os.path.splitext(os.path.basename(path))[0], v[np.array(faces)])]


def read_components(paths):
    comps = []
    for p in paths:
        ext = os.path.splitext(p)[1].lower()
        comps += read_obj(p) if ext == ".obj" else read_off(p) if ext == ".off" else read_stl(p)
    return comps


def write_binary_stl(path, tris):
    tris = np.asarray(tris, dtype=np.float32)
    n = np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0])
    length = np.linalg.norm(n, axis=1, keepdims=True)
    n = np.where(length > 0, n / np.maximum(length, 1e-30), 0).astype(np.float32)
    rec = np.zeros(len(tris), dtype=np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")]))
    rec["n"], rec["v"] = n, tris
    with open(path, "wb") as f:
        f.write(b"symhex benchmark".ljust(80, b" "))
        f.write(struct.pack("<I", len(tris)))
        f.write(rec.tobytes())


def resolve_models(build, names):
    """[(model name, [input paths])]."""
    examples = os.path.join(build, "examples")
    bundled = sorted(f[:-4] for f in os.listdir(examples) if f.endswith(".obj")) if os.path.isdir(examples) else []
    shared = sorted(d for d in os.listdir(SHARED) if os.path.isdir(os.path.join(SHARED, d))) if os.path.isdir(SHARED) else []
    if not names:
        names = bundled + shared
    models = []
    for name in names:
        if os.path.exists(name):
            models.append((os.path.splitext(os.path.basename(name))[0], [os.path.abspath(name)]))
        elif name in bundled:
            models.append((name, [os.path.join(examples, name + ".obj")]))
        elif name in shared:
            folder = os.path.join(SHARED, name)
            objs = sorted(f for f in os.listdir(folder) if f.endswith(".obj"))
            stls = sorted(f for f in os.listdir(folder) if f.lower().endswith(".stl"))
            files = objs[:1] if objs else stls  # an assembly's OBJ holds every solid once
            models.append((name, [os.path.join(folder, f) for f in files]))
        else:
            sys.exit(f"run_benchmarks: unknown model '{name}' (bundled: {', '.join(bundled)}; "
                     f"shared: {', '.join(shared)})")
    return models


# ----------------------------------------------------------------------------- running

def run(cmd, timeout, cwd=None):
    """(returncode or 'timeout', wall seconds, peak RSS MB, stdout, stderr) of one command."""
    t0 = time.perf_counter()
    proc = subprocess.Popen(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            stdin=subprocess.DEVNULL, start_new_session=True)
    try:
        out, err = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        out, err = proc.communicate()
        return "timeout", time.perf_counter() - t0, None, out.decode(errors="replace"), err.decode(errors="replace")
    seconds = time.perf_counter() - t0
    return proc.returncode, seconds, None, out.decode(errors="replace"), err.decode(errors="replace")


def run_measured(cmd, timeout, cwd=None):
    """Like run() plus the command's peak resident memory in MB.

    Measured by /usr/bin/time (GNU time, %M) when it exists: a child forked from this
    Python process would report Python's own resident set as its peak (Linux carries
    the pre-exec high-water mark over exec); without /usr/bin/time the column stays empty."""
    mem_file = None
    if os.path.exists("/usr/bin/time"):
        fd, mem_file = tempfile.mkstemp(prefix="symhex_bench_mem_")
        os.close(fd)
        cmd = ["/usr/bin/time", "-q", "-f", "%M", "-o", mem_file] + list(cmd)
    t0 = time.perf_counter()
    proc = subprocess.Popen(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            stdin=subprocess.DEVNULL, start_new_session=True)
    status = None
    try:
        out, err = proc.communicate(timeout=timeout)
        status = proc.returncode
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        out, err = proc.communicate()
        status = "timeout"
    seconds = time.perf_counter() - t0
    mem = None
    if mem_file:
        try:
            with open(mem_file) as f:
                values = [l.strip() for l in f if l.strip().isdigit()]
            mem = int(values[-1]) / 1024.0 if values else None
        except OSError:
            pass
        os.remove(mem_file)
        if isinstance(status, int) and status != 0:
            # GNU time reports a signal as "Command terminated by signal N" and exits 128+N.
            text = err.decode(errors="replace")
            err = "\n".join(l for l in text.splitlines() if not l.startswith("Command ")).encode()
    return status, seconds, mem, out.decode(errors="replace"), err.decode(errors="replace")


def last_line(text):
    lines = [l.strip() for l in text.replace("\r", "\n").splitlines() if l.strip()]
    return lines[-1][:200] if lines else ""


def gmsh_error(text):
    """Gmsh's first error lines, without the summary block it prints after them."""
    found = []
    for line in text.replace("\r", "\n").splitlines():
        if not line.startswith("Error"):
            continue
        what = line.split(":", 1)[1].strip() if ":" in line else line
        if (not what or set(what) <= set("- ") or what.startswith("Mesh generation error summary")
                or what.startswith("Check the full log") or what.split()[-1] in ("warnings", "errors")):
            continue
        found.append(what)
    return "; ".join(found[:2])[:200] if found else last_line(text)


def last_progress_stage(text):
    """The stage of symhex's last progress line on stderr ("\\rsymhex: <stage>  NN%"), or None."""
    stage = None
    for piece in text.replace("\r", "\n").splitlines():
        parts = piece.split()
        if len(parts) >= 3 and parts[0] == "symhex:" and parts[-1].endswith("%"):
            stage = " ".join(parts[1:-1])
    return stage


# ----------------------------------------------------------------------------- measuring meshes

# Corner i of a hex (VTK/Gmsh order) and its three edge neighbours, right-handed.
HEX_CORNERS = np.array([[0, 1, 3, 4], [1, 2, 0, 5], [2, 3, 1, 6], [3, 0, 2, 7],
                        [4, 7, 5, 0], [5, 4, 6, 1], [6, 5, 7, 2], [7, 6, 4, 3]])
TET_EDGES = np.array([[0, 1], [0, 2], [0, 3], [1, 2], [1, 3], [2, 3]])
HEX_EDGES = np.array([[0, 1], [1, 2], [2, 3], [3, 0], [4, 5], [5, 6], [6, 7], [7, 4],
                      [0, 4], [1, 5], [2, 6], [3, 7]])


def mesh_figures(points, cells, edges_local, inside=None):
    """(elements, used nodes, unique edge count, sum of unique edge lengths); with `inside`
    (a mask per point) only the edges with both ends inside are measured."""
    used = np.unique(cells)
    e = cells[:, edges_local].reshape(-1, 2)
    e = np.sort(e, axis=1)
    e = np.unique(e, axis=0)
    if inside is not None:
        e = e[inside[e[:, 0]] & inside[e[:, 1]]]
    lengths = np.linalg.norm(points[e[:, 0]] - points[e[:, 1]], axis=1)
    return len(cells), len(used), len(e), float(lengths.sum())


def hex_scaled_jacobians(points, hexes):
    """Per hex: the minimum over its 8 corners of the normalised corner Jacobian."""
    p = points[hexes]  # (n, 8, 3)
    c = p[:, HEX_CORNERS]  # (n, 8, 4, 3)
    e1, e2, e3 = c[:, :, 1] - c[:, :, 0], c[:, :, 2] - c[:, :, 0], c[:, :, 3] - c[:, :, 0]
    det = np.einsum("nkj,nkj->nk", np.cross(e1, e2), e3)
    norms = np.linalg.norm(e1, axis=2) * np.linalg.norm(e2, axis=2) * np.linalg.norm(e3, axis=2)
    sj = np.where(norms > 0, det / np.maximum(norms, 1e-300), -1.0)
    return sj.min(axis=1)


def measure_msh(path, kind, box=None):
    import contextlib
    import meshio
    with contextlib.redirect_stdout(io.StringIO()):  # meshio prints warnings on stdout
        m = meshio.read(path)
    blocks = [b.data for b in m.cells if b.type == kind]
    if not blocks:
        return None
    cells = np.concatenate(blocks)
    outside, inside = 0, None
    if box is not None:  # Gmsh occasionally places nodes far off (failed reparametrisations)
        lo, hi = box
        margin = 0.01 * float(np.linalg.norm(hi - lo))
        inside = ~np.any((m.points < lo - margin) | (m.points > hi + margin), axis=1)
        outside = int(np.count_nonzero(~inside[np.unique(cells)]))
    # The mean edge length leaves out edges to such nodes (else one stray node sets it).
    figures = mesh_figures(m.points, cells, TET_EDGES if kind == "tetra" else HEX_EDGES,
                           inside if outside else None)
    sj = hex_scaled_jacobians(m.points, cells) if kind == "hexahedron" else None
    return figures, sj, outside


GEO = """// written by benchmarks/run_benchmarks.py
Merge "{stl}";
ClassifySurfaces{{40 * Pi / 180, 1, 1, Pi}};
CreateGeometry;
Surface Loop(1) = Surface{{:}};
Volume(1) = {{1}};
Mesh.MeshSizeFromPoints = 0;  // the STL points' own sizes would override H
Mesh.MeshSizeMax = {size!r};
Mesh.SubdivisionAlgorithm = {subdivision};
"""


def run_gmsh(comp_stls, size, hexes, work, timeout, box=None):
    """Sums over one Gmsh run per component; `timeout` bounds the whole row."""
    deadline = time.perf_counter() + timeout
    kind = "hexahedron" if hexes else "tetra"
    total = dict(elements=0, nodes=0, edges=0, length=0.0, seconds=0.0, mem=0.0, sj=[], outside=0)
    for i, stl in enumerate(comp_stls):
        geo = os.path.join(work, f"c{i}_{'hex' if hexes else 'tet'}.geo")
        msh = geo[:-4] + ".msh"
        with open(geo, "w") as f:
            f.write(GEO.format(stl=os.path.basename(stl), size=float(size), subdivision=2 if hexes else 0))
        left = deadline - time.perf_counter()
        if left <= 0:
            return None, f"timeout (after {total['seconds']:.0f} s, at component {i} of {len(comp_stls)})"
        status, seconds, mem, out, err = run_measured(
            ["gmsh", os.path.basename(geo), "-3", "-format", "msh4", "-o", os.path.basename(msh), "-v", "2"],
            left, cwd=work)
        total["seconds"] += seconds
        total["mem"] = max(total["mem"], mem or 0.0)
        if status == "timeout":
            return None, f"timeout (after {total['seconds']:.0f} s, in component {i} of {len(comp_stls)})"
        if status != 0 or not os.path.exists(msh):
            return None, f"gmsh {status} on component {i}: {gmsh_error(err + out)}"
        got = measure_msh(msh, kind, box)
        if got is None:
            return None, f"gmsh wrote no {kind} for component {i}: {last_line(err + out)}"
        (elements, nodes, edges, length), sj, outside = got
        total["outside"] += outside
        total["elements"] += elements
        total["nodes"] += nodes
        total["edges"] += edges
        total["length"] += length
        if sj is not None:
            total["sj"].append(sj)
        os.remove(msh)
    row = dict(elements=total["elements"], nodes=total["nodes"],
               mean_edge_length=total["length"] / max(total["edges"], 1),
               seconds=total["seconds"], peak_memory_mb=total["mem"],
               status="ok" if not total["outside"] else
               f"ok, but {total['outside']} nodes outside the input box (their edges left out of the mean edge)")
    if total["sj"]:
        sj = np.concatenate(total["sj"])
        row["min_scaled_jacobian"], row["mean_scaled_jacobian"] = float(sj.min()), float(sj.mean())
    return row, ""


def run_symhex_json(symhex, args, out_dir, timeout, quiet=True):
    """(report or None, seconds, peak MB, why). Without `quiet` the progress lines on stderr
    name the stage a failed or stopped run was in."""
    shutil.rmtree(out_dir, ignore_errors=True)
    status, seconds, mem, out, err = run_measured([symhex] + args + ["--out", out_dir] + (["--quiet"] if quiet else []),
                                                  timeout)
    report_path = os.path.join(out_dir, "report.json")
    if status != 0 or not os.path.exists(report_path):
        stage = last_progress_stage(err)
        where = f" (in stage {stage})" if stage else ""
        if status == "timeout":
            return None, seconds, mem, f"timeout after {seconds:.0f} s{where}"
        return None, seconds, mem, f"exit {status}{where}: {last_line(err)}"
    with open(report_path) as f:
        return json.load(f), seconds, mem, ""


def has_command(symhex, name):
    status, _, _, out, err = run([symhex, "help"], 60)
    return any(line.split()[1:2] == [name] for line in out.splitlines() if line.strip().startswith("symhex "))


# ----------------------------------------------------------------------------- output

def fmt(v, digits=4):
    if v is None or v == "":
        return ""
    if isinstance(v, float):
        return f"{v:.{digits}g}"
    return str(v)


def short(text, limit=160):
    text = str(text).replace("|", "/")
    return text if len(text) <= limit else text[:limit - 3] + "..."


def count(v):
    return f"{v:,}" if isinstance(v, int) else ""


def pct(v):
    return f"{100 * v:.1f} %" if isinstance(v, float) else ""


def table(head, lines):
    return "\n".join(["| " + " | ".join(head) + " |", "|" + "---|" * len(head)] +
                     ["| " + " | ".join(cells) + " |" for cells in lines]) + "\n"


def markdown(rows):
    """Three tables: every row; the ratios of the symhex rows; symhex's seconds per stage."""
    main = table(["model", "tool", "intent", "size H", "elements", "nodes", "direct", "volume meshed", "mean edge",
                  "seconds", "peak MB", "min SJ", "mean SJ", "status"],
                 [[r["model"], r["tool"], r.get("intent", ""), fmt(r.get("size")), count(r.get("elements")),
                   count(r.get("nodes")), pct(r.get("direct_share")), pct(r.get("volume_share")),
                   fmt(r.get("mean_edge_length")), fmt(r.get("seconds"), 3), fmt(r.get("peak_memory_mb"), 3),
                   fmt(r.get("min_scaled_jacobian"), 3), fmt(r.get("mean_scaled_jacobian"), 3),
                   short(r.get("status", ""))] for r in rows])
    hex_rows = [r for r in rows if r["tool"] == "symhex" and r.get("status") == "ok"]
    ratios = table(["model", "intent", "hexes", "hex nodes", "hex mean edge", "TetGen tets @ hex mean edge",
                    "tet nodes", "tet mean edge", "hex/tet elements", "hex/tet nodes", "hex/tet elements (edge³)",
                    "hex / Gmsh tets @ H", "Gmsh tets @ hex mean edge", "Gmsh tet mean edge", "hex/Gmsh elements",
                    "hex/Gmsh nodes", "symhex mesh s", "TetGen s @ H", "mesh/TetGen s", "mesh/TetGen s @ mean edge"],
                   [[r["model"], r["intent"], count(r.get("elements")), count(r.get("nodes")),
                     fmt(r.get("mean_edge_length")), count(r.get("tet_elements_at_mel")), count(r.get("tet_nodes_at_mel")),
                     fmt(r.get("tet_mean_edge_at_mel")), fmt(r.get("hex_per_tet_elements"), 3),
                     fmt(r.get("hex_per_tet_nodes"), 3), fmt(r.get("hex_per_tet_elements_mel3"), 3),
                     fmt(r.get("hex_per_gmsh_tet_elements"), 3), count(r.get("gmsh_tet_elements_at_mel")),
                     fmt(r.get("gmsh_tet_mean_edge_at_mel")), fmt(r.get("hex_per_gmsh_tet_elements_at_mel"), 3),
                     fmt(r.get("hex_per_gmsh_tet_nodes_at_mel"), 3), fmt(r.get("seconds"), 3),
                     fmt(r.get("tetgen_seconds"), 3), fmt(r.get("mesh_per_tetgen_seconds"), 3),
                     fmt(r.get("mesh_per_tetgen_seconds_at_mel"), 3)] for r in hex_rows])
    stages = []
    for r in hex_rows:
        for k in (r.get("stages") or {}):
            if k not in stages:
                stages.append(k)
    per_stage = table(["model", "intent"] + stages + ["wall"],
                      [[r["model"], r["intent"]] + [fmt((r.get("stages") or {}).get(k), 3) for k in stages] +
                       [fmt(r.get("seconds"), 3)] for r in hex_rows])
    if not hex_rows:
        ratios = per_stage = "(no symhex row meshed)\n"
    return (main + "\nRatios at matched mean edge length (symhex rows that meshed):\n\n" + ratios +
            "\n`symhex mesh` seconds per stage (its report's timings; wall = the whole command):\n\n" + per_stage)


def plot(rows, out_dir):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("run_benchmarks: matplotlib is not installed under /usr/bin/python3: no PNG plots "
              "(apt-get install python3-matplotlib)", file=sys.stderr)
        return []
    files = []
    for key, label, name in (("elements", "elements", "elements_vs_size.png"),
                             ("seconds", "seconds", "seconds_vs_size.png")):
        fig, ax = plt.subplots(figsize=(7, 5))
        series = {}
        for r in rows:
            if isinstance(r.get(key), (int, float)) and r.get("status") == "ok" and r.get("size"):
                tool = r["tool"] + (f" {r['intent']}" if r.get("intent") else "")
                series.setdefault((r["model"], tool), []).append((r["size"], r[key]))
        if not series:
            plt.close(fig)
            continue
        for (model, tool), pts in sorted(series.items()):
            pts.sort()
            ax.plot([p[0] for p in pts], [p[1] for p in pts], marker="o", label=f"{model} / {tool}")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("size H (model units)")
        ax.set_ylabel(label)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=6)
        fig.tight_layout()
        path = os.path.join(out_dir, name)
        fig.savefig(path, dpi=120)
        plt.close(fig)
        files.append(path)
    return files


# ----------------------------------------------------------------------------- one model

def failed_before_intent(status):
    """True for a symhex mesh failure in a stage before decompose (read, classify, meridian)."""
    m = re.search(r"\(in stage ([a-z]+)", status)
    return (not status.startswith("ok") and m is not None and m.group(1) in ("read", "classify", "meridian"))


def ratio(a, b):
    return a / b if isinstance(a, (int, float)) and isinstance(b, (int, float)) and b else None


def symhex_row(symhex, model, inputs, size, intent, work, timeout, have_mesh):
    row = dict(model=model, tool="symhex", intent=intent, size=size, status="")
    if not have_mesh:
        row["status"] = "symhex mesh not available"
        return row
    rep, seconds, mem, why = run_symhex_json(
        symhex, ["mesh"] + inputs + ["--size", repr(size), "--intent", intent] + REPAIR,
        os.path.join(work, f"mesh_{intent}_{size:.6g}"), timeout, quiet=False)
    row.update(seconds=seconds, peak_memory_mb=mem)
    if rep is None or "mesh" not in rep:
        row["status"] = why or "no mesh in report"
        return row
    m, chk = rep["mesh"], rep.get("check") or {}
    hexes = m.get("hexahedra")
    share = m.get("direct_share")
    if not isinstance(share, float) and isinstance(m.get("direct_hexahedra"), int) and hexes:
        share = m["direct_hexahedra"] / hexes
    timings = {k: v for k, v in (rep.get("timings") or {}).items() if isinstance(v, (int, float))}
    unmeshed = m.get("unmeshed_cells") or []
    row.update(elements=hexes, nodes=m.get("nodes"), direct_share=share,
               volume_share=ratio(m.get("volume"), chk.get("input_volume")),
               mean_edge_length=m.get("mean_edge_length"),
               min_scaled_jacobian=m.get("min_scaled_jacobian"), mean_scaled_jacobian=chk.get("mean_scaled_jacobian"),
               stages=timings, stage_seconds=";".join(f"{k}={v:.3g}" for k, v in timings.items()),
               unmeshed_cells=len(unmeshed), status="ok")
    if not hexes:
        row["status"] = "ok, but no hexahedra"
    return row


def baseline_row(symhex, model, inputs, tool, size, intent, work, timeout):
    row = dict(model=model, tool=tool, intent=intent, size=size, status="")
    if size is None:
        row["status"] = "no hex mean edge length (symhex mesh did not mesh)"
        return row
    rep, seconds, mem, why = run_symhex_json(symhex, ["baseline"] + inputs + ["--size", repr(size)] + REPAIR,
                                             os.path.join(work, f"{tool.replace('@', '_')}_{intent}_{size:.6g}"),
                                             timeout)
    row.update(seconds=seconds, peak_memory_mb=mem)
    if rep is None:
        row["status"] = why
        return row
    b = rep["baseline"]
    row.update(elements=b["tetrahedra"], nodes=b["nodes"], mean_edge_length=b["mean_edge_length"], status="ok")
    return row


def fill_ratios(hex_row, tet_at_h, tet_at_mel, gmsh_tet, gmsh_at_mel=None):
    """The ratio columns of one symhex row against the peers' rows of the same model and H."""
    if hex_row.get("status") != "ok":
        return
    if tet_at_mel and str(tet_at_mel.get("status", "")).startswith("ok"):
        tets, tmel, hmel = tet_at_mel["elements"], tet_at_mel["mean_edge_length"], hex_row["mean_edge_length"]
        hex_row.update(tet_elements_at_mel=tets, tet_nodes_at_mel=tet_at_mel["nodes"], tet_mean_edge_at_mel=tmel,
                       hex_per_tet_elements=ratio(hex_row["elements"], tets),
                       hex_per_tet_nodes=ratio(hex_row["nodes"], tet_at_mel["nodes"]),
                       mesh_per_tetgen_seconds_at_mel=ratio(hex_row["seconds"], tet_at_mel["seconds"]))
        # TetGen's mean edge misses the requested one (it keeps and refines the input facets):
        # its count rescaled to the hex mean edge, assuming count ~ edge^-3.
        if isinstance(tmel, float) and isinstance(hmel, float) and tmel > 0 and hmel > 0:
            hex_row["hex_per_tet_elements_mel3"] = ratio(hex_row["elements"], tets * (tmel / hmel) ** 3)
    if tet_at_h and tet_at_h.get("status") == "ok":
        hex_row.update(tetgen_seconds=tet_at_h["seconds"],
                       mesh_per_tetgen_seconds=ratio(hex_row["seconds"], tet_at_h["seconds"]))
    if gmsh_tet and str(gmsh_tet.get("status", "")).startswith("ok"):
        hex_row["hex_per_gmsh_tet_elements"] = ratio(hex_row["elements"], gmsh_tet["elements"])
    if gmsh_at_mel and str(gmsh_at_mel.get("status", "")).startswith("ok"):
        hex_row.update(gmsh_tet_elements_at_mel=gmsh_at_mel["elements"],
                       gmsh_tet_mean_edge_at_mel=gmsh_at_mel["mean_edge_length"],
                       hex_per_gmsh_tet_elements_at_mel=ratio(hex_row["elements"], gmsh_at_mel["elements"]),
                       hex_per_gmsh_tet_nodes_at_mel=ratio(hex_row["nodes"], gmsh_at_mel["nodes"]))


def run_model(model, inputs, a, tools, intents, symhex, have_mesh, have_gmsh, out_dir, deadline):
    """Rows of one model, every size: symhex per intent, then its peers."""
    def stopped(row):
        row["status"] = "skipped: suite budget (--budget) used up"
        return row

    try:
        comps = read_components(inputs)
        pts = np.concatenate([c[1].reshape(-1, 3) for c in comps])
    except Exception as e:  # a model the script cannot read still gets its rows, with the reason
        return [dict(model=model, tool=t, status=f"benchmark reader failed: {type(e).__name__}: {e}") for t in tools]
    diagonal = float(np.linalg.norm(pts.max(axis=0) - pts.min(axis=0)))
    sizes = list(a.size) + [r * diagonal for r in (a.size_rel or ([] if a.size else [a.default_size_rel]))]
    work = os.path.join(out_dir, "work", model)
    os.makedirs(work, exist_ok=True)
    comp_stls = []
    if have_gmsh and any(t.startswith("gmsh") for t in tools):
        for i, (name, tris) in enumerate(comps):
            path = os.path.join(work, f"c{i}.stl")
            write_binary_stl(path, tris)
            comp_stls.append(path)
    rows = []
    for size in sizes:
        over = lambda: deadline is not None and time.perf_counter() > deadline  # noqa: E731
        hex_rows = []
        if "symhex" in tools or "tetgen@hex" in tools:
            for intent in intents:
                row = dict(model=model, tool="symhex", intent=intent, size=size)
                first = hex_rows[0] if hex_rows else None
                if first and failed_before_intent(first.get("status", "")):
                    # the intent is first used by decompose: an earlier failure repeats as it was
                    row.update(first, intent=intent, status=f"{first['status']} (the {first['intent']} run's: "
                                                            f"it failed before the intent is used)")
                    hex_rows.append(row)
                    continue
                hex_rows.append(stopped(row) if over() else
                                symhex_row(symhex, model, inputs, size, intent, work, a.timeout, have_mesh))
        tet_at_h = None
        if "tetgen" in tools:
            row = dict(model=model, tool="tetgen", intent="", size=size)
            tet_at_h = stopped(row) if over() else baseline_row(symhex, model, inputs, "tetgen", size, "", work,
                                                                a.timeout)
        tet_at_mel = {}
        if "tetgen@hex" in tools:
            done = {}
            for hr in hex_rows:
                mel = hr.get("mean_edge_length") if hr.get("status") == "ok" else None
                key = f"{mel:.4g}" if isinstance(mel, float) else None
                if key is not None and key in done:  # the same mesh size as the other intent: run once
                    row = dict(done[key], intent=hr["intent"])
                    row["status"] = f"{done[key]['status']} (the {done[key]['intent']} row's run: same mean edge)"
                else:
                    row = dict(model=model, tool="tetgen@hex", intent=hr["intent"], size=mel)
                    row = stopped(row) if over() else baseline_row(symhex, model, inputs, "tetgen@hex", mel,
                                                                   hr["intent"], work, a.timeout)
                    if key is not None:
                        done[key] = row
                tet_at_mel[hr["intent"]] = row
        gmsh = {}
        box = (pts.min(axis=0), pts.max(axis=0))
        for tool, hexes in (("gmsh-tet", False), ("gmsh-hex", True)):
            if tool not in tools and not (tool == "gmsh-tet" and "gmsh-tet@hex" in tools):
                continue
            row = dict(model=model, tool=tool, intent="", size=size, status="")
            if not have_gmsh:
                row["status"] = "gmsh not installed"
            elif over():
                stopped(row)
            else:
                got, why = run_gmsh(comp_stls, size, hexes, work, a.timeout, box)
                if got is None:
                    row["status"] = why
                else:
                    row.update(got)
            gmsh[tool] = row
        gmsh_at_mel = {}
        if "gmsh-tet@hex" in tools:
            done = {}
            g = gmsh.get("gmsh-tet") or {}
            for hr in hex_rows:
                row = dict(model=model, tool="gmsh-tet@hex", intent=hr["intent"], status="")
                mel = hr.get("mean_edge_length") if hr.get("status") == "ok" else None
                if not isinstance(mel, float):
                    row["status"] = "no hex mean edge length (symhex mesh did not mesh)"
                elif not str(g.get("status", "")).startswith("ok"):
                    row["status"] = "no gmsh-tet mean edge at H to scale from"
                else:
                    h = size * mel / g["mean_edge_length"]
                    key = f"{h:.4g}"
                    row["size"] = h
                    if key in done:
                        row = dict(done[key], intent=hr["intent"])
                        row["status"] = f"{done[key]['status']} (the {done[key]['intent']} row's run: same mean edge)"
                    elif over():
                        stopped(row)
                    else:
                        got, why = run_gmsh(comp_stls, h, False, work, a.timeout, box)
                        if got is not None and abs(got["mean_edge_length"] / mel - 1) > MATCH_REL and not over():
                            # a second step from the first one's mean edge; the closer one is kept
                            h2 = h * mel / got["mean_edge_length"]
                            got2, _ = run_gmsh(comp_stls, h2, False, work, a.timeout, box)
                            if got2 is not None and (abs(got2["mean_edge_length"] / mel - 1) <
                                                     abs(got["mean_edge_length"] / mel - 1)):
                                got, row["size"] = got2, h2
                        if got is None:
                            row["status"] = why
                        else:
                            row.update(got)
                        done[key] = row
                gmsh_at_mel[hr["intent"]] = row
        for hr in hex_rows:
            fill_ratios(hr, tet_at_h, tet_at_mel.get(hr["intent"]), gmsh.get("gmsh-tet"), gmsh_at_mel.get(hr["intent"]))
        if "symhex" in tools:
            rows += hex_rows
        rows += ([tet_at_h] if tet_at_h else []) + [tet_at_mel[i] for i in intents if i in tet_at_mel]
        rows += [gmsh[t] for t in ("gmsh-tet",) if t in gmsh and t in tools]
        rows += [gmsh_at_mel[i] for i in intents if i in gmsh_at_mel]
        rows += [gmsh[t] for t in ("gmsh-hex",) if t in gmsh]
    return rows


# ----------------------------------------------------------------------------- main

def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--out", default=None)
    ap.add_argument("--model", action="append", default=[])
    ap.add_argument("--size-rel", type=float, action="append", default=[])
    ap.add_argument("--size", type=float, action="append", default=[])
    ap.add_argument("--tools", default=",".join(TOOLS))
    ap.add_argument("--timeout", type=float, default=None)
    ap.add_argument("--budget", type=float, default=None)
    ap.add_argument("--intent", action="append", default=[], choices=["fine", "coarse"])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--repair", action="store_true")
    a = ap.parse_args()
    if a.repair:
        REPAIR.append("--repair")
    if a.quick:
        a.model = a.model or [QUICK_MODEL]
    a.default_size_rel = QUICK_SIZE_REL if a.quick else 0.025
    if a.timeout is None:
        a.timeout = 120.0
    if not (a.timeout > 0):
        sys.exit("run_benchmarks: --timeout must be positive")
    intents = a.intent or ["fine", "coarse"]
    tools = [t for t in a.tools.split(",") if t]
    for t in tools:
        if t not in TOOLS:
            sys.exit(f"run_benchmarks: unknown tool '{t}' (known: {', '.join(TOOLS)})")
    for s in a.size + a.size_rel:
        if not (s > 0 and math.isfinite(s)):
            sys.exit(f"run_benchmarks: size {s} is not a positive number")
    build = os.path.abspath(a.build)
    symhex = os.path.join(build, "bin", "symhex")
    if not os.path.exists(symhex):
        sys.exit(f"run_benchmarks: {symhex} not found (build the project first, or pass --build)")
    out_dir = os.path.abspath(a.out or os.path.join(build, "benchmarks"))
    os.makedirs(out_dir, exist_ok=True)
    have_mesh = has_command(symhex, "mesh")
    have_gmsh = shutil.which("gmsh") is not None
    if not have_mesh:
        print("run_benchmarks: `symhex mesh` is not available in this build: symhex and tetgen@hex columns "
              "stay empty", file=sys.stderr)
    if not have_gmsh:
        print("run_benchmarks: gmsh not found on PATH: gmsh rows stay empty", file=sys.stderr)

    t_start = time.perf_counter()
    deadline = t_start + a.budget if a.budget else None
    rows = []
    writer = None if a.json else csv.DictWriter(sys.stdout, fieldnames=COLUMNS, extrasaction="ignore",
                                                lineterminator="\n")
    if writer:
        writer.writeheader()
        sys.stdout.flush()
    for model, inputs in resolve_models(build, a.model):
        print(f"run_benchmarks: {model} ({time.perf_counter() - t_start:.0f} s)", file=sys.stderr)
        for row in run_model(model, inputs, a, tools, intents, symhex, have_mesh, have_gmsh, out_dir, deadline):
            rows.append(row)
            if writer:
                writer.writerow({k: fmt(row.get(k), 6) if isinstance(row.get(k), float) else row.get(k, "")
                                 for k in COLUMNS})
                sys.stdout.flush()

    clean = [{k: row.get(k) for k in COLUMNS + ["stages"] if k in row} for row in rows]
    with open(os.path.join(out_dir, "results.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS, extrasaction="ignore", lineterminator="\n")
        w.writeheader()
        for r in rows:
            w.writerow({k: r.get(k, "") for k in COLUMNS})
    meta = dict(command=" ".join([os.path.basename(sys.argv[0])] + sys.argv[1:]), seconds=time.perf_counter() - t_start,
                timeout=a.timeout, columns=COLUMNS, rows=clean)
    with open(os.path.join(out_dir, "results.json"), "w") as f:
        json.dump(meta, f, indent=1)
    md = markdown(rows)
    with open(os.path.join(out_dir, "results.md"), "w") as f:
        f.write(md)
    if a.json:
        json.dump(meta, sys.stdout, indent=1)
        print()
    else:
        print()
        print(md, end="")
    plots = plot(rows, out_dir)
    print(f"run_benchmarks: wrote {os.path.join(out_dir, 'results.csv')}, results.json, results.md"
          + (", " + ", ".join(os.path.basename(p) for p in plots) if plots else "")
          + f" in {time.perf_counter() - t_start:.0f} s", file=sys.stderr)


if __name__ == "__main__":
    main()
