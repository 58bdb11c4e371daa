#!/usr/bin/python3
"""The README's results tables from run_benchmarks.py's results.json files.

usage: /usr/bin/python3 benchmarks/results_md.py RESULTS.json [RESULTS.json ...]
A later file's rows replace an earlier file's rows of the same model (so a re-run of a few
models updates a whole-suite run). Prints Markdown on stdout: one summary line per model
and intent (symhex's figures, or why it did not mesh), the ratios at matched mean edge
length, symhex's seconds per stage, and every row in a collapsed block.
"""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import run_benchmarks as rb  # noqa: E402


def load(paths):
    order, by_model = [], {}
    for p in paths:
        with open(p) as f:
            res = json.load(f)
        models = []
        for r in res["rows"]:
            if r["model"] not in models:
                models.append(r["model"])
        for m in models:
            if m not in by_model:
                order.append(m)
            by_model[m] = [r for r in res["rows"] if r["model"] == m]
    return [r for m in order for r in by_model[m]]


def summary(rows):
    lines = []
    for r in rows:
        if r["tool"] != "symhex":
            continue
        peers = {x["tool"]: x for x in rows if x["model"] == r["model"] and x.get("intent", "") in ("", r["intent"])}
        tg = peers.get("tetgen", {})
        tg_text = (f"{tg['elements']:,} tets, {rb.fmt(tg.get('seconds'), 3)} s" if tg.get("status") == "ok"
                   else rb.short(tg.get("status", ""), 60))
        if r.get("status") == "ok":
            what = (f"{r['elements']:,} hexes / {r['nodes']:,} nodes, direct {rb.pct(r.get('direct_share'))}, "
                    f"volume {rb.pct(r.get('volume_share'))} ({r.get('unmeshed_cells', 0)} cells left out), "
                    f"min SJ {rb.fmt(r.get('min_scaled_jacobian'), 3)}, {rb.fmt(r.get('seconds'), 3)} s")
        else:
            what = rb.short(r.get("status", ""), 200)
        lines.append([r["model"], r["intent"], rb.fmt(r.get("size")), what, tg_text])
    return rb.table(["model", "intent", "H", "symhex mesh", "TetGen at H"], lines)


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    rows = load(sys.argv[1:])
    md = rb.markdown(rows)
    main_table, rest = md.split("\nRatios at matched", 1)
    print("Per model and intent (`symhex mesh` at H = L/40, or why it did not mesh):\n")
    print(summary(rows))
    print("Ratios at matched" + rest)
    print("<details><summary>every row</summary>\n")
    print(main_table)
    print("</details>")


if __name__ == "__main__":
    main()
