#!/usr/bin/env bash
# The layering rule of sim_core (docs/architecture.md): a folder includes only itself and the
# folders below it, base < scene < patch < sensors < sar < study < output < exercise < batch < referees; no Qt or VTK anywhere in
# sim_core; and the GUI (app/ outside cli/, widgets/) never includes the referees. CTest runs it.
set -euo pipefail
top="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
cd "$top"
layers=(base scene patch sensors sar study output exercise batch referees)
rank() { local i; for i in "${!layers[@]}"; do [ "${layers[$i]}" = "$1" ] && { echo "$i"; return; }; done; echo -1; }
bad=0
for dir in sim_core/*/; do
  layer=$(basename "$dir")
  own=$(rank "$layer")
  if [ "$own" -lt 0 ]; then echo "sim_core/$layer: not a known layer (add it to tests/layering/check_layering.sh)"; bad=1; continue; fi
  while IFS= read -r hit; do
    file=${hit%%:*}; inc=$(sed -E 's/.*#include *"([^"]+)".*/\1/' <<<"$hit")
    case "$inc" in */*) ;; *) echo "$file: include \"$inc\" without its folder"; bad=1; continue;; esac
    to=$(rank "${inc%%/*}")
    if [ "$to" -lt 0 ]; then echo "$file: includes \"$inc\", not a sim_core layer"; bad=1
    elif [ "$to" -gt "$own" ]; then echo "$file: $layer includes \"$inc\" from a layer above it"; bad=1; fi
  done < <(grep -HnE '^\s*#include\s*"' "$dir"*.h "$dir"*.cpp 2>/dev/null || true)
done
if grep -rnE '#include *[<"](Q[A-Z][A-Za-z]*|Qt[A-Za-z]*/|vtk[A-Za-z0-9]*\.h)' sim_core; then
  echo "sim_core includes Qt or VTK (above)"; bad=1
fi
if grep -rnE '#include *"referees/' app widgets 2>/dev/null | grep -v '^app/cli/'; then
  echo "the GUI includes the referees (above): they are for the CLI and the tests only"; bad=1
fi
[ $bad -eq 0 ] && echo "layering: sim_core includes only downward (${layers[*]})"
exit $bad
