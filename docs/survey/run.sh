#!/usr/bin/env bash
# Reproduces the table of docs/unfolding-survey.md.
#   docs/survey/run.sh MESH_DIR OUT_DIR [WOVENFOLD] [ONLY...]
# MESH_DIR: the survey meshes (*.obj); OUT_DIR: results (results.jsonl, nets, logs);
# WOVENFOLD: the binary (default target/release/wovenfold); ONLY: mesh stems to run (default all).
# Env BLENDER_FROM=old/results.jsonl reuses the Blender figures of an earlier run (Blender's
# core takes minutes per mesh) and runs only ours.
# One process at a time: Blender, then ours with 1 thread (no preview: the wall time is load +
# unfold + net.json + OBJ), then ours with 2 threads and the SVG preview. If ours crashes
# (exit code other than 0 = ok, 1 = overlaps, 2 = bad input) it is run once more with --tabs 0
# (1 thread) so that the pieces are still known; the crash is recorded.
# Then: python3 docs/survey/summarize.py OUT_DIR/results.jsonl > table.md
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
meshes=$(cd "$1" && pwd); out=$2; bin=${3:-target/release/wovenfold}; shift 3 || shift $#
mkdir -p "$out"
only=("$@")
secs() { python3 -c "import sys; print(round(float(sys.argv[2]) - float(sys.argv[1]), 3))" "$1" "$2"; }
ours_run() { # threads tag extra-args... ; appends a JSON object to the array `ours`
  local th=$1 tag=$2; shift 2
  local t0 t1 rc s
  t0=$(date +%s.%N)
  set +e
  RAYON_NUM_THREADS=$th /usr/bin/time -f '%U %S' -o "$d/ours-$tag.cpu" "$bin" unfold \
    --mesh "$m" --size 150 --max-piece none -o "$d/net-$tag.json" --obj "$d/mesh-$tag.obj" "$@" \
    > "$d/ours-$tag.json" 2> "$d/ours-$tag.err"
  rc=$?
  set -e
  t1=$(date +%s.%N)
  s=$(cat "$d/ours-$tag.json"); [ -n "$s" ] || s=null
  cpu=$(tail -1 "$d/ours-$tag.cpu" | awk '{print $1 + $2}')
  ours+=("{\"tag\":\"$tag\",\"threads\":$th,\"args\":\"$*\",\"rc\":$rc,\"wall_s\":$(secs "$t0" "$t1"),\"cpu_s\":${cpu:-null},\"summary\":$s,\"stderr\":$(python3 -c 'import json,sys; print(json.dumps(open(sys.argv[1]).read()[:300]))' "$d/ours-$tag.err")}")
  last_rc=$rc
}
for m in "$meshes"/*.obj; do
  stem=$(basename "$m" .obj)
  if [ ${#only[@]} -gt 0 ] && [[ ! " ${only[*]} " =~ " $stem " ]]; then continue; fi
  d="$out/$stem"; mkdir -p "$d"
  stats=$(python3 "$here/mesh_stats.py" stats "$m")
  if [ -n "${BLENDER_FROM:-}" ]; then
    bl=$(python3 -c "import json,re,sys
for l in open(sys.argv[1]):
    r = json.loads(re.sub(r'\":(-?)\.', r'\":\g<1>0.', l))
    if r['mesh'] == sys.argv[2]:
        print(json.dumps(r['blender'])); print(r['blender_wall_s'])" "$BLENDER_FROM" "$stem")
    bl_wall=$(echo "$bl" | tail -1); bl=$(echo "$bl" | head -1)
  else
    # Blender's add-on (core time measured inside; wall time of the whole process too)
    t0=$(date +%s.%N)
    blender -b --factory-startup --python "$here/blender_unfold.py" -- "$m" > "$d/blender.log" 2>&1 || true
    t1=$(date +%s.%N)
    bl=$(grep '^RESULT ' "$d/blender.log" | tail -1 | cut -d' ' -f2- || true)
    [ -n "$bl" ] || bl='{"error":"no RESULT line (see blender.log)"}'
    bl_wall=$(secs "$t0" "$t1")
  fi
  ours=()
  ours_run 1 t1
  if [ "$last_rc" -gt 2 ]; then ours_run 1 t1-notabs --tabs 0; fi
  ours_run 2 t2 --svg "$d/net-t2.svg"
  joined=$(IFS=,; echo "${ours[*]}")
  echo "{\"mesh\":\"$stem\",\"path\":\"$m\",\"stats\":$stats,\"blender\":$bl,\"blender_wall_s\":$bl_wall,\"ours\":[$joined]}" >> "$out/results.jsonl"
  echo "$stem done" >&2
done
