#!/usr/bin/env python3
"""Check the "Limits" sections of the docs against the generated engine support table.

gen_params.py writes, into csgm_configs.json, which structural keys each engine needs at one value
(ENGINE_LIMITS) and which configurations it therefore implements.  This check holds the docs to it:
  1. the "## Limits" section of docs/rtl.md (engine rtl) and docs/hls.md (engine hls) names every
     limit of its engine as `key ...` (in backticks), and no other structural key;
  2. a configuration named in backticks in a Limits section as one the engine runs is one it
     implements;
  3. no sentence of docs/*.md, README.md or hls/synth/synth_writer.cpp says an engine implements
     only 8 paths (or only one value of another structural key) unless the table says so.
One line per problem, exit status 1 when there is one.  --self-test runs the checks on bad samples
and fails unless each is caught.

Usage: check_limits.py --json BUILD/generated/csgm_configs.json --root SOURCE_DIR [--self-test]
"""
import argparse
import json
import os
import re
import sys

DOCS = {"rtl": "docs/rtl.md", "hls": "docs/hls.md"}
ENGINE_WORDS = {"rtl": r"\bRTL\b", "hls": r"\bHLS\b", "model": r"\bmodel\b"}
SCAN = ["README.md", "hls/synth/synth_writer.cpp"]


def limits_section(text):
    """The text of the "## Limits..." section (to the next "## "), or None."""
    m = re.search(r"^## Limits\b.*$", text, re.M)
    if not m:
        return None
    rest = text[m.end():]
    n = re.search(r"^## ", rest, re.M)
    return rest[: n.start()] if n else rest


def sentences(text):
    # paragraphs joined, then split at ". " / ".\n" / ";" so a claim stays in one piece
    flat = re.sub(r"\s*\n\s*", " ", text)
    return [s.strip() for s in re.split(r"(?<=[.;:])\s+", flat) if s.strip()]


def stale_claims(text, eng, limited_keys):
    """Sentences saying engine `eng` implements only 8 paths when `paths` is not one of its limits."""
    out = []
    if "paths" in limited_keys:
        return out
    for s in sentences(text):
        if not re.search(ENGINE_WORDS[eng], s):
            continue
        if re.search(r"\b4 or 8\b|\b4 paths\b|\bpaths = 4\b", s):
            continue
        if re.search(r"\b(8 paths only|only 8 paths|implements (the [^,]*, )?8 paths|8-path only)\b", s, re.I):
            out.append(s)
    return out


def check(js, texts):
    """texts: {relative path: text}.  Returns the problems, one line each."""
    problems = []
    struct = js["structural_keys"]
    all_cfgs = set(js["configs"])
    for eng, doc in DOCS.items():
        if doc not in texts:
            problems.append(f"{doc}: missing")
            continue
        sec = limits_section(texts[doc])
        if sec is None:
            problems.append(f"{doc}: no \"## Limits\" section (engine {eng})")
            continue
        limited = {l["key"] for l in js["engines"][eng]["limits"]}
        named = {k for k in struct if re.search(r"`" + re.escape(k) + r"\b[^`]*`", sec)}
        for k in sorted(limited - named):
            impl = [l["implements"] for l in js["engines"][eng]["limits"] if l["key"] == k][0]
            problems.append(f"{doc}: Limits does not name `{k}` (engine {eng} implements {k} = {impl} only)")
        for k in sorted(named - limited):
            problems.append(f"{doc}: Limits names `{k}`, but engine {eng} implements every value of it "
                            f"(scripts/params/gen_params.py ENGINE_LIMITS)")
        supported = set(js["engines"][eng]["configs"])
        for c in sorted({c for c in re.findall(r"`([a-z0-9_]+)`", sec) if c in all_cfgs} - supported):
            problems.append(f"{doc}: Limits names configuration `{c}`, which engine {eng} does not implement")
    for path, text in texts.items():
        for eng in ("rtl", "hls"):
            limited = {l["key"] for l in js["engines"][eng]["limits"]}
            for s in stale_claims(text, eng, limited):
                problems.append(f"{path}: stale claim about the {eng.upper()} (it implements 4 and 8 paths): \"{s[:140]}\"")
    return problems


def load_texts(root):
    texts = {}
    docs_dir = os.path.join(root, "docs")
    for name in sorted(os.listdir(docs_dir)):
        if name.endswith(".md"):
            texts["docs/" + name] = open(os.path.join(docs_dir, name), encoding="utf-8").read()
    for rel in SCAN:
        p = os.path.join(root, rel)
        if os.path.exists(p):
            texts[rel] = open(p, encoding="utf-8").read()
    return texts


def self_test(js, texts):
    """Every bad sample must be caught; the real docs are the good sample."""
    bad = {
        "missing rtl limit": ("docs/rtl.md", lambda t: re.sub(r"`stripe_overlap > 0`", "overlap", t)),
        "extra rtl limit": ("docs/rtl.md", lambda t: t.replace("## Limits (not implemented in RTL)\n",
                                                               "## Limits (not implemented in RTL)\n\n- `paths = 4` is refused.\n", 1)),
        "unsupported config named": ("docs/rtl.md", lambda t: t.replace("## Limits (not implemented in RTL)\n",
                                                                        "## Limits (not implemented in RTL)\n\n- runs `t_ovl`.\n", 1)),
        "no limits section": ("docs/hls.md", lambda t: t.replace("## Limits", "## Other", 1)),
        "stale 8-path sentence": ("docs/results.md", lambda t: t + "\nThe RTL implements the census cost, 8 paths and no overlap.\n"),
        "stale 8-path sentence in code": ("hls/synth/synth_writer.cpp", lambda t: t + "\n// the RTL implements 8 paths only.\n"),
    }
    failed = 0
    base = check(js, texts)
    if base:
        print("self-test: the real docs do not pass:\n  " + "\n  ".join(base))
        return 1
    for name, (path, f) in bad.items():
        t = dict(texts)
        t[path] = f(t.get(path, ""))
        if t[path] == texts.get(path, ""):
            print(f"self-test: sample '{name}' did not change {path}")
            failed += 1
            continue
        if not check(js, t):
            print(f"self-test: sample '{name}' was not caught")
            failed += 1
        else:
            print(f"self-test: sample '{name}' caught")
    return 1 if failed else 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", required=True)
    ap.add_argument("--root", required=True)
    ap.add_argument("--self-test", action="store_true")
    a = ap.parse_args()
    try:
        js = json.load(open(a.json))
    except (OSError, ValueError) as e:
        sys.exit(f"check_limits.py: cannot read {a.json}: {e}")
    texts = load_texts(a.root)
    if a.self_test:
        sys.exit(self_test(js, texts))
    problems = check(js, texts)
    for p in problems:
        print(p)
    if problems:
        sys.exit(1)
    counts = ", ".join(f"{e}: {len(v['configs'])} configurations" for e, v in js["engines"].items())
    print(f"docs Limits agree with the support table ({counts})")


if __name__ == "__main__":
    main()
