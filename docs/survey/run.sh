#!/usr/bin/env bash
# Reproduces the table of docs/unfolding-survey.md.
#   docs/survey/run.sh MESH_DIR OUT_DIR [WOVENFOLD] [ONLY...]
# MESH_DIR: the survey meshes (*.obj); OUT_DIR: results (results.jsonl, nets, logs);
# WOVENFOLD: the binary (default target/release/wovenfold); ONLY: mesh stems to run (default all).
# One process at a time: Blender, then ours with 1 thread, then ours with 2 threads.
# Then: python3 docs/survey/summarize.py OUT_DIR/results.jsonl > table.md
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
meshes=$(cd "$1" && pwd); out=$2; bin=${3:-target/release/wovenfold}; shift 3 || shift $#
mkdir -p "$out"
only=("$@")
for m in "$meshes"/*.obj; do
  stem=$(basename "$m" .obj)
  if [ ${#only[@]} -gt 0 ] && [[ ! " ${only[*]} " =~ " $stem " ]]; then continue; fi
  d="$out/$stem"; mkdir -p "$d"
  stats=$(python3 "$here/mesh_stats.py" stats "$m")
  # Blender's add-on (core time measured inside; wall time of the whole process too)
  t0=$(date +%s.%N)
  blender -b --factory-startup --python "$here/blender_unfold.py" -- "$m" > "$d/blender.log" 2>&1 || true
  t1=$(date +%s.%N)
  bl=$(grep '^RESULT ' "$d/blender.log" | tail -1 | cut -d' ' -f2- || true)
  [ -n "$bl" ] || bl='{"error":"no RESULT line (see blender.log)"}'
  bl_wall=$(python3 -c "print(round($t1 - $t0, 3))")
  ours=()
  for th in 1 2; do
    t0=$(date +%s.%N)
    set +e
    RAYON_NUM_THREADS=$th "$bin" unfold --mesh "$m" --size 150 --max-piece none \
      -o "$d/net-t$th.json" --obj "$d/mesh-t$th.obj" --svg "$d/net-t$th.svg" \
      > "$d/ours-t$th.json" 2> "$d/ours-t$th.err"
    rc=$?
    set -e
    t1=$(date +%s.%N)
    s=$(cat "$d/ours-t$th.json"); [ -n "$s" ] || s=null
    ours+=("{\"threads\":$th,\"rc\":$rc,\"wall_s\":$(python3 -c "print(round($t1 - $t0, 3))"),\"summary\":$s,\"stderr\":$(python3 -c 'import json,sys; print(json.dumps(open(sys.argv[1]).read()[-400:]))' "$d/ours-t$th.err")}")
  done
  echo "{\"mesh\":\"$stem\",\"path\":\"$m\",\"stats\":$stats,\"blender\":$bl,\"blender_wall_s\":$bl_wall,\"ours\":[${ours[0]},${ours[1]}]}" >> "$out/results.jsonl"
  echo "$stem done" >&2
done
