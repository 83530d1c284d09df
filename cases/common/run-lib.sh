# Shared by run-app.sh, allrun.sh and scripts/cpmFoam.sbatch (sourced).

# run_forwarding [--every S HOOK] CMD...: runs CMD in the background and waits
# for it, calling HOOK every S seconds while it runs; a SIGTERM or SIGUSR1 to
# this shell reaches CMD as SIGUSR1 (cpmFoam's stopAtWriteNowSignal: it writes
# a restart pair and stops; mpirun forwards SIGUSR1 but kills on SIGTERM).
# Returns CMD's exit status.
run_forwarding() {
  local every=0 hook=""
  if [ "$1" = --every ]; then every=$2; hook=$3; shift 3; fi
  "$@" &
  local child=$!
  # shellcheck disable=SC2064
  trap "kill -USR1 $child 2>/dev/null || true" TERM USR1
  local status=0
  while kill -0 "$child" 2>/dev/null; do
    if [ "$every" != 0 ]; then
      # a sleep in the background: wait returns at once on a trapped signal
      # (a foreground sleep would hold the signal back until it ends)
      sleep "$every" &
      local nap=$!
      wait "$nap" 2>/dev/null || true
      kill "$nap" 2>/dev/null || true
      "$hook" || true
    else
      wait "$child" 2>/dev/null || true   # a trapped signal ends wait early
    fi
  done
  wait "$child" || status=$?   # bash keeps the status of a child it has reaped
  trap - TERM USR1
  return "$status"
}
