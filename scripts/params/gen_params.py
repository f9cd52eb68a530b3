#!/usr/bin/env python3
"""Generate the C++ header, SystemVerilog packages and tcl settings from csgm_params.toml.

Usage: gen_params.py --toml scripts/params/csgm_params.toml --out BUILD/generated [--check]

Everything is written into --out (the build tree), never into the repository.  Each file is
headed "generated from scripts/params/csgm_params.toml; do not edit".  Derived widths are
computed here and nowhere else.  Structural values are validated; a bad one stops the build
with a message naming the configuration, the key, its value and the allowed range.
"""
import argparse
import json
import math
import os
import sys

try:
    import tomllib  # Python >= 3.11 (Debian 12)
except ImportError:  # pragma: no cover
    sys.exit("gen_params.py needs Python >= 3.11 (tomllib); Debian 12's python3 has it")

HEADER = "generated from scripts/params/csgm_params.toml; do not edit"

STRUCT_KEYS = {
    # key: (type, allowed description, checker)
    "max_width": (int, "16..4096", lambda v: 16 <= v <= 4096),
    "max_height": (int, "8..4096", lambda v: 8 <= v <= 4096),
    "max_disp": (int, "8..256, a multiple of disp_step", lambda v: 8 <= v <= 256),
    "disp_step": (int, "1, 2, 4, 8 or 16", lambda v: v in (1, 2, 4, 8, 16)),
    "census_w": (int, "odd, 3..9", lambda v: v in (3, 5, 7, 9)),
    "census_h": (int, "odd, 3..9", lambda v: v in (3, 5, 7, 9)),
    "census_pattern": (str, "dense, cs or checker", lambda v: v in ("dense", "cs", "checker")),
    "cost": (str, "census or sad", lambda v: v in ("census", "sad")),
    "paths": (int, "4 or 8", lambda v: v in (4, 8)),
    "stripe_height": ((int, str), "2..max_height or \"full\"",
                      lambda v: v == "full" or (isinstance(v, int) and v >= 2)),
    "stripe_overlap": (int, "0..stripe_height", lambda v: v >= 0),
    "path_cost_bits": (int, "6..13", lambda v: 6 <= v <= 13),
}
RUNTIME_KEYS = ["num_disp", "p1", "p2", "p2_adaptive", "uniqueness", "lr_check", "lr_tol",
                "subpixel", "median", "fill"]
BOOL_KEYS = {"p2_adaptive", "lr_check", "subpixel", "median", "fill"}

# SAD cost: window sum of |L-R|, shifted right so the largest value fits SadCostBits.
SAD_COST_BITS = 8


def fail(msg):
    sys.exit(f"csgm_params.toml: {msg}")


def bit_length(v):
    return max(1, int(v).bit_length())


def clog2(v):
    return 0 if v <= 1 else (v - 1).bit_length()


