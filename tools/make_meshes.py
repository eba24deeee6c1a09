#!/usr/bin/python3
"""Writes the meshes the studio's 3D view shows: a simple wearer arm and the arm-borne parts of
the three seed devices, as Wavefront OBJ in millimetres, into assets/meshes/ (or DIR).

    tools/make_meshes.py [DIR]        write the meshes (default: assets/meshes of this repo)
    tools/make_meshes.py --check DIR  write them to a temporary directory and compare them with
                                      DIR byte for byte; exit 1 naming every file that differs

Python's standard library only, no downloads. Every mesh is closed and outward oriented
(counter-clockwise seen from outside), with shared vertices and no normals, so a loader that
merges identical vertices finds every edge used twice.

Frame of every mesh (the ROM frame 0 of core/rom with the arm hanging): z down along the
hanging arm, y forward, x towards the body's midline (the right arm). Each part's origin is
the point it turns about: the shoulder centre for the upper arm and the exoskeleton's parts,
the elbow for the forearm, the wrist for the hand. Lengths are those of the reference wearer
(1.75 m, Winter's table: upper arm 0.186 H, forearm 0.146 H, hand 0.108 H); the view scales a
segment along z to the wearer's own length. Dimensions the papers give are cited below; the
others are assumptions (docs/decisions.md D-ASSET-1 to D-ASSET-4).
"""

import filecmp
import math
import os
import sys
import tempfile

REF_STATURE_M = 1.75
UPPER_ARM_MM = 0.186 * REF_STATURE_M * 1000.0
FOREARM_MM = 0.146 * REF_STATURE_M * 1000.0
HAND_MM = 0.108 * REF_STATURE_M * 1000.0
AROUND = 32  # facets around a round section


class Mesh:
    def __init__(self):
        self.v = []
        self.f = []

    def add(self, other):
        base = len(self.v)
        self.v += other.v
        self.f += [(a + base, b + base, c + base) for a, b, c in other.f]
        return self

    def moved(self, dx, dy, dz):
        m = Mesh()
        m.v = [(x + dx, y + dy, z + dz) for x, y, z in self.v]
        m.f = list(self.f)
        return m

    def rotated_x(self, deg):
        """Turned about the x axis (right hand) by deg."""
        c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
        m = Mesh()
        m.v = [(x, c * y - s * z, s * y + c * z) for x, y, z in self.v]
        m.f = list(self.f)
        return m

    def rotated_y(self, deg):
        c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
        m = Mesh()
        m.v = [(c * x + s * z, y, -s * x + c * z) for x, y, z in self.v]
        m.f = list(self.f)
        return m


def ring_loft(sections, n=AROUND, closed_ends=True):
    """A solid through elliptic sections (z, rx, ry, cx, cy) in increasing z, capped at both
    ends with a centre vertex. Outward: the side quads and the caps turn counter-clockwise seen
    from outside."""
    m = Mesh()
    for z, rx, ry, cx, cy in sections:
        for i in range(n):
            a = 2.0 * math.pi * i / n
            m.v.append((cx + rx * math.cos(a), cy + ry * math.sin(a), z))
    for k in range(len(sections) - 1):
        for i in range(n):
            j = (i + 1) % n
            a, b = k * n + i, k * n + j
            c, d = (k + 1) * n + j, (k + 1) * n + i
            # a -> b turns about +z, a -> d goes to +z: (a, b, c) is counter-clockwise seen
            # from outside (its normal (b - a) x (d - a) points away from the axis).
            m.f.append((a, b, c))
            m.f.append((a, c, d))
    if closed_ends:
        z0, _, _, cx0, cy0 = sections[0]
        z1, _, _, cx1, cy1 = sections[-1]
        top = len(m.v)
        m.v.append((cx0, cy0, z0))
        bottom = len(m.v)
        m.v.append((cx1, cy1, z1))
        last = (len(sections) - 1) * n
        for i in range(n):
            j = (i + 1) % n
            m.f.append((top, j, i))  # faces -z
            m.f.append((bottom, last + i, last + j))  # faces +z
    return m


def tube(r_in, r_out, z0, z1, n=AROUND):
    """A closed annular tube about z from z0 to z1 (a cuff, a ring)."""
    m = Mesh()
    for z in (z0, z1):
        for r in (r_out, r_in):
            for i in range(n):
                a = 2.0 * math.pi * i / n
                m.v.append((r * math.cos(a), r * math.sin(a), z))
    o0, i0, o1, i1 = 0, n, 2 * n, 3 * n
    for i in range(n):
        j = (i + 1) % n
        m.f += [(o0 + i, o0 + j, o1 + j), (o0 + i, o1 + j, o1 + i)]  # outer wall, outward
        m.f += [(i0 + i, i1 + i, i1 + j), (i0 + i, i1 + j, i0 + j)]  # inner wall, towards axis
        m.f += [(o0 + i, i0 + i, i0 + j), (o0 + i, i0 + j, o0 + j)]  # end at z0, faces -z
        m.f += [(o1 + i, o1 + j, i1 + j), (o1 + i, i1 + j, i1 + i)]  # end at z1, faces +z
    return m


