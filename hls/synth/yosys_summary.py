#!/usr/bin/python3
"""Summarise a Yosys `stat` report of synth_xilinx (the === design hierarchy === totals, or the one
module's totals when the design is flat) into LUT, FF, RAMB36/RAMB18, BRAM18K equivalents, URAM,
LUTRAM, DSP and CARRY counts.

Usage: yosys_summary.py STAT.txt [--json] [--modules] [--require CELL=MIN ...]
  --require LUT=1 --require BRAM18K=1   exit 1 unless the summary reaches these counts (tests)
  --modules   also one line per submodule of the top (cells of the module and everything below it)
  --all       also one line per module of the design (each counted once, with everything below it)
LUT counts LUT1..LUT6; INV (Yosys' inverter cell, a LUT1 or absorbed in Vivado) and the MUXF7/8/9
slice multiplexers are given apart.  Standard library only.
"""
import json
import re
import sys


def cells_of(text):
    """Cell counts of the whole design: the design hierarchy section if present, else the last module."""
    sec = text.split("=== design hierarchy ===")
    body = sec[-1]
    m = re.search(r"Number of cells:\s+(\d+)\n((?:\s+\S+\s+\d+\n)+)", body)
    if not m:
        return {}
    cells = {}
    for line in m.group(2).splitlines():
        parts = line.split()
        if len(parts) == 2 and parts[1].isdigit():
            cells[parts[0]] = int(parts[1])
    return cells


def module_cells(text):
    """{module: {cell type: count}} of every `=== module ===` section (submodule instances appear
    as cell types named after the module)."""
    mods = {}
    parts = re.split(r"^=== (.+) ===$", text, flags=re.M)
    for name, body in zip(parts[1::2], parts[2::2]):
        if name == "design hierarchy":
            continue
        m = re.search(r"Number of cells:\s+(\d+)\n((?:\s+\S+\s+\d+\n)+)", body)
        cells = {}
        if m:
            for line in m.group(2).splitlines():
                q = line.split()
                if len(q) == 2 and q[1].isdigit():
                    cells[q[0]] = int(q[1])
        mods[name] = cells
    return mods


def inclusive(mods, name, memo=None):
    """Primitive cell counts of module `name` and all its submodules."""
    memo = {} if memo is None else memo
    if name in memo:
        return memo[name]
    out = {}
    for t, c in mods.get(name, {}).items():
        if t in mods:
            for k, v in inclusive(mods, t, memo).items():
                out[k] = out.get(k, 0) + c * v
        else:
            out[t] = out.get(t, 0) + c
    memo[name] = out
    return out


def summary(cells):
    def n(*names):
        return sum(cells.get(k, 0) for k in names)
    lut = n("LUT1", "LUT2", "LUT3", "LUT4", "LUT5", "LUT6")
    lutram = n("RAM64M8") * 8 + n("RAM32M16") * 8 + n("RAM64M", "RAM32M") * 4 + \
        n("RAM64X1D", "RAM32X1D", "RAM128X1S", "RAM256X1S") * 2 + n("RAM32X1S", "RAM64X1S") + n("RAM128X1D") * 4 + \
        n("RAM256X1D") * 8 + n("RAM512X1S") * 8
    srl = n("SRL16E", "SRLC32E", "SRLC16E")
    ff = sum(v for k, v in cells.items() if re.fullmatch(r"FD[CPRS]E?(_1)?|FD[CPRS]", k))
    r36 = n("RAMB36E2", "RAMB36E1")
    r18 = n("RAMB18E2", "RAMB18E1")
    return {
        "LUT": lut, "LUT_as_logic": lut, "LUTRAM_LUTs": lutram, "SRL": srl, "FF": ff,
        "RAMB36": r36, "RAMB18": r18, "BRAM18K": 2 * r36 + r18, "URAM288": n("URAM288"),
        "DSP": n("DSP48E2", "DSP48E1"), "CARRY": n("CARRY4", "CARRY8"),
        "INV": n("INV"), "MUXF": n("MUXF7", "MUXF8", "MUXF9"),
        "LUT_total": lut + lutram + srl,
    }


def main(argv):
    if not argv or argv[0] in ("-h", "--help"):
        print(__doc__)
        return 0 if argv else 2
    try:
        text = open(argv[0], encoding="utf-8").read()
    except OSError as e:
        print(f"yosys_summary: cannot read {argv[0]}: {e.strerror}", file=sys.stderr)
        return 1
    s = summary(cells_of(text))
    req = []
    i = 1
    as_json = False
    per_module = False
    all_modules = False
    while i < len(argv):
        if argv[i] == "--json":
            as_json = True
        elif argv[i] == "--modules":
            per_module = True
        elif argv[i] == "--all":
            all_modules = True
        elif argv[i] == "--require" and i + 1 < len(argv):
            k, _, v = argv[i + 1].partition("=")
            if not k or not v.isdigit():
                print(f"yosys_summary: --require wants CELL=MIN, got '{argv[i + 1]}'", file=sys.stderr)
                return 2
            req.append((k, int(v)))
            i += 1
        else:
            print(f"yosys_summary: unknown argument '{argv[i]}' (see --help)", file=sys.stderr)
            return 2
        i += 1
    if as_json:
        print(json.dumps(s))
    else:
        print(" ".join(f"{k}={v}" for k, v in s.items()))
    if per_module:
        mods = module_cells(text)
        used = {t for cells in mods.values() for t in cells if t in mods}
        tops = [m for m in mods if m not in used]
        memo = {}
        for top in tops:
            for t, c in sorted(mods[top].items()):
                if t in mods:
                    ms = summary(inclusive(mods, t, memo))
                    label = re.sub(r"^\$paramod(\$[0-9a-f]+)?\\", "", t)
                    print(f"  {label} x{c}: " + " ".join(f"{k}={c * v}" for k, v in ms.items()))
    if all_modules:
        mods = module_cells(text)
        memo = {}
        for t in sorted(mods):
            ms = summary(inclusive(mods, t, memo))
            print(f"  [module] {t}: " + " ".join(f"{k}={v}" for k, v in ms.items() if v))
    bad = [f"{k}={s.get(k, 0)} < {v}" for k, v in req if s.get(k, 0) < v]
    for b in bad:
        print(f"yosys_summary: {b}", file=sys.stderr)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
