"""Stage 7b: plans placed on Earth and written for autopilots and GIS (docs/export.md).

:func:`~uavdsl.export.flight.plan_flights` turns a mission and its plan into
timed flights on WGS84 (:mod:`~uavdsl.export.geodesy` does the coordinates);
the writers format them: QGroundControl ``.plan`` (:mod:`~uavdsl.export.qgc`),
QGC WPL 110 (:mod:`~uavdsl.export.wpl`) and GeoJSON
(:mod:`~uavdsl.export.geojson`). Nothing here reads or writes files.
"""

from uavdsl.export.flight import (
    DEFAULT_SEPARATION,
    END_ACTIONS,
    Flight,
    FlightPlan,
    NotGeoReferenced,
    Separation,
    Visit,
    plan_flights,
)
from uavdsl.export.geodesy import LocalTangentPlane

__all__ = [
    "DEFAULT_SEPARATION",
    "END_ACTIONS",
    "Flight",
    "FlightPlan",
    "LocalTangentPlane",
    "NotGeoReferenced",
    "Separation",
    "Visit",
    "plan_flights",
]
