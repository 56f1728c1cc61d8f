#!/usr/bin/env python3
"""Writes assets/robots/robin.urdf: Robin's torso, two KUKA LWR 4+ arms, two Schunk SDH-2
hands and the KIT head, from the figures in shared/design/robin-facts.md.

Usage: tools/gen_robin_urdf.py OUT.urdf      write the file
       tools/gen_robin_urdf.py --check FILE  exit 1 if FILE differs from what this writes
Frames: world x forward (towards the table and the user), y left, z up; metres, radians.
"""
import math
import sys

D = math.pi / 180.0

# LWR 4+: joint origins along the local z axis, axes, hard limits (deg), speeds (deg/s)
LWR_Z = [0.11, 0.2005, 0.20, 0.20, 0.20, 0.19, 0.078]
LWR_AXIS = ["0 0 1", "0 -1 0", "0 0 1", "0 1 0", "0 0 1", "0 -1 0", "0 0 1"]
LWR_LIMIT = [170, 120, 170, 120, 170, 120, 170]
LWR_SPEED = [110, 110, 128, 128, 204, 184, 184]
LWR_EFFORT = [176, 176, 100, 100, 100, 38, 38]

# SDH-2: finger bases on the corners of a 66 mm equilateral triangle (circumradius 38.1 mm)
# 74.5 mm above the palm; each proximal axis 16.5 mm above its base; links 86.5 and 68.5 mm
SDH_BASE_Z = 0.0745
SDH_RADIUS = 0.066 / math.sqrt(3.0)
SDH_KNUCKLE = 0.0165
SDH_PROX = 0.0865
SDH_DIST = 0.0685
SDH_SPEED = 90.0

out = []


def f(x):
    s = "%.12g" % x
    return "0" if s in ("-0", "") or abs(x) < 1e-15 else s


def cylinder(mass, r, length):
    """A solid cylinder along z from the link origin: (com z, ixx = iyy, izz) about the com."""
    return (length / 2.0, mass * (3 * r * r + length * length) / 12.0, mass * r * r / 2.0)


def box(mass, x, y, z, com_z):
    """A solid box centred at (0, 0, com_z): (com z, ixx, iyy, izz) about the com."""
    return (com_z, mass * (y * y + z * z) / 12.0, mass * (x * x + z * z) / 12.0,
            mass * (x * x + y * y) / 12.0)


def inertial(mass, model):
    """<inertial> from a model: ("cyl", r, length), ("box", x, y, z, com_z) or ("ball", r)."""
    if model[0] == "cyl":
        cz, ixy, izz = cylinder(mass, model[1], model[2])
        ixx = iyy = ixy
    elif model[0] == "box":
        cz, ixx, iyy, izz = box(mass, *model[1:])
    else:
        cz, ixx = 0.0, 2.0 * mass * model[1] * model[1] / 5.0
        iyy = izz = ixx
    return ('    <inertial><origin xyz="0 0 %s"/><mass value="%s"/><inertia ixx="%s" ixy="0" '
            'ixz="0" iyy="%s" iyz="0" izz="%s"/></inertial>' % (f(cz), f(mass), f(ixx), f(iyy), f(izz)))


def link(name, mesh=None, xyz="0 0 0", rpy="0 0 0", mass=None, collision=True, scale=None,
         model=("ball", 0.02)):
    out.append('  <link name="%s">' % name)
    if mesh:
        sc = ' scale="%s"' % scale if scale else ""
        geo = '<geometry><mesh filename="package://pilsim/assets/meshes/%s"%s/></geometry>' % (mesh, sc)
        out.append('    <visual><origin xyz="%s" rpy="%s"/>%s</visual>' % (xyz, rpy, geo))
        if collision:
            out.append('    <collision><origin xyz="%s" rpy="%s"/>%s</collision>' % (xyz, rpy, geo))
    if mass:
        out.append(inertial(mass, model))
    out.append("  </link>")


