#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to the whole test suite: installs what is missing
# (what running needs and what the tests need: install-deps.sh --test), builds, and runs ctest
# under xvfb-run (GUI tests get a real X display), ending with CTest's summary line.
# Tests needing ../shared/data skip with a message where it is absent.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
top="$(dirname "$here")"
"$here/install-deps.sh" --test
"$here/build.sh"
cd "$top/build"
# A fresh default-scene cache per run: the tests must show it builds from nothing.
rm -rf tests/cache
exec xvfb-run -a -s "-screen 0 1920x1080x24" ctest --output-on-failure --no-label-summary -j"$(nproc)"
