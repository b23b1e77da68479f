#!/usr/bin/env python3
"""Frames per second of rviz with gafro's displays under load, headless (Xvfb, Mesa's software GL).

Scenes: an empty one (the baseline); 1,000 spheres in one gafro_msgs/PrimitivesStamped; 1,000 spheres as
the history of a Sphere display (1,000 messages); 100 messages per second on one Sphere display. rviz's
frame-rate limit is raised to 60; the FrameRate display reports what is rendered. Starts its own ROS master
on a private port. Usage: measure_frame_rate.py [--seconds S]
"""
import argparse
import os
import random
import statistics
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from headless_rviz import HeadlessRviz  # noqa: E402

CONFIG = """Panels: []
Visualization Manager:
  Class: ""
  Displays:
    - {Class: rviz/Grid, Name: Grid, Enabled: true, Value: true}
    - {Class: gafro_rviz_plugins/Primitives, Name: Primitives, Enabled: true, Topic: /perf/primitives%(resolution)s, Value: true}
    - {Class: gafro_rviz_plugins/Sphere, Name: Sphere, Enabled: true, Topic: /perf/sphere, Queue Size: 1000, History Length: %(history)d%(resolution)s, Value: true}
    - {Class: gafro_rviz_plugins/FrameRate, Name: Frame rate, Enabled: true, Topic: /rviz_frame_rate, Window: 2, Value: true}
  Enabled: true
  Global Options: {Background Color: 48; 48; 48, Fixed Frame: world, Frame Rate: 60}
  Name: root
  Tools: []
  Value: true
  Views:
    Current: {Class: rviz/Orbit, Distance: 14, Focal Point: {X: 0, Y: 0, Z: 0}, Pitch: 0.5, Yaw: 0.8, Target Frame: <Fixed Frame>, Value: Orbit (rviz)}
Window Geometry: {Height: 768, Width: 1024, X: 0, Y: 0, Hide Left Dock: true, Hide Right Dock: true}
"""


def spheres(n, rng):
    from geometry_msgs.msg import Point
    from gafro_msgs.msg import Sphere
    return [Sphere(Point(rng.uniform(-4, 4), rng.uniform(-4, 4), rng.uniform(0, 3)), rng.uniform(0.05, 0.25)) for _ in range(n)]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--seconds", type=float, default=6.0, help="measuring time per scene")
    parser.add_argument("--resolution", type=int, help="the displays' Resolution (default: the displays' default)")
    args = parser.parse_args()
    port = 11396
    os.environ["ROS_MASTER_URI"] = "http://localhost:%d" % port
    roscore = subprocess.Popen(["roscore", "-p", str(port)], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        for _ in range(100):
            if subprocess.run(["rostopic", "list"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode == 0:
                break
            time.sleep(0.2)
        import rospy
        from std_msgs.msg import Float32, Header
        from gafro_msgs.msg import Primitives, PrimitivesStamped, SphereStamped
        rospy.init_node("measure_frame_rate", disable_signals=True)
        rng = random.Random(1)
        header = Header(frame_id="world")
        scenes = [
            ("empty scene", 1, lambda p, s: None, None),
            ("1,000 spheres in one Primitives message", 1,
             lambda p, s: p.publish(PrimitivesStamped(header, Primitives(spheres=spheres(1000, rng)))), None),
            ("1,000 spheres as the history of one Sphere display", 1000,
             lambda p, s: [s.publish(SphereStamped(header, x)) or time.sleep(0.001) for x in spheres(1000, rng)], None),
            ("100 messages per second on one Sphere display", 1, None, 100.0),
        ]
        results = []
        # One publisher per topic for all scenes (rospy shares them within a node): the latched Primitives
        # message of one scene must not reach the next scene's rviz, so each scene publishes its own.
        primitives = rospy.Publisher("/perf/primitives", PrimitivesStamped, queue_size=1, latch=True)
        sphere = rospy.Publisher("/perf/sphere", SphereStamped, queue_size=1000)
        for name, history, once, rate in scenes:
            directory = tempfile.mkdtemp()
            config = os.path.join(directory, "perf.rviz")
            with open(config, "w") as f:
                f.write(CONFIG % {"history": history, "resolution": ", Resolution: %d" % args.resolution if args.resolution else ""})
            with HeadlessRviz(config, debug=False) as rviz:
                primitives.publish(PrimitivesStamped(header, Primitives()))
                deadline = time.time() + 40
                while time.time() < deadline and not (primitives.get_num_connections() and sphere.get_num_connections()):
                    time.sleep(0.2)
                if once:
                    once(primitives, sphere)
                samples = []
                received = []
                subscriber = rospy.Subscriber("/rviz_frame_rate", Float32, lambda m: received.append(m.data))
                start = time.time()
                sent = 0
                while time.time() - start < 3.0 + args.seconds:
                    if rate:
                        sphere.publish(SphereStamped(header, spheres(1, rng)[0]))
                        sent += 1
                        time.sleep(1.0 / rate)
                    else:
                        time.sleep(0.05)
                    if time.time() - start > 3.0:  # the first seconds load and settle
                        samples.extend(received)
                    received.clear()
                subscriber.unregister()
                if not rviz.alive():
                    sys.exit("rviz exited during '%s':\n%s" % (name, rviz.log_text()))
                fps = statistics.median(samples) if samples else float("nan")
                results.append((name, fps, min(samples) if samples else float("nan")))
                print("%-55s median %5.1f fps, lowest %5.1f fps%s" % (name, results[-1][1], results[-1][2],
                      " (%.0f messages/s sent)" % (sent / (time.time() - start)) if rate else ""), flush=True)
    finally:
        roscore.terminate()
        roscore.wait()


if __name__ == "__main__":
    main()
