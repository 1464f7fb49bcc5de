#!/usr/bin/env bash
# Smoke test of a built bundle, with no network and no Python on the PATH:
#   installer/smoke_test.sh [BUNDLE_DIR]      (default dist/sv3dvision)
#
# 1. `sv3dvision --version`;
# 2. `sv3dvision measure` on the bundled sample: exit 0 and measurements in the JSON;
# 3. `sv3dvision gui SAMPLE --screenshot OUT.png` under xvfb-run: a PNG of the window.
# Prints the start-up times. Runs inside a network namespace with no interface
# (`unshare -n`, as root) when possible, so a hidden download would fail the test.
# Not part of the pytest suite (a build takes minutes); run it after each build.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUNDLE=$(realpath "${1:-$ROOT/dist/sv3dvision}")
EXE=$BUNDLE/sv3dvision
[[ -x $EXE ]] || { echo "smoke: no executable $EXE" >&2; exit 2; }
[[ -x $BUNDLE/sv3dvision-gui ]] || { echo "smoke: no executable $BUNDLE/sv3dvision-gui" >&2; exit 1; }
SAMPLE=$(find "$BUNDLE" -path '*resources/samples/room.project.json' | head -1)
[[ -n $SAMPLE ]] || { echo "smoke: the sample is not in the bundle" >&2; exit 1; }
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT

# A clean environment: no Python, no virtualenv, no user settings from this machine.
run_clean() {
  env -i PATH=/usr/bin:/bin HOME="$WORK/home" XDG_CONFIG_HOME="$WORK/config" \
      XDG_STATE_HOME="$WORK/state" XDG_CACHE_HOME="$WORK/cache" LANG=C.UTF-8 "$@"
}
mkdir -p "$WORK/home"
NET=()
if [[ $(id -u) -eq 0 ]] && unshare -n true 2>/dev/null; then
  NET=(unshare -n)
  echo "smoke: running without network (unshare -n)"
else
  echo "smoke: warning: cannot drop the network (unshare -n needs root); running with it"
fi

now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", b - a }'; }

t0=$(now)
version=$(run_clean "${NET[@]}" "$EXE" --version)
t1=$(now)
echo "smoke: $version; --version took $(elapsed "$t0" "$t1") s"

t0=$(now)
set +e
run_clean "${NET[@]}" "$EXE" measure "$SAMPLE" --json "$WORK/measure.json" 2>"$WORK/measure.err"
rc=$?
set -e
t1=$(now)
if [[ $rc -ne 0 ]]; then
  echo "smoke: measure failed (exit $rc):" >&2; cat "$WORK/measure.err" >&2; exit 1
fi
grep -q '"measurements"' "$WORK/measure.json" || { echo "smoke: measure wrote no measurements" >&2; exit 1; }
echo "smoke: measure on the sample: exit 0 in $(elapsed "$t0" "$t1") s"
# The audit log, in the platform's log folder of the clean environment (XDG_STATE_HOME).
log=$WORK/state/sv3dvision/log/audit.log
grep -q '"event": "measure"' "$log" 2>/dev/null || { echo "smoke: no audit record in $log" >&2; exit 1; }
echo "smoke: audit log written ($log)"

command -v xvfb-run >/dev/null || { echo "smoke: xvfb-run is needed for the GUI check" >&2; exit 2; }
t0=$(now)
set +e
run_clean "${NET[@]}" /usr/bin/xvfb-run -a -s "-screen 0 1920x1200x24" \
  "$EXE" gui "$SAMPLE" --screenshot "$WORK/window.png" 2>"$WORK/gui.err"
rc=$?
set -e
t1=$(now)
if [[ $rc -ne 0 || ! -s $WORK/window.png ]]; then
  echo "smoke: gui --screenshot failed (exit $rc):" >&2; cat "$WORK/gui.err" >&2; exit 1
fi
# PNG signature and the width/height from the IHDR chunk.
sig=$(head -c 8 "$WORK/window.png" | od -An -tx1 | tr -d ' \n')
[[ $sig == 89504e470d0a1a0a ]] || { echo "smoke: the screenshot is not a PNG" >&2; exit 1; }
dims=$(od -An -tu1 -j16 -N8 "$WORK/window.png" | awk '{printf "%dx%d", $3*256+$4, $7*256+$8}')
echo "smoke: gui --screenshot on the sample: $dims PNG in $(elapsed "$t0" "$t1") s (start, load, solve, render, exit)"
if [[ -n ${SMOKE_SCREENSHOT:-} ]]; then cp "$WORK/window.png" "$SMOKE_SCREENSHOT"; fi

# The windowed program (shortcuts, file associations): same window, no console needed.
set +e
run_clean "${NET[@]}" /usr/bin/xvfb-run -a -s "-screen 0 1920x1200x24" \
  "$BUNDLE/sv3dvision-gui" "$SAMPLE" --screenshot "$WORK/window-gui.png" 2>"$WORK/gui2.err"
rc=$?
set -e
[[ $rc -eq 0 && -s $WORK/window-gui.png ]] || { echo "smoke: sv3dvision-gui failed (exit $rc):" >&2; cat "$WORK/gui2.err" >&2; exit 1; }
echo "smoke: sv3dvision-gui --screenshot: ok"

# A bad input is one line, no traceback, from the frozen program too.
printf 'not an image' > "$WORK/bad.jpg"
set +e
run_clean "${NET[@]}" "$EXE" analyze "$WORK/bad.jpg" 2>"$WORK/bad.err" >/dev/null
rc=$?
set -e
if [[ $rc -ne 2 ]] || grep -q Traceback "$WORK/bad.err"; then
  echo "smoke: a bad image did not give exit 2 and one line:" >&2; cat "$WORK/bad.err" >&2; exit 1
fi
echo "smoke: bad image refused: $(head -1 "$WORK/bad.err")"
echo "smoke: bundle $(du -sh "$BUNDLE" | cut -f1) — passed"
