"""Accuracy of grid <-> WGS84 (uavdsl/export/geodesy.py) against pyproj, per origin and radius.

Usage::

    python bench/geodesy_accuracy.py      # prints the table, writes bench/results/geodesy.json

For each origin (the equator, mid and high latitudes, 0.01 degree from the
poles, both sides of the antimeridian) and each radius, 2000 random grid
points within that radius are converted and compared with two pyproj
references: ``topocentric`` (pyproj's ENU conversion, the same definition:
the difference is the implementation's error) and ``aeqd`` (the azimuthal
equidistant projection on the ellipsoid: the difference is how far a grid
distance from the origin is from the true distance). The bound we hold it to
is 0.1 m within 20 km. Deterministic: a fixed seed.
"""

from __future__ import annotations

import json
import math
import random
import sys
from pathlib import Path

from pyproj import Geod, Transformer

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from uavdsl.export.geodesy import LocalTangentPlane  # noqa: E402

ORIGINS = [
    (47.397742, 8.545594),
    (0.0, 0.0),
    (64.1466, -21.9426),
    (78.2232, 15.6267),
    (-77.8463, 166.6682),
    (89.99, 30.0),
    (-89.99, -120.0),
    (-16.5, 179.99),
]
RADII = (1_000.0, 5_000.0, 20_000.0, 50_000.0)
POINTS = 2000
GEOD = Geod(ellps="WGS84")


def measure(origin: tuple[float, float], radius: float, rng: random.Random) -> dict:
    lat0, lon0 = origin
    plane = LocalTangentPlane(lat0, lon0)
    enu = Transformer.from_pipeline(
        "+proj=pipeline +step +proj=cart +ellps=WGS84 "
        f"+step +proj=topocentric +ellps=WGS84 +lat_0={lat0} +lon_0={lon0} +h_0=0"
    )
    aeqd = Transformer.from_crs(
        "EPSG:4326", f"+proj=aeqd +lat_0={lat0} +lon_0={lon0} +ellps=WGS84", always_xy=True
    )
    topo = true = back = 0.0
    done = 0
    while done < POINTS:
        e, n = rng.uniform(-radius, radius), rng.uniform(-radius, radius)
        if math.hypot(e, n) > radius:
            continue
        done += 1
        lat, lon = plane.to_wgs84(e, n)
        rlon, rlat, _ = enu.transform(e, n, 0.0, direction="INVERSE")
        topo = max(topo, GEOD.inv(lon, lat, rlon, rlat)[2])
        x, y = aeqd.transform(lon, lat)
        true = max(true, math.hypot(x - e, y - n))
        be, bn = plane.from_wgs84(lat, lon)
        back = max(back, math.hypot(be - e, bn - n))
    return {
        "origin": list(origin),
        "radius_m": radius,
        "topocentric_m": topo,
        "aeqd_m": true,
        "round_trip_m": back,
    }


def main() -> None:
    rng = random.Random(12)
    rows = [measure(o, r, rng) for o in ORIGINS for r in RADII]
    print(f"{'origin':>24} {'radius':>8} {'vs topocentric':>15} {'vs aeqd':>10} {'round trip':>11}")
    for row in rows:
        lat, lon = row["origin"]
        print(
            f"{lat:>11.4f}, {lon:>10.4f} {row['radius_m'] / 1000:>6.0f}km "
            f"{row['topocentric_m']:>13.1e}m {row['aeqd_m']:>9.4f}m {row['round_trip_m']:>10.1e}m"
        )
    within = [r["aeqd_m"] for r in rows if r["radius_m"] <= 20_000]
    print(f"worst within 20 km against aeqd: {max(within):.4f} m (bound 0.1 m)")
    out = Path(__file__).parent / "results" / "geodesy.json"
    out.write_text(json.dumps({"points_per_cell": POINTS, "rows": rows}, indent=2) + "\n")
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
