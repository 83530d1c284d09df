#!/usr/bin/env bash
# Install the native stack CFD-CPM needs, from Debian's packages only.
# Idempotent: does nothing (and needs no network) when everything is present.
#   - adds a deb-src entry for bookworm main (needed by `apt-get source`)
#   - apt-get installs the packages below if any is missing
# Nothing here may conflict with what OpenFOAM and LIGGGHTS users have
# installed: Debian's paraview, python3-paraview and liggghts (so VTK is
# libvtk9.1 only: libvtk9-dev's python3-vtk9 conflicts with python3-paraview;
# cmake/CfdCpmVTK.cmake). tests/integration/coexists-with-paraview.sh checks it.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build ccache pkg-config dpkg-dev xz-utils bzip2
  libopenmpi-dev openmpi-bin
  libeigen3-dev libgtest-dev
  libvtk9.1 libjpeg-dev zlib1g-dev   # VTK: runtime only (cmake/CfdCpmVTK.cmake says why)
  openfoam libopenfoam openfoam-examples
  python3-numpy python3-matplotlib
)

# --list: print the packages (for tests/integration/coexists-with-paraview.sh)
if [ "${1:-}" = "--list" ]; then echo "${PACKAGES[*]}"; exit 0; fi

LOG_DIR=${CFDCPM_CACHE:-$HOME/.cache/cfd-cpm}/logs
mkdir -p "$LOG_DIR"
LOG=$LOG_DIR/setup-deps.log
# apt is verbose: its output goes to the log; on failure the tail is shown.
run_logged() {
  if ! "$@" >>"$LOG" 2>&1; then
    echo "[setup] FAILED: $*  (last lines of $LOG:)" >&2
    tail -n 25 "$LOG" >&2
    exit 1
  fi
}

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

# deb-src entry, so that `apt-get source --tar-only` works.
SRC_FILE=/etc/apt/sources.list.d/cfd-cpm-deb-src.sources
need_update=0
if ! grep -rqsE '^(deb-src|Types:.*deb-src)' /etc/apt/sources.list /etc/apt/sources.list.d/; then
  echo "[setup] adding deb-src entry: $SRC_FILE"
  $SUDO tee "$SRC_FILE" >/dev/null <<'SRC'
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: bookworm bookworm-updates
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SRC
  need_update=1
fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

# The source lists are needed by apt-get source; refresh them once if never fetched.
if ! ls /var/lib/apt/lists/*_source_Sources* >/dev/null 2>&1; then need_update=1; fi

if [ "${#missing[@]}" -gt 0 ] || [ "$need_update" -eq 1 ]; then
  echo "[setup] apt-get update"
  run_logged $SUDO apt-get update
fi
if [ "${#missing[@]}" -gt 0 ]; then
  echo "[setup] installing: ${missing[*]} (log: $LOG)"
  run_logged $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "[setup] all Debian packages present"
fi
