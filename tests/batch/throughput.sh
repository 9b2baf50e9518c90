#!/usr/bin/env bash
# Throughput of `sarsnap-cli batch` (one process, the scene loaded once) against the same jobs
# as separate `sarsnap-cli snapshot` calls (a process and a scene load per job). Prints figures,
# asserts nothing about time; checks that both wrote the same image bytes.
#   tests/batch/throughput.sh SARSNAP_CLI [DATA_DIR] [JOBS_PER_SCENE]
set -euo pipefail
cli=$(realpath "${1:?usage: throughput.sh SARSNAP_CLI [DATA_DIR] [JOBS]}")
data=${2:-$(dirname "$0")/../../../shared/data}
n=${3:-40}
T=$(mktemp -d /tmp/sarsnap-throughput.XXXXXX)
trap 'rm -rf "$T"' EXIT

run() { # NAME SCENE_JSON CENTRES SCENE_OPTIONS...
  local name=$1 scene=$2 centres=$3; shift 3
  local seeds; seeds=$(seq -s, 1 $((n / 8)))
  cat >"$T/$name.json" <<SPEC
{"generate": {"scene": $scene, "centers": $centres, "scalesNmi": [1.3], "rangesNmi": [12],
  "bearingsDeg": [0, 90, 180, 270], "altitudesFt": [8000], "seeds": [$seeds], "grid": 256}}
SPEC
  local jobs; jobs=$("$cli" batch "$T/$name.json" --list | wc -l)
  local t0 t1 t2
  t0=$(date +%s.%N)
  "$cli" batch "$T/$name.json" --out "$T/$name-batch" --threads 1 --quiet >/dev/null
  t1=$(date +%s.%N)
  mkdir -p "$T/$name-single"
  "$cli" batch "$T/$name.json" --list | while read -r index id lat lon scale range bearing alt heading mode fid sensor seed; do
    "$cli" snapshot "$@" --center "${lat#lat=},${lon#lon=}" --scale "${scale#scale=}" --grid 256 \
      --range "${range#range=}" --bearing "${bearing#bearing=}" --alt "${alt#alt=}" --heading "${heading#heading=}" \
      --mode "${mode#mode=}" --fidelity "${fid#fidelity=}" --seed "${seed#seed=}" --threads 1 \
      --out "$T/$name-single/$id" >/dev/null
  done
  t2=$(date +%s.%N)
  local differ=0
  for d in "$T/$name-batch"/*/; do
    id=$(basename "$d")
    cmp -s "$d/snapshot.png" "$T/$name-single/$id.png" || differ=$((differ + 1))
  done
  python3 - "$name" "$jobs" "$t0" "$t1" "$t2" "$differ" <<'PY'
import sys
name, jobs, t0, t1, t2, differ = sys.argv[1], int(sys.argv[2]), *map(float, sys.argv[3:6]), int(sys.argv[6])
b, s = t1 - t0, t2 - t1
print(f"| {name} | {jobs} | {b:.1f} s | {jobs / b:.1f} | {s:.1f} s | {jobs / s:.2f} | {s / b:.1f}x | {'same bytes' if differ == 0 else str(differ) + ' PNGs differ'} |")
PY
}

echo "| scene | jobs (grid 256) | batch, one process | jobs/s | separate snapshot calls | jobs/s | saving | images |"
echo "|---|---|---|---|---|---|---|---|"
run default '"default"' '[[47.05, -40.03], [47.10, -39.95]]' --scene default
if [ -f "$data/monaco/N43E007.hgt.zip" ]; then
  dem="/vsizip/$(realpath "$data/monaco/N43E007.hgt.zip")/N43E007.hgt" osm=$(realpath "$data/monaco/monaco.osm.gz")
  run monaco "{\"dem\": \"$dem\", \"features\": [\"$osm\"]}" '[[43.737, 7.423], [43.745, 7.430]]' --dem "$dem" --features "$osm"
else
  echo "(monaco data absent in $data: the real-data row is skipped)"
fi
