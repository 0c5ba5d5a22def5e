#!/usr/bin/env python3
"""Writes synthetic-florida.asc: a SYNTHETIC population density grid (people/km^2, ESRI ASCII,
0.1 deg cells over 24-32 N, 84-74 W) for the analysis demo. Not real data: a rough, hand-drawn
land mask of Florida, the Georgia coast and two Bahamian islands, a made-up rural density and
Gaussian "cities"; ocean 0; the closed area around the launch site 0. Usage:
    python3 make_synthetic_florida.py > synthetic-florida.asc
"""
import math

NCOLS, NROWS, WEST, SOUTH, CELL = 100, 80, -84.0, 24.0, 0.1
# Atlantic coast (lat, lon) from south to north, and the Gulf coast up to the Big Bend.
ATLANTIC = [(25.1, -80.4), (25.8, -80.1), (27.0, -80.05), (28.0, -80.5), (28.5, -80.55), (29.5, -81.1),
            (30.5, -81.4), (31.5, -81.2), (32.1, -80.8)]
GULF = [(25.1, -81.1), (26.5, -82.0), (27.8, -82.75), (29.0, -82.8), (29.8, -84.2)]
ISLANDS = [(26.6, -78.5, 0.25, 0.08), (25.05, -77.35, 0.12, 0.05)]  # lat, lon, half-width lon, lat
CITIES = [(25.77, -80.19, 3000, 0.25), (26.12, -80.14, 1500, 0.2), (26.7, -80.05, 800, 0.2),
          (27.95, -82.46, 1500, 0.25), (28.54, -81.38, 1200, 0.3), (30.33, -81.66, 900, 0.25),
          (29.2, -81.02, 400, 0.15), (28.08, -80.61, 500, 0.15), (28.32, -80.61, 400, 0.08),
          (28.61, -80.81, 300, 0.08), (32.08, -81.09, 600, 0.15), (25.05, -77.35, 1500, 0.08)]
CLOSED = (28.35, 28.65, -81.15, -80.85)  # around the launch site


def interp(coast, lat):
    for (la0, lo0), (la1, lo1) in zip(coast, coast[1:]):
        if la0 <= lat <= la1:
            return lo0 + (lo1 - lo0) * (lat - la0) / (la1 - la0)
    return None


def land(lat, lon):
    for la, lo, hw, hh in ISLANDS:
        if abs(lon - lo) <= hw and abs(lat - la) <= hh:
            return True
    east = interp(ATLANTIC, lat)
    if east is None or lon > east:
        return False
    west = interp(GULF, lat)
    return lat > GULF[-1][0] or (west is not None and lon >= west)


def density(lat, lon):
    if not land(lat, lon):
        return 0
    if CLOSED[0] <= lat <= CLOSED[1] and CLOSED[2] <= lon <= CLOSED[3]:
        return 0
    d = 40.0
    for la, lo, peak, r in CITIES:
        d += peak * math.exp(-((lat - la) ** 2 + (lon - lo) ** 2) / (2 * r * r))
    return int(round(d))


print(f"ncols {NCOLS}\nnrows {NROWS}\nxllcorner {WEST}\nyllcorner {SOUTH}\ncellsize {CELL}\nNODATA_value -9999")
for row in range(NROWS):
    lat = SOUTH + (NROWS - row - 0.5) * CELL
    print(" ".join(str(density(lat, WEST + (col + 0.5) * CELL)) for col in range(NCOLS)))
