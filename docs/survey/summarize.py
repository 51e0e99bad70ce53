#!/usr/bin/env python3
"""Markdown table of the unfolding survey from run.sh's results.jsonl.

  summarize.py OUT_DIR/results.jsonl
Columns: faces, kind (from mesh_stats), Blender pieces and core time (wall / CPU), ours
(1 thread) pieces, time (the summary's `seconds`: the unfold call alone) and process wall time,
ours with 2 threads, pieces ratio ours/Blender, time ratio Blender core / ours, overlaps,
tabs missing, and flags.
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
        g = s.get("genus_total", 0)
        parts.append("closed genus %d" % g if g else "closed genus 0")
    if s["components"] > 1:
        parts.append("%d parts" % s["components"])
    q, t, n = s["quads"], s["tris"], s["ngons"]
    parts.append("quads" if q and not t and not n else "tris" if t and not q and not n
                 else "mixed")
    return ", ".join(parts)


def main():
    # bc prints 0.05 as .05: repair such numbers before parsing
    rows = [json.loads(re.sub(r'":(-?)\.', r'":\g<1>0.', l)) for l in open(sys.argv[1]) if l.strip()]
    rows.sort(key=lambda r: r["stats"]["faces"])
    print("| mesh | faces | kind | Blender pieces | Blender core s (CPU s) | ours pieces | ours s "
          "(wall) | ours 2 thr pieces / s | pieces ours/Bl | Bl time / ours | overlaps | tabs "
          "missing / cut edges with tabs | flags |")
    print("|" + "---|" * 13)
    tot = {"bl": 0, "ours": 0, "ours2": 0, "bl_s": 0.0, "ours_s": 0.0}
    for r in rows:
        b = r["blender"]
        o1, o2 = r["ours"]
        s1, s2 = o1["summary"] or {}, o2["summary"] or {}
        flags = []
        if "error" in b:
            flags.append("Blender: " + b["error"][:80])
        if b.get("repaired_merged_verts") is not None:
            flags.append("Blender needed merge-by-distance (%d verts, %d faces deleted)" % (
                b["repaired_merged_verts"], b["repaired_deleted_faces"]))
        if b.get("twisted_triangulated"):
            flags.append("Blender triangulated %d twisted" % b["twisted_triangulated"])
        for o, s in ((o1, s1), (o2, s2)):
            if o["rc"] != 0:
                flags.append("ours t%d rc=%d %s" % (o["threads"], o["rc"], o["stderr"][-120:].strip()))
            if s.get("timed_out"):
                flags.append("ours t%d timed out" % o["threads"])
        if s1 and s2 and s1.get("pieces") != s2.get("pieces"):
            flags.append("pieces differ with threads")
        bp = b.get("pieces")
        op = s1.get("pieces")
        ratio = "%.2f" % (op / bp) if bp and op else "-"
        tr = "%.1f" % (b["core_s"] / s1["seconds"]) if "core_s" in b and s1.get("seconds") else "-"
        tabs = s1.get("tabs", {})
        with_tab = tabs.get("full", 0) + tabs.get("shrunk", 0)
        print("| %s | %d | %s | %s | %s (%s) | %s | %s (%.1f) | %s / %s | %s | %s | %s | %s / %s | %s |" % (
            r["mesh"], r["stats"]["faces"], kind(r["stats"]), bp if bp is not None else "-",
            b.get("core_s", "-"), b.get("core_cpu_s", "-"), op if op is not None else "-",
            "%.2f" % s1["seconds"] if s1 else "-", o1["wall_s"],
            s2.get("pieces", "-"), "%.2f" % s2["seconds"] if s2 else "-", ratio, tr,
            s1.get("overlaps", "-"), tabs.get("missing", "-"), with_tab,
            "; ".join(flags)))
        if bp and op:
            tot["bl"] += bp
            tot["ours"] += op
            tot["ours2"] += s2.get("pieces", 0)
            tot["bl_s"] += b["core_s"]
            tot["ours_s"] += s1["seconds"]
    print()
    print("Totals over %d meshes: Blender %d pieces in %.1f s of core time; ours %d pieces "
          "(%.2f of Blender's) in %.1f s with 1 thread; %d pieces with 2 threads." % (
              len(rows), tot["bl"], tot["bl_s"], tot["ours"],
              tot["ours"] / tot["bl"] if tot["bl"] else 0, tot["ours_s"], tot["ours2"]))


main()
