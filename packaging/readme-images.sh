#!/usr/bin/env bash
# Regenerates the pictures of README.md and docs/ (into docs/images/) from the current build: a
# default-scene snapshot with its reflectivity and shadow layers, the instructor, trainee, coverage and exercise screenshots
# the GUI tests write, the out-the-window view from sarsnap-cli render and the out-the-window tab
# test_perspective writes, and the workbench screenshots of test_workbench_gui.
# Run after packaging/test.sh (it needs build/ and the test's screenshot).
set -euo pipefail
top="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="$top/docs/images"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out"
"$top/build/app/sarsnap-cli" snapshot --scene default --out "$tmp/d" --layers >/dev/null
cp "$tmp/d.png" "$out/snapshot_default.png"
GDAL_PAM_ENABLED=NO gdal_translate -q -of PNG -ot Byte -scale 0 255 0 255 "$tmp/d_reflectivity.tif" "$out/snapshot_default_reflectivity.png"
GDAL_PAM_ENABLED=NO gdal_translate -q -of PNG -ot Byte -scale 0 1 0 255 "$tmp/d_shadow.tif" "$out/snapshot_default_shadow.png"
# The out-the-window view from the command line (VTK offscreen: needs an X display, so Xvfb).
xvfb-run -a -s "-screen 0 1920x1080x24" "$top/build/app/sarsnap-cli" render --scene default --size 1280x800 \
    --out "$out/otw_default.png" >/dev/null
f="$top/build/tests/tmp/screenshots_otw/perspective_panel.png" # written by test_perspective
if [ -f "$f" ]; then cp "$f" "$out/perspective_panel.png"; else echo "no perspective_panel.png: run packaging/test.sh first" >&2; fi
for shot in mainwindow trainee trainee_sar_ir; do
  f="$top/build/tests/tmp/screenshots/$shot.png"
  if [ -f "$f" ]; then cp "$f" "$out/$shot.png"; else echo "no GUI screenshot $shot.png: run packaging/test.sh first" >&2; fi
done
f="$top/build/tests/tmp/screenshots_correlation/correlation.png" # written by test_correlation
if [ -f "$f" ]; then cp "$f" "$out/correlation.png"; else echo "no GUI screenshot correlation.png: run packaging/test.sh first" >&2; fi
# The visual and IR plan views of the default snapshot.
"$top/build/app/sarsnap-cli" snapshot --scene default --out "$tmp/s" --sensors visual,ir --time 2026-06-21T10:00 >/dev/null
cp "$tmp/s_visual.png" "$out/snapshot_default_visual.png"
cp "$tmp/s_ir.png" "$out/snapshot_default_ir.png"
"$top/build/app/sarsnap-cli" snapshot --scene default --out "$tmp/n" --sensors ir --env-preset night >/dev/null
cp "$tmp/n_ir.png" "$out/snapshot_default_ir_night.png"
for shot in coverage exercise_trainee exercise_score; do
  f="$top/build/tests/tmp/screenshots_exercise/$shot.png"
  if [ -f "$f" ]; then cp "$f" "$out/$shot.png"; else echo "no GUI screenshot $shot.png: run packaging/test.sh first" >&2; fi
done
for shot in workbench workbench_ab; do # written by test_workbench_gui
  f="$top/build/tests/tmp/screenshots_workbench/$shot.png"
  if [ -f "$f" ]; then cp "$f" "$out/$shot.png"; else echo "no GUI screenshot $shot.png: run packaging/test.sh first" >&2; fi
done
# A parameter sweep's contact sheet: ambient k1 against the noise sigma on the
# default scene at 512 px.
"$top/build/app/sarsnap-cli" snapshot --scene default --grid 512 --out "$tmp/sw" --save-request "$tmp/sweep_base.json" >/dev/null
"$top/build/app/sarsnap-cli" sweep --params "$tmp/sweep_base.json" --vary incidence.k1=0.1,0.3,0.6 --vary noise.sigma=0,10,25 \
    --thumb 200 --out "$tmp/sweep" >/dev/null
cp "$tmp/sweep/contact_sheet.png" "$out/sweep_contact_sheet.png"
# Faceted against continuous terrain normals (params.planView.smoothNormals false / true) on a
# São Tomé patch whose pixels are much finer than its 3" DTED posts: crops of I.N (incidence
# layer) and of the final image.
sao="$top/../shared/data/sao_tome/n00_e006_3arc_v2.dt1"
if [ -f "$sao" ]; then
  echo '{"params": {"planView": {"smoothNormals": false}}}' > "$tmp/faceted.json"
  for v in faceted smooth; do
    extra=(); [ "$v" = faceted ] && extra=(--params "$tmp/faceted.json")
    "$top/build/app/sarsnap-cli" snapshot --dem "$sao" --center 0.215,6.59 --scale 1.3 --grid 1024 --range 8 --bearing 45 \
        --alt 25000 --heading 315 "${extra[@]}" --out "$tmp/sao_$v" --layers >/dev/null
    GDAL_PAM_ENABLED=NO gdal_translate -q -of PNG -ot Byte -scale -0.2 1 0 255 -srcwin 352 352 320 320 "$tmp/sao_${v}_incidence.tif" \
        "$out/surface_${v}_incidence.png"
    GDAL_PAM_ENABLED=NO gdal_translate -q -of PNG -srcwin 352 352 320 320 "$tmp/sao_$v.png" "$out/surface_${v}_image.png"
  done
else
  echo "no $sao: the faceted/smooth surface crops were not regenerated" >&2
fi
echo "Documentation images updated in $out"
