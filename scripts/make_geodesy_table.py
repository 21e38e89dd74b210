#!/usr/bin/env python3
"""Writes tests/data/geodesy_wgs84_geographiclib.csv, the geodesy table of `uavdyn verify`.

The ECEF coordinates of each geodetic point come from GeographicLib's CartConvert (C. F. F. Karney,
GeographicLib::Geocentric on WGS-84; Debian package geographiclib-tools), printed to 1e-9 m
(`-p 9`), the same independent implementation the unit tests of uavdyn/frames/geodetic.hpp use.
The points: the poles, the equator, the prime and the anti-meridian, heights from -10 km to
1000 km, plus 24 points drawn with a fixed seed. Run from the source root:
    python3 scripts/make_geodesy_table.py > tests/data/geodesy_wgs84_geographiclib.csv
"""
import random
import subprocess

points = [(0.0, 0.0, 0.0), (90.0, 0.0, 0.0), (-90.0, 0.0, 0.0), (0.0, 180.0, 0.0), (0.0, -90.0, 0.0),
          (0.0, 90.0, 1000000.0), (45.0, 10.0, 1000.0), (-33.5, -70.25, -10000.0), (89.999999, 45.0, 30000.0),
          (-89.999999, -135.0, 400000.0), (37.4, -122.1, 0.0), (-0.000001, 179.999999, 10.0)]
rng = random.Random(20)
for _ in range(24):
    points.append((round(rng.uniform(-90, 90), 6), round(rng.uniform(-180, 180), 6),
                   round(rng.uniform(-10000, 1000000), 3)))
# Fixed-point text: CartConvert reads "1e-06" as degrees with the hemisphere letter E.
rows = [(f"{lat:.6f}", f"{lon:.6f}", f"{h:.3f}") for lat, lon, h in points]
text = "".join(" ".join(r) + "\n" for r in rows)
out = subprocess.run(["CartConvert", "-p", "9"], input=text, capture_output=True, text=True, check=True).stdout
print("# WGS-84 geodetic -> ECEF, by GeographicLib 2.1.2 CartConvert -p 9 (scripts/make_geodesy_table.py)")
print("lat_deg,lon_deg,h_m,x_m,y_m,z_m")
for (lat, lon, h), line in zip(rows, out.splitlines()):
    x, y, z = line.split()
    print(f"{lat},{lon},{h},{x},{y},{z}")
