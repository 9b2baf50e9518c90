#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to the workstation on the embedded default scene:
# installs what is missing to build and run it (not the test tools), builds (Release) and
# launches sarsnap. Arguments go to sarsnap.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
"$here/build.sh"
exec "$(dirname "$here")/build/app/sarsnap" "$@"
