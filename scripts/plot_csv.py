#!/usr/bin/env python3
"""Line plots of CSV columns as PNG, with nothing beyond the standard library
and ImageMagick (/usr/bin/convert renders the SVG this writes).

  scripts/plot_csv.py OUT.png --title "Wedge drop" --xlabel "t (s)" --ylabel "V (m/s)" \
      FILE.csv:XCOL:YCOL:LABEL [FILE.csv:XCOL:YCOL:LABEL ...]

Each series is drawn as a line; a label ending in '*' is drawn as markers
(reference data), one ending in '+' as a line through markers (a sweep's points). Columns are named by their CSV header.
"""
import argparse
import csv
import math
import subprocess
import sys
import tempfile

COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"]
W, H, LEFT, RIGHT, TOP, BOTTOM = 900, 560, 90, 30, 50, 70


def nice_ticks(lo, hi, n=6):
    span = hi - lo if hi > lo else 1.0
    step = 10 ** math.floor(math.log10(span / n))
    for m in (1, 2, 5, 10):
        if span / (m * step) <= n:
            step *= m
            break
    start = math.ceil(lo / step) * step
    ticks = []
    t = start
    while t <= hi + 1e-9 * span:
        ticks.append(round(t, 12))
        t += step
    return ticks


def read_series(spec):
    path, xcol, ycol, label = spec.split(":", 3)
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for c in (xcol, ycol):
        if rows and c not in rows[0]:
            sys.exit(f"plot_csv: {path} has no column '{c}' (it has {', '.join(rows[0])})")
    return label, [(float(r[xcol]), float(r[ycol])) for r in rows]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out")
    ap.add_argument("series", nargs="+")
    ap.add_argument("--title", default="")
    ap.add_argument("--xlabel", default="")
    ap.add_argument("--ylabel", default="")
    a = ap.parse_args()
    series = [read_series(s) for s in a.series]
    xs = [p[0] for _, pts in series for p in pts]
    ys = [p[1] for _, pts in series for p in pts]
    x0, x1 = min(xs), max(xs)
    if any(label.endswith(("*", "+")) for label, _ in series):  # room for the end markers
        xpad = 0.04 * (x1 - x0 if x1 > x0 else 1.0)
        x0, x1 = x0 - xpad, x1 + xpad
    y0, y1 = min(ys), max(ys)
    pad = 0.05 * (y1 - y0 if y1 > y0 else 1.0)
    y0, y1 = y0 - pad, y1 + pad

    def px(x):
        return LEFT + (x - x0) / (x1 - x0 or 1) * (W - LEFT - RIGHT)

    def py(y):
        return H - BOTTOM - (y - y0) / (y1 - y0 or 1) * (H - TOP - BOTTOM)

    svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}">',
           f'<rect width="{W}" height="{H}" fill="white"/>',
           f'<text x="{W / 2}" y="30" font-size="20" text-anchor="middle" font-family="sans-serif">{a.title}</text>']
    for t in nice_ticks(x0, x1):
        svg.append(f'<line x1="{px(t)}" y1="{TOP}" x2="{px(t)}" y2="{H - BOTTOM}" stroke="#ddd"/>')
        svg.append(f'<text x="{px(t)}" y="{H - BOTTOM + 20}" font-size="14" text-anchor="middle" '
                   f'font-family="sans-serif">{t:g}</text>')
    for t in nice_ticks(y0, y1):
        svg.append(f'<line x1="{LEFT}" y1="{py(t)}" x2="{W - RIGHT}" y2="{py(t)}" stroke="#ddd"/>')
        svg.append(f'<text x="{LEFT - 8}" y="{py(t) + 5}" font-size="14" text-anchor="end" '
                   f'font-family="sans-serif">{t:g}</text>')
    svg.append(f'<rect x="{LEFT}" y="{TOP}" width="{W - LEFT - RIGHT}" height="{H - TOP - BOTTOM}" '
               f'fill="none" stroke="black"/>')
    svg.append(f'<text x="{W / 2}" y="{H - 20}" font-size="16" text-anchor="middle" '
               f'font-family="sans-serif">{a.xlabel}</text>')
    svg.append(f'<text x="22" y="{H / 2}" font-size="16" text-anchor="middle" font-family="sans-serif" '
               f'transform="rotate(-90 22 {H / 2})">{a.ylabel}</text>')
    for k, (label, pts) in enumerate(series):
        c = COLOURS[k % len(COLOURS)]
        if label.endswith(("*", "+")):
            for x, y in pts:
                svg.append(f'<circle cx="{px(x)}" cy="{py(y)}" r="4" fill="{c}"/>')
        if label.endswith("*"):
            label = label[:-1]
        else:
            label = label.rstrip("+")
            path = " ".join(f"{px(x):.1f},{py(y):.1f}" for x, y in pts)
            svg.append(f'<polyline points="{path}" fill="none" stroke="{c}" stroke-width="2"/>')
        ly = TOP + 20 + 22 * k
        svg.append(f'<line x1="{W - RIGHT - 230}" y1="{ly}" x2="{W - RIGHT - 200}" y2="{ly}" stroke="{c}" '
                   f'stroke-width="3"/>')
        svg.append(f'<text x="{W - RIGHT - 192}" y="{ly + 5}" font-size="14" font-family="sans-serif">{label}</text>')
    svg.append("</svg>")
    with tempfile.NamedTemporaryFile("w", suffix=".svg", delete=False) as f:
        f.write("\n".join(svg))
        name = f.name
    subprocess.run(["/usr/bin/convert", name, a.out], check=True)


if __name__ == "__main__":
    main()
