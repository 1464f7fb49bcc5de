#!/usr/bin/env bash
# Install the Debian/Ubuntu packages sv3dvision needs beyond Python itself. Idempotent:
# packages already installed are skipped, so it is cheap to run every time.
#
#   scripts/install-system-packages.sh [--gui | --test] [--list]
#
#   (default) --test  everything: the venv module, the desktop libraries, the virtual X
#                     server and poppler-utils (what the README's test command and CI need)
#   --gui             the venv module and the libraries the desktop application loads
#   --list            print the package names and exit (for other distributions or by hand)
#
# Runs apt-get as root, or through sudo when not root. On a system without apt-get it says
# which packages to install by hand and exits 1. The one list of packages: .ci/run, the
# README and installer/README.md all use this script.
set -euo pipefail

want=test
list=0
for arg in "$@"; do
  case $arg in
    --gui) want=gui ;;
    --test) want=test ;;
    --list) list=1 ;;
    -h|--help) sed -n '2,15p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "install-system-packages: unknown option $arg (try --help)" >&2; exit 2 ;;
  esac
done

# python3-venv: `python3 -m venv`. The rest are the shared libraries the PySide6 (Qt 6) and
# VTK wheels load: EGL/GL, GLib, fontconfig (and through it a font), xkbcommon, D-Bus and
# the libraries of Qt's xcb platform plugin. A desktop session already has them; a server
# or a minimal system does not.
base=(python3-venv)
gui=(
  libegl1 libgl1 libfontconfig1 libxkbcommon0 libxkbcommon-x11-0 libdbus-1-3
  libxcb-cursor0 libxcb-icccm4 libxcb-image0 libxcb-keysyms1 libxcb-randr0
  libxcb-render-util0 libxcb-shape0 libxcb-xinerama0 libxcb-xfixes0 libxcb-xkb1 libx11-xcb1
)
# The tests: a virtual X server for the window tests, pdftotext/pdfinfo to read the report.
test=(xvfb xauth poppler-utils)

packages=("${base[@]}" "${gui[@]}")
[[ $want == test ]] && packages+=("${test[@]}")

if ! command -v apt-get >/dev/null 2>&1; then
  if [[ $list == 1 ]]; then
    echo "${packages[*]} libglib2.0-0"
    exit 0
  fi
  echo "install-system-packages: no apt-get here; install these (or your distribution's" \
       "equivalents) by hand: ${packages[*]} libglib2.0-0" >&2
  exit 1
fi
# GLib was renamed for the 64-bit time_t transition (Debian 13, Ubuntu 24.04).
if apt-cache show libglib2.0-0t64 >/dev/null 2>&1; then
  packages+=(libglib2.0-0t64)
else
  packages+=(libglib2.0-0)
fi
if [[ $list == 1 ]]; then
  echo "${packages[*]}"
  exit 0
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}\n' "$p" 2>/dev/null | grep -q '^install ok installed$' \
    || missing+=("$p")
done
((${#missing[@]})) || exit 0

sudo=()
if [[ $(id -u) -ne 0 ]]; then
  if ! command -v sudo >/dev/null 2>&1; then
    echo "install-system-packages: not root and no sudo; as root run:" \
         "apt-get install ${missing[*]}" >&2
    exit 1
  fi
  sudo=(sudo)
fi
echo "install-system-packages: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -qq
"${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
