#!/usr/bin/env python3
"""Writes patch-built meshes with the defects real tools leave (run once; the outputs are committed).

The same box as make_box_files.py (x in [-1, 1], y in [-0.5, 0.5], draught 0.5 m: V = 1 m^3, wetted area
5 m^2, B = (0, 0, -0.25) m, waterplane 2 m^2, BMt = 1/6 m, BMl = 2/3 m), built of one patch per face with
node counts that do not match across the seams, as WAMIT, NEMOH and CAD exports are:
  box_tjunctions.gdf  WAMIT GDF, half hull (ISY = 1): T-junctions / hanging nodes on every seam, and every
                      vertex written with its own round-off of up to 4e-7 m per coordinate (welded on reading)
  box_cracks.dat      NEMOH, half hull (ISYM = 1): the same patches, the bow patch 2e-4 m short of the sides
                      and bottom (a crack along its three seams, and where its seams meet the waterline)
  cad_box.stl         ASCII STL of the closed box (z up to +0.5), each face triangulated on its own grid,
                      every triangle with its own three vertices (9 significant digits)
  box_hole.gdf        box_tjunctions.gdf without one bottom panel (a real hole: refused, naming the panel)
  higher_order.gdf    the header of a higher-order GDF (IGDEF = -11): refused as not supported
"""
import random

X0, X1, Y1, ZB = -1.0, 1.0, 0.5, -0.5


def grid(origin, du, dv, nu, nv):
    """Quads on the parallelogram origin + s du + t dv, counter-clockwise seen from the side du x dv."""
    def at(i, j):
        return tuple(origin[k] + i / nu * du[k] + j / nv * dv[k] for k in range(3))
    return [(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)) for j in range(nv) for i in range(nu)]


def half_box_patches(bow_x=X1):
    """Wetted half box y >= 0, normals out of the body, one patch per face with mismatched node counts."""
    return (grid((X0, 0.0, ZB), (0.0, Y1, 0.0), (X1 - X0, 0.0, 0.0), 2, 4)              # bottom, -z
            + grid((X0, Y1, ZB), (0.0, 0.0, -ZB), (X1 - X0, 0.0, 0.0), 3, 6)            # side y = 0.5, +y
            + grid((bow_x, 0.0, ZB), (0.0, Y1, 0.0), (0.0, 0.0, -ZB), 1, 2)             # bow x = 1, +x
            + grid((X0, Y1, ZB), (0.0, -Y1, 0.0), (0.0, 0.0, -ZB), 3, 1))               # stern x = -1, -x


def write_gdf(name, panels, jitter, seed):
    rng = random.Random(seed)
    with open(name, "w") as f:
        f.write("patch-built half box with non-conforming seams (Helmwave tests)\n")
        f.write("1.0 9.80665 ULEN GRAV\n0 1 ISX ISY\n%d\n" % len(panels))
        for panel in panels:
            for p in panel:
                # Round-off, but none off the planes y = 0 (the symmetry plane) and z = 0 (the waterline).
                q = [c + (rng.uniform(-jitter, jitter) if c not in (0.0,) else 0.0) for c in p]
                f.write("  %.9f %.9f %.9f\n" % tuple(q))


def write_nemoh(name, panels):
    with open(name, "w") as f:
        f.write("2 1\n")
        for n, panel in enumerate(panels):
            for k, p in enumerate(panel):
                f.write("%d %.9f %.9f %.9f\n" % ((4 * n + k + 1,) + p))
        f.write("0 0. 0. 0.\n")
        for n in range(len(panels)):
            f.write("%d %d %d %d\n" % tuple(4 * n + k + 1 for k in range(4)))
        f.write("0 0 0 0\n")


def write_cad_stl(name):
    faces = (grid((X0, -Y1, ZB), (0.0, 2 * Y1, 0.0), (X1 - X0, 0.0, 0.0), 3, 5)          # bottom
             + grid((X0, -Y1, -ZB), (X1 - X0, 0.0, 0.0), (0.0, 2 * Y1, 0.0), 4, 2)       # deck
             + grid((X0, Y1, ZB), (0.0, 0.0, -2 * ZB), (X1 - X0, 0.0, 0.0), 3, 7)        # port
             + grid((X0, -Y1, ZB), (X1 - X0, 0.0, 0.0), (0.0, 0.0, -2 * ZB), 5, 2)       # starboard
             + grid((X1, -Y1, ZB), (0.0, 2 * Y1, 0.0), (0.0, 0.0, -2 * ZB), 3, 2)        # bow
             + grid((X0, -Y1, ZB), (0.0, 0.0, -2 * ZB), (0.0, 2 * Y1, 0.0), 2, 3))       # stern
    with open(name, "w") as f:
        f.write("solid exported_from_cad\n")
        for a, b, c, d in faces:
            for tri in ((a, b, c), (a, c, d)):
                f.write("  facet normal 0 0 0\n    outer loop\n")
                for p in tri:
                    f.write("      vertex %.9g %.9g %.9g\n" % p)
                f.write("    endloop\n  endfacet\n")
        f.write("endsolid exported_from_cad\n")


patches = half_box_patches()
write_gdf("seams/box_tjunctions.gdf", patches, 4e-7, 15)
write_gdf("seams/box_hole.gdf", patches[:3] + patches[4:], 0.0, 15)
write_nemoh("seams/box_cracks.dat", half_box_patches(bow_x=X1 - 2e-4))
write_cad_stl("seams/cad_box.stl")
with open("seams/higher_order.gdf", "w") as f:
    f.write("higher-order geometry (B-spline patches)\n1.0 9.80665 ULEN GRAV\n0 1 ISX ISY\n"
            "1 -11 NPATCH IGDEF\n4 NLINES\n1.0 0.5 0.5\n1.0 0.5 0.5\n")
