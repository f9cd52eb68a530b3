#!/usr/bin/env python3
"""CTest FuseSoC.CoreFiles: the rtl file set of census_sgm.core is rtl/csgm_top.f followed by
rtl/csgm_axi_top.f, in their order, and every file a target names exists; the per-configuration
targets (lint_, sim_, synth_) exist for the configurations the core lists and each names its
configuration's generator.  Needs no FuseSoC (a line reader for the core's simple YAML).
Usage: check_core_files.py SOURCE_DIR"""
import os
import re
import sys


def flist(path):
    out = []
    for line in open(path, encoding="utf-8"):
        line = line.split("//")[0].strip()
        if line:
            out.append("rtl/" + line)
    return out


def main():
    src = sys.argv[1]
    core = open(os.path.join(src, "census_sgm.core"), encoding="utf-8").read().splitlines()
    fails = []
    # file sets: "  NAME:" under filesets, then "      - path"
    filesets, cur, section = {}, None, None
    for line in core:
        if re.match(r"^\S", line):
            section = line.split(":")[0]
            cur = None
            continue
        if section == "filesets":
            m = re.match(r"^  (\w+):\s*$", line)
            if m:
                cur = m.group(1)
                filesets[cur] = []
                continue
            m = re.match(r"^      - (\S+)\s*$", line)
            if m and cur:
                filesets[cur].append(m.group(1))
    want = flist(os.path.join(src, "rtl", "csgm_top.f")) + flist(os.path.join(src, "rtl", "csgm_axi_top.f"))
    if filesets.get("rtl") != want:
        fails.append(f"fileset rtl is {filesets.get('rtl')}, rtl/csgm_top.f + rtl/csgm_axi_top.f give {want}")
    for name, files in filesets.items():
        for f in files:
            if not os.path.isfile(os.path.join(src, f)):
                fails.append(f"fileset {name}: {f} does not exist")
    text = "\n".join(core)
    configs = re.findall(r"^  params_(\w+):", text, re.M)
    if "small" not in configs:
        fails.append(f"no params_small generator call (configurations: {configs})")
    for cfg in configs:
        for kind in ("lint", "sim", "synth"):
            m = re.search(rf"^  {kind}_{cfg}:\n((?:    .*\n?)+)", text, re.M)
            if not m:
                fails.append(f"target {kind}_{cfg} missing")
            elif f"generate: [params_{cfg}]" not in m.group(1):
                fails.append(f"target {kind}_{cfg} does not generate params_{cfg}")
        if not re.search(rf"^\[config\.{cfg}\]", open(os.path.join(src, "scripts", "params", "csgm_params.toml")).read(), re.M):
            fails.append(f"configuration {cfg} is not in scripts/params/csgm_params.toml")
    for f in fails:
        print("FAIL:", f)
    if fails:
        sys.exit(1)
    print(f"check_core_files: rtl file set = {len(want)} files of the .f lists; targets for {' '.join(configs)}")


if __name__ == "__main__":
    main()
