"""Grid <-> WGS84: a local tangent plane (east, north, up) on the WGS84 ellipsoid.

The grid of a mission is a flat plane: grid point (x, y) is ``x * cell``
metres east and ``y * cell`` metres north of the origin (docs/export.md). That
plane is laid tangent to the WGS84 ellipsoid at the origin (the ENU frame of
geodesy), and a point of it is put on the ellipsoid along the ellipsoid's
normal through it (its geodetic latitude and longitude; the height, about
d^2 / 2R above the surface, is dropped). Going back is the exact inverse:
the point of the plane on the ellipsoid normal through the given latitude
and longitude.

Accuracy: the conversion is exact for this definition (closed forms, one
fixed-point iteration that converges to 1e-12 rad in six rounds). Against an
azimuthal equidistant projection (distances and bearings from the origin
exact on the ellipsoid) it differs by less than 0.1 m within 20 km of the
origin, about d^3 / 3R^2; ``tests/export/test_geodesy.py`` checks both
against pyproj.

Poles and the antimeridian: an origin at a pole is allowed. The local east
there is the direction of increasing longitude at the origin's stated
longitude, so the grid is well defined; a point exactly at a pole is given
the longitude 0. Longitudes are always returned in [-180, 180), so a mission
across the antimeridian jumps from 180 to -180, as autopilots expect.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

__all__ = ["WGS84_A", "WGS84_F", "LocalTangentPlane"]

WGS84_A = 6_378_137.0
"""Semi-major axis of the WGS84 ellipsoid, metres."""
WGS84_F = 1 / 298.257223563
"""Flattening of the WGS84 ellipsoid."""
_E2 = WGS84_F * (2 - WGS84_F)
_ITERATIONS = 6


def _ecef(lat: float, lon: float, h: float = 0.0) -> tuple[float, float, float]:
    """Earth-centred, Earth-fixed coordinates of a geodetic point (degrees, metres)."""
    phi, lam = math.radians(lat), math.radians(lon)
    sin_phi = math.sin(phi)
    n = WGS84_A / math.sqrt(1 - _E2 * sin_phi * sin_phi)
    return (
        (n + h) * math.cos(phi) * math.cos(lam),
        (n + h) * math.cos(phi) * math.sin(lam),
        (n * (1 - _E2) + h) * sin_phi,
    )


def _geodetic(x: float, y: float, z: float) -> tuple[float, float]:
    """Latitude and longitude (degrees) of an ECEF point near the ellipsoid's surface.

    ``phi = atan2(z + e^2 N(phi) sin(phi), p)`` is a contraction (factor about
    e^2) for points near the surface, stable at the poles (p = 0).
    """
    p = math.hypot(x, y)
    phi = math.atan2(z, p * (1 - _E2))
    for _ in range(_ITERATIONS):
        sin_phi = math.sin(phi)
        n = WGS84_A / math.sqrt(1 - _E2 * sin_phi * sin_phi)
        phi = math.atan2(z + _E2 * n * sin_phi, p)
    lon = math.degrees(math.atan2(y, x)) if p > 0 else 0.0
    return math.degrees(phi), _wrap(lon)


def _wrap(lon: float) -> float:
    """A longitude in [-180, 180)."""
    wrapped = (lon + 180.0) % 360.0 - 180.0
    return 0.0 if wrapped == 0 else wrapped


def _dot(a: tuple[float, float, float], b: tuple[float, float, float]) -> float:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _up(lat: float, lon: float) -> tuple[float, float, float]:
    """The ellipsoid's outward normal at a geodetic point (a unit vector)."""
    phi, lam = math.radians(lat), math.radians(lon)
    return (math.cos(phi) * math.cos(lam), math.cos(phi) * math.sin(lam), math.sin(phi))


@dataclass(frozen=True)
class LocalTangentPlane:
    """The east-north plane tangent to WGS84 at ``(latitude, longitude)`` (degrees).

    >>> plane = LocalTangentPlane(47.397742, 8.545594)
    >>> lat, lon = plane.to_wgs84(250.0, -100.0)
    >>> [round(v, 3) for v in plane.from_wgs84(lat, lon)]
    [250.0, -100.0]
    """

    latitude: float
    longitude: float

    def __post_init__(self) -> None:
        if not -90.0 <= self.latitude <= 90.0 or not -180.0 <= self.longitude <= 180.0:
            raise ValueError(f"not a WGS84 position: {self.latitude}, {self.longitude}")

    @property
    def _frame(self):
        phi, lam = math.radians(self.latitude), math.radians(self.longitude)
        sp, cp, sl, cl = math.sin(phi), math.cos(phi), math.sin(lam), math.cos(lam)
        east = (-sl, cl, 0.0)
        north = (-sp * cl, -sp * sl, cp)
        up = (cp * cl, cp * sl, sp)
        return _ecef(self.latitude, self.longitude), east, north, up

    def to_wgs84(self, east: float, north: float) -> tuple[float, float]:
        """Latitude and longitude (degrees) of the plane's point ``east``, ``north`` metres."""
        (ox, oy, oz), e, n, _ = self._frame
        x = ox + east * e[0] + north * n[0]
        y = oy + east * e[1] + north * n[1]
        z = oz + east * e[2] + north * n[2]
        return _geodetic(x, y, z)

    def from_wgs84(self, lat: float, lon: float) -> tuple[float, float]:
        """East and north (metres) of the plane's point whose normal passes through lat, lon."""
        origin, e, n, u = self._frame
        surface = _ecef(lat, lon)
        d = (surface[0] - origin[0], surface[1] - origin[1], surface[2] - origin[2])
        normal = _up(lat, lon)
        # Walk along the normal from the surface point to the plane (up component 0).
        t = -_dot(d, u) / _dot(normal, u)
        point = (d[0] + t * normal[0], d[1] + t * normal[1], d[2] + t * normal[2])
        return (_dot(point, e), _dot(point, n))
