#!/usr/bin/env python3
"""LUT against pixels per clock for lane-folded configurations (issue 14, docs/resources.md
"Lane folding"), from Yosys `stat` reports of `csgm synth --config NAME --out DIR` followed by
`sh DIR/yosys/run_yosys.sh xc7` (DIR/reports/yosys_xc7_stat.txt).

  scripts/fpga/plot_folding.py --configs BUILD/generated/csgm_configs.json \\
      --out docs/figures/folding.svg [--table FILE.md] NAME=STAT.txt [NAME=STAT.txt ...]

For each configuration: LUT (LUT1..LUT6 of the whole csgm_top), paths P, disparities D,
cycles per pixel F = max_disp / lanes (LaneGroups), pixels per clock 1 / F, and
LUT / (P x D x pixels per clock), the figure docs/resources.md compares with Vitis Vision SGBM's
149 (19,102 LUT, 4 paths, D = 64, 0.5 pixel per clock; ../shared/ANCHORS.md).  Configurations of
one size (the same max_width, max_height, max_disp, paths) are one line in the plot.
The table (markdown) goes to --table or stdout.  matplotlib comes from a virtual environment this
script creates under build/plot-venv when the running Python lacks it.
"""
import argparse
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "hls", "synth"))
import yosys_summary  # noqa: E402

VITIS = {"name": "Vitis Vision SGBM (Vivado)", "lut": 19102, "paths": 4, "disp": 64, "ppc": 0.5}
VENV = os.path.join(ROOT, "build", "plot-venv")


def fail(msg):
    sys.exit(f"plot_folding: {msg}")


def ensure_matplotlib():
    try:
        import matplotlib  # noqa: F401
        return
    except ImportError:
        pass
    py = os.path.join(VENV, "bin", "python")
    if os.path.realpath(sys.prefix) == os.path.realpath(VENV):
        fail(f"matplotlib is not importable in {VENV}")
    if not os.path.exists(py):
        r = subprocess.run([sys.executable, "-m", "venv", VENV])
        if r.returncode != 0:
            fail(f"cannot create {VENV} (python3-venv missing? scripts/install_deps.sh python3-venv)")
    r = subprocess.run([py, "-m", "pip", "install", "-q", "matplotlib"])
    if r.returncode != 0:
        fail("pip install matplotlib failed")
    os.execv(py, [py] + sys.argv)


def load(configs_json, pairs):
    try:
        with open(configs_json) as f:
            d = json.load(f)
    except (OSError, ValueError) as e:
        fail(f"cannot read {configs_json}: {e}")
    cfgs = d.get("configs", d)
    if isinstance(cfgs, list):
        cfgs = {c["name"]: c for c in cfgs}
    rows = []
    for p in pairs:
        if "=" not in p:
            fail(f"'{p}': expected NAME=STAT.txt")
        name, stat = p.split("=", 1)
        if name not in cfgs:
            fail(f"unknown configuration '{name}' (not in {configs_json})")
        try:
            with open(stat) as f:
                text = f.read()
        except OSError as e:
            fail(f"cannot read {stat}: {e}")
        s = yosys_summary.summary(yosys_summary.cells_of(text))
        if not s["LUT"]:
            fail(f"{stat}: no LUT cells (not a synth_xilinx stat report?)")
        c = cfgs[name]
        f_ = c.get("lane_groups", 1)
        rows.append({"name": name, "lut": s["LUT"], "ff": s["FF"], "bram18k": s["BRAM18K"],
                     "paths": c["paths"], "disp": c["max_disp"], "lanes": c.get("lanes", c["max_disp"]),
                     "groups": f_, "ppc": 1.0 / f_,
                     "size": (c["max_width"], c["max_height"], c["max_disp"], c["paths"])})
    return rows


def per_unit(r):
    return r["lut"] / (r["paths"] * r["disp"] * r["ppc"])


def table(rows):
    out = ["| configuration | paths | D | lanes | cycles / pixel | LUT | FF | BRAM18K | "
           "LUT / (path x D x px/clk) |", "|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in sorted(rows, key=lambda r: (r["size"], r["groups"])):
        out.append(f"| {r['name']} | {r['paths']} | {r['disp']} | {r['lanes']} | {r['groups']} | "
                   f"{r['lut']:,} | {r['ff']:,} | {r['bram18k']:,} | {per_unit(r):.0f} |")
    v = VITIS
    out.append(f"| {v['name']} | {v['paths']} | {v['disp']} | 32 | 2 | {v['lut']:,} | | 205 | "
               f"{v['lut'] / (v['paths'] * v['disp'] * v['ppc']):.0f} |")
    return "\n".join(out) + "\n"


def plot(rows, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.5))
    groups = {}
    for r in rows:
        groups.setdefault(r["size"], []).append(r)
    for size, rs in sorted(groups.items()):
        rs.sort(key=lambda r: r["ppc"])
        w, h, d, p = size
        ax.plot([r["ppc"] for r in rs], [r["lut"] for r in rs], "o-",
                label=f"{w}x{h}, D = {d}, {p} paths")
        seen = {}
        for r in rs:
            k = seen.get(r["ppc"], 0)   # labels of points at the same rate one under the other
            seen[r["ppc"]] = k + 1
            ax.annotate(f"{r['name']}: {per_unit(r):.0f}", (r["ppc"], r["lut"]), fontsize=7,
                        textcoords="offset points", xytext=(-70 if r["ppc"] >= 1 else 5, 6 - 11 * k))
    v = VITIS
    ax.plot([v["ppc"]], [v["lut"]], "s", color="black", label=f"{v['name']}, D = 64, 4 paths")
    ax.set_xscale("log", base=2)
    ticks = sorted({r["ppc"] for r in rows} | {v["ppc"]})
    ax.set_xticks(ticks)
    ax.set_xticklabels([f"1/{round(1 / t)}" if t < 1 else "1" for t in ticks])
    ax.set_xlim(min(ticks) / 1.3, 1.3)
    ax.set_xlabel("pixels per clock (1 / cycles per pixel)")
    ax.set_ylabel("LUT (Yosys synth_xilinx, xc7)")
    ax.set_title("census-sgm lane folding: logic against rate\n(labels: LUT per path x disparity x pixel per clock)",
                 fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    fig.savefig(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--configs", required=True, help="csgm_configs.json of a build")
    ap.add_argument("--out", help="plot file (.svg or .png)")
    ap.add_argument("--table", help="markdown table file (default: stdout)")
    ap.add_argument("pairs", nargs="+", metavar="NAME=STAT.txt")
    a = ap.parse_args()
    if a.out:
        ensure_matplotlib()   # may re-run this script under build/plot-venv
    rows = load(a.configs, a.pairs)
    t = table(rows)
    if a.table:
        with open(a.table, "w") as f:
            f.write(t)
    else:
        sys.stdout.write(t)
    if a.out:
        plot(rows, a.out)


if __name__ == "__main__":
    main()
