#!/usr/bin/env python3
"""Writes the seed corpora of the fuzz targets into fuzz/corpus/<target>/ (run by scripts/run_fuzzers.sh when a
seed directory is empty): the shipped and test robot files for the loaders, the shipped primitive list, and
messages serialised with ROS's Python serialisation (genpy) for the message readers, with the values the
message tests use (valid ones, degenerate ones, NaN)."""

import glob
import io
import math
import os
import shutil
import sys

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(here)


def corpus(name):
    path = os.path.join(here, "corpus", name)
    os.makedirs(path, exist_ok=True)
    return path


def copy_files(patterns, target):
    out = corpus(target)
    for pattern in patterns:
        for f in sorted(glob.glob(os.path.join(root, pattern))):
            shutil.copy(f, os.path.join(out, os.path.basename(f)))


def serialised(message):
    buffer = io.BytesIO()
    message.serialize(buffer)
    return buffer.getvalue()


def main():
    copy_files(["gafro/robots/*.yaml", "gafro/tests/robots/*.yaml"], "yaml_loader")
    copy_files(["gafro/robots/*.urdf", "gafro/tests/robots/*.urdf", "gafro/tests/robots/real/*.urdf"], "urdf_loader")
    lists = corpus("primitive_list")
    with open(os.path.join(root, "gafro_ros/config/primitives.yaml")) as f:
        text = f.read()
    # The file is a parameter map {primitives: [...]}: the list itself is what the publisher reads as text.
    body = text.split("primitives:", 1)[1] if "primitives:" in text else text
    open(os.path.join(lists, "shipped.yaml"), "w").write(body)
    open(os.path.join(lists, "readme.yaml"), "w").write("[{type: sphere, center: [0.5, 0, 0.4], radius: 0.1}]")
    open(os.path.join(lists, "every_kind.yaml"), "w").write(
        "[{type: point, position: [1, 2, 3]}, {type: point_pair, first: [0, 0, 0], second: [1, 0, 0]},"
        " {type: line, point: [0, 0, 0.3], direction: [1, 0, 0], topic: edge, frame: table},"
        " {type: circle, center: [0, 0, 1], normal: [0, 0, 1], radius: 0.2}, {type: plane, normal: [0, 0, 1], distance: 0.5},"
        " {type: multivector, blades: [0, 6], values: [1, 0.5], topic: m}]")

    try:
        import gafro_msgs.msg as G
        import geometry_msgs.msg as GM
        import sensor_msgs.msg as SM
    except ImportError as e:
        sys.exit(f"make_seeds.py: the message seeds need the workspace's Python messages (source devel/setup.bash): {e}")

    def v(x, y, z):
        return GM.Vector3(x, y, z)

    def p(x, y, z):
        return GM.Point(x, y, z)

    nan = math.nan
    kinds = {
        0: [G.Point(position=p(1, 2, 3)), G.Point(position=p(nan, 0, 0))],
        1: [G.PointPair(first=p(0, 0, 0), second=p(1, 0, 0)), G.PointPair(first=p(1, 1, 1), second=p(1, 1, 1))],
        2: [G.Line(point=p(0, 0, 0.3), direction=v(1, 0, 0)), G.Line(point=p(0, 0, 0), direction=v(0, 0, 0))],
        3: [G.Circle(center=p(0, 0, 1), normal=v(0, 0, 1), radius=0.2), G.Circle(center=p(0, 0, 1), normal=v(0, 0, 1), radius=-0.2)],
        4: [G.Plane(normal=v(0, 0, 1), distance=0.5), G.Plane(normal=v(0, 0, 0), distance=1)],
        5: [G.Sphere(center=p(0.5, 0, 0.4), radius=0.1), G.Sphere(center=p(0, 0, 0), radius=-1)],
        6: [G.Multivector(blades=[0, 6, 10, 12], values=[1, 0, 0, 0]), G.Multivector(blades=[0, 0], values=[1])],
        7: [G.Multivector(blades=[1, 2, 4, 8, 16], values=[1, 2, 3, 7, 1]), G.Multivector(blades=[40], values=[1])],
        8: [GM.Pose(position=p(0.4, 0.1, 0.5), orientation=GM.Quaternion(1, 0, 0, 0)), GM.Pose(orientation=GM.Quaternion(0, 0, 0, 0))],
        9: [GM.Transform(translation=v(1, 2, 3), rotation=GM.Quaternion(0, 0, 0.7071, 0.7071))],
        10: [GM.Twist(linear=v(1, 0, 0), angular=v(0, 0, 1))],
        11: [GM.Wrench(force=v(0, 0, -9.81), torque=v(0.1, 0, 0))],
        12: [SM.JointState(name=["a", "b", "c"], position=[0.1, 0.2, 0.3]), SM.JointState(name=["a"], position=[0.1, 0.2])],
    }
    messages = corpus("ros_messages")
    for kind, examples in kinds.items():
        for k, m in enumerate(examples):
            open(os.path.join(messages, f"kind{kind:02d}_{k}.bin"), "wb").write(bytes([kind]) + serialised(m))
    scenes = corpus("rviz_messages")
    everything = G.Primitives(points=kinds[0], point_pairs=kinds[1], lines=kinds[2], circles=kinds[3], planes=kinds[4], spheres=kinds[5],
                              multivectors=kinds[6] + kinds[7])
    open(os.path.join(scenes, "everything.bin"), "wb").write(serialised(everything))
    open(os.path.join(scenes, "empty.bin"), "wb").write(serialised(G.Primitives()))
    open(os.path.join(scenes, "spheres.bin"), "wb").write(serialised(G.Primitives(spheres=kinds[5])))


if __name__ == "__main__":
    main()
