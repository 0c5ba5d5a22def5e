#!/usr/bin/python3
"""Unit tests of the pure parts of tools/plots and tools/report (no drawing): ranges on the
sphere, body classes, failure windows, wrap breaking, ellipse rings, the thesis's rc, the
GSHHG decoding, the report's number formatting. Run: /usr/bin/python3 test_plots.py [SOURCE_DIR]."""
import math
import sys
import unittest
from pathlib import Path

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
SOURCE = Path(sys.argv[1]) if len(sys.argv) > 1 and not sys.argv[1].startswith("-") else \
    Path(__file__).resolve().parents[2]
sys.path.insert(0, str(SOURCE / "tools"))
sys.path.insert(0, str(SOURCE / "tools" / "report"))

import numpy as np  # noqa: E402

from plots import coastlines, common  # noqa: E402
from plots.range_histogram import log_bins  # noqa: E402
from plots.thesis_mass import rc_from_cm  # noqa: E402
from plots.trajectory import event_marks  # noqa: E402

R = common.EARTH_RADIUS


class Geometry(unittest.TestCase):
    def test_distance_along_the_equator_and_a_meridian(self):
        self.assertAlmostEqual(common.great_circle_distance(0, 0, 0, 1), R * math.pi / 180, delta=1e-6)
        self.assertAlmostEqual(common.great_circle_distance(10, 20, 11, 20), R * math.pi / 180, delta=1e-6)
        self.assertAlmostEqual(common.great_circle_distance(0, 0, 0, 180), R * math.pi, delta=1e-6)

    def test_azimuths(self):
        self.assertAlmostEqual(common.initial_azimuth(0, 0, 1, 0), 0.0, places=9)
        self.assertAlmostEqual(common.initial_azimuth(0, 0, 0, 1), 90.0, places=9)
        self.assertAlmostEqual(common.initial_azimuth(0, 0, -1, 0), 180.0, places=9)
        self.assertAlmostEqual(common.initial_azimuth(0, 0, 0, -1), 270.0, places=9)

    def test_point_on_the_track_is_pure_downrange(self):
        for az in (30.0, 87.4, 135.0):
            for d in (1e3, 50e3, 2500e3):
                lat, lon = common.destination(28.5, -81.0, az, d)
                down, cross = common.along_cross_track(28.5, -81.0, az, lat, lon)
                self.assertAlmostEqual(float(down), d, delta=1e-6 * d + 1e-6)
                self.assertAlmostEqual(float(cross), 0.0, delta=1e-6 * d + 1e-6)

    def test_crossrange_sign_and_uprange(self):
        # flying east from the equator: south is to the right (positive), north to the left
        _, right = common.along_cross_track(0, 0, 90, -0.5, 0)
        _, left = common.along_cross_track(0, 0, 90, 0.5, 0)
        self.assertGreater(float(right), 0)
        self.assertLess(float(left), 0)
        self.assertAlmostEqual(float(right), R * math.radians(0.5), delta=1e-3)
        back, _ = common.along_cross_track(0, 0, 90, 0, -2)
        self.assertAlmostEqual(float(back), -R * math.radians(2), delta=1e-3)

    def test_small_offsets_are_pythagorean(self):
        rng = np.random.default_rng(1)
        lat = 28.5 + rng.uniform(-0.2, 0.2, 200)
        lon = -81.0 + rng.uniform(-0.2, 0.2, 200)
        down, cross = common.along_cross_track(28.5, -81.0, 60.0, lat, lon)
        dist = common.great_circle_distance(28.5, -81.0, lat, lon)
        np.testing.assert_allclose(np.hypot(down, cross), dist, rtol=1e-5)

    def test_ellipse_ring_has_its_semi_axes(self):
        lat, lon = common.ellipse_points(28.5, -80.0, 20e3, 5e3, 45.0, vertices=360)
        d = common.great_circle_distance(28.5, -80.0, lat, lon)
        self.assertAlmostEqual(d.max(), 20e3, delta=20.0)
        self.assertAlmostEqual(d.min(), 5e3, delta=20.0)
        k = int(np.argmax(d))
        az = common.initial_azimuth(28.5, -80.0, lat[k], lon[k]) % 180
        self.assertAlmostEqual(az, 45.0, delta=0.5)

    def test_unwrap_and_break_wraps(self):
        np.testing.assert_allclose(common.unwrap_longitudes([179.0, -179.0], 180.0), [179.0, 181.0])
        t, v = common.break_wraps_xy([0, 1, 2, 3], [170, 179, -179, -170])
        self.assertEqual(len(t), 5)
        self.assertTrue(np.isnan(v[2]) and np.isnan(t[2]))


