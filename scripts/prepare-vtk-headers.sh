#!/usr/bin/env bash
# Prepare VTK 9.1's headers in the cache (idempotent), without installing
# Debian's libvtk9-dev.
#
#   prepare-vtk-headers.sh CACHE_DIR
#
# Why: libvtk9-dev depends on python3-vtk9, which conflicts with ParaView's
# python3-paraview (what `apt install paraview` brings, and Debian's liggghts
# recommends ParaView). Installing libvtk9-dev would remove the user's
# ParaView Python; installing ParaView later would remove libvtk9-dev and
# break the next build. So the build uses VTK's runtime libraries
# (libvtk9.1, which coexists with ParaView) and the headers of libvtk9-dev
# taken from its .deb into the cache (apt-get download + dpkg-deb -x), as the
# OpenFOAM headers come from the openfoam source package (docs/build.md).
# The .deb is the one of the installed libvtk9.1's version, so headers and
# libraries always match. The last line printed on stdout is the folder
# whose include/vtk-9.1 is the include path.
set -euo pipefail

CACHE_DIR=$1
log() { echo "[vtk-prepare] $*" >&2; }
die() { echo "[vtk-prepare] ERROR: $*" >&2; exit 1; }

arch=$(dpkg --print-architecture)
status=$(dpkg-query -W -f='${db:Status-Status}' "libvtk9.1:$arch" 2>/dev/null || true)
[ "$status" = installed ] \
  || die "libvtk9.1 (VTK's runtime libraries) is not installed: scripts/setup-deps.sh installs it"
version=$(dpkg-query -W -f='${Version}' "libvtk9.1:$arch")
mkdir -p "$CACHE_DIR/downloads"
exec 9>"$CACHE_DIR/.vtk-prepare.lock"
flock 9

safe=$(echo "$version" | tr -c 'A-Za-z0-9.+\n' '_')
dest="$CACHE_DIR/vtk-headers-$safe"
if [ -f "$dest/.prepared" ]; then echo "$dest"; exit 0; fi

deb="$CACHE_DIR/downloads/libvtk9-dev_${safe}_$arch.deb"
if [ ! -f "$deb" ]; then
  log "fetching libvtk9-dev=$version with apt-get download (not installed)"
  dl=$(mktemp -d "$CACHE_DIR/downloads/.vtk-dl.XXXXXX")
  ( cd "$dl" && apt-get download "libvtk9-dev:$arch=$version" >&2 ) \
    || { rm -rf "$dl"; die "apt-get download libvtk9-dev=$version failed: run apt-get update; if the mirror has a newer point release, apt-get install --only-upgrade libvtk9.1 first (headers and libraries must be of one version)"; }
  mv "$dl"/*.deb "$deb"; rm -rf "$dl"
fi

log "extracting the headers of $(basename "$deb") into $dest"
tmp=$(mktemp -d "$CACHE_DIR/.vtk-tmp.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
dpkg-deb -x "$deb" "$tmp/deb"
[ -f "$tmp/deb/usr/include/vtk-9.1/vtkXMLUnstructuredGridWriter.h" ] || die "$deb holds no usr/include/vtk-9.1"
mkdir -p "$tmp/out/include"
mv "$tmp/deb/usr/include/vtk-9.1" "$tmp/out/include/"
echo "$version" > "$tmp/out/version"
touch "$tmp/out/.prepared"
rm -rf "$dest"; mv "$tmp/out" "$dest"
log "done"
echo "$dest"
