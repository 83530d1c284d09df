#!/usr/bin/env bash
# cmake --install into a temporary prefix, then the smoke case from there
# with only the prefix's environment script (issue 13; docs/build.md, "Install"):
#   install-prefix.sh BUILD_DIR WORK
# 1. the install has liggghts (with fix cpm), libliggghts, cpmFoam, the
#    coupling library, the case templates, the docs and etc/cfd-cpm.sh;
# 2. with the clone and the build tree off every path, the installed
#    binaries resolve their libraries inside the prefix;
# 3. the smoke case, copied out of the prefix, runs cpmCouplingCheck on 1
#    and 2 ranks; the installed liggghts lists fix cpm.
set -euo pipefail
build=$(cd "$1" && pwd -P)
rm -rf "$2"; mkdir -p "$2"
work=$(cd "$2" && pwd -P)   # ldd resolves $ORIGIN through symlinks
prefix=$work/prefix
fail() { echo "install-prefix: FAIL: $*"; exit 1; }
cmake --install "$build" --prefix "$prefix" > "$work/install.log" 2>&1 || { tail -n 20 "$work/install.log"; fail "cmake --install"; }
for f in bin/liggghts bin/cpmFoam bin/cpmCouplingCheck lib/libliggghts.so lib/libcpmCoupling.so lib/libcpm_core.a \
         etc/cfd-cpm.sh etc/modulefiles/cfd-cpm share/cfd-cpm/cases/goldschmidt/Allrun share/cfd-cpm/cases/smoke/Allrun \
         share/cfd-cpm/cases/common/allrun.sh share/cfd-cpm/scripts/plot-pressure-drop.py \
         share/doc/cfd-cpm/fix_cpm.txt share/doc/cfd-cpm/cpmFoam.md include/cfd-cpm/cpm/grid.hpp \
         include/cfd-cpm/liggghts/fix_cpm.h include/cfd-cpm/cpmCoupling/cpmParticleCloud.H; do
  [ -e "$prefix/$f" ] || fail "the install has no $f"
done
echo "1. installed: $(cd "$prefix" && find . -type f | wc -l) files in $prefix"

# 2. a clean environment: the prefix's script only (no clone, no build tree)
env -i HOME="$HOME" PATH=/usr/bin:/bin TMPDIR="${TMPDIR:-/tmp}" \
    OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 CFDCPM_MPIRUN_ARGS=--oversubscribe \
    bash -c '
  set -euo pipefail
  prefix=$1; work=$2; build=$3
  . "$prefix/etc/cfd-cpm.sh"
  for exe in liggghts cpmFoam cpmCouplingCheck; do
    [ "$(command -v $exe)" = "$prefix/bin/$exe" ] || { echo "install-prefix: FAIL: $exe is $(command -v $exe)"; exit 1; }
    if ldd "$prefix/bin/$exe" | grep -E "libliggghts|libcpmCoupling" | grep -v -F "=> $prefix/" | grep -q .; then
      echo "install-prefix: FAIL: $exe links outside the prefix:"; ldd "$prefix/bin/$exe" | grep -E "liggghts|cpmCoupling"; exit 1
    fi
    if ldd "$prefix/bin/$exe" | grep -F "$build/lib/" | grep -q .; then echo "install-prefix: FAIL: $exe uses the build tree"; exit 1; fi
    # without LD_LIBRARY_PATH (the script sets none): the RUNPATH finds them
    if env -u LD_LIBRARY_PATH ldd "$prefix/bin/$exe" | grep -q "not found"; then
      echo "install-prefix: FAIL: $exe without LD_LIBRARY_PATH:"; env -u LD_LIBRARY_PATH ldd "$prefix/bin/$exe" | grep "not found"; exit 1
    fi
  done
  echo "2. liggghts, cpmFoam, cpmCouplingCheck from $prefix/bin, their libraries from $prefix/lib"
  { liggghts -h || true; } | sed -n "/^. Fix styles/,/^. Compute styles/p" | grep -w cpm >/dev/null || { echo "install-prefix: FAIL: the installed liggghts does not list fix cpm"; exit 1; }
  for np in 1 2; do
    rm -rf "$work/smoke$np"; cp -r "$CFDCPM_CASES/smoke" "$work/smoke$np"
    ( cd "$work/smoke$np" && ./Allrun $np ) > "$work/smoke$np.log" 2>&1 || { tail -n 30 "$work/smoke$np.log"; echo "install-prefix: FAIL: smoke on $np rank(s)"; exit 1; }
    grep "cpmCouplingCheck: mesh cells 128, particles 100, ranks $np" "$work/smoke$np.log" \
      || { tail -n 20 "$work/smoke$np.log"; echo "install-prefix: FAIL: smoke on $np rank(s) printed no counts"; exit 1; }
  done
  echo "3. the installed smoke case ran on 1 and 2 ranks; the installed liggghts lists fix cpm"
' _ "$prefix" "$work" "$build"
echo "install-prefix: OK"