def joint(name, kind, parent, child, xyz="0 0 0", rpy="0 0 0", axis=None, lower=None,
          upper=None, velocity=None, effort=10.0, mimic=None):
    out.append('  <joint name="%s" type="%s">' % (name, kind))
    out.append('    <parent link="%s"/><child link="%s"/>' % (parent, child))
    out.append('    <origin xyz="%s" rpy="%s"/>' % (xyz, rpy))
    if axis:
        out.append('    <axis xyz="%s"/>' % axis)
    if kind == "revolute":
        out.append('    <limit lower="%s" upper="%s" velocity="%s" effort="%s"/>'
                   % (f(lower), f(upper), f(velocity), f(effort)))
    if mimic:
        out.append('    <mimic joint="%s" multiplier="%s" offset="0"/>' % mimic)
    out.append("  </joint>")


def arm(side, y_sign):
    p = side + "_"
    # the arms stand out of the shoulders pointing forward and 45 deg down, towards the table
    joint(p + "arm_mount", "fixed", "torso", p + "lwr_base",
          xyz="0.05 %s 1.25" % f(0.25 * y_sign), rpy="0 %s 0" % f(135.0 * D))
    link(p + "lwr_base", "lwr_base.glb", mass=2.0, model=("cyl", 0.07, LWR_Z[0]))
    parent = p + "lwr_base"
    for i in range(7):
        child = p + "link%d" % (i + 1)
        joint(p + "a%d" % (i + 1), "revolute", parent, child, xyz="0 0 %s" % f(LWR_Z[i]),
              axis=LWR_AXIS[i], lower=-LWR_LIMIT[i] * D, upper=LWR_LIMIT[i] * D,
              velocity=LWR_SPEED[i] * D, effort=LWR_EFFORT[i])
        # a solid cylinder of the LWR's 70 mm radius up to the next joint
        length = LWR_Z[i + 1] if i < 6 else 0.03
        link(child, "lwr_link%d.glb" % (i + 1), mass=2.0 if i < 6 else 0.3,
             model=("cyl", 0.07 if i < 6 else 0.04, length))
        parent = child
    # the SDH-2 sits on the flange
    joint(p + "sdh_mount", "fixed", p + "link7", p + "sdh_palm")
    link(p + "sdh_palm", "sdh_palm.glb", mass=1.0, model=("cyl", 0.05, SDH_BASE_Z))
    # the grasp frame, about 0.15 m from the wrist
    joint(p + "grasp_frame", "fixed", p + "sdh_palm", p + "grasp", xyz="0 0 0.15")
    link(p + "grasp")
    # fingers 1 and 3 at +-60 deg, finger 2 opposite; x of each base frame points inwards
    for k, phi in ((1, 60.0), (2, 180.0), (3, -60.0)):
        fp = p + "sdh_f%d_" % k
        x = SDH_RADIUS * math.cos(phi * D)
        y = SDH_RADIUS * math.sin(phi * D)
        yaw = (phi + 180.0) * D
        base = fp + "base"
        if k == 2:
            joint(fp + "base_joint", "fixed", p + "sdh_palm", base,
                  xyz="%s %s %s" % (f(x), f(y), f(SDH_BASE_Z)), rpy="0 0 %s" % f(yaw))
        else:
            # the 7th joint: fingers 1 and 3 turn about their base axes together (one motor)
            mimic = None if k == 1 else (p + "sdh_knuckle", "1")
            name = p + "sdh_knuckle" if k == 1 else fp + "knuckle"
            axis = "0 0 -1" if k == 1 else "0 0 1"
            joint(name, "revolute", p + "sdh_palm", base,
                  xyz="%s %s %s" % (f(x), f(y), f(SDH_BASE_Z)), rpy="0 0 %s" % f(yaw),
                  axis=axis, lower=0, upper=90 * D, velocity=SDH_SPEED * D, effort=5,
                  mimic=mimic)
        link(base, "sdh_knuckle.glb", mass=0.05, model=("cyl", 0.0125, SDH_KNUCKLE))
        joint(fp + "proximal_joint", "revolute", base, fp + "proximal",
              xyz="0 0 %s" % f(SDH_KNUCKLE), axis="0 1 0",
              lower=-90 * D, upper=90 * D, velocity=SDH_SPEED * D, effort=5)
        link(fp + "proximal", "sdh_proximal.glb", mass=0.1, model=("cyl", 0.01, SDH_PROX))
        joint(fp + "distal_joint", "revolute", fp + "proximal", fp + "distal",
              xyz="0 0 %s" % f(SDH_PROX), axis="0 1 0", lower=-90 * D, upper=90 * D,
              velocity=SDH_SPEED * D, effort=5)
        link(fp + "distal", "sdh_distal.glb", mass=0.08, model=("cyl", 0.01, SDH_DIST))
        joint(fp + "tip_frame", "fixed", fp + "distal", fp + "tip", xyz="0 0 %s" % f(SDH_DIST))
        link(fp + "tip")


