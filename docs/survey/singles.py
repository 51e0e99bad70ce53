#!/usr/bin/env python3
"""Where do the small pieces of a net come from?  singles.py NET.json NET_MESH.obj [MAX=1]

For every piece of at most MAX faces, classifies the edges of its faces in the net's mesh
(the OBJ written with the net; face indices refer to it): boundary (1 face), manifold (2),
non-manifold (3+), and for the manifold ones whether the neighbour face is in a big piece.
Also: the face's area against the median face area, and its smallest corner angle.
"""
import json
import math
import statistics
import sys
from collections import defaultdict

sys.path.insert(0, __import__("os").path.dirname(__file__))
from mesh_stats import read_obj  # noqa: E402


def main():
    net = json.load(open(sys.argv[1]))
    vs, fs = read_obj(sys.argv[2])
    mx = int(sys.argv[3]) if len(sys.argv) > 3 else 1
    edge_faces = defaultdict(list)
    for fi, f in enumerate(fs):
        for a, b in zip(f, f[1:] + f[:1]):
            edge_faces[(min(a, b), max(a, b))].append(fi)
    piece_of = {}
    for p in net["pieces"]:
        for f in p["faces"]:
            piece_of[f["face"]] = (p["id"], len(p["faces"]))

    def area_angle(f):
        pts = [vs[i] for i in f]
        n = [0.0, 0.0, 0.0]
        for i in range(len(pts)):
            a, b = pts[i], pts[(i + 1) % len(pts)]
            n[0] += (a[1] - b[1]) * (a[2] + b[2])
            n[1] += (a[2] - b[2]) * (a[0] + b[0])
            n[2] += (a[0] - b[0]) * (a[1] + b[1])
        area = 0.5 * math.sqrt(sum(c * c for c in n))
        angs = []
        for i in range(len(pts)):
            p, q, r = pts[i - 1], pts[i], pts[(i + 1) % len(pts)]
            u = [p[k] - q[k] for k in range(3)]
            w = [r[k] - q[k] for k in range(3)]
            nu, nw = math.sqrt(sum(x * x for x in u)), math.sqrt(sum(x * x for x in w))
            if nu and nw:
                c = sum(u[k] * w[k] for k in range(3)) / (nu * nw)
                angs.append(math.degrees(math.acos(max(-1, min(1, c)))))
        return area, min(angs) if angs else 0
    med = statistics.median(area_angle(f)[0] for f in fs)
    small = [p for p in net["pieces"] if len(p["faces"]) <= mx]
    summary = defaultdict(int)
    for p in small:
        for pf in p["faces"]:
            fi = pf["face"]
            f = fs[fi]
            kinds = []
            for a, b in zip(f, f[1:] + f[:1]):
                nb = [g for g in edge_faces[(min(a, b), max(a, b))] if g != fi]
                if not nb:
                    kinds.append("B")
                elif len(nb) > 1:
                    kinds.append("N")
                else:
                    kinds.append("M%d" % piece_of[nb[0]][1])
            area, ang = area_angle(f)
            key = "".join(sorted(k[0] for k in kinds))
            summary[key] += 1
            print("piece %d face %d: %d corners, area %.2f x median, min angle %.1f deg, edges %s"
                  % (p["id"], fi, len(f), area / med, ang, " ".join(kinds)))
    print("edge-kind signatures of faces in pieces of <= %d faces (B boundary, N non-manifold, "
          "M manifold):" % mx, dict(summary))


main()
