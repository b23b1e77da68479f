#!/usr/bin/env python3
"""Converts a URDF robot description into gafro's YAML robot file (schema: gafro/robots/README.md).

Kinematics and inertias are copied as they are: joint origins (xyz, rpy), axes exactly as written (no
mirroring), limits, and each link's inertial block (origin, mass, inertia). Visual geometry is kept when it
is a primitive (box, cylinder, sphere) or a mesh reference.

usage: urdf_to_yaml.py robot.urdf robot.yaml
"""
import sys
import xml.etree.ElementTree as ET


def floats(text, count, where):
    values = [float(v) for v in (text or "").split()]
    if len(values) != count:
        raise SystemExit(f"{where}: expected {count} numbers, got '{text}'")
    return values


def origin(element, where):
    o = element.find("origin") if element is not None else None
    if o is None:
        return [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]
    return floats(o.get("xyz", "0 0 0"), 3, where + "/origin xyz"), floats(o.get("rpy", "0 0 0"), 3, where + "/origin rpy")


def fmt(values):
    return "[" + ", ".join(repr(float(v)) for v in values) + "]"


def main(source, target):
    root = ET.parse(source).getroot()
    out = [f"# Generated from {source.split('/')[-1]} by gafro/tools/urdf_to_yaml.py.", f"name: {root.get('name')}", "links:"]
    for link in root.findall("link"):
        name = link.get("name")
        out.append(f"  - name: {name}")
        inertial = link.find("inertial")
        if inertial is not None:
            xyz, rpy = origin(inertial, f"link {name} inertial")
            mass = float(inertial.find("mass").get("value"))
            i = inertial.find("inertia")
            tensor = [float(i.get(k, "0")) for k in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")]
            out += ["    inertial:", f"      origin: {{xyz: {fmt(xyz)}, rpy: {fmt(rpy)}}}", f"      mass: {mass!r}",
                    f"      inertia: {fmt(tensor)}"]
        visual = link.find("visual")
        if visual is not None and visual.find("geometry") is not None:
            geometry = visual.find("geometry")[0]
            xyz, rpy = origin(visual, f"link {name} visual")
            out += ["    visual:", f"      origin: {{xyz: {fmt(xyz)}, rpy: {fmt(rpy)}}}", f"      type: {geometry.tag}"]
            for key, value in sorted(geometry.attrib.items()):
                out.append(f"      {key}: {value!r}" if key != "size" else f"      size: {fmt(floats(value, 3, name + ' box size'))}")
    out.append("joints:")
    for joint in root.findall("joint"):
        name = joint.get("name")
        xyz, rpy = origin(joint, f"joint {name}")
        out += [f"  - name: {name}", f"    type: {joint.get('type')}", f"    parent: {joint.find('parent').get('link')}",
                f"    child: {joint.find('child').get('link')}", f"    origin: {{xyz: {fmt(xyz)}, rpy: {fmt(rpy)}}}"]
        if joint.get("type") != "fixed":
            axis = joint.find("axis")
            out.append(f"    axis: {fmt(floats(axis.get('xyz') if axis is not None else '1 0 0', 3, name + ' axis'))}")
        limit = joint.find("limit")
        if limit is not None and joint.get("type") in ("revolute", "prismatic"):
            keys = [k for k in ("lower", "upper", "velocity", "effort") if limit.get(k) is not None]
            out.append("    limits: {" + ", ".join(f"{k}: {float(limit.get(k))!r}" for k in keys) + "}")
    with open(target, "w") as f:
        f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        raise SystemExit(__doc__)
    main(sys.argv[1], sys.argv[2])