def head():
    # the KIT head: neck lower pitch, roll, yaw, upper pitch (+-45 deg each); common eye tilt
    # (-30..45 deg) and independent eye pans (+-30 deg), 93 mm baseline
    joint("neck_mount", "fixed", "torso", "neck_base", xyz="0 0 1.3")
    link("neck_base", "kit_neck.glb", mass=0.5, model=("cyl", 0.04, 0.02))
    chain = [("neck_pitch_lower", "0 1 0", "0 0 0.02", "neck_link1"),
             ("neck_roll", "1 0 0", "0 0 0.04", "neck_link2"),
             ("neck_yaw", "0 0 1", "0 0 0.04", "neck_link3"),
             ("neck_pitch_upper", "0 1 0", "0 0 0.05", "head")]
    parent = "neck_base"
    for name, axis, xyz, child in chain:
        joint(name, "revolute", parent, child, xyz=xyz, axis=axis, lower=-45 * D, upper=45 * D,
              velocity=100 * D, effort=10)
        link(child, "kit_head.glb" if child == "head" else None, xyz="0 0 0.1", mass=0.5,
             model=("box", 0.2, 0.2, 0.2, 0.1) if child == "head" else ("ball", 0.03))
        parent = child
    joint("eyes_tilt", "revolute", "head", "eyes", xyz="0.09 0 0.12", axis="0 1 0",
          lower=-30 * D, upper=45 * D, velocity=200 * D, effort=2)
    link("eyes", mass=0.05, model=("ball", 0.02))
    for side, y in (("left", 0.0465), ("right", -0.0465)):
        joint(side + "_eye_pan", "revolute", "eyes", side + "_eye", xyz="0 %s 0" % f(y),
              axis="0 0 1", lower=-30 * D, upper=30 * D, velocity=200 * D, effort=1)
        link(side + "_eye", "kit_eye.glb", mass=0.02, collision=False, model=("ball", 0.015))
        # the wide-angle camera: optical z forward, x right, y down (OpenCV convention)
        joint(side + "_eye_camera_frame", "fixed", side + "_eye", side + "_eye_camera",
              rpy="%s 0 %s" % (f(-math.pi / 2), f(-math.pi / 2)))
        link(side + "_eye_camera")


def main():
    out.append('<?xml version="1.0"?>')
    out.append("<!-- Robin: torso, two KUKA LWR 4+ arms, two Schunk SDH-2 hands, the KIT head.")
    out.append("     Written by tools/gen_robin_urdf.py from shared/design/robin-facts.md;")
    out.append("     do not edit by hand. Limits are the hard ones; the usable ones are 10 deg")
    out.append("     inside (src/robot). Meshes are our own (tools/mesh_gen). -->")
    out.append('<robot name="robin">')
    # the torso: a 0.35 x 0.5 x 1.3 m box standing on the floor
    link("torso", "torso.glb", mass=50.0, model=("box", 0.35, 0.5, 1.3, 0.65))
    arm("left", 1)
    arm("right", -1)
    head()
    out.append("</robot>")
    return "\n".join(out) + "\n"


if __name__ == "__main__":
    text = main()
    if len(sys.argv) == 3 and sys.argv[1] == "--check":
        with open(sys.argv[2]) as fh:
            same = fh.read() == text
        if not same:
            print("%s differs from tools/gen_robin_urdf.py: regenerate it" % sys.argv[2])
        sys.exit(0 if same else 1)
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    with open(sys.argv[1], "w") as fh:
        fh.write(text)
