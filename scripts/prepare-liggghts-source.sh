#!/usr/bin/env bash
# Prepare the patched LIGGGHTS 3.8.0 source tree in the cache (idempotent).
#
#   prepare-liggghts-source.sh CACHE_DIR PATCH_DIR CORE_CMAKELISTS [EXISTING_TREE]
#
# Without EXISTING_TREE the orig tarball of Debian's source package `liggghts`
# is fetched with `apt-get source --tar-only` (into CACHE_DIR/downloads) and its
# sha256 verified. With EXISTING_TREE (a LIGGGHTS-PUBLIC checkout: the folder
# holding src/), that tree is copied instead; nothing is downloaded.
# The prepared tree lands in CACHE_DIR/liggghts-<version>-<key>/, where key
# hashes the pristine sources, our patches and the core build file, so that
# any change to either gives a fresh tree and an unchanged set reuses the old.
# The last line printed on stdout is that folder.
set -euo pipefail

CACHE_DIR=$1; PATCH_DIR=$2; CORE_CMAKELISTS=$3; EXISTING_TREE=${4:-}
VERSION=3.8.0+repack1
TARBALL=liggghts_${VERSION}.orig.tar.xz
TARBALL_SHA256=c18721d9a870c5170f03b91e4f1ffe13335c66ed1f0ff2c64ebd3be91c37867a

log() { echo "[liggghts-prepare] $*" >&2; }
die() { echo "[liggghts-prepare] ERROR: $*" >&2; exit 1; }
# shellcheck source=lib-source-package.sh
. "$(dirname "${BASH_SOURCE[0]}")/lib-source-package.sh"

mkdir -p "$CACHE_DIR/downloads"
exec 9>"$CACHE_DIR/.liggghts-prepare.lock"
flock 9

if [ -n "$EXISTING_TREE" ]; then
  [ -f "$EXISTING_TREE/src/lammps.cpp" ] || die "CFDCPM_LIGGGHTS_SOURCE=$EXISTING_TREE is not a LIGGGHTS tree (no src/lammps.cpp)"
  pristine_hash=$(cd "$EXISTING_TREE/src" && find . -maxdepth 1 -type f \( -name '*.cpp' -o -name '*.h' -o -name '*.sh' -o -name '*.txt' \) \
                    ! -name 'style_*.h' ! -name 'version_liggghts.h' -print0 | sort -z | xargs -0 sha256sum | sha256sum | cut -c1-16)
  VERSION=local
else
  tarball=$(fetch_orig_tarball liggghts "$TARBALL" "$TARBALL_SHA256" "$CACHE_DIR/downloads")
  pristine_hash=$TARBALL_SHA256
fi

key=$( { echo "$pristine_hash"; cat "$PATCH_DIR"/*.patch; cat "$CORE_CMAKELISTS"; } | sha256sum | cut -c1-12)
dest="$CACHE_DIR/liggghts-${VERSION}-${key}"
if [ -f "$dest/.prepared" ]; then
  echo "$dest"; exit 0
fi

log "preparing $dest"
tmp=$(mktemp -d "$CACHE_DIR/.liggghts-tmp.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
if [ -n "$EXISTING_TREE" ]; then
  mkdir -p "$tmp/src"
  cp -a "$EXISTING_TREE/src/." "$tmp/src/"
else
  tar --no-same-owner -xJf "$tarball" -C "$tmp" --strip-components=1 LIGGGHTS-PUBLIC-3.8.0/src
fi
for p in "$PATCH_DIR"/*.patch; do
  if patch -d "$tmp" -p1 -R --dry-run -s -f < "$p" >/dev/null 2>&1; then
    log "patch $(basename "$p") already applied in the source tree"
  else
    patch -d "$tmp" -p1 -s -f < "$p" || die "patch $(basename "$p") does not apply"
  fi
done
# Generate LIGGGHTS' own style and model headers once (pristine style list;
# the project build adds our styles in its own generated copies).
( cd "$tmp/src" && sh Make.sh style >/dev/null && sh Make.sh models >/dev/null ) || die "Make.sh style/models failed"
# The build date in version_liggghts.h would change every time: make it stable.
echo "#define LIGGGHTS_VERSION \"LIGGGHTS-PUBLIC 3.8.0, built for CFD-CPM (tree ${key})\"" > "$tmp/src/version_liggghts.h"
cp "$CORE_CMAKELISTS" "$tmp/CMakeLists.txt"
touch "$tmp/.prepared"
rm -rf "$dest"
mv "$tmp" "$dest"
trap - EXIT
log "done"
echo "$dest"
