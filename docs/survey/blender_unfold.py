"""Headless baseline: Blender's "Export Paper Model" add-on unfolding an OBJ mesh.

Run:  blender -b --factory-startup --python blender_unfold.py -- MESH.obj
Prints one line `RESULT {json}` with the faces read, the faces after triangulating the
twisted ones, the pieces (islands) and the core times of the add-on.

What it does, in the order the add-on's export operator would:
1. imports the OBJ with Blender's OBJ importer (`wm.obj_import`, no axis change), joins every
   imported object into one mesh;
2. triangulates only the faces the add-on calls "twisted" (`Mesh.check_correct.is_twisted`:
   a vertex more than 1 % of the face's diameter off the plane through its median centre),
   as the shared baseline did (SOURCES.md: the add-on refuses them otherwise); if the add-on
   then still refuses the mesh for zero-length edges / zero-area faces it merges vertices
   closer than 1e-6 (Blender's "Merge by Distance") and dissolves degenerate faces, and says so;
3. runs the add-on's core with its defaults and no page limit (`limit_by_page=False`):
   `Unfolder(ob)` (builds its edge wrappers, checks the mesh) then `Unfolder.prepare`
   (generate_cuts: the greedy join over edges sorted by priority, with its overlap test;
   finalize_islands: each island's rotation into its bounding box; enumerate; save_uv).
   `core_s` = both (wall clock); `core_cpu_s` = the same in process CPU time (fairer when the
   machine is loaded); `cuts_s` = generate_cuts alone. No page file is written.

Other modes (to make survey meshes):
  -- --primitive NAME OUT.obj      NAME: monkey, torus, torus_fine, plane_subdiv, cylinder_open,
                                    cone, uvsphere, grid_wave
  -- --decimate RATIO IN.obj OUT.obj   Blender's Decimate modifier (collapse) at RATIO
Env SURVEY_ISLANDS=FILE.json: also write the islands (per face, its first vertex), for
compare_components.py.
"""
import json
import math
import os
import sys
import time

import bmesh
import bpy

EPS_NULL = 1e-6  # the add-on's own zero-length / zero-area threshold (check_correct epsilon)


def args_after_dashes():
    argv = sys.argv
    return argv[argv.index("--") + 1:] if "--" in argv else []


def clear_scene():
    for ob in list(bpy.data.objects):
        bpy.data.objects.remove(ob, do_unlink=True)


def import_obj(path):
    """Import an OBJ as one mesh object, axes untouched, and make it active."""
    clear_scene()
    bpy.ops.wm.obj_import(filepath=path, forward_axis='Y', up_axis='Z')
    obs = [ob for ob in bpy.context.scene.objects if ob.type == 'MESH']
    if not obs:
        raise SystemExit("no mesh in " + path)
    bpy.ops.object.select_all(action='DESELECT')
    for ob in obs:
        ob.select_set(True)
    bpy.context.view_layer.objects.active = obs[0]
    if len(obs) > 1:
        bpy.ops.object.join()
    ob = bpy.context.view_layer.objects.active
    ob.matrix_world.identity()
    return ob


def export_obj(ob, path):
    bpy.ops.object.select_all(action='DESELECT')
    ob.select_set(True)
    bpy.context.view_layer.objects.active = ob
    bpy.ops.wm.obj_export(
        filepath=path, export_selected_objects=True, apply_modifiers=True,
        export_uv=False, export_normals=False, export_materials=False,
        forward_axis='Y', up_axis='Z')


def is_twisted(face):
    """Verbatim the add-on's test (io_export_paper_model.Mesh.check_correct)."""
    if len(face.verts) <= 3:
        return False
    center = face.calc_center_median()
    plane_d = center.dot(face.normal)
    diameter = max((center - vertex.co).length for vertex in face.verts)
    threshold = 0.01 * diameter
    return any(abs(v.co.dot(face.normal) - plane_d) > threshold for v in face.verts)


def triangulate_twisted(ob):
    me = ob.data
    bm = bmesh.new()
    bm.from_mesh(me)
    bm.normal_update()
    twisted = [f for f in bm.faces if is_twisted(f)]
    if twisted:
        bmesh.ops.triangulate(bm, faces=twisted)
    bm.to_mesh(me)
    bm.free()
    me.update()
    return len(twisted)


def repair_null(ob):
    me = ob.data
    bm = bmesh.new()
    bm.from_mesh(me)
    v0 = len(bm.verts)
    bmesh.ops.remove_doubles(bm, verts=bm.verts, dist=EPS_NULL)
    bmesh.ops.dissolve_degenerate(bm, dist=EPS_NULL, edges=bm.edges)
    # faces still of (near) zero area
    null_faces = [f for f in bm.faces if f.calc_area() < EPS_NULL]
    if null_faces:
        bmesh.ops.delete(bm, geom=null_faces, context='FACES')
    merged = v0 - len(bm.verts)
    bm.to_mesh(me)
    bm.free()
    me.update()
    return merged, len(null_faces)