class Classes(unittest.TestCase):
    def test_numbered_copies_merge(self):
        body = ["element"] * 5 + ["fragment", "vehicle", "element"]
        names = ["strap_on_1", "strap_on_2", "strap_on_4", "first_stage", "fairing", "tank_panels", "vehicle",
                 "booster_1"]
        self.assertEqual(common.class_names(body, names),
                         ["strap_on", "strap_on", "strap_on", "first_stage", "fairing", "tank_panels", "vehicle",
                          "booster_1"])
        self.assertEqual(common.numbered_base("strap_on_12"), "strap_on")
        self.assertEqual(common.numbered_base("first_stage"), "")

    def test_class_order(self):
        order = common.ordered_classes(["tank_panels", "strap_on", "vehicle"], ["fragment", "element", "vehicle"])
        self.assertEqual([c for c, _ in order], ["vehicle", "strap_on", "tank_panels"])


class Windows(unittest.TestCase):
    def test_windows_from_the_timeline(self):
        r = common.Results(path="x")
        r.timeline = [("liftoff", 0.0, 0, 0, 0), ("burnout strap_on_1", 63.0, 0, 0, 0),
                      ("jettison strap_on_1", 64.0, 0, 0, 0), ("jettison strap_on_2", 64.0, 0, 0, 0),
                      ("burnout first_stage", 263.3, 0, 0, 0), ("burnout second_stage", 708.0, 0, 0, 0),
                      ("orbit", 708.0, 0, 0, 0)]
        w = common.failure_windows(r)
        self.assertEqual([(a, b) for a, b, _ in w], [(0.0, 64.0), (64.0, 263.3), (263.3, 708.0)])
        self.assertEqual(w[-1][2], "[263.3, 708] s")
        idx = common.window_index([0.0, 63.9, 64.0, 708.0, 709.0, math.inf], w)
        self.assertEqual(idx.tolist(), [0, 0, 1, 2, -1, 3])

    def test_event_marks_merge_copies(self):
        marks = event_marks([("liftoff", 0.0), ("burnout strap_on_1", 63.0), ("burnout strap_on_2", 63.0),
                             ("jettison strap_on_1", 64.0), ("apogee", 600.0), ("orbit", 708.0)], 1000.0)
        self.assertEqual(marks, [(63.0, "burnout strap_on"), (64.0, "jettison strap_on"), (708.0, "orbit")])


class Thesis(unittest.TestCase):
    def test_rc_positive_when_the_cm_moves_to_the_nose(self):
        # B's X points to the nose; positions from the nose tip are x = -station
        np.testing.assert_allclose(rc_from_cm([-28.3, -25.4, -15.4]), [0.0, 2.9, 12.9])

    def test_log_bins_cover_the_data(self):
        b = log_bins(np.array([0.5, 8421.0]))
        self.assertLessEqual(b[0], 0.1 + 1e-12)
        self.assertGreaterEqual(b[-1], 8421.0)
        self.assertTrue(np.all(np.diff(np.log10(b)) > 0))


@unittest.skipUnless(coastlines.available(), "no GSHHG coastline files installed")
class Coastlines(unittest.TestCase):
    def test_florida_coast_near_cape_canaveral(self):
        segs = coastlines.segments((-82.0, -79.5, 27.0, 29.5), "i")
        self.assertTrue(segs)
        pts = np.concatenate([np.column_stack([la, lo]) for lo, la in segs])
        # Cape Canaveral, 28.46 N 80.53 W, is on the shoreline (within ~5 km at this resolution)
        d = common.great_circle_distance(28.46, -80.53, pts[:, 0], pts[:, 1]).min()
        self.assertLess(d, 5e3)
        # and the middle of the Florida peninsula (Orlando) is not
        self.assertGreater(common.great_circle_distance(28.54, -81.38, pts[:, 0], pts[:, 1]).min(), 10e3)

    def test_box_across_the_antimeridian(self):
        segs = coastlines.segments((170.0, 190.0, -50.0, -30.0), "l")  # New Zealand, Chatham Islands
        lons = np.concatenate([lo for lo, _ in segs])
        # whole bins come back (10 deg at this resolution), longitudes continuous across 180
        self.assertTrue(((lons >= 160) & (lons <= 200)).all())
        self.assertTrue(((lons > 183) & (lons < 184.5)).any())  # the Chatham Islands, 176.5 W


class Report(unittest.TestCase):
    def test_number_cells(self):
        import make_report as mr

        self.assertEqual(mr.fnum(float("nan")), "&ndash;")
        self.assertEqual(mr.fnum(12345.6), "12,346")
        self.assertIn("10<sup>-5</sup>", mr.fnum(3.2e-5))
        self.assertEqual(mr.pct(0.865), "86.5&nbsp;%")
        rows = mr.adequacy_rows(852, 0.9, (0.9973,))
        self.assertEqual(rows[0][1], "852")


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]] + [a for a in sys.argv[1:] if a.startswith("-")], verbosity=1)
