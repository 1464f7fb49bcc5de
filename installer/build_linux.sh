#!/usr/bin/env bash
# Build the one-folder Linux bundle: dist/sv3dvision/sv3dvision (+ a .tar.gz of it).
#
#   installer/build_linux.sh [--wheelhouse DIR] [--skip-smoke]
#
# Creates its own virtual environment (build/installer-venv), installs the project and
# PyInstaller into it, builds from installer/sv3dvision.spec and runs installer/smoke_test.sh
# on the result. Needs network access for the pip step only, unless --wheelhouse DIR points
# to wheels downloaded beforehand (see installer/README.md, "wheelhouse"). The bundle it
# makes needs neither network nor Python.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
PYTHON=${PYTHON:-python3}
VENV=$ROOT/build/installer-venv
WHEELHOUSE=""
SMOKE=1
while (($#)); do
  case $1 in
    --wheelhouse) WHEELHOUSE=$(realpath "$2"); shift 2 ;;
    --skip-smoke) SMOKE=0; shift ;;
    *) echo "build_linux.sh: unknown option $1" >&2; exit 2 ;;
  esac
done

pip_args=(-q)
[[ -n $WHEELHOUSE ]] && pip_args+=(--no-index --find-links "$WHEELHOUSE")

echo "== venv $VENV"
"$PYTHON" -m venv --clear "$VENV"
"$VENV/bin/pip" install "${pip_args[@]}" --upgrade pip
# A regular (not editable) install: PyInstaller must see the package as installed files.
"$VENV/bin/pip" install "${pip_args[@]}" "$ROOT[gui]" "pyinstaller>=6.6"

echo "== pyinstaller"
rm -rf "$ROOT/dist/sv3dvision"
start=$(date +%s)
"$VENV/bin/pyinstaller" --noconfirm --clean --log-level WARN \
  --distpath "$ROOT/dist" --workpath "$ROOT/build/pyinstaller" "$ROOT/installer/sv3dvision.spec"
echo "built in $(( $(date +%s) - start )) s"

version=$("$VENV/bin/python" -c "from importlib.metadata import version; print(version('sv3dvision'))")
archive="$ROOT/dist/sv3dvision-$version-linux-$(uname -m).tar.gz"
tar -C "$ROOT/dist" -czf "$archive" sv3dvision
echo "== bundle: $(du -sh "$ROOT/dist/sv3dvision" | cut -f1) on disk, archive $(du -h "$archive" | cut -f1): $archive"

if ((SMOKE)); then
  "$ROOT/installer/smoke_test.sh" "$ROOT/dist/sv3dvision"
fi
