#!/usr/bin/env bash
# Download every wheel sv3dvision needs into a folder, once, on a connected machine:
#   installer/make_wheelhouse.sh [DIR] [--with-pyinstaller]      (default DIR: dist/wheelhouse)
# The machine must match the station: OS, CPU architecture and Python minor version
# (wheels are platform-specific). Copy DIR to the station and run install_offline.sh there.
set -euo pipefail
cd "$(dirname "$0")/.."
DIR=${1:-dist/wheelhouse}
PYTHON=${PYTHON:-python3}
mkdir -p "$DIR"
"$PYTHON" -m pip download -q --dest "$DIR" ".[gui]"
"$PYTHON" -m pip wheel -q --no-deps --wheel-dir "$DIR" .     # the project's own wheel
if [[ ${2:-} == --with-pyinstaller ]]; then
  "$PYTHON" -m pip download -q --dest "$DIR" "pyinstaller>=6.6" pip   # to build the bundle offline too
fi
echo "wheelhouse $DIR: $(ls "$DIR" | wc -l) files, $(du -sh "$DIR" | cut -f1)"
