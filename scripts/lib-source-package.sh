# Shared by the prepare-*.sh scripts (sourced, not run).
#
# fetch_orig_tarball PACKAGE TARBALL SHA256 DIR
#   Makes sure DIR/TARBALL, the orig tarball of Debian's source package
#   PACKAGE, is there (apt-get source --tar-only, which needs a deb-src
#   entry) and has the expected sha256; prints its path. Needs die().
fetch_orig_tarball() {
  local package=$1 tarball=$2 sha256=$3 dir=$4
  if [ ! -f "$dir/$tarball" ]; then
    log "fetching $tarball with apt-get source --tar-only"
    ( cd "$dir" && apt-get source --tar-only "$package" >&2 ) \
      || die "apt-get source --tar-only $package failed: is there a deb-src entry? (scripts/setup-deps.sh adds one)"
  fi
  echo "$sha256  $dir/$tarball" | sha256sum -c --status \
    || die "checksum mismatch for $dir/$tarball (expected sha256 $sha256); delete it to re-download"
  echo "$dir/$tarball"
}
