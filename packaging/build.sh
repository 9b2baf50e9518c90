#!/usr/bin/env bash
# Installs what is missing to build and run (install-deps.sh; test.sh adds the test tools
# first), then configures and builds sarsnap (Release) in build/.
# Usage: packaging/build.sh [extra cmake configure arguments]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
top="$(dirname "$here")"
"$here/install-deps.sh"
cmake -S "$top" -B "$top/build" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build "$top/build" -j"$(nproc)"
