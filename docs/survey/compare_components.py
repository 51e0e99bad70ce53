#!/usr/bin/env python3
"""Pieces per connected component: Blender's islands against our net.

  compare_components.py MESH.obj BLENDER_ISLANDS.json NET.json NET_MESH.obj
MESH.obj: the survey mesh; BLENDER_ISLANDS.json: written by blender_unfold.py with
SURVEY_ISLANDS set (per island, the first vertex of each face); NET.json / NET_MESH.obj: our net
and the mesh it refers to (scaled to --size). Both are mapped back to MESH.obj's vertices after
normalising to the bounding box (our mesh is scaled), then to MESH.obj's edge-connected
components. Prints, per component with a difference, faces / Blender pieces / our pieces.
"""
import json
import sys
from collections import defaultdict

sys.path.insert(0, __import__("os").path.dirname(__file__))
from mesh_stats import read_obj  # noqa: E402

GRID = 1e-6  # of the bounding box's largest side: far below any edge of these meshes


def normaliser(vs):
    lo = [min(v[k] for v in vs) for k in range(3)]
    ext = max(max(v[k] for v in vs) - lo[k] for k in range(3))
    return lambda p: tuple(round((p[k] - lo[k]) / ext / GRID) for k in range(3))


def main():
    vs, fs = read_obj(sys.argv[1])
    islands = json.load(open(sys.argv[2]))
    net = json.load(open(sys.argv[3]))
    nvs, nfs = read_obj(sys.argv[4])
    parent = list(range(len(fs)))

    def find(x):
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x
    by_edge = defaultdict(list)
    for fi, f in enumerate(fs):
        for a, b in zip(f, f[1:] + f[:1]):
            by_edge[(min(a, b), max(a, b))].append(fi)
    for faces in by_edge.values():
        for g in faces[1:]:
            ra, rb = find(faces[0]), find(g)
            if ra != rb:
                parent[ra] = rb
    comp_of_vertex = {}
    key = normaliser([vs[i] for f in fs for i in f])
    for fi, f in enumerate(fs):
        for i in f:
            comp_of_vertex[key(vs[i])] = find(fi)

    def comp(p, k):
        c = comp_of_vertex.get(k(p))
        if c is None:  # rounding fell into a neighbouring cell
            q = k(p)
            for d in ((1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)):
                c = comp_of_vertex.get((q[0] + d[0], q[1] + d[1], q[2] + d[2]))
                if c is not None:
                    break
        return c
    faces_per = defaultdict(int)
    for fi in range(len(fs)):
        faces_per[find(fi)] += 1
    bl, ours = defaultdict(int), defaultdict(int)
    miss = 0
    for island in islands:
        cs = {comp(p, key) for p in island}
        miss += None in cs
        for c in cs - {None}:
            bl[c] += 1
    nkey = normaliser([nvs[i] for f in nfs for i in f])
    for p in net["pieces"]:
        cs = {comp(nvs[nfs[f["face"]][0]], nkey) for f in p["faces"]}
        miss += None in cs
        for c in cs - {None}:
            ours[c] += 1
    comps = sorted(faces_per, key=lambda c: -faces_per[c])
    worse = [c for c in comps if ours[c] > bl[c]]
    better = [c for c in comps if ours[c] < bl[c]]
    print("components %d; ours more pieces on %d (%d extra), fewer on %d (%d fewer); unmapped %d"
          % (len(comps), len(worse), sum(ours[c] - bl[c] for c in worse), len(better),
             sum(bl[c] - ours[c] for c in better), miss))
    import math

    def min_angle(f):
        best = 180.0
        for j in range(len(f)):
            p, q, r = vs[f[j - 1]], vs[f[j]], vs[f[(j + 1) % len(f)]]
            u = [p[k] - q[k] for k in range(3)]
            w = [r[k] - q[k] for k in range(3)]
            nu, nw = math.dist(p, q), math.dist(r, q)
            if nu and nw:
                c = sum(u[k] * w[k] for k in range(3)) / (nu * nw)
                best = min(best, math.degrees(math.acos(max(-1, min(1, c)))))
        return best
    for c in worse:
        faces = [fi for fi in range(len(fs)) if find(fi) == c]
        fset = set(faces)
        bnd = sum(1 for e, fl in by_edge.items() if len(fl) == 1 and fl[0] in fset)
        nm = sum(1 for e, fl in by_edge.items() if len(fl) > 2 and fl[0] in fset)
        slivers = sum(1 for fi in faces if min_angle(fs[fi]) < 5.0)
        print("  worse: component of %d faces (%d boundary edges, %d non-manifold edges, %d "
              "faces with a corner under 5 deg): Blender %d pieces, ours %d"
              % (faces_per[c], bnd, nm, slivers, bl[c], ours[c]))


main()
