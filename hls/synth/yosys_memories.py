#!/usr/bin/python3
"""The memories Yosys infers in the RTL of one `csgm synth` folder, against the buffer sizes the
parameters give (csgm::memory_bits, the figures of DIR/README.txt).

Usage: yosys_memories.py DIR [--no-run] [--top MODULE] [--require-equal]
  DIR       a folder written by `csgm synth --config NAME --out DIR`
  --no-run  only parse DIR/reports/yosys_memories.il of an earlier run
  --require-equal  exit 1 (naming the buffer and both figures) unless every buffer and the total
            are the formula's bits exactly

Writes DIR/yosys/memories.ys and runs (nice -n 19, timed into DIR/reports/yosys_memories.time):
  read_verilog -sv <the sources of yosys/synth_xcup.ys>; hierarchy -check -top csgm_top;
  proc; flatten; opt; memory -nomap; dump -o DIR/reports/yosys_memories.il t:$mem_v2
then prints one line per inferred memory (depth, width, bits, read/write ports, registered read)
and the totals per buffer next to the parameter formula.  Standard library only.
"""
import os
import re
import subprocess
import sys

# README.txt line label -> buffer key; memory instance path -> buffer key
FORMULA_LABELS = [("census line buffers", "census"), ("path line buffers", "paths"),
                  ("stripe buffer", "stripe"), ("reorder buffer", "reorder"),
                  ("fill, median", "post"), ("P2 table", "p2 table"), ("WTA beats (folded)", "wta beats"),
                  ("total", "total")]
BUFFER_OF = [(r"u_census\.", "census"), (r"u_aggregate\.(g_\w+\.)?u_(fwd|bwd)_line\.", "paths"),
             (r"u_aggregate\.u_stripe\.", "stripe"), (r"u_reorder\.", "reorder"),
             (r"u_(fill|median|lr_check)\.", "post"), (r"u_p2\.", "p2 table"), (r"u_wta\.", "wta beats")]
BUFFER_NAME = {"census": "census line buffers", "paths": "path line buffers", "stripe": "stripe buffer",
               "reorder": "reorder buffer", "post": "fill, median (LR check)", "p2 table": "P2 table",
               "wta beats": "WTA beats (folded)", "other": "other"}


def sources_of(d):
    text = open(os.path.join(d, "yosys", "synth_xcup.ys"), encoding="utf-8").read()
    m = re.search(r"^read_verilog -sv (.*)$", text, re.M)
    if not m:
        sys.exit("yosys_memories: no read_verilog line in yosys/synth_xcup.ys")
    return m.group(1).strip()


def formula_of(d):
    text = open(os.path.join(d, "README.txt"), encoding="utf-8").read()
    out = {}
    for label, key in FORMULA_LABELS:
        m = re.search(r"^\s+" + re.escape(label) + r"\s+(\d+) bits", text, re.M)
        if m:
            out[key] = int(m.group(1))
    return out


def run(d, top):
    js = os.path.join(d, "reports", "yosys_memories.il")
    ys = os.path.join(d, "yosys", "memories.ys")
    with open(ys, "w", encoding="utf-8") as f:
        f.write("# written by hls/synth/yosys_memories.py: the memories as Yosys infers them (not mapped)\n")
        f.write(f"read_verilog -sv {sources_of(d)}\n")
        f.write(f"hierarchy -check -top {top}\nproc\nflatten\nopt\nmemory -nomap\n")
        f.write(f"tee -o {os.path.join(d, 'reports', 'yosys_memories_stat.txt')} stat\n")
        f.write(f"dump -o {js} t:$mem_v2\n")
    os.makedirs(os.path.join(d, "reports"), exist_ok=True)
    cmd = ["nice", "-n", "19", "yosys", "-q", "-l", os.path.join(d, "reports", "yosys_memories.log"), "-s", ys]
    if os.path.exists("/usr/bin/time"):
        cmd = ["/usr/bin/time", "-v", "-o", os.path.join(d, "reports", "yosys_memories.time")] + cmd
    subprocess.run(cmd, check=True)
    return js


def param_val(v):
    """An RTLIL parameter value: decimal, N'bits or a string."""
    v = v.strip()
    if v.startswith('"'):
        return v.strip('"').replace("\\\\", "\\")
    m = re.fullmatch(r"(\d+)'([01xz]*)", v)
    if m:
        return m.group(2)
    return int(v)


