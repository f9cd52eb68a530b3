#!/usr/bin/env python3
"""Generate the C++ header, SystemVerilog packages and tcl settings from csgm_params.toml.

Usage: gen_params.py --toml scripts/params/csgm_params.toml --out BUILD/generated [--rtl-pkg rtl/csgm_pkg.sv]

Everything is written into --out (the build tree), never into the repository.  Each file is
headed "generated from ...; do not edit".  Derived widths are computed here and nowhere else.
Structural values are validated; a bad one stops the build with a message naming the
configuration, the key, its value and the allowed range.

One key table (KEYS, RUNTIME_KEYS, ENGINE_LIMITS below) drives every output: the name of each
value in C++, SystemVerilog and tcl, the X-macros of the runtime keys and of the host view
(csgm::ConfigInfo), and which configurations each engine supports.  The constants shared by the
RTL modules (stream flag bits, status bits, the disparity word) are read from rtl/csgm_pkg.sv
and written as C++ into csgm_pkg.hpp, so the testbenches and engines never copy them.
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
    "rows_interleave": (int, "1, 2, 4, 8 or 16, dividing the stripe height", lambda v: v in (1, 2, 4, 8, 16)),
    # optional (0 when absent): the runtime min_disp may lie in -min_disp_limit..min_disp_limit
    "min_disp_limit": (int, "0 or 2..1024 (0 with cost = \"sad\")", lambda v: 0 <= v <= 1024),
}
# structural keys a configuration may leave out, with the value it then has
STRUCT_OPTIONAL = {"min_disp_limit": 0}
# optional structural keys and the value a configuration without them gets (the lossless default)
OPTIONAL_KEYS = {
    # stored forward sums (docs/fixed_point.md s6): 0 = F as it is; q = min((F - min_d F) >> r, 2^q - 1)
    "fwd_bits": (int, "0 (lossless) or 2..fwd_cost_bits", lambda v: v == 0 or 2 <= v <= 16, 0),
    "fwd_shift": (int, "0..fwd_cost_bits - fwd_bits (only with fwd_bits > 0)", lambda v: 0 <= v <= 8, 0),
    # lane folding (docs/rtl.md "Lane folding"): disparities computed per cycle; 0 = max_disp (unfolded)
    "lanes": (int, "0 (= max_disp) or a divisor of max_disp", lambda v: 0 <= v <= 256, 0),
}

# ---- the key table -------------------------------------------------------------------------
# Every per-configuration value the generator emits, one row each, with its name in each language:
#   key   name in csgm_params.toml / csgm_configs.json (a structural key or a derived value)
#   cpp   C++: csgm::params::<Config>::<cpp>            (None: not emitted)
#   sv    SystemVerilog: csgm_params_pkg::<sv>
#   tcl   tcl: set <tcl> VALUE (csgm_params.tcl)
#   host  field of csgm::ConfigInfo, the run-time view (model/include/csgm/runtime.hpp)
#   kind  int | bool (SV and tcl: 0/1) | str (C++ const char*, tcl word) |
#         enum (C++ enum value, SV integer id, tcl word; see ENUMS) | word (SV: DispW-bit constant)
KEYS = [
    # key                  cpp                 sv                  tcl                 host                  kind
    ("name",               "Name",             None,               "csgm_config",      "name",               "str"),
    ("description",        "Description",      None,               None,               "description",        "str"),
    ("max_width",          "MaxWidth",         "MaxWidth",         "MaxWidth",         "max_width",          "int"),
    ("max_height",         "MaxHeight",        "MaxHeight",        "MaxHeight",        "max_height",         "int"),
    ("max_disp",           "MaxDisp",          "MaxDisp",          "MaxDisp",          "max_disp",           "int"),
    ("disp_step",          "DispStep",         "DispStep",         "DispStep",         "disp_step",          "int"),
    ("census_w",           "CensusW",          "CensusW",          "CensusW",          "census_w",           "int"),
    ("census_h",           "CensusH",          "CensusH",          "CensusH",          "census_h",           "int"),
    ("census_rx",          None,               "CensusRx",         "CensusRx",         None,                 "int"),
    ("census_ry",          None,               "CensusRy",         "CensusRy",         None,                 "int"),
    ("census_pattern",     "Pattern",          "CensusPattern",    "CensusPattern",    None,                 "enum"),
    ("census_pattern",     "PatternName",      None,               None,               "census_pattern",     "str"),
    ("census_bits",        "CensusBits",       "CensusBits",       "CensusBits",       "census_bits",        "int"),
    ("cost",               "Cost",             "CostKind",         "Cost",             None,                 "enum"),
    ("cost",               "CostName",         None,               None,               "cost",               "str"),
    ("sad_shift",          "SadShift",         "SadShift",         "SadShift",         None,                 "int"),
    ("cost_max",           "CostMax",          "CostMax",          "CostMax",          "cost_max",           "int"),
    ("cost_bits",          "CostW",            "CostW",            "CostW",            "cost_bits",          "int"),
    ("paths",              "NumPaths",         "NumPaths",         "NumPaths",         "num_paths",          "int"),
    ("num_fwd_paths",      "NumFwdPaths",      "NumFwdPaths",      "NumFwdPaths",      None,                 "int"),
    ("full_frame_stripes", "FullFrameStripes", "FullFrameStripes", "FullFrameStripes", "full_frame_stripes", "bool"),
    ("stripe_rows",        "StripeRows",       "StripeRows",       "StripeRows",       "stripe_rows",        "int"),
    ("stripe_overlap",     "StripeOverlap",    "StripeOverlap",    "StripeOverlap",    "stripe_overlap",     "int"),
    ("stripe_buf_rows",    "StripeBufRows",    "StripeBufRows",    "StripeBufRows",    "stripe_buf_rows",    "int"),
    ("path_cost_bits",     "PathCostW",        "PathCostW",        "PathCostW",        "path_cost_bits",     "int"),
    ("rows_interleave",    "RowsInterleave",   "RowsInterleave",   "RowsInterleave",   "rows_interleave",    "int"),
    ("lanes",              "Lanes",            "Lanes",            "Lanes",            "lanes",              "int"),
    ("lane_groups",        "LaneGroups",       "LaneGroups",       "LaneGroups",       "lane_groups",        "int"),
    ("rows_skew",          "RowsSkew",         "RowsSkew",         "RowsSkew",         None,                 "int"),
    ("path_stages",        "PathStages",       "PathStages",       "PathStages",       None,                 "int"),
    ("p2_max",             "P2Max",            "P2Max",            "P2Max",            "p2_max",             "int"),
    ("fwd_cost_bits",      "FwdCostW",         "FwdCostW",         "FwdCostW",         "fwd_cost_bits",      "int"),
    ("fwd_bits",           "FwdBits",          "FwdBits",          "FwdBits",          "fwd_bits",           "int"),
    ("fwd_shift",          "FwdShift",         "FwdShift",         "FwdShift",         "fwd_shift",          "int"),
    ("fwd_store_bits",     "FwdStoreW",        "FwdStoreW",        "FwdStoreW",        "fwd_store_bits",     "int"),
    ("agg_cost_bits",      "AggCostW",         "AggCostW",         "AggCostW",         "agg_cost_bits",      "int"),
    ("x_bits",             "XW",               "XW",               "XW",               None,                 "int"),
    ("y_bits",             "YW",               "YW",               "YW",               None,                 "int"),
    ("disp_count_bits",    "DispCountW",       "DispCountW",       "DispCountW",       None,                 "int"),
    ("disp_idx_bits",      "DispIdxW",         "DispIdxW",         "DispIdxW",         None,                 "int"),
    ("disp_bits",          "DispW",            "DispW",            "DispW",            None,                 "int"),
    ("disp_frac_bits",     "DispFracBits",     "DispFracBits",     "DispFracBits",     None,                 "int"),
    ("disp_invalid",       "DispInvalid",      "DispInvalid",      "DispInvalid",      None,                 "word"),
    ("min_disp_limit",     "MinDispLimit",     "MinDispLimit",     "MinDispLimit",     "min_disp_limit",     "int"),
    ("stored_word_bits",   "StoredWordW",      "StoredWordW",      "StoredWordW",      "stored_word_bits",   "int"),
    # memory style of each buffer ([memory] and [config.NAME.memory]; MEMORY_BUFFERS below)
    ("mem_census_lines",   "MemCensusLines",   "MemCensusLines",   "MemCensusLines",   None,                 "enum"),
    ("mem_path_lines",     "MemPathLines",     "MemPathLines",     "MemPathLines",     None,                 "enum"),
    ("mem_stripe",         "MemStripe",        "MemStripe",        "MemStripe",        None,                 "enum"),
    ("mem_reorder",        "MemReorder",       "MemReorder",       "MemReorder",       None,                 "enum"),
    ("mem_post_lines",     "MemPostLines",     "MemPostLines",     "MemPostLines",     None,                 "enum"),
]
# enum keys: C++ enum type, and per TOML value the C++ enumerator and the SV integer id
ENUMS = {
    "census_pattern": ("CensusPattern", {"dense": ("Dense", 0), "cs": ("CenterSymmetric", 1), "checker": ("Checker", 2)}),
    "cost": ("CostKind", {"census": ("Census", 0), "sad": ("Sad", 1)}),
}

# Memory style of each buffer (issue 13 item 4).  The ids are csgm_ram_sdp's MemStyle (0 auto, 1 block,
# 2 distributed, 3 ultra); "auto" lets the flow choose (RTL: the tool by size, or the device preset
# of `csgm synth --device`; HLS: block RAM, as before).  Buffer key in [memory] / [config.NAME.memory]:
#   (what it is, the RTL instances and HLS variables that take it)
MEMORY_STYLES = {"auto": ("Auto", 0), "block": ("Block", 1), "distributed": ("Distributed", 2), "ultra": ("Ultra", 3)}
MEMORY_BUFFERS = {
    "census_lines": "census line buffers (csgm_census u_lines; HLS census st.left / st.right)",
    "path_lines": "path line buffers (csgm_aggregate u_fwd_line / u_bwd_line; HLS st.fwd_row / st.bwd_row)",
    "stripe": "stripe buffer (csgm_aggregate u_stripe; HLS st.sb_*)",
    "reorder": "reorder buffer (csgm_reorder u_rev; HLS reorder st.word / st.conf)",
    "post_lines": "LR check, fill and median line buffers (csgm_fill u_rev_a / u_rev_b, csgm_median u_lines; HLS lr_check, fill, median)",
}
for _b in MEMORY_BUFFERS:
    ENUMS["mem_" + _b] = ("MemStyle", MEMORY_STYLES)

# Device presets of `csgm synth --device NAME` ([device.NAME]): part, Yosys family, clock target, the
# memory style of the buffers a configuration leaves at "auto", and the resources the fit report
# divides by (hls/synth/fit_report.py; Xilinx: LUT FF BRAM36 URAM DSP; ECP5: LUT4 FF EBR MULT18).
DEVICE_FAMILIES = {"xc7": ("LUT", "FF", "BRAM36", "DSP"), "xcup": ("LUT", "FF", "BRAM36", "URAM", "DSP"),
                   "ecp5": ("LUT4", "FF", "EBR", "MULT18")}
DEVICE_KEYS = {"description", "board", "part", "family", "clock_ns", "memory", "resources", "source"}

# The runtime keys (per frame), in the order reports list them: key, kind (int keys have a range
# Range_<key> / Min_<key>..Max_<key>), whether [config.NAME.defaults] sets it (width and height
# come from the images).  C++ gets X-macros over them; the RTL's ports are cfg_<key>_i.
RUNTIME_KEYS = [
    ("width", "int", False), ("height", "int", False), ("num_disp", "int", True), ("p1", "int", True),
    ("p2", "int", True), ("p2_adaptive", "bool", True), ("uniqueness", "int", True), ("lr_check", "bool", True),
    ("lr_tol", "int", True), ("subpixel", "bool", True), ("median", "bool", True), ("fill", "bool", True),
    ("min_disp", "int", True),
]
# runtime defaults a configuration may leave out, with the value they then have
DEFAULT_OPTIONAL = {"min_disp": 0}
DEFAULT_KEYS = [k for k, _, dflt in RUNTIME_KEYS if dflt]
BOOL_KEYS = {k for k, kind, _ in RUNTIME_KEYS if kind == "bool"}

# Which configurations each engine supports: per engine, the structural keys it needs at one value
# (key, the value it implements).  The RTL stops at elaboration outside these (csgm_aggregate,
# csgm_top); the model and the HLS top implement every configuration.  docs/rtl.md and docs/hls.md
# list the same in their "Limits" section (test Docs.Limits).
ENGINE_LIMITS = {
    "model": [],
    "hls": [],
    "rtl": [("stripe_overlap", 0), ("cost", "census")],
}

# the [memory] table: the style of every buffer a configuration does not name (main() fills it)
MEMORY_DEFAULTS = {}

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
            if k in ("defaults", "memory"):
                d = dict(merged.get(k, {}))
                d.update(v)
                merged[k] = d
            elif k != "base":
                merged[k] = v
        merged["name"] = name
        out[name] = merged
        return merged

    for n in cfgs:
        get(n)
    return out


def derive(c, pkg):
    n = c["name"]
    for k, v in STRUCT_OPTIONAL.items():
        c.setdefault(k, v)
    for k, (typ, allowed, ok) in STRUCT_KEYS.items():
        if k not in c:
            fail(f"[config.{n}] misses structural key '{k}' (allowed: {allowed})")
        v = c[k]
        if isinstance(v, bool) or not isinstance(v, typ) or not ok(v):
            fail(f"[config.{n}] {k} = {v!r} is not allowed (allowed: {allowed})")
    c = dict(c)
    for k, (typ, allowed, ok, dflt) in OPTIONAL_KEYS.items():
        v = c.setdefault(k, dflt)
        if isinstance(v, bool) or not isinstance(v, typ) or not ok(v):
            fail(f"[config.{n}] {k} = {v!r} is not allowed (allowed: {allowed})")
    known = set(STRUCT_KEYS) | set(OPTIONAL_KEYS) | {"name", "description", "defaults", "memory"}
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
    if d["stripe_rows"] % c["rows_interleave"]:
        fail(f"[config.{n}] rows_interleave = {c['rows_interleave']} does not divide the stripe height "
             f"{d['stripe_rows']} (allowed: a power of two dividing it)")
    # lane folding: `lanes` disparities per cycle, lane_groups = max_disp / lanes cycles per pixel
    d["lanes"] = c["lanes"] or c["max_disp"]
    if c["max_disp"] % d["lanes"]:
        fail(f"[config.{n}] lanes = {c['lanes']} does not divide max_disp = {c['max_disp']} "
             f"(allowed: 0 (= max_disp) or a divisor of max_disp)")
    d["lane_groups"] = c["max_disp"] // d["lanes"]
    if d["lane_groups"] > 1 and c["rows_interleave"] != 1:
        fail(f"[config.{n}] lanes = {c['lanes']} < max_disp needs rows_interleave = 1 "
             f"(the RTL folds the raster schedule; docs/rtl.md \"Lane folding\")")
    # the K-row wavefront's skew in columns per row (docs/rtl.md, "K-row wavefront"); 0 for K = 1
    d["rows_skew"] = 2 if c["rows_interleave"] > 1 else 0
    # register stages of the forward path units: the wavefront gives the LR loop K cycles
    d["path_stages"] = min(c["rows_interleave"], clog2(c["max_disp"]) + 2)
    pos = census_positions(c["census_w"], c["census_h"], c["census_pattern"])
    d["census_bits"] = len(pos)
    if d["census_bits"] > 64:
        fail(f"[config.{n}] census {c['census_w']}x{c['census_h']} {c['census_pattern']} has "
             f"{len(pos)} bits; at most 64 are allowed")
    d["census_rx"], d["census_ry"] = (c["census_w"] - 1) // 2, (c["census_h"] - 1) // 2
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
    # stored forward sums: fwd_bits = 0 keeps F (FwdCostW bits per lane); else q bits per lane
    # plus min_d F once per pixel (FwdCostW bits)
    if c["fwd_bits"] > d["fwd_cost_bits"] or (c["fwd_bits"] and c["fwd_bits"] + c["fwd_shift"] > d["fwd_cost_bits"]):
        fail(f"[config.{n}] fwd_bits = {c['fwd_bits']} with fwd_shift = {c['fwd_shift']} is not allowed "
             f"(allowed: fwd_bits + fwd_shift <= fwd_cost_bits = {d['fwd_cost_bits']})")
    if c["fwd_shift"] and not c["fwd_bits"]:
        fail(f"[config.{n}] fwd_shift = {c['fwd_shift']} needs fwd_bits > 0")
    if c["fwd_bits"] and c["cost"] != "census":
        fail(f"[config.{n}] fwd_bits = {c['fwd_bits']} is implemented with cost = \"census\" only")
    d["fwd_store_bits"] = c["fwd_bits"] if c["fwd_bits"] else d["fwd_cost_bits"]
    if d["agg_cost_bits"] > 16:
        fail(f"[config.{n}] aggregated cost needs {d['agg_cost_bits']} bits; at most 16 are allowed "
             f"(lower path_cost_bits)")
    d["x_bits"] = bit_length(c["max_width"])
    d["y_bits"] = bit_length(c["max_height"])
    d["disp_count_bits"] = bit_length(c["max_disp"])
    d["disp_idx_bits"] = max(1, clog2(c["max_disp"]))
    # the disparity word is the same in every configuration (rtl/csgm_pkg.sv, docs/fixed_point.md s11)
    d["disp_bits"] = pkg["DispWordW"]
    d["disp_frac_bits"] = pkg["DispWordFracBits"]
    d["disp_invalid"] = pkg["DispWordInvalid"]
    if (c["max_disp"] << d["disp_frac_bits"]) >= d["disp_invalid"]:
        fail(f"[config.{n}] max_disp = {c['max_disp']} does not fit the {d['disp_bits']}-bit disparity word")
    # the index word as reorder, fill and median store it (docs/rtl.md, "Stored word width"): valid words
    # are 0 .. 16 (MaxDisp - 1), so clog2(16 MaxDisp) bits hold them with all ones left for the marker
    d["stored_word_bits"] = min(d["disp_bits"], clog2(c["max_disp"] << d["disp_frac_bits"]))
    # runtime ranges
    r = {
        "width": (c["census_w"], c["max_width"]),
        "height": (c["census_h"], c["max_height"]),
        "num_disp": (max(c["disp_step"], 4), c["max_disp"]),
        "p1": (0, d["p2_max"]),
        "p2": (0, d["p2_max"]),
        "uniqueness": (0, 99),
        "lr_tol": (0, 15),
        "min_disp": (-c["min_disp_limit"], c["min_disp_limit"]),
    }
    if c["cost"] == "sad" and c["min_disp_limit"]:
        fail(f"[config.{n}] min_disp_limit = {c['min_disp_limit']} needs cost = \"census\" (set min_disp_limit = 0)")
    if c["min_disp_limit"] == 1:
        fail(f"[config.{n}] min_disp_limit = 1 is not allowed (allowed: 0 or 2..1024)")
    if c["min_disp_limit"] >= c["max_width"]:
        fail(f"[config.{n}] min_disp_limit = {c['min_disp_limit']} is not allowed (allowed: 0..max_width-1 = {c['max_width'] - 1})")
    if 16 * (c["min_disp_limit"] + c["max_disp"]) > 0x7FFF:
        fail(f"[config.{n}] min_disp_limit + max_disp = {c['min_disp_limit'] + c['max_disp']} does not fit the "
             f"signed disparity word (allowed: at most 2047)")
    d["ranges"] = r
    dflt = dict(c.get("defaults", {}))
    for k, v in DEFAULT_OPTIONAL.items():
        dflt.setdefault(k, v)
    for k in dflt:
        if k not in DEFAULT_KEYS:
            fail(f"[config.{n}.defaults] unknown runtime key '{k}' (known: {', '.join(DEFAULT_KEYS)})")
    for k in DEFAULT_KEYS:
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
    mem = dict(MEMORY_DEFAULTS)
    mem.update(c.get("memory", {}))
    for k, v in mem.items():
        if k not in MEMORY_BUFFERS:
            fail(f"[config.{n}.memory] unknown buffer '{k}' (known: {', '.join(MEMORY_BUFFERS)})")
        if v not in MEMORY_STYLES:
            fail(f"[config.{n}.memory] {k} = {v!r} is not allowed (allowed: {', '.join(MEMORY_STYLES)})")
        d["mem_" + k] = v
    d["memory"] = {k: mem[k] for k in MEMORY_BUFFERS}
    # engine support: "" when the engine implements this configuration, else what it lacks
    d["support"] = {}
    for eng, limits in ENGINE_LIMITS.items():
        gaps = [f"{k} = {fmt_value(c[k])} (the {eng.upper() if eng != 'model' else 'model'} implements {k} = "
                f"{fmt_value(v)} only)" for k, v in limits if c[k] != v]
        d["support"][eng] = "; ".join(gaps)
    return d


def parse_devices(raw):
    """The [device.NAME] tables, validated: {name: {...}} in file order."""
    out = {}
    for name, t in raw.get("device", {}).items():
        where = f"[device.{name}]"
        for k in t:
            if k not in DEVICE_KEYS:
                fail(f"{where} unknown key '{k}' (known: {', '.join(sorted(DEVICE_KEYS))})")
        for k in ("part", "family", "clock_ns", "resources"):
            if k not in t:
                fail(f"{where} misses '{k}'")
        if t["family"] not in DEVICE_FAMILIES:
            fail(f"{where} family = {t['family']!r} is not allowed (allowed: {', '.join(DEVICE_FAMILIES)})")
        if not isinstance(t["clock_ns"], (int, float)) or isinstance(t["clock_ns"], bool) or not 0 < t["clock_ns"] <= 1000:
            fail(f"{where} clock_ns = {t['clock_ns']!r} is not allowed (allowed: a period in ns, 0..1000)")
        res = t["resources"]
        want = DEVICE_FAMILIES[t["family"]]
        if sorted(res) != sorted(want):
            fail(f"{where} resources has {', '.join(sorted(res))}; family {t['family']} needs {', '.join(want)}")
        for k, v in res.items():
            if isinstance(v, bool) or not isinstance(v, int) or v < 0:
                fail(f"{where} resources.{k} = {v!r} is not a count")
        mem = {b: "auto" for b in MEMORY_BUFFERS}
        for k, v in t.get("memory", {}).items():
            if k not in MEMORY_BUFFERS:
                fail(f"{where} memory: unknown buffer '{k}' (known: {', '.join(MEMORY_BUFFERS)})")
            if v not in MEMORY_STYLES:
                fail(f"{where} memory.{k} = {v!r} is not allowed (allowed: {', '.join(MEMORY_STYLES)})")
            if v == "ultra" and not res.get("URAM"):
                fail(f"{where} memory.{k} = \"ultra\" but the device has no UltraRAM")
            mem[k] = v
        out[name] = {"name": name, "description": t.get("description", ""), "board": t.get("board", name),
                     "part": t["part"], "family": t["family"], "clock_ns": float(t["clock_ns"]),
                     "memory": mem, "resources": {k: res[k] for k in want}, "source": t.get("source", "")}
    return out


def fmt_value(v):
    return f'"{v}"' if isinstance(v, str) else str(v)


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


def cpp_str(v):
    return '"' + str(v).replace("\\", "\\\\").replace('"', '\\"') + '"'


def key_rows(lang):
    col = {"cpp": 1, "sv": 2, "tcl": 3, "host": 4}[lang]
    return [(r[0], r[col], r[5]) for r in KEYS if r[col]]


def value_of(d, key):
    return d.get(key, "") if key == "description" else d[key]


# ---- rtl/csgm_pkg.sv: the constants shared by the RTL modules, read here for C++ -------------
PKG_LINE = __import__("re").compile(
    r"^\s*localparam\s+(?:int|[A-Za-z_]\w*|logic\s*\[[^\]]*\])\s+([A-Za-z_]\w*)\s*=\s*"
    r"(?:(\d+)|\d*'h([0-9A-Fa-f_]+))\s*;\s*(?://\s*(.*))?$")
PKG_NEEDED = ["FlagsW", "FlagSof", "FlagSol", "FlagEol", "FlagEof", "ErrW", "DispWordW", "DispWordFracBits",
              "DispWordInvalid"]


def read_pkg(path):
    """Every `localparam <type> Name = <decimal or N'hHEX>;  // comment` of package csgm_pkg, in order."""
    try:
        text = open(path).read()
    except OSError as e:
        sys.exit(f"gen_params.py: cannot read {path}: {e}")
    vals = {}
    for line in text.splitlines():
        m = PKG_LINE.match(line)
        if m:
            vals[m.group(1)] = (int(m.group(2)) if m.group(2) is not None else int(m.group(3).replace("_", ""), 16),
                                (m.group(4) or "").strip())
    m = __import__("re").search(r"typedef\s+logic\s*\[(\d+):0\]\s+disp_word_t\s*;", text)
    if m and "DispWordW" in vals and int(m.group(1)) + 1 != vals["DispWordW"][0]:
        sys.exit(f"gen_params.py: {path}: disp_word_t is {int(m.group(1)) + 1} bits but DispWordW = {vals['DispWordW'][0]}")
    for k in PKG_NEEDED:
        if k not in vals:
            sys.exit(f"gen_params.py: {path} has no `localparam ... {k} = N;` (needed by the generated csgm_pkg.hpp)")
    return vals


def gen_pkg_hpp(vals, src):
    L = [f"// generated from {src} by scripts/params/gen_params.py; do not edit", "#pragma once", "",
         "// The constants shared by the RTL modules (package csgm_pkg): stream flag bits, status bits of",
         "// csgm_top, the disparity word.  Bit positions as in SystemVerilog; the k* masks are 1 << bit.",
         "namespace csgm {", "namespace rtl_pkg {", ""]
    for k, (v, comment) in vals.items():
        L.append(f"constexpr int {k} = {v};" + (f"  // {comment}" if comment else ""))
    L.append("")
    for prefix, enum in (("Flag", "StreamFlag"), ("Err", "TopError")):
        bits = [(k, v) for k, (v, _) in vals.items() if k.startswith(prefix) and k != prefix + "W" and k != prefix + "sW"]
        L.append(f"/// {prefix}* bits of csgm_pkg as masks")
        L.append(f"enum {enum} : int {{ " + ", ".join(f"k{k} = 1 << {v}" for k, v in bits) + " };")
        L.append(f"/// every {prefix}* mask")
        L.append(f"constexpr int k{prefix}All = " + (" | ".join(f"k{k}" for k, _ in bits) or "0") + ";")
    L += ["", "}  // namespace rtl_pkg", "}  // namespace csgm", ""]
    return "\n".join(L)


def gen_cpp(cfgs, synth, pkg, devices):
    # C++14 (the HLS kernels include this header; docs/hls.md "C++ standard"): no nested namespace
    # definition, no inline variables; the census offsets are also given as constexpr functions,
    # which a C++14 kernel can index with a loop counter without odr-using the static arrays
    L = [f"// {HEADER}", "#pragma once", "", "namespace csgm {", "namespace params {", ""]
    done = set()
    for key, (enum, vals) in ENUMS.items():
        if enum in done:
            continue
        done.add(enum)
        L.append(f"enum class {enum} : int {{ " + ", ".join(f"{e} = {i}" for e, i in vals.values()) + " };")
    L.append("")
    for d in cfgs.values():
        s = camel(d["name"])
        dx = ", ".join(str(v) for v in d["census_dx"])
        dy = ", ".join(str(v) for v in d["census_dy"])
        df = d["defaults"]
        r = d["ranges"]
        L += [f"// {d.get('description', '')}", f"struct {s} {{"]
        for key, name, kind in key_rows("cpp"):
            v = value_of(d, key)
            if kind == "str":
                L.append(f"  static constexpr const char* {name} = {cpp_str(v)};")
            elif kind == "bool":
                L.append(f"  static constexpr bool {name} = {cpp_bool(v)};")
            elif kind == "enum":
                enum, vals = ENUMS[key]
                L.append(f"  static constexpr {enum} {name} = {enum}::{vals[v][0]};")
            else:
                L.append(f"  static constexpr int {name} = {v};")
            if key == "census_bits":
                L += [f"  static constexpr int CensusDx[CensusBits] = {{{dx}}};",
                      f"  static constexpr int CensusDy[CensusBits] = {{{dy}}};",
                      f"  static constexpr int census_dx(int k) {{ constexpr int v[CensusBits] = {{{dx}}}; return v[k]; }}",
                      f"  static constexpr int census_dy(int k) {{ constexpr int v[CensusBits] = {{{dy}}}; return v[k]; }}"]
        L.append("  struct Range { int lo, hi; };")
        for k, (lo, hi) in r.items():
            L.append(f"  static constexpr Range Range_{k} = {{{lo}, {hi}}};")
        L.append("  struct Defaults {")
        for k in DEFAULT_KEYS:
            v = df[k]
            if k in BOOL_KEYS:
                L.append(f"    static constexpr bool {k} = {cpp_bool(v)};")
            else:
                L.append(f"    static constexpr int {k} = {v};")
        L.append("  };")
        L.append("  // engine support (ENGINE_LIMITS of gen_params.py): \"\" = implemented, else what is missing")
        for eng, gap in d["support"].items():
            L.append(f"  static constexpr bool {camel(eng)}Supported = {cpp_bool(not gap)};")
            L.append(f"  static constexpr const char* {camel(eng)}Unsupported = {cpp_str(gap)};")
        L += ["};", ""]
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
            f"static_assert(({s}::MaxDisp << {s}::DispFracBits) < {s}::DispInvalid, \"disparity word leaves the invalid marker free\");",
            "",
        ]
    names = " ".join(f"X({camel(n)})" for n in cfgs)
    L += ["// X-macro over every configuration, in file order", f"#define CSGM_FOR_EACH_CONFIG(X) {names}", ""]
    for eng in ENGINE_LIMITS:
        sup = " ".join(f"X({camel(n)})" for n, d in cfgs.items() if not d["support"][eng])
        L.append(f"// the configurations engine '{eng}' implements")
        L.append(f"#define CSGM_FOR_EACH_{eng.upper()}_CONFIG(X) {sup}")
    L += ["// X(engine, Engine): every engine of the support table",
          "#define CSGM_FOR_EACH_ENGINE(X) " + " ".join(f"X({e}, {camel(e)})" for e in ENGINE_LIMITS)]
    lim = " ".join(f"X({cpp_str(e)}, {cpp_str(k)}, {cpp_str(v)})" for e, ls in ENGINE_LIMITS.items() for k, v in ls)
    L += ["// X(engine, structural key, the one value the engine implements), every limit of every engine",
          f"#define CSGM_FOR_EACH_ENGINE_LIMIT(X) {lim}", ""]
    I = lambda kinds: " ".join(f"X({k})" for k, kind, _ in RUNTIME_KEYS if kind in kinds)
    rk = " ".join(f"{'I' if kind == 'int' else 'B'}({k})" for k, kind, _ in RUNTIME_KEYS)
    dk = " ".join(f"{'I' if kind == 'int' else 'B'}({k})" for k, kind, dflt in RUNTIME_KEYS if dflt)
    L += ["// The runtime keys (docs/parameters.md), in report order: I(key) an integer with a range",
          "// (<Config>::Range_<key>), B(key) a switch.  csgm::Runtime has one field per key.",
          f"#define CSGM_FOR_EACH_RUNTIME_KEY(I, B) {rk}",
          "// the runtime keys with a configuration default (<Config>::Defaults; width and height come from the images)",
          f"#define CSGM_FOR_EACH_RUNTIME_DEFAULT(I, B) {dk}", ""]
    hk = lambda kinds: " ".join(f"X({host}, {cpp})" for key, cpp, sv, tcl, host, kind in KEYS
                                if host and cpp and kind in kinds)
    L += ["// the host view of a configuration (csgm::ConfigInfo): X(field, <Config> member)",
          f"#define CSGM_CONFIG_INFO_INTS(X) {hk(('int',))}",
          f"#define CSGM_CONFIG_INFO_BOOLS(X) {hk(('bool',))}",
          f"#define CSGM_CONFIG_INFO_STRS(X) {hk(('str',))}",
          "// the structural keys of csgm_params.toml, in table order",
          "#define CSGM_FOR_EACH_STRUCT_KEY(X) " + " ".join(f"X({k})" for k in list(STRUCT_KEYS) + list(OPTIONAL_KEYS)), ""]
    L += ["// the output disparity word (docs/fixed_point.md s11), the same in every configuration (rtl/csgm_pkg.sv)",
          f"constexpr int DispWordBits = {pkg['DispWordW'][0]};",
          f"constexpr int DispWordFracBits = {pkg['DispWordFracBits'][0]};",
          f"constexpr int DispInvalidWord = 0x{pkg['DispWordInvalid'][0]:X};", ""]
    L += [f"constexpr const char* SynthPartXcup = \"{synth.get('part_xcup', '')}\";",
          f"constexpr const char* SynthPartXc7 = \"{synth.get('part_xc7', '')}\";",
          f"constexpr double SynthClockNs = {float(synth.get('clock_ns', 5.0))};", ""]
    # memory styles as preprocessor values, for the HLS pragmas (hls/top/csgm_top.hpp: a pragma's
    # text cannot hold a macro, so the kind is chosen with #if between whole pragma texts)
    L += ["}  // namespace params", "}  // namespace csgm", ""]
    L += ["// memory style ids of every configuration, CSGM_MEM_<Config>_<BUFFER> (MemStyle: 0 auto, 1 block,",
          "// 2 distributed, 3 ultra), for #if in hls/top/csgm_top.hpp"]
    for d in cfgs.values():
        for b in MEMORY_BUFFERS:
            L.append(f"#define CSGM_MEM_{camel(d['name'])}_{b.upper()} {MEMORY_STYLES[d['mem_' + b]][1]}")
    L.append("")
    # device presets (csgm synth --device): X(name, description, part, family, clock_ns,
    # census_lines, path_lines, stripe, reorder, post_lines, resources as JSON text)
    L += ["// the device presets of csgm synth --device ([device.NAME]): X(name, description, part, family,",
          "// clock_ns, " + ", ".join(MEMORY_BUFFERS) + " (styles for \"auto\" buffers), resources as JSON)"]
    dev = " ".join("X(" + ", ".join([cpp_str(v["name"]), cpp_str(v["description"]), cpp_str(v["part"]), cpp_str(v["family"]),
                                     repr(v["clock_ns"])] + [cpp_str(v["memory"][b]) for b in MEMORY_BUFFERS] +
                                    [cpp_str(json.dumps(v["resources"]))]) + ")" for v in devices.values())
    L += [f"#define CSGM_FOR_EACH_DEVICE(X) {dev}", ""]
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
    df = d["defaults"]
    L = [f"// {HEADER}", f"// configuration: {n}: {d.get('description', '')}", "package csgm_params_pkg;"]
    for key, name, kind in key_rows("sv"):
        v = d[key]
        if kind == "enum":
            v = ENUMS[key][1][v][1]
        if kind == "word":
            L.append(f"  localparam logic [DispW-1:0] {name} = {d['disp_bits']}'h{v:x};")
        else:
            L.append(f"  localparam int {name} = {int(v)};")
    L.append("  // census offsets, entry i at [4*i +: 4], stored as dx + CensusRx and dy + CensusRy")
    L.append(f"  localparam logic [4*CensusBits-1:0] CensusDxPacked = {sv_packed(d['census_dx'], 4, d['census_rx'])};")
    L.append(f"  localparam logic [4*CensusBits-1:0] CensusDyPacked = {sv_packed(d['census_dy'], 4, d['census_ry'])};")
    L.append("  // the index word in StoredWordW bits (reorder, fill, median; docs/rtl.md): the marker as all ones")
    L.append("  function automatic logic [StoredWordW-1:0] stored_word(input logic [DispW-1:0] w);")
    L.append("    stored_word = (w == DispInvalid) ? {StoredWordW{1'b1}} : w[StoredWordW-1:0];")
    L.append("  endfunction")
    L.append("  function automatic logic [DispW-1:0] unstored_word(input logic [StoredWordW-1:0] s);")
    L.append("    unstored_word = '0;")
    L.append("    unstored_word[StoredWordW-1:0] = s;")
    L.append("    if (s == {StoredWordW{1'b1}}) unstored_word = DispInvalid;")
    L.append("  endfunction")
    L.append("  // runtime defaults and ranges")
    for k, (lo, hi) in d["ranges"].items():
        L.append(f"  localparam int Min_{k} = {lo};")
        L.append(f"  localparam int Max_{k} = {hi};")
    for k in DEFAULT_KEYS:
        L.append(f"  localparam int Default_{k} = {int(df[k])};")
    L.append("  // engine support: 1 when the RTL implements this configuration")
    L.append(f"  localparam int RtlSupported = {int(not d['support']['rtl'])};")
    L += ["endpackage", ""]
    return "\n".join(L)


def gen_tcl(d, synth):
    L = [f"# {HEADER}", f"# configuration: {d['name']}: {d.get('description', '')}"]
    for key, name, kind in key_rows("tcl"):
        v = d[key]
        L.append(f"set {name} {int(v) if kind in ('bool', 'word') else v}")
    L.append(f"set RtlSupported {int(not d['support']['rtl'])}")
    L.append(f"set PartXcup {synth.get('part_xcup', '')}")
    L.append(f"set PartXc7 {synth.get('part_xc7', '')}")
    L.append(f"set ClockNs {float(synth.get('clock_ns', 5.0))}")
    L.append("")
    return "\n".join(L)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--toml", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--rtl-pkg", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "rtl",
                                                      "csgm_pkg.sv"),
                    help="the RTL's shared package (default: rtl/csgm_pkg.sv of this checkout)")
    a = ap.parse_args()
    try:
        with open(a.toml, "rb") as f:
            raw = tomllib.load(f)
    except (OSError, tomllib.TOMLDecodeError) as e:
        fail(f"cannot read {a.toml}: {e}")
    if raw.get("schema") != 1:
        fail("schema must be 1")
    synth = raw.get("synth", {})
    for k, v in raw.get("memory", {}).items():
        if k not in MEMORY_BUFFERS:
            fail(f"[memory] unknown buffer '{k}' (known: {', '.join(MEMORY_BUFFERS)})")
        if v not in MEMORY_STYLES:
            fail(f"[memory] {k} = {v!r} is not allowed (allowed: {', '.join(MEMORY_STYLES)})")
    MEMORY_DEFAULTS.update({b: raw.get("memory", {}).get(b, "auto") for b in MEMORY_BUFFERS})
    devices = parse_devices(raw)
    pkg = read_pkg(a.rtl_pkg)
    pkgv = {k: v for k, (v, _) in pkg.items()}
    cfgs = {n: derive(c, pkgv) for n, c in resolve(raw).items()}
    write(os.path.join(a.out, "csgm_params.hpp"), gen_cpp(cfgs, synth, pkg, devices))
    write(os.path.join(a.out, "csgm_pkg.hpp"), gen_pkg_hpp(pkg, "rtl/csgm_pkg.sv"))
    for n, d in cfgs.items():
        write(os.path.join(a.out, n, "csgm_params_pkg.sv"), gen_sv(d))
        write(os.path.join(a.out, n, "csgm_params.tcl"), gen_tcl(d, synth))
    cm = [f"# {HEADER}", "set(CSGM_CONFIG_NAMES " + " ".join(cfgs) + ")"]
    for n in cfgs:
        cm.append(f"set(CSGM_CONFIG_CAMEL_{n} {camel(n)})")
    for eng in ENGINE_LIMITS:
        cm.append(f"# the configurations engine '{eng}' implements")
        cm.append(f"set(CSGM_{eng.upper()}_SUPPORTED_CONFIGS " + " ".join(n for n, d in cfgs.items() if not d["support"][eng]) + ")")
    write(os.path.join(a.out, "csgm_configs.cmake"), "\n".join(cm) + "\n")
    engines = {e: {"limits": [{"key": k, "implements": v} for k, v in ls],
                   "configs": [n for n, d in cfgs.items() if not d["support"][e]]} for e, ls in ENGINE_LIMITS.items()}
    write(os.path.join(a.out, "csgm_configs.json"),
          json.dumps({"generated": HEADER, "synth": synth, "structural_keys": list(STRUCT_KEYS) + list(OPTIONAL_KEYS),
                      "runtime_keys": [k for k, _, _ in RUNTIME_KEYS], "engines": engines,
                      "memory_buffers": MEMORY_BUFFERS, "memory_styles": {k: v[1] for k, v in MEMORY_STYLES.items()},
                      "devices": devices, "configs": cfgs}, indent=1) + "\n")


if __name__ == "__main__":
    main()
