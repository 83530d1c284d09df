#!/usr/bin/env bash
# Prepare OpenFOAM v1912 headers (lnInclude trees) in the cache (idempotent).
#
#   prepare-openfoam-headers.sh CACHE_DIR
#
# Debian ships OpenFOAM's binaries (`openfoam`, `libopenfoam`) but no headers.
# This fetches the orig tarball of Debian's source package `openfoam` with
# `apt-get source --tar-only` (sha256 verified), extracts the source folders of
# the libraries we compile against, and runs OpenFOAM's own wmakeLnInclude on
# each, as wmake would. The last line printed on stdout is the prepared folder;
# its src/<lib>/lnInclude are the include paths.
set -euo pipefail

CACHE_DIR=$1
VERSION=1912.200626
TARBALL=openfoam_${VERSION}.orig.tar.bz2
TARBALL_SHA256=c75ca0f04cc4f49708296c1926cbde9d0138b3fef298fed54270dfe29e2df404
TOP=openfoam-OpenFOAM-v${VERSION}
# Libraries whose lnInclude we make (folders under src/). Changing the list
# changes the cache key.
LIBS="OpenFOAM OSspecific/POSIX finiteVolume meshTools fileFormats surfMesh
      TurbulenceModels/turbulenceModels TurbulenceModels/incompressible
      transportModels/incompressible transportModels/twoPhaseMixture"

log() { echo "[openfoam-prepare] $*" >&2; }
die() { echo "[openfoam-prepare] ERROR: $*" >&2; exit 1; }
# shellcheck source=lib-source-package.sh
. "$(dirname "${BASH_SOURCE[0]}")/lib-source-package.sh"

mkdir -p "$CACHE_DIR/downloads"
exec 9>"$CACHE_DIR/.openfoam-prepare.lock"
flock 9

key=$(echo "$TARBALL_SHA256 $LIBS" | sha256sum | cut -c1-12)
dest="$CACHE_DIR/openfoam-${VERSION}-headers-${key}"
if [ -f "$dest/.prepared" ]; then echo "$dest"; exit 0; fi

tarball=$(fetch_orig_tarball openfoam "$TARBALL" "$TARBALL_SHA256" "$CACHE_DIR/downloads")

log "extracting headers into $dest"
tmp=$(mktemp -d "$CACHE_DIR/.openfoam-tmp.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
members=("$TOP/wmake" "$TOP/etc")
for lib in $LIBS; do members+=("$TOP/src/$lib"); done
tar --no-same-owner -xjf "$tarball" -C "$tmp" --strip-components=1 "${members[@]}"
for lib in $LIBS; do
  ( cd "$tmp/src/$lib" && WM_PROJECT_DIR="$tmp" WM_DIR="$tmp/wmake" \
      sh "$tmp/wmake/wmakeLnInclude" -u . >/dev/null 2>&1 ) || die "wmakeLnInclude failed for $lib"
  [ -d "$tmp/src/$lib/lnInclude" ] || die "no lnInclude made for $lib"
done
# lnInclude entries are relative symlinks: the tree can move as a whole.
touch "$tmp/.prepared"
rm -rf "$dest"; mv "$tmp" "$dest"; trap - EXIT
log "done"
echo "$dest"
