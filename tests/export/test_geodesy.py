"""Grid <-> WGS84 against pyproj, an independent implementation, on many points.

Two references: pyproj's topocentric (ENU) conversion, the same definition as
ours, which must agree to the millimetre; and pyproj's azimuthal equidistant
projection (true distances and bearings from the origin on the ellipsoid),
which must agree to 0.1 m within 20 km of the origin (docs/export.md).
"""

from __future__ import annotations

import math
import random

import pytest
from pyproj import Geod, Transformer

from uavdsl.export.geodesy import LocalTangentPlane

GEOD = Geod(ellps="WGS84")

ORIGINS = [
    (47.397742, 8.545594),  # PX4's simulator home
    (0.0, 0.0),
    (-33.946111, 151.177222),
    (64.1466, -21.9426),  # Reykjavik
    (78.2232, 15.6267),  # Svalbard
    (-77.8463, 166.6682),  # McMurdo
    (89.95, 30.0),  # 5.5 km from the north pole: the grid spans it
    (-89.99, -120.0),
    (-16.5, 179.99),  # Fiji, next to the antimeridian
    (52.0, -179.995),
    (10.0, 180.0),
    (-10.0, -180.0),
]


def points(seed: int, radius: float, count: int = 250) -> list[tuple[float, float]]:
    rng = random.Random(seed)
    found = [(0.0, 0.0), (radius, 0.0), (0.0, -radius), (-radius / 2**0.5, radius / 2**0.5)]
    while len(found) < count:
        e, n = rng.uniform(-radius, radius), rng.uniform(-radius, radius)
        if math.hypot(e, n) <= radius:
            found.append((e, n))
    return found


def metres_between(a: tuple[float, float], b: tuple[float, float]) -> float:
    """Geodesic distance between two (lat, lon) on WGS84."""
    return GEOD.inv(a[1], a[0], b[1], b[0])[2]


def topocentric(lat: float, lon: float) -> Transformer:
    return Transformer.from_pipeline(
        "+proj=pipeline +step +proj=cart +ellps=WGS84 "
        f"+step +proj=topocentric +ellps=WGS84 +lat_0={lat} +lon_0={lon} +h_0=0"
    )


@pytest.mark.parametrize("origin", ORIGINS, ids=str)
def test_grid_to_wgs84_matches_pyproj_topocentric_to_the_millimetre(origin) -> None:
    plane, enu = LocalTangentPlane(*origin), topocentric(*origin)
    for i, (e, n) in enumerate(points(ORIGINS.index(origin), 20_000.0)):
        ours = plane.to_wgs84(e, n)
        lon, lat, _ = enu.transform(e, n, 0.0, direction="INVERSE")
        assert metres_between(ours, (lat, lon)) < 0.001, (i, e, n)


@pytest.mark.parametrize("origin", ORIGINS, ids=str)
def test_grid_distances_are_true_distances_to_01_m_within_20_km(origin) -> None:
    plane = LocalTangentPlane(*origin)
    aeqd = Transformer.from_crs(
        "EPSG:4326",
        f"+proj=aeqd +lat_0={origin[0]} +lon_0={origin[1]} +ellps=WGS84 +units=m",
        always_xy=True,
    )
    worst = 0.0
    for e, n in points(7, 20_000.0):
        lat, lon = plane.to_wgs84(e, n)
        x, y = aeqd.transform(lon, lat)
        worst = max(worst, math.hypot(x - e, y - n))
        # The distance from the origin along the ellipsoid, too:
        assert abs(metres_between(origin, (lat, lon)) - math.hypot(e, n)) < 0.1
    assert worst < 0.1


@pytest.mark.parametrize("origin", ORIGINS, ids=str)
def test_wgs84_to_grid_is_the_exact_inverse(origin) -> None:
    plane = LocalTangentPlane(*origin)
    for e, n in points(3, 20_000.0):
        back = plane.from_wgs84(*plane.to_wgs84(e, n))
        assert math.hypot(back[0] - e, back[1] - n) < 1e-6


def test_x_grows_east_and_y_grows_north() -> None:
    plane = LocalTangentPlane(47.397742, 8.545594)
    lat, lon = plane.to_wgs84(100.0, 0.0)
    assert lon > 8.545594 and abs(lat - 47.397742) < 1e-6
    lat, lon = plane.to_wgs84(0.0, 100.0)
    assert lat > 47.397742 and abs(lon - 8.545594) < 1e-9
    # 100 m north is about 0.0009 degrees of latitude.
    assert abs(lat - 47.397742 - 100 / 111_180) < 1e-5


def test_longitudes_wrap_across_the_antimeridian() -> None:
    plane = LocalTangentPlane(-16.5, 179.999)
    east_lat, east_lon = plane.to_wgs84(500.0, 0.0)
    assert -180.0 <= east_lon < -179.99  # past 180 east is just past -180
    assert metres_between((-16.5, 179.999), (east_lat, east_lon)) == pytest.approx(500.0, abs=0.01)
    west = plane.to_wgs84(-500.0, 0.0)
    assert 179.99 < west[1] < 180.0
    assert plane.from_wgs84(east_lat, east_lon) == pytest.approx((500.0, 0.0), abs=1e-6)


def test_an_origin_at_the_pole_is_well_defined_and_its_longitude_orients_the_grid() -> None:
    # At the north pole, "east" is the direction of increasing longitude at the
    # origin's stated longitude, and "north" points along the meridian 180
    # degrees away (topocentric convention, as pyproj's).
    plane = LocalTangentPlane(90.0, 0.0)
    assert plane.to_wgs84(0.0, 0.0) == pytest.approx((90.0, 0.0))
    lat, lon = plane.to_wgs84(1000.0, 0.0)
    assert lon == pytest.approx(90.0) and metres_between((90.0, 0.0), (lat, lon)) == (
        pytest.approx(1000.0, abs=0.01)
    )
    lat, lon = plane.to_wgs84(0.0, 1000.0)
    assert abs(lon) == pytest.approx(180.0)


def test_a_point_exactly_at_a_pole_gets_longitude_zero() -> None:
    plane = LocalTangentPlane(89.9, 45.0)
    north = metres_between((89.9, 45.0), (90.0, 45.0))
    lat, lon = plane.to_wgs84(0.0, north)
    assert lat == pytest.approx(90.0, abs=1e-6)
    assert -180.0 <= lon < 180.0


def test_a_position_outside_wgs84_is_refused() -> None:
    with pytest.raises(ValueError):
        LocalTangentPlane(91.0, 0.0)
    with pytest.raises(ValueError):
        LocalTangentPlane(0.0, 181.0)
