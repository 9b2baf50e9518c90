#!/usr/bin/env bash
# The build runs on older CPUs and gives the same bytes there: the golden requests
# (tests/golden/output_hashes.sh, at a small grid: qemu is slow) run natively, then under
# qemu-x86_64 as a Nehalem (x86-64-v2: no AVX, the baseline paths) and as a Haswell (AVX2 and
# FMA, no AVX-512: the x86-64-v3 clones and no AVX-512 intrinsics), and every PNG and GeoTIFF
# must be byte-identical to the native run's. A build that uses an instruction the emulated CPU
# lacks dies with SIGILL here.
#   cpu_portability.sh CLI DATA_DIR [GRID]     (GRID default 128)
# Exits 77 (CTest's skip) where qemu-x86_64 is absent; real-data cases are left out, with a
# message, where ../shared/data is absent.
set -euo pipefail
cli="$1"; data="$2"; grid="${3:-128}"
qemu="$(command -v qemu-x86_64 || true)"
if [ -z "$qemu" ]; then
  echo "cpu_portability: qemu-x86_64 not installed (packaging/install-deps.sh --test installs qemu-user): skipped"
  exit 77
fi
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
export GDAL_PAM_ENABLED=NO

# The golden cases, each at GRID.
cases=(default)
args_default=(--scene default)
if [ -f "$data/sao_tome/n00_e006_3arc_v2.dt1" ]; then
  cases+=(sao_tome)
  args_sao_tome=(--dem "$data/sao_tome/n00_e006_3arc_v2.dt1" --center 0.25,6.6 --scale 2.6 --range 20 --bearing 0
                 --alt 15000 --heading 90)
else echo "cpu_portability: ../shared/data/sao_tome absent, case skipped"; fi
if [ -f "$data/monaco/N43E007.hgt.zip" ]; then
  cases+=(monaco)
  args_monaco=(--dem "$data/monaco/N43E007.hgt.zip" --features "$data/monaco/monaco.osm.gz" --center 43.737,7.423
               --scale 0.65 --range 12 --bearing 0 --alt 8000 --heading 60)
else echo "cpu_portability: ../shared/data/monaco absent, case skipped"; fi
if [ -f "$data/mt_hood/lf_elev_220_mt_hood_utm.tif" ]; then
  cases+=(mt_hood)
  args_mt_hood=(--dem "$data/mt_hood/lf_elev_220_mt_hood_utm.tif" --center 45.373,-121.696 --scale 1.3 --range 10
                --bearing 45 --alt 14000 --heading 135 --fidelity reference)
else echo "cpu_portability: ../shared/data/mt_hood absent, case skipped"; fi

run_all() { # label, launcher...
  local label="$1"; shift
  local dir="$tmp/$label" start
  mkdir -p "$dir"
  start=$(date +%s)
  for c in "${cases[@]}"; do
    local -n a="args_$c"
    # qemu's warnings about CPU features TCG does not model are noise; anything else is shown.
    if ! "$@" "$cli" snapshot "${a[@]}" --grid "$grid" --out "$dir/$c" --layers --threads 2 >"$dir/$c.log" 2>&1; then
      echo "FAIL: $c on $label:"; grep -v "TCG doesn't support requested feature" "$dir/$c.log" | tail -20
      return 1
    fi
  done
  (cd "$dir" && sha256sum -- *.png *.tif | LC_ALL=C sort -k2) >"$tmp/$label.txt"
  echo "cpu_portability: $label: $(wc -l <"$tmp/$label.txt") outputs in $(( $(date +%s) - start )) s"
}

run_all native
fail=0
for cpu in Nehalem Haswell; do
  if ! run_all "$cpu" "$qemu" -cpu "$cpu"; then fail=1; continue; fi
  if ! diff -u "$tmp/native.txt" "$tmp/$cpu.txt" >"$tmp/$cpu.diff"; then
    echo "CHANGED under qemu -cpu $cpu (native vs emulated hashes):"; cat "$tmp/$cpu.diff"; fail=1
  fi
done
[ $fail -eq 0 ] && echo "cpu_portability: every output byte-identical natively and as Nehalem and Haswell (grid $grid)"
exit $fail
