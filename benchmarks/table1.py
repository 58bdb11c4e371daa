#!/usr/bin/python3
"""The paper's Table 1 on the bundled hub/casing, and its volume-fractions table on the
bundled five-component assembly, measured in one invocation.

Table 1 ("Efficient Symmetry-Based Decomposition for Meshing Quasi-Axisymmetric
Assemblies"): for the hub/casing, case 1 (fine intent) and case 2 (coarse intent) — hex
elements and nodes, the share generated directly, and the ratios against a tet mesh of the
same model at matched mean edge length. Here the tet mesh is TetGen's (`symhex baseline`)
at the hex mesh's measured mean edge length, so the ratios compare meshes of equal
resolution. Our hub/casing is a procedural analogue of the paper's (not the same part), so
the counts are not expected to equal the paper's; the ratios and shares are the comparable
figures.

usage: /usr/bin/python3 benchmarks/table1.py [--build BUILD] [--out DIR] [--size H]
  --build  the build folder (default: build next to this script's parent)
  --out    where the runs and table1.md go (default <build>/benchmarks/table1)
  --size   target size H (default: symhex's default, the assembly diagonal / 40)
Prints a Markdown table on stdout and writes it to OUT/table1.md, with the rows as JSON in
OUT/table1.json.
"""
import argparse
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import run_benchmarks as rb  # noqa: E402

ROOT = os.path.dirname(HERE)

PAPER = {
    "fine": {"elements": 38870, "nodes": 75480, "direct": 0.07, "direct_mixed": 0.025, "fewer_than_tets": 0.65},
    "coarse": {"elements": 12024, "nodes": 22728, "direct": 0.18, "fewer_than_tets": 0.89},
    "tets": 110000,
    "fractions": {"axisymmetric": 0.60, "cyclic": 0.28, "transition": 0.05, "residual": 0.04, "other": 0.03},
}


def pct(v):
    return f"{100 * v:.1f} %" if isinstance(v, (int, float)) else "—"