def as_int(v):
    return int(v, 2) if isinstance(v, str) else v


def as_bits(v):
    return v if isinstance(v, str) else format(v, "b")


def cells_of_dump(text):
    """[(name, {param: value})] of the $mem_v2 cells of an RTLIL dump."""
    out = []
    for m in re.finditer(r"^\s*cell \$mem_v2 (\S+)\n(.*?)^\s*end$", text, re.M | re.S):
        params = {}
        for pm in re.finditer(r"^\s*parameter (?:signed )?\\(\S+) (.*)$", m.group(2), re.M):
            params[pm.group(1)] = param_val(pm.group(2))
        out.append((m.group(1), params))
    return out


def memories(js):
    rows = []
    for name, p in cells_of_dump(open(js, encoding="utf-8").read()):
        if True:
            memid = str(p.get("MEMID", name)).lstrip("\\")
            nrd, nwr = as_int(p["RD_PORTS"]), as_int(p["WR_PORTS"])
            rd_en = as_bits(p["RD_CLK_ENABLE"])
            size, width = as_int(p["SIZE"]), as_int(p["WIDTH"])
            key = "other"
            for pat, k in BUFFER_OF:
                if re.search(pat, memid):
                    key = k
                    break
            rows.append({"memid": memid, "depth": size, "width": width, "bits": size * width, "rd": nrd, "wr": nwr,
                         "rd_registered": rd_en.count("1"), "buffer": key})
    return sorted(rows, key=lambda r: r["memid"])


def main(argv):
    if not argv or argv[0].startswith("-"):
        print(__doc__)
        return 2
    d = argv[0]
    if not os.path.isfile(os.path.join(d, "yosys", "synth_xcup.ys")):
        print(f"yosys_memories: {d} is not a folder written by `csgm synth` (no yosys/synth_xcup.ys)", file=sys.stderr)
        return 1
    if "--top" in argv and argv.index("--top") + 1 >= len(argv):
        print("yosys_memories: --top needs a module name", file=sys.stderr)
        return 2
    top = argv[argv.index("--top") + 1] if "--top" in argv else "csgm_top"
    js = os.path.join(d, "reports", "yosys_memories.il") if "--no-run" in argv else run(d, top)
    if not os.path.isfile(js):
        print(f"yosys_memories: {js} does not exist (run without --no-run first)", file=sys.stderr)
        return 1
    rows = memories(js)
    formula = formula_of(d)
    print(f"{'memory (flattened name)':64s} {'depth':>6s} {'width':>6s} {'bits':>9s} rd wr rd-reg  buffer")
    for r in rows:
        print(f"{r['memid']:64s} {r['depth']:6d} {r['width']:6d} {r['bits']:9d} {r['rd']:2d} {r['wr']:2d} "
              f"{r['rd_registered']:2d}/{r['rd']:<2d}  {r['buffer']}")
    print()
    print(f"{'buffer':32s} {'Yosys bits':>11s} {'formula bits':>13s} {'Yosys/formula':>14s}")
    tot = 0
    unequal = []
    for key in ["census", "paths", "stripe", "reorder", "post", "p2 table", "wta beats", "other"]:
        b = sum(r["bits"] for r in rows if r["buffer"] == key)
        if not b and key not in formula:
            continue
        tot += b
        f = formula.get(key)
        ratio = f"{b / f:.3f}" if f else "-"
        print(f"{BUFFER_NAME[key]:32s} {b:11d} {f if f is not None else '-':>13} {ratio:>14s}")
        if b != (f or 0):
            unequal.append(f"{BUFFER_NAME[key]}: Yosys {b} bits, formula {f if f is not None else 'none'}")
    f = formula.get("total")
    print(f"{'total':32s} {tot:11d} {f if f is not None else '-':>13} {(f'{tot / f:.3f}' if f else '-'):>14s}")
    if tot != (f or 0):
        unequal.append(f"total: Yosys {tot} bits, formula {f if f is not None else 'none'}")
    if "--require-equal" in argv and unequal:
        print("yosys_memories: the inferred memories differ from the formula (csgm::memory_bits): "
              + "; ".join(unequal), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
