#!/usr/bin/env bash
# Build the macOS bundle: dist/sv3dvision.app (and the one-folder dist/sv3dvision) plus a
# compressed disk image dist/sv3dvision-<version>-macos-<arch>.dmg.
#
#   installer/build_macos.sh [--wheelhouse DIR] [--skip-smoke]
#
# Needs Python 3.11+ from python.org or Homebrew (PYTHON=... to choose). Network is needed
# for the pip step only, unless --wheelhouse DIR holds wheels downloaded beforehand. Build
# on the oldest macOS you support and on each architecture (arm64, x86_64): PyInstaller
# does not cross-compile. The app is not signed: users open it the first time with
# right-click > Open (or sign it with `codesign --deep -s "Developer ID ..."` and notarize).
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
PYTHON=${PYTHON:-python3}
VENV=$ROOT/build/installer-venv
WHEELHOUSE=""
SMOKE=1
while (($#)); do
  case $1 in
    --wheelhouse) WHEELHOUSE=$(cd "$2" && pwd); shift 2 ;;
    --skip-smoke) SMOKE=0; shift ;;
    *) echo "build_macos.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
pip_args=(-q)
[[ -n $WHEELHOUSE ]] && pip_args+=(--no-index --find-links "$WHEELHOUSE")

"$PYTHON" -m venv --clear "$VENV"
"$VENV/bin/pip" install "${pip_args[@]}" --upgrade pip
"$VENV/bin/pip" install "${pip_args[@]}" "$ROOT[gui]" "pyinstaller>=6.6"
rm -rf "$ROOT/dist/sv3dvision" "$ROOT/dist/sv3dvision.app"
"$VENV/bin/pyinstaller" --noconfirm --clean --log-level WARN \
  --distpath "$ROOT/dist" --workpath "$ROOT/build/pyinstaller" "$ROOT/installer/sv3dvision.spec"

version=$("$VENV/bin/python" -c "from importlib.metadata import version; print(version('sv3dvision'))")
echo "== bundle: $(du -sh "$ROOT/dist/sv3dvision.app" | cut -f1)"
if ((SMOKE)); then
  exe=$ROOT/dist/sv3dvision.app/Contents/MacOS/sv3dvision
  sample=$(find "$ROOT/dist/sv3dvision.app" -name room.project.json | head -1)
  tmp=$(mktemp -d)
  /usr/bin/time -p "$exe" --version
  "$exe" measure "$sample" --json "$tmp/measure.json"
  /usr/bin/time -p "$exe" gui "$sample" --screenshot "$tmp/window.png"
  [[ -s $tmp/window.png ]] && echo "smoke: passed"
fi
dmg=$ROOT/dist/sv3dvision-$version-macos-$(uname -m).dmg
rm -f "$dmg"
hdiutil create -volname sv3dvision -srcfolder "$ROOT/dist/sv3dvision.app" -ov -format UDZO "$dmg"
echo "== $dmg"