def enable_addon():
    import addon_utils
    addon_utils.enable("io_export_paper_model", default_set=True, persistent=False)
    import io_export_paper_model
    return io_export_paper_model


def unfold(path):
    pm = enable_addon()
    ob = import_obj(path)
    faces_in = len(ob.data.polygons)
    twisted = triangulate_twisted(ob)
    repaired = None
    result = {"mesh": path, "faces_in": faces_in, "twisted_triangulated": twisted}
    for attempt in range(2):
        bpy.ops.object.mode_set(mode='EDIT')
        try:
            c0 = time.process_time()
            t0 = time.perf_counter()
            unfolder = pm.Unfolder(ob)
            t1 = time.perf_counter()
            mesh = unfolder.mesh
            mesh.generate_cuts(None, pm.default_priority_effect)
            t2 = time.perf_counter()
            mesh.finalize_islands(pm.M.Vector((1, 1)))
            mesh.enumerate_islands()
            mesh.save_uv()
            t3 = time.perf_counter()
            c3 = time.process_time()
        except pm.UnfoldError as error:
            bpy.ops.object.mode_set(mode='OBJECT')
            if attempt == 0 and "zero-" in error.args[0]:
                repaired = repair_null(ob)
                continue
            result["error"] = error.args[0].replace("\n", " ")
            break
        sizes = sorted((len(i.faces) for i in mesh.islands), reverse=True)
        result.update({
            "faces_unfolded": len(mesh.data.faces),
            "pieces": len(mesh.islands),
            "single_face_pieces": sum(1 for s in sizes if s == 1),
            "largest_piece": sizes[0] if sizes else 0,
            "init_s": round(t1 - t0, 4),
            "cuts_s": round(t2 - t1, 4),
            "core_s": round(t3 - t0, 4),
            "core_cpu_s": round(c3 - c0, 4),
        })
        dump = os.environ.get("SURVEY_ISLANDS")
        if dump:
            # each island as the first vertex of each of its faces (object = world coordinates)
            with open(dump, "w") as fh:
                json.dump([[list(face.verts[0].co) for face in island.faces]
                           for island in mesh.islands], fh)
        del unfolder
        bpy.ops.object.mode_set(mode='OBJECT')
        break
    if repaired is not None:
        result["repaired_merged_verts"], result["repaired_deleted_faces"] = repaired
    print("RESULT " + json.dumps(result), flush=True)


def primitive(name, out):
    clear_scene()
    ops = bpy.ops.mesh
    if name == "monkey":
        ops.primitive_monkey_add(size=2)
    elif name == "torus":
        ops.primitive_torus_add(major_segments=48, minor_segments=12)
    elif name == "torus_fine":
        ops.primitive_torus_add(major_segments=96, minor_segments=48)
    elif name == "plane_subdiv":
        ops.primitive_grid_add(x_subdivisions=40, y_subdivisions=40, size=2)
    elif name == "grid_wave":
        ops.primitive_grid_add(x_subdivisions=60, y_subdivisions=60, size=2)
        ob = bpy.context.active_object
        for v in ob.data.vertices:
            x, y = v.co.x, v.co.y
            v.co.z = 0.25 * math.sin(3 * x) * math.cos(2 * y) + 0.1 * math.sin(7 * x + 5 * y)
    elif name == "cylinder_open":
        ops.primitive_cylinder_add(vertices=64, depth=2, end_fill_type='NOTHING')
        bpy.ops.object.modifier_add(type='SUBSURF')
    elif name == "cone":
        ops.primitive_cone_add(vertices=48)
    elif name == "uvsphere":
        ops.primitive_uv_sphere_add(segments=64, ring_count=32)
    else:
        raise SystemExit("unknown primitive " + name)
    export_obj(bpy.context.active_object, out)
    print("RESULT " + json.dumps({"primitive": name, "out": out,
                                  "faces": len(bpy.context.active_object.data.polygons)}))


def decimate(ratio, src, out):
    ob = import_obj(src)
    f0 = len(ob.data.polygons)
    mod = ob.modifiers.new("decimate", 'DECIMATE')
    mod.decimate_type = 'COLLAPSE'
    mod.ratio = ratio
    export_obj(ob, out)
    print("RESULT " + json.dumps({"decimate": ratio, "src": src, "out": out, "faces_in": f0}))


def main():
    args = args_after_dashes()
    if args and args[0] == "--primitive":
        primitive(args[1], args[2])
    elif args and args[0] == "--decimate":
        decimate(float(args[1]), args[2], args[3])
    elif len(args) == 1:
        unfold(args[0])
    else:
        raise SystemExit(__doc__)


main()
