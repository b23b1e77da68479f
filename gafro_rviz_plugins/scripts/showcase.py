#!/usr/bin/env python3
"""Example scenes for each gafro display: what scripts/make_screenshots.sh pictures.

  showcase.py config KIND OUTPUT.rviz   an rviz config with a grid and the KIND display on /showcase/KIND
  showcase.py publish KIND              publishes KIND's scene twice a second until interrupted
  showcase.py kinds                     the kinds: point point_pair line circle plane sphere multivector primitives
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import conformal  # noqa: E402

DISPLAYS = {
    # kind: (display class, message class name, colour, extra properties)
    "point": ("Point", "PointStamped", "230; 40; 40", {"Point Size": 0.15}),
    "point_pair": ("PointPair", "PointPairStamped", "240; 200; 0", {"Point Size": 0.14, "Line Width": 0.03}),
    "line": ("Line", "LineStamped", "40; 200; 60", {"Line Length": 3, "Line Width": 0.02}),
    "circle": ("Circle", "CircleStamped", "0; 200; 220", {"Line Width": 0.02, "Resolution": 96}),
    "plane": ("Plane", "PlaneStamped", "60; 90; 240", {"Plane Size": 1.4, "Alpha": 0.75}),
    "sphere": ("Sphere", "SphereStamped", "200; 40; 200", {"Resolution": 64}),
    "multivector": ("Multivector", "MultivectorStamped", "255; 140; 0", {"Line Width": 0.02, "Resolution": 64}),
    "primitives": ("Primitives", "PrimitivesStamped", "230; 230; 230", {"Point Size": 0.14, "Line Length": 2.5, "Line Width": 0.02,
                                                                       "Plane Size": 2.6, "Resolution": 64, "Alpha": 0.9}),
}


def config(kind, path):
    cls, _, colour, extra = DISPLAYS[kind]
    history = len(scene(kind))
    properties = "".join("      %s: %s\n" % item for item in extra.items() if item[0] != "Alpha")
    alpha = extra.get("Alpha", 1)
    with open(path, "w") as f:
        f.write("""Panels: []
Visualization Manager:
  Class: ""
  Displays:
    - Class: rviz/Grid
      Name: Grid
      Enabled: true
      Cell Size: 0.5
      Plane Cell Count: 12
      Color: 160; 160; 164
      Alpha: 0.5
      Value: true
    - Class: gafro_rviz_plugins/%s
      Name: %s
      Enabled: true
      Topic: /showcase/%s
      Color: %s
      Alpha: %s
      History Length: %d
%s      Value: true
  Enabled: true
  Global Options:
    Background Color: 48; 48; 48
    Fixed Frame: world
    Frame Rate: 30
  Name: root
  Tools: []
  Value: true
  Views:
    Current:
      Class: rviz/Orbit
      Distance: 5.5
      Focal Point:
        X: 0
        Y: 0
        Z: 0.5
      Pitch: 0.45
      Yaw: 0.6
      Target Frame: <Fixed Frame>
      Value: Orbit (rviz)
Window Geometry:
  Height: 768
  Width: 1024
  X: 0
  Y: 0
  Hide Left Dock: true
  Hide Right Dock: true
""" % (cls, cls, kind, colour, alpha, history, properties))


def scene(kind):
    """The messages (payloads) of KIND's scene, in metres."""
    from geometry_msgs.msg import Point as P, Vector3 as V
    from gafro_msgs.msg import Circle, Line, Multivector, Plane, Point, PointPair, Primitives, Sphere

    def unit(x, y, z):
        n = math.sqrt(x * x + y * y + z * z)
        return V(x / n, y / n, z / n)

    if kind == "point":
        return [Point(P(math.cos(t), math.sin(t), 0.1 + 0.12 * t)) for t in (k * 0.6 for k in range(12))]
    if kind == "point_pair":
        return [PointPair(P(-1.2, -0.6, 0.3), P(-0.4, -1.2, 1.1)), PointPair(P(0.4, 0.9, 0.3), P(1.1, -0.3, 0.6)),
                PointPair(P(-1.0, 1.0, 1.4), P(0.2, 1.4, 1.4))]
    if kind == "line":
        return [Line(P(0, 0, 0.5), V(1, 0, 0)), Line(P(0, 0, 0.5), V(0, 1, 0)), Line(P(0.6, -0.6, 0.0), unit(0, 0.3, 1))]
    if kind == "circle":
        return [Circle(P(0, 0, 0.3), V(0, 0, 1), 1.0), Circle(P(0, 0, 0.8), V(1, 0, 0), 0.6), Circle(P(0.3, 0.3, 1.3), unit(1, 1, 1), 0.35)]
    if kind == "plane":
        return [Plane(unit(1, 0, 1), 0.6), Plane(unit(0.2, 1, 0.2), -0.5)]
    if kind == "sphere":
        return [Sphere(P(0, 0, 0.6), 0.6), Sphere(P(1.1, -0.6, 0.35), 0.35), Sphere(P(-0.8, 1.0, 0.25), 0.25)]
    if kind == "multivector":
        # A circle through three points and a sphere through four, as multivectors (grades 3 and 4).
        circle = conformal.join((1.0, 0.0, 0.2), (0.0, 1.0, 0.2), (-1.0, 0.0, 0.2))
        sphere = conformal.join((0.5, 0.0, 0.8), (0.0, 0.5, 0.8), (-0.5, 0.0, 0.8), (0.0, 0.0, 1.3))
        return [Multivector(*conformal.blades_and_values(m)) for m in (circle, sphere)]
    if kind == "primitives":
        return [Primitives(points=[Point(P(0.9, -0.9, 0.2))], point_pairs=[PointPair(P(-1.0, -0.8, 0.2), P(-0.4, -1.1, 0.7))],
                           lines=[Line(P(0, 0, 1.6), V(1, 0, 0))], circles=[Circle(P(0, 0, 0.05), V(0, 0, 1), 1.3)],
                           planes=[Plane(unit(0.6, 0.8, 0), -1.3)], spheres=[Sphere(P(0, 0, 0.6), 0.5)])]
    raise SystemExit("unknown kind %r: expected one of %s" % (kind, " ".join(DISPLAYS)))


def publish(kind):
    import rospy
    import gafro_msgs.msg
    from std_msgs.msg import Header
    _, message_class, _, _ = DISPLAYS[kind]
    stamped = getattr(gafro_msgs.msg, message_class)
    rospy.init_node("showcase_" + kind)
    publisher = rospy.Publisher("/showcase/" + kind, stamped, queue_size=100, latch=False)
    messages = scene(kind)
    rate = rospy.Rate(2)
    while not rospy.is_shutdown():
        for payload in messages:
            publisher.publish(stamped(Header(frame_id="world", stamp=rospy.Time.now()), payload))
        rate.sleep()


def main():
    if len(sys.argv) >= 2 and sys.argv[1] == "kinds":
        print(" ".join(DISPLAYS))
    elif len(sys.argv) == 4 and sys.argv[1] == "config":
        config(sys.argv[2], sys.argv[3])
    elif len(sys.argv) == 3 and sys.argv[1] == "publish":
        publish(sys.argv[2])
    else:
        raise SystemExit(__doc__)


if __name__ == "__main__":
    main()
