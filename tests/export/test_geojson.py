"""GeoJSON checked against RFC 7946: a closed schema, and assertions on what it cannot say."""

from __future__ import annotations

import json
from pathlib import Path

import jsonschema
import pytest

from tests.export.conftest import RENDEZVOUS, mission_from, plan_of
from uavdsl.export import plan_flights
from uavdsl.export.geojson import feature_collection, geojson_text

SCHEMA = json.loads((Path(__file__).parent / "geojson.schema.json").read_text(encoding="utf-8"))


def collection(mission, plan) -> dict:
    return json.loads(geojson_text(mission, plan_flights(mission, plan)))


def test_the_collection_follows_the_schema(rendezvous, rendezvous_plan) -> None:
    jsonschema.validate(collection(rendezvous, rendezvous_plan), SCHEMA)


def test_the_schema_refuses_what_rfc_7946_refuses() -> None:
    bad = {
        "type": "FeatureCollection",
        "features": [
            {
                "type": "Feature",
                "geometry": {"type": "Point", "coordinates": [47.4, 208.5]},
                "properties": {"kind": "base", "name": "hb"},
            }
        ],
    }
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate(bad, SCHEMA)


def test_fixed_objects_are_points_in_longitude_latitude_order(rendezvous, rendezvous_plan) -> None:
    doc = collection(rendezvous, rendezvous_plan)
    fixed = [f for f in doc["features"] if f["properties"]["kind"] != "uav"]
    points = {f["properties"]["name"]: f for f in fixed}
    assert set(points) == {"hb", "r1", "t1", "t2"}
    assert points["hb"]["geometry"] == {"type": "Point", "coordinates": [8.545594, 47.397742]}
    # t1 is 120 m east of the base: a larger longitude, the same latitude.
    lon, lat = points["t1"]["geometry"]["coordinates"]
    assert lon > 8.545594 and lat == pytest.approx(47.397742, abs=1e-5)
    assert points["t1"]["properties"] == {"kind": "target", "name": "t1", "grid": [6, 0]}


def test_each_uav_path_is_a_timed_line(rendezvous, rendezvous_plan) -> None:
    flights = plan_flights(rendezvous, rendezvous_plan)
    doc = feature_collection(rendezvous, flights)
    paths = [f for f in doc["features"] if f["properties"]["kind"] == "uav"]
    assert [p["properties"]["name"] for p in paths] == ["u1", "u2"]
    for path, flight in zip(paths, flights.flights, strict=True):
        assert path["geometry"]["type"] == "LineString"
        coordinates = path["geometry"]["coordinates"]
        assert coordinates == [[lon, lat] for lat, lon in flight.positions]
        props = path["properties"]
        assert props["steps"] == [0, 1, 2, 3, 4]
        assert props["times_s"] == [0.0, 10.0, 20.0, 30.0, 40.0]
        assert props["altitude_m"] == flight.altitude
    assert doc["uavdsl"]["origin"] == [8.545594, 47.397742]


def test_a_path_across_the_antimeridian_is_cut_there() -> None:
    text = RENDEZVOUS.replace("origin 47.397742, 8.545594", "origin -16.5, 179.9995")
    mission = mission_from(text)
    plan = plan_of(mission, {"u1": ((0, 0), (3, 0), (6, 0)), "u2": ((0, 0), (0, 3), (0, 3))})
    doc = collection(mission, plan)
    jsonschema.validate(doc, SCHEMA)
    u1 = next(f for f in doc["features"] if f["properties"]["name"] == "u1")
    assert u1["geometry"]["type"] == "MultiLineString"
    first, second = u1["geometry"]["coordinates"]
    assert first[-1][0] == 180.0 and second[0][0] == -180.0
    assert first[-1][1] == second[0][1]
    assert all(abs(lon) <= 180 for part in (first, second) for lon, _ in part)
    # 180 is about 53 m east of 179.9995 at 16.5 S: crossed during the first move (60 m).
    (s0, crossing), (crossing_again, s1, s2) = u1["properties"]["steps"]
    assert crossing == crossing_again and 0.8 < crossing < 0.95 and (s0, s1, s2) == (0, 1, 2)
    u2 = next(f for f in doc["features"] if f["properties"]["name"] == "u2")
    assert u2["geometry"]["type"] == "LineString"
