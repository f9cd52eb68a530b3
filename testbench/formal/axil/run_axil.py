#!/usr/bin/env python3
"""Bounded proof of the AXI4-Lite slave side of csgm_axi_top (docs/formal.md, job `axil`).

The register block and the glue of csgm_axi_top with csgm_top replaced by a stand-in whose outputs
are free (fv_csgm_top_free.sv); the properties are in fv_axil.sv.  Uses the model building and the
engines of ../run_formal.py (Yosys, then ABC bmc3 or yosys-smtbmc): all properties in one BMC
(bisected on a failure), then each cover, then with --selftest every mutation of mutations.txt
here must make the properties it names fail.

Exit codes as run_formal.py: 0 passed, 1 a property failed / a cover unreachable / a mutation
survived, 2 bad arguments or no generated package, 77 yosys / the engine missing (CTest SKIPPED).
"""
import argparse
import os
import re
import subprocess
import shutil
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
import run_formal as rf  # noqa: E402


def axi_rtl_list():
    with open(os.path.join(rf.RTL, "csgm_axi_top.f")) as f:
        return [ln.strip() for ln in f if ln.strip() and not ln.startswith("//")]


rf.JOBS["axil"] = dict(top="fv_axil", rtl=["csgm_pkg.sv"] + axi_rtl_list(),
                       extra=[os.path.join(HERE, "fv_csgm_top_free.sv"),
                              os.path.join(HERE, "fv_axil.sv")],
                       chparam="", cut=[])


class AxilRunner(rf.Runner):
    """run_formal's Runner plus the engine `pdr`: ABC's property-directed reachability on the same
    AIGER model, an unbounded proof (an inductive invariant) instead of a bounded one."""

    def bmc(self, work, prove=False):
        if not self.args.pdr:
            return super().bmc(work, prove)
        cmd = [self.abc, "-c", f"read_aiger {work}/model.aig; fold; pdr -T {self.args.timeout}"]
        try:
            r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                               timeout=self.args.timeout + 30)
        except subprocess.TimeoutExpired:
            raise RuntimeError(f"timeout after {self.args.timeout} s")
        with open(os.path.join(work, "engine.log"), "w") as f:
            f.write(r.stdout)
        if "Property proved" in r.stdout:
            return True, ""
        m = re.search(r"asserted in frame (\d+)", r.stdout)
        if m:
            return False, f"fails in cycle {m.group(1)}"
        raise RuntimeError("pdr gave no answer: " + r.stdout.strip()[-200:])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--gen-dir", default=os.path.join(rf.ROOT, "build", "generated"),
                    help="generated parameter packages (<build>/generated)")
    ap.add_argument("--config", default="small", help="configuration package (default small)")
    ap.add_argument("--out", default=os.path.join(rf.ROOT, "build", "formal", "axil"))
    ap.add_argument("--engine", choices=["pdr", "abc", "smtbmc"], default="pdr",
                    help="pdr (default): ABC pdr, unbounded; abc: ABC bmc3 to --depth; "
                         "smtbmc: yosys-smtbmc + z3 to --depth")
    ap.add_argument("--depth", type=int, default=16, help="BMC depth of abc / smtbmc (default 16)")
    ap.add_argument("--timeout", type=int, default=600, help="seconds per check")
    ap.add_argument("--only", default="", help="comma list of property / cover names")
    ap.add_argument("--no-covers", action="store_true", help="skip the cover checks")
    ap.add_argument("--selftest", action="store_true",
                    help="also require every mutation of mutations.txt to be caught")
    args = ap.parse_args()
    if args.depth < 1:
        print("error: --depth must be at least 1", file=sys.stderr)
        return 2
    args.pdr = args.engine == "pdr"
    if args.pdr:
        args.engine = "abc"   # the same AIGER model as bmc3
    runner = AxilRunner(args)
    bound = "unbounded" if args.pdr else f"depth {args.depth}"
    only = set(filter(None, args.only.split(",")))
    job, failures, t_all = "axil", 0, time.time()

    all_names = runner.names(job, rf.RTL, "P_") + runner.names(job, rf.RTL, "C_", ("FV_COVER_AS_ASSERT",))
    unknown = sorted(only - set(all_names))
    if unknown:
        print(f"error: --only names {', '.join(unknown)}: not a property or cover of fv_axil.sv",
              file=sys.stderr)
        return 2
    props = [p for p in all_names if p.startswith("P_") and (not only or p in only)]
    if props:
        try:
            ok, why, dt = runner.check(job, props)
            if not ok:
                name, why = runner.find_failing(job, props)
                why = f"{name} {why}"
        except RuntimeError as e:
            ok, why, dt = False, str(e), 0.0
        print(f"axil {len(props):2d} properties {'PASS' if ok else 'FAIL'} {bound} "
              f"{dt:6.1f} s {why}", flush=True)
        if ok:
            print("axil   " + " ".join(props), flush=True)
        failures += not ok
    if not args.no_covers:
        for c in runner.names(job, rf.RTL, "C_", ("FV_COVER_AS_ASSERT",)):
            if only and c not in only:
                continue
            try:
                ok, why, dt = runner.check(job, [c], defines=("FV_COVER_AS_ASSERT",), tag="cover")
                reached = not ok
            except RuntimeError as e:
                reached, why, dt = False, str(e), 0.0
            why = why.replace("fails in", "in") if reached else f"{why} ({bound})"
            print(f"axil {c:26s} {'REACHED' if reached else 'UNREACHED'} {dt:6.1f} s {why}",
                  flush=True)
            failures += not reached
    if args.selftest:
        killed = set()
        for m in rf.read_mutations(os.path.join(HERE, "mutations.txt")):
            mdir = os.path.join(args.out, "mutants", m["name"])
            shutil.rmtree(mdir, ignore_errors=True)
            shutil.copytree(rf.RTL, mdir)
            target = os.path.join(mdir, os.path.relpath(os.path.join(rf.ROOT, m["file"]), rf.RTL))
            with open(target) as f:
                text = f.read()
            if text.count(m["old"]) != 1:
                print(f"mutant {m['name']:24s} BROKEN: its 'old' text occurs "
                      f"{text.count(m['old'])} times in {m['file']}")
                failures += 1
                continue
            with open(target, "w") as f:
                f.write(text.replace(m["old"], m["new"]))
            for p in (s.strip() for s in m["kills"].split(",")):
                try:
                    ok, why, dt = runner.check(job, [p], rtl_dir=mdir, tag="mut_" + m["name"])
                except RuntimeError as e:
                    ok, why, dt = True, str(e), 0.0
                print(f"mutant {m['name']:24s} {p:14s} {'KILLED' if not ok else 'SURVIVED'} "
                      f"{dt:6.1f} s {why}", flush=True)
                failures += ok
                if not ok:
                    killed.add(p)
        for p in runner.names(job, rf.RTL, "P_"):
            if p not in killed and (not only or p in only):
                print(f"selftest {p:22s} NO MUTATION kills it")
                failures += 1
    print(f"formal axil: {'FAILED' if failures else 'PASSED'} ({failures} failures, "
          f"{time.time() - t_all:.1f} s, engine {'pdr' if args.pdr else args.engine}, {bound})")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