def box(x0, x1, y0, y1, z0, z1):
    m = Mesh()
    m.v = [(x, y, z) for z in (z0, z1) for y in (y0, y1) for x in (x0, x1)]
    # vertex index = 4 * (z is z1) + 2 * (y is y1) + (x is x1)
    m.f = [
        (0, 2, 3), (0, 3, 1),  # z0, faces -z
        (4, 5, 7), (4, 7, 6),  # z1, faces +z
        (0, 1, 5), (0, 5, 4),  # y0, faces -y
        (2, 6, 7), (2, 7, 3),  # y1, faces +y
        (0, 4, 6), (0, 6, 2),  # x0, faces -x
        (1, 3, 7), (1, 7, 5),  # x1, faces +x
    ]
    return m


def cylinder_x(radius, x0, x1, cy=0.0, cz=0.0, n=AROUND):
    """A solid cylinder about an axis parallel to x (a hinge, a pulley, a cam disc)."""
    c = ring_loft([(x0, radius, radius, -cz, cy), (x1, radius, radius, -cz, cy)], n)
    # built about z, then turned so that z -> x: (x, y, z) -> (z, y, -x)
    return c.rotated_y(90.0)


# --- the wearer (reference 1.75 m): upper arm, forearm, hand and, for orientation, the trunk ---
def upper_arm():
    # Radii: D-ASSET-1 (about 30 cm round at the biceps, 25 cm above the elbow).
    return ring_loft([
        (0.0, 42.0, 44.0, 0.0, 0.0),
        (40.0, 48.0, 50.0, 0.0, 0.0),
        (UPPER_ARM_MM * 0.45, 46.0, 48.0, 0.0, 0.0),
        (UPPER_ARM_MM, 38.0, 36.0, 0.0, 0.0),
    ])


def forearm():
    return ring_loft([
        (0.0, 36.0, 34.0, 0.0, 0.0),
        (FOREARM_MM * 0.3, 40.0, 36.0, 0.0, 0.0),
        (FOREARM_MM, 28.0, 20.0, 0.0, 0.0),
    ])


def hand():
    # A flat paddle, its palm facing the body's midline (x) when the arm hangs.
    return ring_loft([
        (0.0, 18.0, 28.0, 0.0, 0.0),
        (HAND_MM * 0.55, 16.0, 45.0, 0.0, 4.0),
        (HAND_MM, 10.0, 38.0, 0.0, 6.0),
    ])


def trunk():
    # The right half of a trunk, shoulder centre at the origin: D-ASSET-1.
    return box(25.0, 200.0, -110.0, 90.0, -40.0, 520.0)


# --- the devices' arm-borne parts -------------------------------------------------------------
CUFF_FROM_MM, CUFF_TO_MM = 135.0, 185.0  # 50 mm wide around D_user = 160 mm (core/rom default)
ARM_SURFACE_AT_CUFF_MM = 47.5  # the upper arm's radius there (upper_arm(), mean of rx, ry)


def cuff():
    # D-ASSET-2: 2.5 mm PA12 shell with 3 mm of padding room: about 0.04 kg.
    r_in = ARM_SURFACE_AT_CUFF_MM + 3.0
    return tube(r_in, r_in + 2.5, CUFF_FROM_MM, CUFF_TO_MM)


def arm_link():
    # D-ASSET-2: an aluminium bar 18 x 5 mm from the shoulder joint to the cuff, on the arm's
    # outer side (-x), about 0.04 kg: with the cuff the 0.08 kg of seed 000.
    x_out = -(ARM_SURFACE_AT_CUFF_MM + 5.5)
    return box(x_out - 5.0, x_out, -9.0, 9.0, -10.0, CUFF_TO_MM - 10.0)


def shoulder_hinge():
    # Seed 000: the shoulder hinge's cable wheel, r_0 = 25 mm (50 mm diameter); 12 mm wide
    # (D-ASSET-3), beside the link on the outer side.
    x_out = -(ARM_SURFACE_AT_CUFF_MM + 10.5)
    return cylinder_x(25.0, x_out - 12.0, x_out)


