#!/usr/bin/python3
"""Whole `symhex mesh` on the bundled axisymmetric stack at about 1e5, 1e6 and 1e7 hexahedra,
side by side with Gmsh revolving the same (r, z) profile (transfinite quads, Extrude Rotate
in four quarter turns with Layers and Recombine), in the same run. Prints CSV rows:

    tool,target_hexahedra,size,hexahedra,nodes,seconds,peak_rss_mb,bytes_per_hex_node_budget_ratio,stages

Usage: /usr/bin/python3 benchmarks/bench_mesh_revolve.py BUILD_DIR [--max 1e7]
"""
import json
import math
import os
import re
import subprocess
import sys
import tempfile

def timed(cmd):
    """Runs cmd under /usr/bin/time -v; returns (wall seconds, peak RSS in MB, returncode)."""
    p = subprocess.run(["/usr/bin/time", "-v"] + cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    wall = rss = float("nan")
    for line in p.stderr.splitlines():
        if "Elapsed (wall clock)" in line:
            t = line.split(": ", 1)[1].strip().split(":")
            wall = sum(float(x) * 60 ** i for i, x in enumerate(reversed(t)))
        if "Maximum resident set size" in line:
            rss = float(line.split(":")[1]) / 1024.0
    if p.returncode != 0:
        sys.stderr.write(p.stderr[-2000:])
    return wall, rss, p.returncode

# The stack's profile (r, z): shaft [0,10]x[0,100], sleeve [10,16]x[20,80], disc [16,60]x[40,60].
RECTS = [(0, 10, 0, 100), (10, 16, 20, 80), (16, 60, 40, 60)]

def gmsh_geo(h, m):
    """A .geo revolving the three rectangles (shared points and lines) with m layers around."""
    xs = sorted({0, 10, 16, 60})
    zs = sorted({0, 20, 40, 60, 80, 100})
    pts, lines, out = {}, {}, []
    def P(x, z):
        if (x, z) not in pts:
            pts[(x, z)] = len(pts) + 1
            out.append(f"Point({pts[(x, z)]}) = {{{x}, 0, {z}, {h}}};")
        return pts[(x, z)]
    def L(a, b):
        key = (min(a, b), max(a, b))
        if key not in lines:
            lines[key] = len(lines) + 1
            pa, pb = [k for k, v in pts.items() if v == a][0], [k for k, v in pts.items() if v == b][0]
            n = max(1, int(math.ceil(math.dist(pa, pb) / h)))
            out.append(f"Line({lines[key]}) = {{{key[0]}, {key[1]}}};")
            out.append(f"Transfinite Curve {{{lines[key]}}} = {n + 1};")
        return lines[key] if a < b else -lines[key]
    surf = 0
    for (r0, r1, z0, z1) in RECTS:
        # split each rectangle at every grid coordinate inside it so shared edges match
        rs = [x for x in xs if r0 <= x <= r1]
        zz = [z for z in zs if z0 <= z <= z1]
        for i in range(len(rs) - 1):
            for k in range(len(zz) - 1):
                a, b, c, d = P(rs[i], zz[k]), P(rs[i + 1], zz[k]), P(rs[i + 1], zz[k + 1]), P(rs[i], zz[k + 1])
                surf += 1
                out.append(f"Curve Loop({surf}) = {{{L(a, b)}, {L(b, c)}, {L(c, d)}, {L(d, a)}}};")
                out.append(f"Plane Surface({surf}) = {{{surf}}};")
                out.append(f"Transfinite Surface {{{surf}}}; Recombine Surface {{{surf}}};")
    q = m // 4
    for s in range(1, surf + 1):
        prev = f"Surface{{{s}}}"
        for turn in range(4):
            out.append(f"ex{s}_{turn}[] = Extrude {{{{0,0,1}}, {{0,0,0}}, Pi/2}} {{ {prev}; Layers{{{q}}}; Recombine; }};")
            prev = f"Surface{{ex{s}_{turn}[0]}}"
    out.append("Coherence Mesh;")
    return "\n".join(out) + "\n"

def main():
    build = sys.argv[1] if len(sys.argv) > 1 else "build"
    top = 1e7
    if "--max" in sys.argv:
        top = float(sys.argv[sys.argv.index("--max") + 1])
    symhex = os.path.join(build, "bin", "symhex")
    stack = os.path.join(build, "examples", "stack.obj")
    print("tool,target_hexahedra,size,hexahedra,nodes,seconds,peak_rss_mb,memory_per_budget,stages")
    # hexes ~ (profile area / h^2) * (2 pi 60 / h): area 3000 + 360 + 880 = 4240
    for target in [1e5, 1e6, 1e7]:
        if target > top:
            break
        h = (4240 * 2 * math.pi * 60 / target) ** (1 / 3)
        with tempfile.TemporaryDirectory() as tmp:
            wall, rss, rc = timed([symhex, "mesh", stack, "--size", f"{h:.6g}", "--quiet", "--no-check", "--out", tmp])
            if rc == 0:
                rep = json.load(open(os.path.join(tmp, "report.json")))
                nh, nn = rep["mesh"]["hexahedra"], rep["mesh"]["nodes"]
                budget = (32 + 12) * nh + 24 * nn
                stages = ";".join(f"{k}={v:.3f}" for k, v in rep["timings"].items())
                print(f"symhex,{target:.0e},{h:.4g},{nh},{nn},{wall:.2f},{rss:.0f},{rss * 2**20 / budget:.2f},{stages}")
                m = rep["mesh"]["angle_divisions"]
            else:
                print(f"symhex,{target:.0e},{h:.4g},,,{wall:.2f},{rss:.0f},,failed")
                m = 4 * math.ceil(2 * math.pi * 60 / h / 4)
            geo = os.path.join(tmp, "revolve.geo")
            with open(geo, "w") as f:
                f.write(gmsh_geo(h, m))
            msh = os.path.join(tmp, "revolve.msh")
            wall, rss, rc = timed(["gmsh", "-3", "-v", "1", geo, "-o", msh])
            nh = nn = ""
            if rc == 0:
                with open(msh) as f:
                    text = f.read()
                mm = re.search(r"\$Nodes\n(\d+) (\d+)", text)
                nn = mm.group(2) if mm else ""
                me = re.search(r"\$Elements\n(\d+) (\d+)", text)
                nh = me.group(2) if me else ""
            print(f"gmsh,{target:.0e},{h:.4g},{nh},{nn},{wall:.2f},{rss:.0f},,elements of all types (hexes+prisms at the axis+boundary quads)")
            sys.stdout.flush()

if __name__ == "__main__":
    main()
