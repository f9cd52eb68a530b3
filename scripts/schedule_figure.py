#!/usr/bin/env python3
"""Draws the K-row wavefront schedule of docs/plan_rtl.md as an SVG (standard library only).

  scripts/schedule_figure.py OUT.svg [--k 4] [--skew 3] [--width 14] [--rows 8]

Each cell is one pixel (x, y) of the forward section; its number is the cycle in which the path
units take it: t(x, y) = (x + s*k) * K + k + g*W*K for row y = g*K + k (group g, slot k).  Arrows
mark the predecessors of one pixel (LR: x-1 same row; TL, T, TR: row above) with their distance in
cycles.  The backward section reads the stripe buffer in exactly the reverse order.
"""
import argparse
import sys


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--k", type=int, default=4)
    ap.add_argument("--skew", type=int, default=3)
    ap.add_argument("--width", type=int, default=14)
    ap.add_argument("--rows", type=int, default=8)
    a = ap.parse_args()
    K, s, W, R = a.k, a.skew, a.width, a.rows
    if K < 1 or s < 1 or W < 2 or R < 1:
        print("schedule_figure: K, skew >= 1, width >= 2, rows >= 1", file=sys.stderr)
        sys.exit(2)

    def t(x, y):
        g, k = divmod(y, K)
        return (x + s * k) * K + k + g * W * K

    cw, ch, ml, mt = 34, 26, 60, 56
    colours = ["#cfe2f3", "#d9ead3", "#fff2cc", "#f4cccc", "#d9d2e9", "#fce5cd", "#d0e0e3", "#ead1dc"]
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{max(ml + W * cw + 20, 980)}" height="{mt + R * ch + 80}" '
           f'font-family="sans-serif" font-size="11">',
           f'<text x="{ml}" y="18" font-size="13">Forward section, K = {K} rows interleaved, skew {s} columns per row: '
           f'cycle of each pixel</text>',
           f'<text x="{ml}" y="36">row y = g*K + k runs in slot k: t = (x + {s}k)*{K} + k + g*W*{K}; '
           f'each slot takes one pixel every {K} cycles</text>']
    for x in range(W):
        out.append(f'<text x="{ml + x * cw + cw / 2}" y="{mt - 4}" text-anchor="middle">x={x}</text>')
    for y in range(R):
        out.append(f'<text x="{ml - 6}" y="{mt + y * ch + ch / 2 + 4}" text-anchor="end">y={y}</text>')
        for x in range(W):
            c = colours[(y % K) % len(colours)]
            out.append(f'<rect x="{ml + x * cw}" y="{mt + y * ch}" width="{cw}" height="{ch}" fill="{c}" '
                       f'stroke="#888" stroke-width="0.5"/>')
            out.append(f'<text x="{ml + x * cw + cw / 2}" y="{mt + y * ch + ch / 2 + 4}" '
                       f'text-anchor="middle">{t(x, y)}</text>')
    # predecessors of one pixel in the middle
    px, py = W // 2, min(R - 1, K // 2 + 1)
    cx, cy = ml + px * cw + cw / 2, mt + py * ch + ch / 2
    out.append(f'<rect x="{ml + px * cw}" y="{mt + py * ch}" width="{cw}" height="{ch}" fill="none" '
               f'stroke="#c00" stroke-width="2"/>')
    notes = []
    for name, (dx, dy) in (("LR", (-1, 0)), ("TL", (-1, -1)), ("T", (0, -1)), ("TR", (1, -1))):
        qx, qy = px + dx, py + dy
        if 0 <= qx < W and 0 <= qy < R:
            ox, oy = ml + qx * cw + cw / 2, mt + qy * ch + ch / 2
            out.append(f'<line x1="{ox}" y1="{oy}" x2="{cx}" y2="{cy}" stroke="#c00" stroke-width="1.5"/>')
            notes.append(f"{name}: {t(px, py) - t(qx, qy)} cycles")
    out.append(f'<rect x="{cx - 11}" y="{cy - 8}" width="22" height="15" fill="#fff"/>')
    out.append(f'<text x="{cx}" y="{cy + 4}" text-anchor="middle" font-weight="bold">{t(px, py)}</text>')
    out.append(f'<text x="{ml}" y="{mt + R * ch + 22}">predecessors of the red pixel and their distance: '
               f'{", ".join(notes)}</text>')
    out.append(f'<text x="{ml}" y="{mt + R * ch + 62}">a path unit may spend up to the smallest distance '
               f'(LR: K cycles; TR: (s-1)K+1 less the line-buffer latency) in pipeline stages</text>')
    out.append(f'<text x="{ml}" y="{mt + R * ch + 42}">the backward section reads the stripe buffer in '
               f'exactly the reverse order: RL, BR, B, BL see the same distances</text>')
    out.append("</svg>")
    with open(a.out, "w") as f:
        f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