def count(v):
    return f"{v:,}" if isinstance(v, int) else "—"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--out", default=None)
    ap.add_argument("--size", type=float, default=None)
    ap.add_argument("--timeout", type=float, default=1800)
    a = ap.parse_args()
    build = os.path.abspath(a.build)
    symhex = os.path.join(build, "bin", "symhex")
    model = os.path.join(build, "examples", "hub_casing.obj")
    engine = os.path.join(build, "examples", "engine5.obj")
    for p in (symhex, model, engine):
        if not os.path.exists(p):
            sys.exit(f"table1: {p} not found (build the project first, or pass --build)")
    out = os.path.abspath(a.out or os.path.join(build, "benchmarks", "table1"))
    os.makedirs(out, exist_ok=True)
    size_args = ["--size", repr(a.size)] if a.size else []

    rows = {}
    for intent in ("fine", "coarse"):
        rep, seconds, mem, why = rb.run_symhex_json(symhex, ["mesh", model, "--intent", intent] + size_args,
                                                    os.path.join(out, f"mesh_{intent}"), a.timeout)
        if rep is None or "mesh" not in rep:
            rows[intent] = {"status": why or "no mesh in report"}
            continue
        m = rep["mesh"]
        rows[intent] = {"status": "ok", "hexahedra": m.get("hexahedra"), "nodes": m.get("nodes"),
                        "direct_hexahedra": m.get("direct_hexahedra"),
                        "direct_quadrilaterals": m.get("direct_quadrilaterals"),
                        "mean_edge_length": m.get("mean_edge_length"),
                        "min_scaled_jacobian": m.get("min_scaled_jacobian"), "seconds": seconds}
        h = m.get("hexahedra") or 0
        # the paper's share: the profiles' quads (revolved) plus the hexes meshed directly
        rows[intent]["direct_share"] = m.get("direct_share") if isinstance(m.get("direct_share"), float) else (
            (m.get("direct_hexahedra") or 0) / h if h else None)
        chk = rep.get("check") or {}
        vol, vin = m.get("volume"), chk.get("input_volume")
        rows[intent]["volume_share"] = vol / vin if isinstance(vol, (int, float)) and vin else None
        rows[intent]["unmeshed_cells"] = len(m.get("unmeshed_cells") or [])
        rep_b, sec_b, _, why_b = rb.run_symhex_json(symhex, ["baseline", model, "--size", repr(m["mean_edge_length"])],
                                                    os.path.join(out, f"baseline_{intent}"), a.timeout)
        if rep_b is not None:
            b = rep_b["baseline"]
            rows[intent].update(tets=b["tetrahedra"], tet_nodes=b["nodes"], tet_mean_edge=b["mean_edge_length"],
                                tet_seconds=sec_b)
        else:
            rows[intent]["tet_status"] = why_b
    rep_d, _, _, why_d = rb.run_symhex_json(symhex, ["decompose", engine], os.path.join(out, "decompose_engine5"),
                                            a.timeout)
    fractions = (rep_d or {}).get("volume_fractions")

    lines = ["## Table 1 — bundled hub/casing (ours) beside the paper's", "",
             "| | case 1 fine (ours) | case 1 (paper) | case 2 coarse (ours) | case 2 (paper) |",
             "|---|---|---|---|---|"]

    def get(intent, key):
        return rows.get(intent, {}).get(key)

    def ratio(intent, a_key, b_key):
        x, y = get(intent, a_key), get(intent, b_key)
        return x / y if isinstance(x, (int, float)) and isinstance(y, (int, float)) and y else None

    lines.append(f"| hex elements | {count(get('fine', 'hexahedra'))} | {PAPER['fine']['elements']:,} | "
                 f"{count(get('coarse', 'hexahedra'))} | {PAPER['coarse']['elements']:,} |")
    lines.append(f"| hex nodes | {count(get('fine', 'nodes'))} | {PAPER['fine']['nodes']:,} | "
                 f"{count(get('coarse', 'nodes'))} | {PAPER['coarse']['nodes']:,} |")
    lines.append(f"| generated directly | {pct(get('fine', 'direct_share'))} | 7 % (all-solid), 2.5 % (mixed) | "
                 f"{pct(get('coarse', 'direct_share'))} | 18 % |")
    lines.append(f"| input volume meshed (cells left out) | {pct(get('fine', 'volume_share'))} "
                 f"({get('fine', 'unmeshed_cells')}) | 100 % | {pct(get('coarse', 'volume_share'))} "
                 f"({get('coarse', 'unmeshed_cells')}) | 100 % |")
    lines.append(f"| mean edge length | {rb.fmt(get('fine', 'mean_edge_length'))} | | "
                 f"{rb.fmt(get('coarse', 'mean_edge_length'))} | |")
    lines.append(f"| TetGen tets at that mean edge | {count(get('fine', 'tets'))} | 110,000 | "
                 f"{count(get('coarse', 'tets'))} | 110,000 |")
    lines.append(f"| TetGen nodes | {count(get('fine', 'tet_nodes'))} | | {count(get('coarse', 'tet_nodes'))} | |")
    for label, a_key, b_key in (("hex / tet elements", "hexahedra", "tets"), ("hex / tet nodes", "nodes", "tet_nodes")):
        lines.append(f"| {label} | {rb.fmt(ratio('fine', a_key, b_key), 3)} | "
                     f"{'0.35' if a_key == 'hexahedra' else ''} | {rb.fmt(ratio('coarse', a_key, b_key), 3)} | "
                     f"{'0.11' if a_key == 'hexahedra' else ''} |")
    lines.append(f"| min scaled Jacobian | {rb.fmt(get('fine', 'min_scaled_jacobian'), 3)} | | "
                 f"{rb.fmt(get('coarse', 'min_scaled_jacobian'), 3)} | |")
    lines.append(f"| symhex mesh seconds / TetGen seconds | {rb.fmt(get('fine', 'seconds'), 3)} / "
                 f"{rb.fmt(get('fine', 'tet_seconds'), 3)} | | {rb.fmt(get('coarse', 'seconds'), 3)} / "
                 f"{rb.fmt(get('coarse', 'tet_seconds'), 3)} | |")
    for intent in ("fine", "coarse"):
        for key in ("status", "tet_status"):
            if rows.get(intent, {}).get(key) not in (None, "ok"):
                lines.append(f"\n{intent}: {key}: {rows[intent][key]}")
    lines += ["", "## Volume fractions — bundled engine5 (ours) beside the paper's five-component assembly", "",
              "| class | ours | paper |", "|---|---|---|"]
    if fractions:
        for key in ("axisymmetric", "cyclic", "transition", "residual"):
            lines.append(f"| {key} | {pct(fractions.get(key))} | {pct(PAPER['fractions'][key])} |")
        lines.append(f"| other | — | {pct(PAPER['fractions']['other'])} |")
    else:
        lines.append(f"| (decompose failed: {why_d or 'no volume_fractions'}) | | |")
    md = "\n".join(lines) + "\n"
    with open(os.path.join(out, "table1.md"), "w") as f:
        f.write(md)
    with open(os.path.join(out, "table1.json"), "w") as f:
        json.dump({"rows": rows, "volume_fractions": fractions, "paper": PAPER}, f, indent=2)
    print(md, end="")


if __name__ == "__main__":
    main()
