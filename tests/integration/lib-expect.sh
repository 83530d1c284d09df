# Shared by the bad-input scripts (sourced): expect() and its counters.
# The sourcing script sets bin (the build's bin/) and work (a scratch folder).
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
cases=$(cd "$here/../../cases/tests" && pwd)
failed=0
# expect NAME MESSAGE [ENV=V] -- KEY=VALUE...: the settling case fails with MESSAGE in log.cpmFoam
expect() {
  local name=$1 message=$2; shift 2
  local envs=()
  while [ "$1" != -- ]; do envs+=("$1"); shift; done; shift
  if env "${envs[@]}" bash "$here/run-coupled-case.sh" "$bin" "$cases/settling" "$work/$name" 1 endTime=0.01 "$@" \
       > "$work/$name.out" 2>&1; then
    echo "FAILED $name: the run did not stop"; failed=1; return
  fi
  if grep -qF -- "$message" "$work/$name/CFD/log.cpmFoam"; then echo "ok $name"
  else echo "FAILED $name: missing message: $message"; tail -n 20 "$work/$name/CFD/log.cpmFoam"; failed=1; fi
}
