#!/usr/bin/env python3
"""Markdown table of the unfolding survey from run.sh's results.jsonl.

  summarize.py OUT_DIR/results.jsonl
Per mesh: faces, kind (from mesh_stats), Blender pieces and core time (wall; CPU), ours with
1 thread: pieces, the summary's `seconds` (the unfold call alone, the figure comparable with
Blender's core) and the process's wall time (load + unfold + net.json + OBJ, no preview);
ours with 2 threads: pieces, seconds and the wall time with the SVG preview; the ratios
ours/Blender in pieces and Blender core / ours in time; overlaps; tabs missing against tabs
placed; flags (crashes, time-outs, Blender's repairs).
"""
import json
import re
import sys


def kind(s):
    parts = []
    if s["nonmanifold_edges"]:
        parts.append("non-manifold (%d edges)" % s["nonmanifold_edges"])
    if s["boundary_edges"]:
        parts.append("open (%d loops)" % s["boundary_loops"])
    elif not s["nonmanifold_edges"]:
        parts.append("closed genus %d" % s.get("genus_total", 0))
    if s["components"] > 1:
        parts.append("%d parts" % s["components"])
    q, t, n = s["quads"], s["tris"], s["ngons"]
    parts.append("quads" if q and not t and not n else "tris" if t and not q and not n
                 else "mixed")
    return ", ".join(parts)


def load(path):
    # bc (first runs) printed 0.05 as .05: repair such numbers before parsing
    return [json.loads(re.sub(r'":(-?)\.', r'":\g<1>0.', l)) for l in open(path) if l.strip()]


def f2(x):
    return "-" if x is None else "%.2f" % x


def main():
    rows = load(sys.argv[1])
    rows.sort(key=lambda r: r["stats"]["faces"])
    print("| mesh | faces | kind | Blender pieces | Blender core s (CPU s) | ours pieces | ours s "
          "(process wall) | ours 2 threads: pieces, s (wall with SVG) | pieces ours / Blender "
          "| time Blender / ours | overlaps | tabs missing / placed | flags |")
    print("|" + "---|" * 13)
    tot = {"bl": 0, "ours": 0, "ours2": 0, "bl_s": 0.0, "bl_cpu": 0.0, "ours_s": 0.0,
           "ours_wall": 0.0, "ours2_s": 0.0, "n": 0}
    for r in rows:
        b = r["blender"]
        runs = {o["tag"]: o for o in r["ours"]}
        o1, o2 = runs["t1"], runs["t2"]
        flags = []
        if "error" in b:
            flags.append("Blender: " + b["error"][:80])
        if b.get("repaired_merged_verts") is not None:
            flags.append("Blender needed merge by distance (%d vertices merged, %d faces "
                         "deleted)" % (b["repaired_merged_verts"], b["repaired_deleted_faces"]))
        if b.get("twisted_triangulated"):
            flags.append("Blender triangulated %d twisted faces" % b["twisted_triangulated"])
        p1 = o1
        if o1["rc"] > 1:
            m = re.search(r"panicked at ([^\n]*)\n([^\n]*)", o1["stderr"])
            flags.append("**ours crashes** (exit %d%s); pieces from a `--tabs 0` run" % (
                o1["rc"], ": panic at %s %s" % (m.group(1), m.group(2)) if m else ""))
            p1 = runs.get("t1-notabs", o1)
        s1, s2 = p1["summary"] or {}, o2["summary"] or {}
        if s1.get("timed_out"):
            flags.append("ours hit its time limit")
        if s1 and s2 and s1.get("pieces") != s2.get("pieces"):
            flags.append("pieces differ with 2 threads")
        if s1.get("merged", {}).get("faces"):
            flags.append("ours merged %d coplanar faces into %d" % (
                s1["merged"]["faces"], s1["merged"]["groups"]))
        if s1.get("split_faces"):
            flags.append("ours split %d non-planar faces" % s1["split_faces"])
        bp, op = b.get("pieces"), s1.get("pieces")
        ratio = "%.2f" % (op / bp) if bp and op else "-"
        tr = "%.1f" % (b["core_s"] / s1["seconds"]) if "core_s" in b and s1.get("seconds") else "-"
        tabs = s1.get("tabs", {}) if p1 is o1 else {}
        placed = tabs.get("full", 0) + tabs.get("shrunk", 0)
        print("| %s | %d | %s | %s | %s (%s) | %s | %s (%s) | %s, %s (%s) | %s | %s | %s | %s | %s |" % (
            r["mesh"], r["stats"]["faces"], kind(r["stats"]), "-" if bp is None else bp,
            f2(b.get("core_s")), f2(b.get("core_cpu_s")), "-" if op is None else op,
            f2(s1.get("seconds")), f2(p1["wall_s"]), s2.get("pieces", "crash"),
            f2(s2.get("seconds")), f2(o2["wall_s"]), ratio, tr, s1.get("overlaps", "-"),
            "%s / %s" % (tabs["missing"], placed) if tabs else "-", "; ".join(flags)))
        if bp and op:
            tot["n"] += 1
            tot["bl"] += bp
            tot["ours"] += op
            tot["ours2"] += s2.get("pieces", op)
            tot["bl_s"] += b["core_s"]
            tot["bl_cpu"] += b["core_cpu_s"]
            tot["ours_s"] += s1["seconds"]
            tot["ours_wall"] += p1["wall_s"]
            tot["ours2_s"] += s2.get("seconds", 0)
    print()
    print("**Totals** over %d meshes: Blender %d pieces in %.1f s of core time (%.1f s CPU); "
          "ours %d pieces (%.2f of Blender's) in %.1f s with 1 thread (%.1f s process wall "
          "time), %d pieces in %.1f s with 2 threads." % (
              tot["n"], tot["bl"], tot["bl_s"], tot["bl_cpu"], tot["ours"],
              tot["ours"] / tot["bl"] if tot["bl"] else 0, tot["ours_s"], tot["ours_wall"],
              tot["ours2"], tot["ours2_s"]))


main()
