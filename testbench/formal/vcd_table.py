#!/usr/bin/env python3
"""Print chosen signals of a yosys-smtbmc counterexample VCD as one row per step.

usage: vcd_table.py trace.vcd [signal-suffix ...]   (no suffix: every top-level signal)
"""
import sys


def read_vcd(path):
    ids, values, times, cur = {}, {}, [], {}
    scope = []
    with open(path) as f:
        for line in f:
            tok = line.split()
            if not tok:
                continue
            if tok[0] == "$scope":
                scope.append(tok[2])
            elif tok[0] == "$upscope":
                scope.pop()
            elif tok[0] == "$var":
                ids.setdefault(tok[3], []).append(".".join(scope[1:] + [tok[4]]))
            elif tok[0].startswith("#"):
                if times:
                    values[times[-1]] = dict(cur)
                times.append(int(tok[0][1:]))
            elif tok[0][0] in "01xz" and len(tok) == 1:
                cur[tok[0][1:]] = tok[0][0]
            elif tok[0][0] == "b":
                cur[tok[1]] = tok[0][1:]
    if times:
        values[times[-1]] = dict(cur)
    return ids, times, values


def main():
    if len(sys.argv) < 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    ids, times, values = read_vcd(sys.argv[1])
    want = sys.argv[2:]
    cols = []
    for code, names in ids.items():
        for n in names:
            if (not want and "." not in n) or any(n == w or n.endswith("." + w) for w in want):
                cols.append((n, code))
    cols.sort(key=lambda c: (want.index(next(w for w in want if c[0] == w or c[0].endswith("." + w)))
                             if want else 0, c[0]))
    steps = [t for t in times if t % 10 == 0] or times
    print("step " + " ".join(n for n, _ in cols))
    for i, t in enumerate(steps):
        row = []
        for _, code in cols:
            v = values[t].get(code, "?")
            row.append(str(int(v, 2)) if set(v) <= {"0", "1"} else v)
        print(f"{i:4d} " + " ".join(row))
    return 0


if __name__ == "__main__":
    sys.exit(main())