def cam():
    # Seed 000's eccentric cam on the back with the preset's geometry (assets/presets/
    # spring_cam.json: r = 10.5 mm, dr = 25 mm): a disc of radius r whose centre is dr from the
    # axis it turns about (the origin), 8 mm thick (D-ASSET-3). dr > r puts the axis outside the
    # disc (a disc on a crank); the crank is left out so that the solid stays one closed shell.
    return cylinder_x(10.539, -4.0, 4.0, cy=25.0)


def pulley_housing():
    # Seeds 001/002: the generator's carbon-fibre shell around the sagittal F/E joint, holding
    # pulleys 3-6 and the guide rail r_2 = 40 mm from the joint; 110 x 70 x 24 mm (D-ASSET-4),
    # on the outer side of the shoulder, centred on the joint.
    x_out = -(ARM_SURFACE_AT_CUFF_MM + 10.5)
    return box(x_out - 24.0, x_out, -45.0, 65.0, -50.0, 20.0)


def pulley():
    # Seeds 001/002: pulley 2 on the shoulder bending linkage, radius 7 mm, r_1 = 20 mm from the
    # joint O along the link, 6 mm wide (D-ASSET-4), outside the shell.
    x_out = -(ARM_SURFACE_AT_CUFF_MM + 34.5)
    return cylinder_x(7.0, x_out - 6.0, x_out, cz=20.0)


def drive_housing():
    # Seed 002: Maxon EC-max 16 with the GP 22 S gearhead and the ball screw, a Ø 22 mm body
    # about 90 mm long (D-ASSET-4), behind the shell.
    # along the joint's axis of the hanging arm (z), behind the shell.
    x_c = -(ARM_SURFACE_AT_CUFF_MM + 22.5)
    return ring_loft([(-60.0, 11.0, 11.0, x_c, -58.0), (30.0, 11.0, 11.0, x_c, -58.0)])


MESHES = {
    "wearer/upper_arm.obj": upper_arm,
    "wearer/forearm.obj": forearm,
    "wearer/hand.obj": hand,
    "wearer/trunk.obj": trunk,
    "spring_cam/cuff.obj": cuff,
    "spring_cam/arm_link.obj": arm_link,
    "spring_cam/shoulder_hinge.obj": shoulder_hinge,
    "spring_cam/cam.obj": cam,
    "pulley/cuff.obj": cuff,
    "pulley/arm_link.obj": arm_link,
    "pulley/pulley_housing.obj": pulley_housing,
    "pulley/pulley.obj": pulley,
    "motorised/drive_housing.obj": drive_housing,
}


def obj_text(name, mesh):
    lines = ["# Exo Studio: %s, written by tools/make_meshes.py (do not edit by hand)" % name,
             "# units: mm; frame: z down the hanging arm, y forward, x towards the midline",
             "o %s" % name.rsplit(".", 1)[0].replace("/", "_")]
    for x, y, z in mesh.v:
        lines.append("v %.4f %.4f %.4f" % (x + 0.0, y + 0.0, z + 0.0))
    for a, b, c in mesh.f:
        lines.append("f %d %d %d" % (a + 1, b + 1, c + 1))
    return "\n".join(lines).replace("-0.0000", "0.0000") + "\n"


def write_all(out_dir):
    for name, make in sorted(MESHES.items()):
        path = os.path.join(out_dir, name)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w", encoding="ascii", newline="\n") as f:
            f.write(obj_text(name, make()))


def main(argv):
    if len(argv) == 3 and argv[1] == "--check":
        committed = argv[2]
        with tempfile.TemporaryDirectory() as tmp:
            write_all(tmp)
            bad = []
            for name in sorted(MESHES):
                theirs = os.path.join(committed, name)
                if not os.path.isfile(theirs):
                    bad.append("%s: missing from %s" % (name, committed))
                elif not filecmp.cmp(os.path.join(tmp, name), theirs, shallow=False):
                    bad.append("%s: differs from the script's output" % name)
            for root, _, files in os.walk(committed):
                for f in files:
                    rel = os.path.relpath(os.path.join(root, f), committed).replace(os.sep, "/")
                    if rel.endswith(".obj") and rel not in MESHES:
                        bad.append("%s: not written by the script" % rel)
        for line in bad:
            print("make_meshes --check: " + line, file=sys.stderr)
        if bad:
            print("make_meshes --check: run tools/make_meshes.py to rewrite assets/meshes",
                  file=sys.stderr)
            return 1
        print("make_meshes --check: %d meshes match" % len(MESHES))
        return 0
    if len(argv) > 2 or (len(argv) == 2 and argv[1].startswith("-")):
        print(__doc__.strip().split("\n\n")[1], file=sys.stderr)
        return 2
    here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    out = argv[1] if len(argv) == 2 else os.path.join(here, "assets", "meshes")
    write_all(out)
    print("make_meshes: wrote %d meshes to %s" % (len(MESHES), out))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
