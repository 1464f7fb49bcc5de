#!/usr/bin/env bash
# Install sv3dvision at the station from a wheelhouse (make_wheelhouse.sh), with no network:
#   installer/install_offline.sh WHEELHOUSE [VENV]        (default VENV: /opt/sv3dvision-venv)
# Then checks the installation on the bundled sample project.
set -euo pipefail
WHEELHOUSE=$(realpath "$1")
VENV=${2:-/opt/sv3dvision-venv}
PYTHON=${PYTHON:-python3}
"$PYTHON" -m venv "$VENV"
"$VENV/bin/pip" install -q --no-index --find-links "$WHEELHOUSE" "sv3dvision[gui]"
"$VENV/bin/sv3dvision" --version
sample=$("$VENV/bin/python" -c "from sv3dvision.resources import resource_path; print(resource_path('samples', 'room.project.json'))")
out=$(mktemp)
"$VENV/bin/sv3dvision" measure "$sample" --json "$out"
echo "installed in $VENV; the sample measures (sv3dvision measure $sample)"
rm -f "$out"
