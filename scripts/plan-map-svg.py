#!/usr/bin/env python3
"""Draw a garst GeoJSON plan (garst solve ... --geojson PLAN) as an SVG map.

Usage: scripts/plan-map-svg.py PLAN.geojson OUT.svg [--title TEXT]

Longitude is scaled by cos(mean latitude), a local equirectangular view: fine for the tens of
kilometres a mission spans. Fires: red = served (with its order along the route), grey = not
reached in time; circles scaled by sqrt(initial area) so that small fires stay visible. Routes
are lines from each UAV base (blue square). Standard library only."""
import json
import math
import sys


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    plan = json.load(open(argv[1]))
    title = argv[argv.index("--title") + 1] if "--title" in argv else plan.get("properties", {}).get("name", "")
    routes = [f for f in plan["features"] if f["properties"].get("role") == "route"]
    fires = [f for f in plan["features"] if f["properties"].get("role") == "fire"]

    points = [f["geometry"]["coordinates"] for f in fires]
    for r in routes:
        g = r["geometry"]
        points += g["coordinates"] if g["type"] == "LineString" else [g["coordinates"]]
    lat0 = sum(p[1] for p in points) / len(points)
    k = math.cos(math.radians(lat0))
    xs = [p[0] * k for p in points]
    ys = [p[1] for p in points]
    x0, x1, y0, y1 = min(xs), max(xs), min(ys), max(ys)
    span = max(x1 - x0, y1 - y0, 1e-6)
    size, margin = 760, 40
    scale = (size - 2 * margin) / span

    def xy(p):
        return margin + (p[0] * k - x0) * scale, margin + 30 + (y1 - p[1]) * scale

    width = margin * 3 + (x1 - x0) * scale
    height = margin * 2 + 30 + (y1 - y0) * scale + 40
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0f}" height="{height:.0f}" '
           f'font-family="sans-serif" font-size="11">',
           f'<rect width="100%" height="100%" fill="white"/>',
           f'<text x="{margin}" y="24" font-size="15">{title}</text>']
    px_per_km = scale / 111.195  # 1° of latitude ≈ 111.2 km
    bar = 5 if span * 111 > 8 else 1
    bx, by = margin, height - 12
    out.append(f'<line x1="{bx}" y1="{by}" x2="{bx + bar * px_per_km:.1f}" y2="{by}" stroke="black" stroke-width="2"/>')
    out.append(f'<text x="{bx}" y="{by - 5}">{bar} km</text>')
    for f in fires:
        p = f["properties"]
        cx, cy = xy(f["geometry"]["coordinates"])
        r = 1.5 + 0.12 * math.sqrt(p["initial_area_m2"])
        colour = "#d62728" if p["served"] else "#999999"
        out.append(f'<circle cx="{cx:.1f}" cy="{cy:.1f}" r="{r:.1f}" fill="{colour}" fill-opacity="0.7"/>')
    for r in routes:
        g = r["geometry"]
        coords = g["coordinates"] if g["type"] == "LineString" else [g["coordinates"]]
        pts = [xy(c) for c in coords]
        if len(pts) > 1:
            path = " ".join(f"{a:.1f},{b:.1f}" for a, b in pts)
            out.append(f'<polyline points="{path}" fill="none" stroke="#1f77b4" stroke-width="1.5"/>')
            for n, (a, b) in enumerate(pts[1:], 1):
                out.append(f'<text x="{a + 4:.1f}" y="{b - 4:.1f}" fill="#1f77b4">{n}</text>')
        a, b = pts[0]
        out.append(f'<rect x="{a - 4:.1f}" y="{b - 4:.1f}" width="8" height="8" fill="#1f77b4"/>')
        out.append(f'<text x="{a + 6:.1f}" y="{b + 12:.1f}">{r["properties"]["uav"]}</text>')
    m = plan.get("properties", {}).get("metrics", {})
    served = sum(1 for f in fires if f["properties"]["served"])
    out.append(f'<text x="{width - 10:.0f}" y="{height - 30:.0f}" text-anchor="end">'
               f'{served} of {len(fires)} fires served (red), {len(fires) - served} not reachable in time (grey); '
               f'total quench {m.get("total_quench_time_s", 0) / 60:.1f} min</text>')
    out.append("</svg>")
    open(argv[2], "w").write("\n".join(out) + "\n")


if __name__ == "__main__":
    main(sys.argv)