def census_positions(w, h, pattern):
    """Window offsets in raster order (dy outer, dx inner), centre excluded.

    dense:   every pixel of the window;
    cs:      the first half of the window in raster order (its mirror is compared with it);
    checker: the pixels with dx + dy even (a sparse pattern).
    """
    rx, ry = (w - 1) // 2, (h - 1) // 2
    pos = []
    for dy in range(-ry, ry + 1):
        for dx in range(-rx, rx + 1):
            if dx == 0 and dy == 0:
                continue
            if pattern == "checker" and (dx + dy) % 2 != 0:
                continue
            pos.append((dx, dy))
    if pattern == "cs":
        pos = pos[: len(pos) // 2]
    return pos


def camel(name):
    parts = [p for p in name.replace("-", "_").split("_") if p]
    s = "".join(p[:1].upper() + p[1:] for p in parts)
    if s[0].isdigit():
        s = "C" + s
    return s


def resolve(raw):
    cfgs = raw.get("config", {})
    if not cfgs:
        fail("no [config.NAME] tables")
    out = {}

    def get(name, seen=()):
        if name in out:
            return out[name]
        if name not in cfgs:
            fail(f"base configuration '{name}' does not exist")
        if name in seen:
            fail(f"configuration '{name}' inherits from itself")
        c = cfgs[name]
        base = {}
        if "base" in c:
            base = json.loads(json.dumps(get(c["base"], seen + (name,))))
            base.pop("description", None)
        merged = dict(base)
        for k, v in c.items():
            if k == "defaults":
                d = dict(merged.get("defaults", {}))
                d.update(v)
                merged["defaults"] = d
            elif k != "base":
                merged[k] = v
        merged["name"] = name
        out[name] = merged
        return merged

    for n in cfgs:
        get(n)
    return out


def derive(c):
    n = c["name"]
    for k, (typ, allowed, ok) in STRUCT_KEYS.items():
        if k not in c:
            fail(f"[config.{n}] misses structural key '{k}' (allowed: {allowed})")
        v = c[k]
        if isinstance(v, bool) or not isinstance(v, typ) or not ok(v):
            fail(f"[config.{n}] {k} = {v!r} is not allowed (allowed: {allowed})")
    known = set(STRUCT_KEYS) | {"name", "description", "defaults"}
    for k in c:
        if k not in known:
            fail(f"[config.{n}] unknown key '{k}'")
    if c["max_disp"] % c["disp_step"]:
        fail(f"[config.{n}] max_disp = {c['max_disp']} is not a multiple of disp_step = {c['disp_step']}")
    if c["max_disp"] > c["max_width"]:
        fail(f"[config.{n}] max_disp = {c['max_disp']} exceeds max_width = {c['max_width']}")
    d = dict(c)
    d["full_frame_stripes"] = c["stripe_height"] == "full"
    d["stripe_rows"] = c["max_height"] if d["full_frame_stripes"] else c["stripe_height"]
    if d["stripe_rows"] > c["max_height"]:
        fail(f"[config.{n}] stripe_height = {c['stripe_height']} exceeds max_height = {c['max_height']}")
    if c["stripe_overlap"] > d["stripe_rows"]:
        fail(f"[config.{n}] stripe_overlap = {c['stripe_overlap']} is not allowed (allowed: 0..stripe_height = {d['stripe_rows']})")
    if d["full_frame_stripes"] and c["stripe_overlap"]:
        fail(f"[config.{n}] stripe_overlap must be 0 with stripe_height = \"full\"")
    d["stripe_buf_rows"] = min(d["stripe_rows"] + c["stripe_overlap"], c["max_height"])
    pos = census_positions(c["census_w"], c["census_h"], c["census_pattern"])
    d["census_bits"] = len(pos)
    if d["census_bits"] > 64:
        fail(f"[config.{n}] census {c['census_w']}x{c['census_h']} {c['census_pattern']} has "
             f"{len(pos)} bits; at most 64 are allowed")
    d["census_dx"] = [p[0] for p in pos]
    d["census_dy"] = [p[1] for p in pos]
    if c["cost"] == "census":
        d["cost_max"] = d["census_bits"]
        d["sad_shift"] = 0
    else:
        full = 255 * c["census_w"] * c["census_h"]
        shift = max(0, bit_length(full) - SAD_COST_BITS)
        d["sad_shift"] = shift
        d["cost_max"] = full >> shift
    d["cost_bits"] = bit_length(d["cost_max"])
    d["p2_max"] = (1 << c["path_cost_bits"]) - 1 - d["cost_max"]
    if d["p2_max"] < 2:
        fail(f"[config.{n}] path_cost_bits = {c['path_cost_bits']} leaves no room for P2 above the "
             f"largest cost {d['cost_max']}; use more bits")
    d["num_fwd_paths"] = c["paths"] // 2
    d["fwd_cost_bits"] = c["path_cost_bits"] + clog2(d["num_fwd_paths"])
    d["agg_cost_bits"] = c["path_cost_bits"] + clog2(c["paths"])
    if d["agg_cost_bits"] > 16:
        fail(f"[config.{n}] aggregated cost needs {d['agg_cost_bits']} bits; at most 16 are allowed "
             f"(lower path_cost_bits)")
    d["x_bits"] = bit_length(c["max_width"])
    d["y_bits"] = bit_length(c["max_height"])
    d["disp_count_bits"] = bit_length(c["max_disp"])
    d["disp_idx_bits"] = max(1, clog2(c["max_disp"]))
    d["disp_bits"] = 16
    d["disp_frac_bits"] = 4
    d["disp_invalid"] = 0xFFFF
    if 16 * c["max_disp"] > 0xFFFF:
        fail(f"[config.{n}] max_disp = {c['max_disp']} does not fit the 16-bit disparity word")
    # runtime ranges
    r = {
        "width": (c["census_w"], c["max_width"]),
        "height": (c["census_h"], c["max_height"]),
        "num_disp": (max(c["disp_step"], 4), c["max_disp"]),
        "p1": (0, d["p2_max"]),
        "p2": (0, d["p2_max"]),
        "uniqueness": (0, 99),
        "lr_tol": (0, 15),
    }
    d["ranges"] = r
    dflt = c.get("defaults", {})
    for k in dflt:
        if k not in RUNTIME_KEYS:
            fail(f"[config.{n}.defaults] unknown runtime key '{k}' (known: {', '.join(RUNTIME_KEYS)})")
    for k in RUNTIME_KEYS:
        if k not in dflt:
            fail(f"[config.{n}.defaults] misses '{k}'")
        v = dflt[k]
        if k in BOOL_KEYS:
            if not isinstance(v, bool):
                fail(f"[config.{n}.defaults] {k} = {v!r} must be true or false")
        else:
            lo, hi = r[k]
            if isinstance(v, bool) or not isinstance(v, int) or not lo <= v <= hi:
                fail(f"[config.{n}.defaults] {k} = {v!r} is not allowed (allowed: {lo}..{hi})")
    if dflt["num_disp"] % c["disp_step"]:
        fail(f"[config.{n}.defaults] num_disp = {dflt['num_disp']} is not a multiple of disp_step = {c['disp_step']}")
    if dflt["p1"] > dflt["p2"]:
        fail(f"[config.{n}.defaults] p1 = {dflt['p1']} exceeds p2 = {dflt['p2']}")
    d["defaults"] = dflt
    return d


def cpp_bool(v):
    return "true" if v else "false"


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    # only touch the file when it changes, so the build does not recompile needlessly
    if os.path.exists(path) and open(path).read() == text:
        os.remove(tmp)
    else:
        os.replace(tmp, path)


PATTERN_ID = {"dense": 0, "cs": 1, "checker": 2}
COST_ID = {"census": 0, "sad": 1}


def gen_cpp(cfgs, synth):
    # C++14 (the HLS kernels include this header; docs/hls.md "C++ standard"): no nested namespace
    # definition, no inline variables; the census offsets are also given as constexpr functions,
    # which a C++14 kernel can index with a loop counter without odr-using the static arrays
    L = [f"// {HEADER}", "#pragma once", "", "namespace csgm {", "namespace params {", "",
         "enum class CensusPattern : int { Dense = 0, CenterSymmetric = 1, Checker = 2 };",
         "enum class CostKind : int { Census = 0, Sad = 1 };", ""]
    for d in cfgs.values():
        s = camel(d["name"])
        dx = ", ".join(str(v) for v in d["census_dx"])
        dy = ", ".join(str(v) for v in d["census_dy"])
        df = d["defaults"]
        r = d["ranges"]
        L += [
            f"// {d.get('description', '')}",
            f"struct {s} {{",
            f"  static constexpr const char* Name = \"{d['name']}\";",
            f"  static constexpr const char* Description = \"{d.get('description', '')}\";",
            f"  static constexpr int MaxWidth = {d['max_width']};",
            f"  static constexpr int MaxHeight = {d['max_height']};",
            f"  static constexpr int MaxDisp = {d['max_disp']};",
            f"  static constexpr int DispStep = {d['disp_step']};",
            f"  static constexpr int CensusW = {d['census_w']};",
            f"  static constexpr int CensusH = {d['census_h']};",
            f"  static constexpr CensusPattern Pattern = CensusPattern::{['Dense', 'CenterSymmetric', 'Checker'][PATTERN_ID[d['census_pattern']]]};",
            f"  static constexpr const char* PatternName = \"{d['census_pattern']}\";",
            f"  static constexpr int CensusBits = {d['census_bits']};",
            f"  static constexpr int CensusDx[CensusBits] = {{{dx}}};",
            f"  static constexpr int CensusDy[CensusBits] = {{{dy}}};",
            f"  static constexpr int census_dx(int k) {{ constexpr int v[CensusBits] = {{{dx}}}; return v[k]; }}",
            f"  static constexpr int census_dy(int k) {{ constexpr int v[CensusBits] = {{{dy}}}; return v[k]; }}",
            f"  static constexpr CostKind Cost = CostKind::{'Census' if d['cost'] == 'census' else 'Sad'};",
            f"  static constexpr const char* CostName = \"{d['cost']}\";",
            f"  static constexpr int SadShift = {d['sad_shift']};",
            f"  static constexpr int CostMax = {d['cost_max']};",
            f"  static constexpr int CostW = {d['cost_bits']};",
            f"  static constexpr int NumPaths = {d['paths']};",
            f"  static constexpr int NumFwdPaths = {d['num_fwd_paths']};",
            f"  static constexpr bool FullFrameStripes = {cpp_bool(d['full_frame_stripes'])};",
            f"  static constexpr int StripeRows = {d['stripe_rows']};",
            f"  static constexpr int StripeOverlap = {d['stripe_overlap']};",
            f"  static constexpr int StripeBufRows = {d['stripe_buf_rows']};",
            f"  static constexpr int PathCostW = {d['path_cost_bits']};",
            f"  static constexpr int P2Max = {d['p2_max']};",
            f"  static constexpr int FwdCostW = {d['fwd_cost_bits']};",
            f"  static constexpr int AggCostW = {d['agg_cost_bits']};",
            f"  static constexpr int XW = {d['x_bits']};",
            f"  static constexpr int YW = {d['y_bits']};",
            f"  static constexpr int DispCountW = {d['disp_count_bits']};",
            f"  static constexpr int DispIdxW = {d['disp_idx_bits']};",
            f"  static constexpr int DispW = {d['disp_bits']};",
            f"  static constexpr int DispFracBits = {d['disp_frac_bits']};",
            f"  static constexpr int DispInvalid = {d['disp_invalid']};",
            "  struct Range { int lo, hi; };",
        ]
        for k, (lo, hi) in r.items():
            L.append(f"  static constexpr Range Range_{k} = {{{lo}, {hi}}};")
        L.append("  struct Defaults {")
        for k in RUNTIME_KEYS:
            v = df[k]
            if k in BOOL_KEYS:
                L.append(f"    static constexpr bool {k} = {cpp_bool(v)};")
            else:
                L.append(f"    static constexpr int {k} = {v};")
        L += ["  };", "};", ""]
        # constraints, checked again by the compiler
        L += [
            f"static_assert({s}::CensusW % 2 == 1 && {s}::CensusH % 2 == 1, \"census window must be odd\");",
            f"static_assert({s}::CensusBits >= 1 && {s}::CensusBits <= 64, \"census word is at most 64 bits\");",
            f"static_assert({s}::MaxDisp % {s}::DispStep == 0, \"max_disp must be a multiple of disp_step\");",
            f"static_assert({s}::MaxDisp <= {s}::MaxWidth, \"max_disp must not exceed max_width\");",
            f"static_assert({s}::NumPaths == 4 || {s}::NumPaths == 8, \"4 or 8 paths\");",
            f"static_assert({s}::CostMax < (1 << {s}::CostW), \"cost width\");",
            f"static_assert({s}::CostMax + {s}::P2Max < (1 << {s}::PathCostW), \"path cost bound C+P2 fits PathCostW\");",
            f"static_assert(({s}::NumPaths * ((1 << {s}::PathCostW) - 1)) < (1 << {s}::AggCostW), \"aggregated cost width\");",
            f"static_assert(({s}::NumFwdPaths * ((1 << {s}::PathCostW) - 1)) < (1 << {s}::FwdCostW), \"forward sum width\");",
            f"static_assert({s}::AggCostW <= 16, \"aggregated cost fits 16 bits\");",
            f"static_assert({s}::StripeOverlap <= {s}::StripeRows, \"overlap at most one stripe\");",
            f"static_assert({s}::StripeBufRows <= {s}::MaxHeight, \"stripe buffer rows\");",
            f"static_assert(16 * {s}::MaxDisp < {s}::DispInvalid, \"disparity word leaves the invalid marker free\");",
            "",
        ]
    names = " ".join(f"X({camel(n)})" for n in cfgs)
    L += ["// X-macro over every configuration, in file order", f"#define CSGM_FOR_EACH_CONFIG(X) {names}", ""]
    L += ["// the output disparity word (docs/fixed_point.md s11), the same in every configuration",
          "constexpr int DispWordBits = 16;",
          "constexpr int DispWordFracBits = 4;",
          "constexpr int DispInvalidWord = 0xFFFF;", ""]
    L += [f"constexpr const char* SynthPartXcup = \"{synth.get('part_xcup', '')}\";",
          f"constexpr const char* SynthPartXc7 = \"{synth.get('part_xc7', '')}\";",
          f"constexpr double SynthClockNs = {float(synth.get('clock_ns', 5.0))};", ""]
    L += ["}  // namespace params", "}  // namespace csgm", ""]
    return "\n".join(L)


def sv_packed(values, width, bias):
    # entry i at bits [i*width +: width], stored as value + bias (unsigned)
    hexw = (len(values) * width + 3) // 4
    acc = 0
    for i, v in enumerate(values):
        acc |= ((v + bias) & ((1 << width) - 1)) << (i * width)
    return f"{len(values) * width}'h{acc:0{hexw}x}"


def gen_sv(d):
    n = d["name"]
    rx, ry = (d["census_w"] - 1) // 2, (d["census_h"] - 1) // 2
    df = d["defaults"]
    L = [f"// {HEADER}", f"// configuration: {n}: {d.get('description', '')}", "package csgm_params_pkg;"]
    ints = [
        ("MaxWidth", d["max_width"]), ("MaxHeight", d["max_height"]), ("MaxDisp", d["max_disp"]),
        ("DispStep", d["disp_step"]), ("CensusW", d["census_w"]), ("CensusH", d["census_h"]),
        ("CensusRx", rx), ("CensusRy", ry),
        ("CensusPattern", PATTERN_ID[d["census_pattern"]]), ("CensusBits", d["census_bits"]),
        ("CostKind", COST_ID[d["cost"]]), ("SadShift", d["sad_shift"]),
        ("CostMax", d["cost_max"]), ("CostW", d["cost_bits"]), ("NumPaths", d["paths"]),
        ("NumFwdPaths", d["num_fwd_paths"]), ("FullFrameStripes", int(d["full_frame_stripes"])),
        ("StripeRows", d["stripe_rows"]), ("StripeOverlap", d["stripe_overlap"]),
        ("StripeBufRows", d["stripe_buf_rows"]), ("PathCostW", d["path_cost_bits"]),
        ("P2Max", d["p2_max"]), ("FwdCostW", d["fwd_cost_bits"]), ("AggCostW", d["agg_cost_bits"]),
        ("XW", d["x_bits"]), ("YW", d["y_bits"]), ("DispCountW", d["disp_count_bits"]),
        ("DispIdxW", d["disp_idx_bits"]), ("DispW", d["disp_bits"]), ("DispFracBits", d["disp_frac_bits"]),
    ]
    for k, v in ints:
        L.append(f"  localparam int {k} = {v};")
    L.append(f"  localparam logic [15:0] DispInvalid = 16'h{d['disp_invalid']:04x};")
    L.append("  // census offsets, entry i at [4*i +: 4], stored as dx + CensusRx and dy + CensusRy")
    L.append(f"  localparam logic [4*CensusBits-1:0] CensusDxPacked = {sv_packed(d['census_dx'], 4, rx)};")
    L.append(f"  localparam logic [4*CensusBits-1:0] CensusDyPacked = {sv_packed(d['census_dy'], 4, ry)};")
    L.append("  // runtime defaults and ranges")
    for k, (lo, hi) in d["ranges"].items():
        L.append(f"  localparam int Min_{k} = {lo};")
        L.append(f"  localparam int Max_{k} = {hi};")
    for k in RUNTIME_KEYS:
        L.append(f"  localparam int Default_{k} = {int(df[k])};")
    L += ["endpackage", ""]
    return "\n".join(L)


def gen_tcl(d, synth):
    L = [f"# {HEADER}", f"# configuration: {d['name']}: {d.get('description', '')}",
         f"set csgm_config {d['name']}"]
    keys = ["max_width", "max_height", "max_disp", "disp_step", "census_w", "census_h", "census_pattern",
            "census_bits", "cost", "cost_bits", "paths", "stripe_rows", "stripe_overlap", "stripe_buf_rows",
            "path_cost_bits", "p2_max", "fwd_cost_bits", "agg_cost_bits", "disp_bits", "disp_frac_bits"]
    for k in keys:
        L.append(f"set {camel(k)} {d[k]}")
    L.append(f"set PartXcup {synth.get('part_xcup', '')}")
    L.append(f"set PartXc7 {synth.get('part_xc7', '')}")
    L.append(f"set ClockNs {float(synth.get('clock_ns', 5.0))}")
    L.append("")
    return "\n".join(L)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--toml", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    try:
        with open(a.toml, "rb") as f:
            raw = tomllib.load(f)
    except (OSError, tomllib.TOMLDecodeError) as e:
        fail(f"cannot read {a.toml}: {e}")
    if raw.get("schema") != 1:
        fail("schema must be 1")
    synth = raw.get("synth", {})
    cfgs = {n: derive(c) for n, c in resolve(raw).items()}
    write(os.path.join(a.out, "csgm_params.hpp"), gen_cpp(cfgs, synth))
    for n, d in cfgs.items():
        write(os.path.join(a.out, n, "csgm_params_pkg.sv"), gen_sv(d))
        write(os.path.join(a.out, n, "csgm_params.tcl"), gen_tcl(d, synth))
    cm = [f"# {HEADER}", "set(CSGM_CONFIG_NAMES " + " ".join(cfgs) + ")"]
    for n in cfgs:
        cm.append(f"set(CSGM_CONFIG_CAMEL_{n} {camel(n)})")
    write(os.path.join(a.out, "csgm_configs.cmake"), "\n".join(cm) + "\n")
    write(os.path.join(a.out, "csgm_configs.json"),
          json.dumps({"generated": HEADER, "synth": synth, "configs": cfgs}, indent=1) + "\n")


if __name__ == "__main__":
    main()
