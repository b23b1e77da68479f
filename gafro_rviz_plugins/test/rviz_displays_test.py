#!/usr/bin/env python3
"""Headless rviz test of the displays (run by rviz_displays.test, which brings the ROS master).

rviz starts on its own Xvfb display with test/displays.rviz: every gafro display class, a top-down
orthographic view of 80 pixels per metre. Known primitives are published in distinct colours; in the
screenshot each colour must cover the pixels its primitive projects to, and no others. Where a primitive
projects is computed here from its definition (the sphere's centre and radius, the circle's ring, ...);
the multivector is a sphere built here by a brute-force outer product of four points. Then invalid messages
must leave rviz running, with the display reporting why.
"""
import os
import sys
import time
import unittest

# catkin caches the test environment when the workspace is configured; in a fresh workspace the devel space's
# Python folder (with the gafro_msgs modules) does not exist yet then, so its path is added here.
for prefix in filter(None, os.environ.get("CMAKE_PREFIX_PATH", "").split(":")):
    folder = os.path.join(prefix, "lib", "python3", "dist-packages")
    if os.path.isdir(folder) and folder not in sys.path:
        sys.path.append(folder)

import numpy  # noqa: E402
import rospy  # noqa: E402
import rostest  # noqa: E402
from geometry_msgs.msg import Point as PointMsg, Vector3  # noqa: E402
from gafro_msgs.msg import (Circle, CircleStamped, Line, LineStamped, Multivector, MultivectorStamped, Plane, PlaneStamped,
                            Point, PointPair, PointPairStamped, PointStamped, Primitives, PrimitivesStamped, Sphere,
                            SphereStamped)  # noqa: E402
from std_msgs.msg import Float32, Header  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "scripts"))
import conformal  # noqa: E402
from headless_rviz import HeadlessRviz, render_area  # noqa: E402

SCALE = 80.0  # pixels per metre (displays.rviz)
MARGIN = 4    # pixels of antialiasing allowed around a footprint


def point(x, y, z=0.0):
    return PointMsg(x=x, y=y, z=z)


# ---- the scene: each entry is (display, topic, message, colour, footprint) ----
# A footprint: (centre x, centre y, half width, half height) in metres, and the fraction of its bounding
# box the colour must at least cover.
def scene():
    header = Header(frame_id="world")
    items = []
    items.append(("point", PointStamped(header, Point(point(-5.0, 2.2))), "red", (-5.0, 2.2, 0.3, 0.3), 0.6))
    items.append(("point_pair", PointPairStamped(header, PointPair(point(-3.0, 2.2), point(-2.0, 2.2))), "yellow",
                  (-2.5, 2.2, 0.7, 0.2), 0.35))
    items.append(("circle", CircleStamped(header, Circle(point(0.5, 2.2), Vector3(0, 0, 1), 0.8)), "cyan",
                  (0.5, 2.2, 0.84, 0.84), 0.15))
    items.append(("sphere", SphereStamped(header, Sphere(point(3.5, 2.2), 0.8)), "magenta", (3.5, 2.2, 0.8, 0.8), 0.6))
    # The plane z = 0 is infinite: its 1.6 m square is centred where the view's axis meets it, the origin.
    items.append(("plane", PlaneStamped(header, Plane(Vector3(0, 0, 1), 0.0)), "blue", (0.0, 0.0, 0.8, 0.8), 0.9))
    # The line x = 5.5 (along y): its 2 m piece is centred on the point nearest the view's axis, (5.5, 0).
    items.append(("line", LineStamped(header, Line(point(5.5, 7.0), Vector3(0, -3, 0))), "green", (5.5, 0.0, 0.04, 1.0), 0.6))
    # The sphere of centre (-3.5, -2.2) and radius 0.6 as P1 ^ P2 ^ P3 ^ P4 of four of its points.
    c, r = (-3.5, -2.2, 0.0), 0.6
    points = [(c[0] + r, c[1], c[2]), (c[0], c[1] + r, c[2]), (c[0] - r, c[1], c[2]), (c[0], c[1], c[2] + r)]
    blades, values = conformal.blades_and_values(conformal.join(*points))
    items.append(("multivector", MultivectorStamped(header, Multivector(blades, values)), "orange",
                  (-3.5, -2.2, 0.6, 0.6), 0.6))
    mixed = Primitives(points=[Point(point(0.5, -2.2))], spheres=[Sphere(point(3.5, -2.2), 0.5)])
    items.append(("primitives", PrimitivesStamped(header, mixed), "white", None, None))
    return items


COLOURS = {"red": 0, "orange": 30, "yellow": 60, "green": 120, "cyan": 180, "blue": 240, "magenta": 300}


