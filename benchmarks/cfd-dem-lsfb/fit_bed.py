"""The shared settled bed in the fluid mesh's column (issue 18, section 1).

../shared/bench/dem/settled-bed.csv was settled with LIGGGHTS in the exact cylinder of
radius R = 0.05 m. Eunoe's DEM walls are the mesh's flat faces: at initial refinement 2
the 16-gon inscribed in that circle (vertices at k 22.5 degrees in the (y, z) plane, as
deal.II's subdivided_cylinder puts them), R (1 - cos(pi / 16)) = 0.96 mm inside the
circle at a face's middle. The particles of the wall ring there overlap the faces by up
to 1 mm, a third of their diameter, which eunoe-particles refuses (more than 10 % of the
diameter) and which would blow them off at the first step. This writes the bed without
the particles that overlap a face more deeply than the deepest wall contact of the bed
in its cylinder, and prints how many it dropped.

Usage: fit_bed.py <settled-bed.csv> <out.csv> [R (0.05)] [sides (16)]
"""
import csv
import math
import sys


def face_overlap(y, z, r, radius, sides):
    """Deepest overlap of a sphere at (y, z) of radius r with the polygon's faces."""
    h = radius * math.cos(math.pi / sides)
    return max(y * math.cos((k + 0.5) * 2 * math.pi / sides)
               + z * math.sin((k + 0.5) * 2 * math.pi / sides)
               for k in range(sides)) + r - h


def main():
    src, dst = sys.argv[1], sys.argv[2]
    radius = float(sys.argv[3]) if len(sys.argv) > 3 else 0.05
    sides = int(sys.argv[4]) if len(sys.argv) > 4 else 16
    with open(src) as f:
        reader = csv.DictReader(f)
        fields, rows = reader.fieldnames, list(reader)
    cylinder = max(math.hypot(float(p["y"]), float(p["z"])) + 0.5 * float(p["diameter"])
                   - radius for p in rows)
    limit = max(cylinder, 0.0)
    kept = [p for p in rows
            if face_overlap(float(p["y"]), float(p["z"]), 0.5 * float(p["diameter"]),
                            radius, sides) <= limit]
    with open(dst, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        w.writerows(kept)
    print(f"fit_bed.py: kept {len(kept)} of {len(rows)} particles; dropped "
          f"{len(rows) - len(kept)} that overlap the {sides}-gon's faces by more than "
          f"{limit * 1e3:.3f} mm, the bed's deepest overlap with the cylinder")


if __name__ == "__main__":
    main()
