#!/usr/bin/env bash
# What the CLI makes for the default scene and three real-data requests (São Tomé DTED, Monaco
# SRTM + OSM, Mt Hood UTM with every preset's knobs at their defaults), hashed.
#   output_hashes.sh CLI DIGEST DATA_DIR record [all]        writes tests/golden/output_hashes.txt
#   output_hashes.sh CLI DIGEST DATA_DIR check [CASES]       compares against it (CTest runs this)
# CASES: all (the default), default (the embedded scene only) or data (the real-data requests
# only). DIGEST is sarsnap_raster_digest (raster_digest.cpp). DATA_DIR is ../shared/data, or
# $SARSNAP_DATA when set (as the Qt Test executables read it: an empty folder hides the data).
#
# Hashed per raster (the PNG, the GeoTIFF and every layer GeoTIFF): its decoded pixels
# (NAME:pixels) and its georeference (NAME:georef: geotransform, CRS as a PROJ string, nodata),
# not the file's bytes, so that a libpng, zlib, libtiff or GDAL upgrade that encodes the same
# image differently is not a change. The JSON is not hashed (it holds timings).
#
# Real-data cases are left out, with a message, where their data is absent; `check data` with
# every real-data case absent exits 77, which CTest reports as Skipped (SKIP_RETURN_CODE).
set -euo pipefail
cli="$1"; digest="$2"; data="${SARSNAP_DATA:-$3}"; mode="${4:-check}"; cases="${5:-all}"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
golden="$here/output_hashes.txt"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
export GDAL_PAM_ENABLED=NO
case "$cases" in all|default|data) ;; *) echo "output_hashes: cases must be all, default or data, not '$cases'"; exit 2;; esac
if [ "$mode" = record ] && [ "$cases" != all ]; then echo "output_hashes: record writes every case (all)"; exit 2; fi

ran=() absent=()
run() { # name, args...
  local name="$1"; shift
  "$cli" snapshot "$@" --out "$tmp/$name" --layers --threads 2 >/dev/null
  ran+=("$name")
}
real() { # name, the data file it needs, args...
  local name="$1" need="$2"; shift 2
  if [ -f "$need" ]; then run "$name" "$@"
  else echo "output_hashes: $need absent, case $name skipped (see ../shared/data/README.md)"; absent+=("$name"); fi
}
if [ "$cases" != data ]; then run default --scene default; fi
if [ "$cases" != default ]; then
  real sao_tome "$data/sao_tome/n00_e006_3arc_v2.dt1" --dem "$data/sao_tome/n00_e006_3arc_v2.dt1" --center 0.25,6.6 \
      --scale 2.6 --grid 256 --range 20 --bearing 0 --alt 15000 --heading 90
  real monaco "$data/monaco/N43E007.hgt.zip" --dem "$data/monaco/N43E007.hgt.zip" --features "$data/monaco/monaco.osm.gz" \
      --center 43.737,7.423 --scale 0.65 --grid 512 --range 12 --bearing 0 --alt 8000 --heading 60
  real mt_hood "$data/mt_hood/lf_elev_220_mt_hood_utm.tif" --dem "$data/mt_hood/lf_elev_220_mt_hood_utm.tif" \
      --center 45.373,-121.696 --scale 1.3 --grid 256 --range 10 --bearing 45 --alt 14000 --heading 135 --fidelity reference
fi
if [ "$mode" = record ] && [ ${#absent[@]} -gt 0 ]; then
  echo "output_hashes: not recording without ${absent[*]} (their lines would be lost)"; exit 1
fi
if [ ${#ran[@]} -eq 0 ]; then echo "output_hashes: every case's data absent: nothing checked (skipped)"; exit 77; fi

for f in "$tmp"/*.png "$tmp"/*.tif; do
  name="$(basename "$f")"
  # Assignments, so that a digest that fails stops the script (set -e, pipefail).
  pixels=$("$digest" pixels "$f" | sha256sum); georef=$("$digest" georef "$f" | sha256sum)
  echo "${pixels%% *}  $name:pixels" >> "$tmp/unsorted.txt"
  echo "${georef%% *}  $name:georef" >> "$tmp/unsorted.txt"
done
LC_ALL=C sort -k2 "$tmp/unsorted.txt" > "$tmp/hashes.txt"
if [ "$mode" = record ]; then
  cp "$tmp/hashes.txt" "$golden"; echo "recorded $(wc -l < "$golden") hashes in $golden"; exit 0
fi
# Compare the files this run produced (cases skipped for absent data are not failures), and
# miss none the record holds for the cases that ran.
fail=0
while read -r sum entry; do
  want=$(awk -v f="$entry" '$2 == f { print $1 }' "$golden")
  if [ -z "$want" ]; then echo "no recorded hash for $entry"; fail=1
  elif [ "$want" != "$sum" ]; then
    echo "CHANGED: $entry"; fail=1
    if [[ "$entry" == *:georef ]]; then echo "  its georeference now:"; "$digest" georef "$tmp/${entry%:georef}" | sed 's/^/    /'; fi
  fi
done < "$tmp/hashes.txt"
for c in "${ran[@]}"; do
  while read -r _ entry; do
    case "$entry" in "$c".*|"$c"_*) awk -v f="$entry" '$2 == f { n++ } END { exit !n }' "$tmp/hashes.txt" || { echo "MISSING: $entry (recorded, not made)"; fail=1; };; esac
  done < "$golden"
done
if [ $fail -eq 0 ]; then
  echo "output_hashes: $(wc -l < "$tmp/hashes.txt") pixel and georeference hashes of ${ran[*]} identical to the record"
fi
exit $fail