def classify(pixels):
    """A label image: the index in LABELS of each pixel's colour, -1 for background, grid and edges."""
    rgb = pixels.astype(numpy.float64) / 255.0
    high = rgb.max(axis=2)
    low = rgb.min(axis=2)
    chroma = high - low
    saturation = numpy.where(high > 0, chroma / numpy.maximum(high, 1e-9), 0)
    r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
    safe = numpy.maximum(chroma, 1e-9)
    hue = numpy.where(high == r, ((g - b) / safe) % 6, numpy.where(high == g, (b - r) / safe + 2, (r - g) / safe + 4)) * 60.0
    labels = numpy.full(high.shape, -1, dtype=int)
    coloured = (saturation > 0.6) & (high > 0.12)
    for k, name in enumerate(LABELS[:-1]):
        distance = numpy.abs((hue - COLOURS[name] + 180.0) % 360.0 - 180.0)
        labels[coloured & (distance < 12.0)] = k
    labels[(saturation < 0.1) & (low > 0.8)] = len(LABELS) - 1
    return labels


LABELS = list(COLOURS) + ["white"]


class RvizDisplays(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("rviz_displays_test")
        cls.rviz = HeadlessRviz(os.path.join(HERE, "displays.rviz"))
        cls.rviz.start()
        cls.publishers = {}
        cls.items = scene()
        classes = {PointStamped: "point", PointPairStamped: "point_pair", LineStamped: "line", CircleStamped: "circle",
                   PlaneStamped: "plane", SphereStamped: "sphere", MultivectorStamped: "multivector", PrimitivesStamped: "primitives"}
        for message_class, topic in classes.items():
            cls.publishers[topic] = rospy.Publisher("/test/" + topic, message_class, queue_size=10, latch=True)
        # rviz is ready when every display has subscribed.
        deadline = time.time() + 40
        while time.time() < deadline and not all(p.get_num_connections() for p in cls.publishers.values()):
            if not cls.rviz.alive():
                break
            time.sleep(0.2)

    @classmethod
    def tearDownClass(cls):
        cls.rviz.stop()

    def log(self):
        return self.rviz.log_text()

    def test_1_every_display_loads_and_subscribes(self):
        self.assertTrue(self.rviz.alive(), "rviz exited:\n" + self.log())
        missing = [t for t, p in self.publishers.items() if not p.get_num_connections()]
        self.assertEqual(missing, [], "displays that did not subscribe:\n" + self.log())
        for failure in ("PluginlibFactory", "failed to load", "Failed to load", "could not be loaded"):
            self.assertNotIn(failure, self.log())
        # The frame-rate display publishes what rviz renders.
        rate = rospy.wait_for_message("/rviz_frame_rate", Float32, timeout=20).data
        self.assertGreater(rate, 1.0)

    def test_2_each_colour_is_where_its_primitive_projects_and_nowhere_else(self):
        for topic, message, _, _, _ in self.items:
            self.publishers[topic].publish(message)
        # Software rendering: retry until the picture is complete (or report the last one).
        failures = None
        for attempt in range(6):
            time.sleep(1.5)
            width, height, data = self.rviz.capture(os.path.join(self.rviz.directory, "displays.png"))
            failures = self.check(numpy.frombuffer(data, dtype=numpy.uint8).reshape(height, width, 3))
            if not failures:
                break
        self.assertEqual(failures, [], "screenshot %s" % os.path.join(self.rviz.directory, "displays.png"))

    def check(self, pixels):
        labels = classify(pixels)
        found = {}
        for k, name in enumerate(LABELS):
            ys, xs = numpy.nonzero(labels == k)
            found[name] = (xs, ys)
        failures = []
        # Where the world origin is on the screen: the median over all primitives of measured minus
        # expected centroid (one misplaced primitive cannot move it).
        offsets = []
        expected = {}
        for _, _, colour, footprint, _ in self.items:
            if footprint is None:
                continue
            cx, cy, hw, hh = footprint
            expected[colour] = (cx * SCALE, -cy * SCALE, hw * SCALE, hh * SCALE)
            xs, ys = found[colour]
            if len(xs) == 0:
                failures.append("%s: no pixel of this colour" % colour)
                continue
            offsets.append((xs.mean() - cx * SCALE, ys.mean() + cy * SCALE))
        if failures:
            return failures
        ox = float(numpy.median([o[0] for o in offsets]))
        oy = float(numpy.median([o[1] for o in offsets]))
        x0, x1, y0, y1 = render_area(pixels.shape[1], pixels.shape[0], pixels.tobytes())
        if abs(ox - (x0 + x1) / 2) > 3 or abs(oy - (y0 + y1) / 2) > 3:
            failures.append("the origin projects to (%.0f, %.0f), not to the centre of the render area [%d, %d] x [%d, %d]" % (
                ox, oy, x0, x1, y0, y1))
        for _, _, colour, footprint, coverage in self.items:
            if footprint is None:
                continue
            ex, ey, hw, hh = expected[colour]
            xs, ys = found[colour]
            x0, x1, y0, y1 = ox + ex - hw, ox + ex + hw, oy + ey - hh, oy + ey + hh
            inside = (xs >= x0 - MARGIN) & (xs <= x1 + MARGIN) & (ys >= y0 - MARGIN) & (ys <= y1 + MARGIN)
            if (~inside).sum() > 0.002 * len(xs) + 2:
                failures.append("%s: %d of %d pixels outside [%.0f, %.0f] x [%.0f, %.0f], e.g. at (%d, %d)" % (
                    colour, (~inside).sum(), len(xs), x0, x1, y0, y1, xs[~inside][0], ys[~inside][0]))
            box = (x1 - x0 + 1) * (y1 - y0 + 1)
            if inside.sum() < coverage * box:
                failures.append("%s: covers %d pixels of its %.0f-pixel box, expected at least %.0f%%" % (
                    colour, inside.sum(), box, 100 * coverage))
            # Its extent is the footprint's: a primitive drawn too small or too large fails here.
            width, height = xs[inside].max() - xs[inside].min() + 1, ys[inside].max() - ys[inside].min() + 1
            if abs(width - 2 * hw) > MARGIN or abs(height - 2 * hh) > MARGIN:
                failures.append("%s: %d x %d pixels, its footprint is %.0f x %.0f" % (colour, width, height, 2 * hw, 2 * hh))
            dx, dy = xs.mean() - (ox + ex), ys.mean() - (oy + ey)
            if abs(dx) > 2.5 or abs(dy) > 2.5:
                failures.append("%s: centred %.1f, %.1f pixels off where it projects" % (colour, dx, dy))
        # The mixed message: a white point at (0.5, -2.2) and a white sphere at (3.5, -2.2), nothing else white.
        xs, ys = found["white"]
        for cx, cy, radius in ((0.5, -2.2, 0.25), (3.5, -2.2, 0.5)):
            px, py, pr = ox + cx * SCALE, oy - cy * SCALE, radius * SCALE
            near = (xs - px) ** 2 + (ys - py) ** 2 <= (pr + MARGIN) ** 2
            # Lit from the camera, a white sphere is white only towards its middle.
            if near.sum() < 0.2 * numpy.pi * pr * pr:
                failures.append("white: only %d pixels in the disc of radius %.0f at (%.0f, %.0f)" % (near.sum(), pr, px, py))
        far = numpy.ones(len(xs), dtype=bool)
        for cx, cy, radius in ((0.5, -2.2, 0.25), (3.5, -2.2, 0.5)):
            far &= (xs - (ox + cx * SCALE)) ** 2 + (ys - (oy - cy * SCALE)) ** 2 > (radius * SCALE + MARGIN) ** 2
        # The menu bar, toolbar and borders of the window are light grey-white too: only the render area counts.
        x0, x1, y0, y1 = render_area(pixels.shape[1], pixels.shape[0], pixels.tobytes())
        far &= (xs > x0) & (xs < x1) & (ys > y0) & (ys < y1)
        if far.sum() > 10:
            failures.append("white: %d pixels away from the mixed message's primitives, e.g. at (%d, %d)" % (
                far.sum(), xs[far][0], ys[far][0]))
        return failures

    def test_3_invalid_messages_leave_rviz_running_with_an_error_status(self):
        header = Header(frame_id="world")
        self.publishers["sphere"].publish(SphereStamped(header, Sphere(point(0, 0), float("nan"))))
        self.publishers["line"].publish(LineStamped(header, Line(point(0, 0), Vector3(0, 0, 0))))
        self.publishers["multivector"].publish(MultivectorStamped(header, Multivector([40], [1.0])))
        self.publishers["point"].publish(PointStamped(Header(frame_id="no_such_frame"), Point(point(0, 0))))
        deadline = time.time() + 15
        expected = ["display 'Sphere': Message: not drawn: gafro_msgs/Sphere.radius: expected a finite number",
                    "display 'Line': Message: not drawn: gafro_msgs/Line.direction: expected a non-zero vector",
                    "display 'Multivector': Message: not drawn: gafro_msgs/Multivector: blades[0] is 40"]
        while time.time() < deadline and not all(e in self.log() for e in expected):
            time.sleep(0.3)
        for e in expected:
            self.assertIn(e, self.log())
        time.sleep(1.0)
        self.assertTrue(self.rviz.alive(), "rviz exited:\n" + self.log())
        # What was drawn before stays drawn.
        width, height, data = self.rviz.capture()
        labels = classify(numpy.frombuffer(data, dtype=numpy.uint8).reshape(height, width, 3))
        for name in ("magenta", "green", "orange", "red"):
            self.assertGreater((labels == LABELS.index(name)).sum(), 100, name)


if __name__ == "__main__":
    rostest.rosrun("gafro_rviz_plugins", "rviz_displays", RvizDisplays)
