#!/usr/bin/python3
"""The pragma text reaches the HLS tool as written (docs/hls.md, "Style check").

CSGM_PRAGMA(x) must stringise x without macro expansion: the vendor's ap_common.h defines INLINE (as
`inline`, or `inline __attribute__((always_inline))` under __SYNTHESIS__), and an expanding
CSGM_PRAGMA turned every `HLS INLINE off` into `HLS inline __attribute__((always_inline)) off`.

  1. self-test: a translation unit defining a macro that a pragma names, built against the vendor
     headers (which define INLINE: the probe fails to build if they do not), must preprocess to the
     pragma text unchanged (`#pragma HLS INLINE off`, `#pragma HLS PIPELINE II = CSGM_PT_MACRO`),
     also with INLINE redefined as the synthesis form `inline __attribute__((always_inline))`
     (the open-source headers refuse __SYNTHESIS__ itself);
  2. every `#pragma HLS` line of the preprocessed FILEs starts with an upper-case directive, holds
     no `__attribute__` and no lower-case `inline`, and `INLINE off` occurs.

Usage: pragma_text.py --cxx CXX [-I DIR ...] [-D DEF ...] FILE ...
Exit 0 when clean, 1 on a finding (one line each), 2 on a usage or compiler error.
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile

DIRECTIVES = {"INLINE", "PIPELINE", "UNROLL", "DATAFLOW", "INTERFACE", "ARRAY_PARTITION", "ARRAY_RESHAPE",
              "BIND_STORAGE", "BIND_OP", "STREAM", "DEPENDENCE", "LOOP_TRIPCOUNT", "AGGREGATE", "DISAGGREGATE",
              "LOOP_FLATTEN", "LOOP_MERGE", "LATENCY", "ALLOCATION", "RESOURCE", "STABLE", "EXPRESSION_BALANCE"}


def preprocess(cxx, flags, path):
    r = subprocess.run([cxx, "-E", "-P", "-std=c++14"] + flags + [path], capture_output=True, text=True)
    if r.returncode != 0:
        print(f"pragma_text: {cxx} -E {path} failed:\n{r.stderr}", file=sys.stderr)
        return None
    return r.stdout


def hls_pragmas(text):
    return [re.sub(r"\s+", " ", m.group(1)).strip() for m in re.finditer(r"#\s*pragma\s+HLS\s+([^\n]*)", text)]


def self_test(cxx, flags):
    bad = []
    head = ('#include "csgm/hw_types.hpp"\n'
            "#ifndef INLINE\n#error the vendor headers were expected to define INLINE\n#endif\n")
    body = ("#define CSGM_PT_MACRO expanded_text\n"
            "inline void pt_probe() {\n"
            "  CSGM_PRAGMA(HLS INLINE off)\n"
            "  CSGM_PRAGMA(HLS PIPELINE II = CSGM_PT_MACRO)\n"
            "}\n")
    synth = "#undef INLINE\n#define INLINE inline __attribute__((always_inline))\n"
    with tempfile.TemporaryDirectory() as td:
        for extra in ([], ["synthesis INLINE"]):
            path = os.path.join(td, "pragma_probe.cpp")
            with open(path, "w", encoding="utf-8") as f:
                f.write(head + (synth if extra else "") + body)
            out = preprocess(cxx, flags + ["-DCSGM_VENDOR_HLS"], path)
            if out is None:
                return None
            got = hls_pragmas(out)
            tag = " with the synthesis INLINE" if extra else ""
            for want in ("INLINE off", "PIPELINE II = CSGM_PT_MACRO"):
                if want not in got:
                    bad.append(f"self-test{tag}: '#pragma HLS {want}' not in the preprocessed probe (got: {got})")
            if "expanded_text" in out or "__attribute__" in " ".join(got):
                bad.append(f"self-test{tag}: CSGM_PRAGMA expanded a macro of its argument: {got}")
    return bad


def check_file(cxx, flags, path):
    out = preprocess(cxx, flags + ["-DCSGM_VENDOR_HLS"], path)
    if out is None:
        return None
    bad = []
    prags = hls_pragmas(out)
    if not prags:
        bad.append(f"{path}: no #pragma HLS after preprocessing (is CSGM_VENDOR_HLS honoured?)")
    for p in prags:
        word = p.split(" ")[0]
        if word not in DIRECTIVES:
            bad.append(f"{path}: '#pragma HLS {p}': '{word}' is not an HLS directive as written in the source")
        if "__attribute__" in p or re.search(r"\binline\b", p):
            bad.append(f"{path}: '#pragma HLS {p}': a macro was expanded inside the pragma")
    if "INLINE off" not in prags:
        bad.append(f"{path}: no '#pragma HLS INLINE off' after preprocessing")
    print(f"pragma_text: {path}: {len(prags)} HLS pragmas", file=sys.stderr)
    return bad


def main(argv):
    ap = argparse.ArgumentParser(description="pragma text check (see the module docstring)")
    ap.add_argument("--cxx", required=True)
    ap.add_argument("-I", dest="inc", action="append", default=[])
    ap.add_argument("-D", dest="defs", action="append", default=[])
    ap.add_argument("files", nargs="+")
    a = ap.parse_args(argv)
    flags = [f"-I{d}" for d in a.inc] + [f"-D{d}" for d in a.defs]
    found = self_test(a.cxx, flags)
    if found is None:
        return 2
    for f in a.files:
        r = check_file(a.cxx, flags, f)
        if r is None:
            return 2
        found += r
    for line in found:
        print(line)
    print(f"pragma_text: {len(found)} findings", file=sys.stderr)
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
