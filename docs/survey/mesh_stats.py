#!/usr/bin/env python3
"""Mesh topology figures for the unfolding survey, and format conversion to plain OBJ.

  mesh_stats.py stats MESH.obj          -> one JSON line: faces, triangles, quads, n-gons,
                                           vertices, edges, boundary edges and loops,
                                           non-manifold edges (3+ faces), inconsistently
                                           oriented manifold edges, components,
                                           Euler characteristic, genus (closed components)
  mesh_stats.py convert IN.{off,stl,obj} OUT.obj   (positions and faces only; STL vertices
                                           welded when bit-identical)
Only the standard library; reads `v` and `f` records of OBJ (negative indices allowed).
"""
import json
import struct
import sys
from collections import defaultdict


def read_obj(path):
    vs, fs = [], []
    with open(path, errors="replace") as fh:
        for line in fh:
            p = line.split()
            if not p:
                continue
            if p[0] == "v":
                vs.append(tuple(float(x) for x in p[1:4]))
            elif p[0] == "f":
                idx = []
                for tok in p[1:]:
                    i = int(tok.split("/")[0])
                    idx.append(i - 1 if i > 0 else len(vs) + i)
                fs.append(idx)
    return vs, fs


def read_off(path):
    toks = []
    with open(path) as fh:
        for line in fh:
            line = line.split("#")[0]
            toks.extend(line.split())
    assert toks[0].endswith("OFF")
    nv, nf = int(toks[1]), int(toks[2])
    k = 4
    vs = []
    for _ in range(nv):
        vs.append(tuple(float(x) for x in toks[k:k + 3]))
        k += 3
    fs = []
    for _ in range(nf):
        n = int(toks[k])
        fs.append([int(x) for x in toks[k + 1:k + 1 + n]])
        k += 1 + n
    return vs, fs


def read_stl(path):
    data = open(path, "rb").read()
    tris = []
    if data[:5] == b"solid" and b"facet" in data[:400]:
        cur = []
        for line in data.decode(errors="replace").splitlines():
            p = line.split()
            if p and p[0] == "vertex":
                cur.append(tuple(float(x) for x in p[1:4]))
                if len(cur) == 3:
                    tris.append(cur)
                    cur = []
    else:
        n = struct.unpack("<I", data[80:84])[0]
        for i in range(n):
            o = 84 + 50 * i
            f = struct.unpack("<12f", data[o:o + 48])
            tris.append([f[3:6], f[6:9], f[9:12]])
    index, vs, fs = {}, [], []
    for t in tris:
        face = []
        for v in t:
            if v not in index:
                index[v] = len(vs)
                vs.append(v)
            face.append(index[v])
        fs.append(face)
    return vs, fs


def read(path):
    low = path.lower()
    if low.endswith(".off"):
        return read_off(path)
    if low.endswith(".stl"):
        return read_stl(path)
    return read_obj(path)


def stats(vs, fs):
    edges = defaultdict(int)
    directed = defaultdict(int)
    for f in fs:
        for a, b in zip(f, f[1:] + f[:1]):
            edges[(min(a, b), max(a, b))] += 1
            directed[(a, b)] += 1
    # manifold edges whose two faces run it the same way: the faces disagree on the outside
    inconsistent = sum(1 for (a, b), c in edges.items() if c == 2 and directed[(a, b)] != 1)
    parent = list(range(len(vs)))

    def find(x):
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x
    for f in fs:
        for v in f[1:]:
            ra, rb = find(f[0]), find(v)
            if ra != rb:
                parent[ra] = rb
    used = {v for f in fs for v in f}
    comps = {find(v) for v in used}
    boundary = [e for e, c in edges.items() if c == 1]
    # boundary loops: components of the boundary-edge graph
    bparent = {}

    def bfind(x):
        while bparent.setdefault(x, x) != x:
            x = bparent[x]
        return x
    for a, b in boundary:
        ra, rb = bfind(a), bfind(b)
        if ra != rb:
            bparent[ra] = rb
    loops = len({bfind(a) for a, _ in boundary})
    chi = len(used) - len(edges) + len(fs)
    nonman = sum(1 for c in edges.values() if c > 2)
    out = {
        "faces": len(fs), "tris": sum(1 for f in fs if len(f) == 3),
        "quads": sum(1 for f in fs if len(f) == 4), "ngons": sum(1 for f in fs if len(f) > 4),
        "verts": len(used), "edges": len(edges), "boundary_edges": len(boundary),
        "boundary_loops": loops, "nonmanifold_edges": nonman,
        "inconsistent_edges": inconsistent, "components": len(comps),
        "euler": chi,
    }
    if not boundary and not nonman:
        out["genus_total"] = (2 * len(comps) - chi) // 2
    return out


def write_obj(path, vs, fs):
    with open(path, "w") as fh:
        for v in vs:
            fh.write("v %r %r %r\n" % v)
        for f in fs:
            fh.write("f " + " ".join(str(i + 1) for i in f) + "\n")


if __name__ == "__main__":
    if sys.argv[1] == "stats":
        print(json.dumps(stats(*read(sys.argv[2]))))
    elif sys.argv[1] == "convert":
        write_obj(sys.argv[3], *read(sys.argv[2]))
    else:
        raise SystemExit(__doc__)
