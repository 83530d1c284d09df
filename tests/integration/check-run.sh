#!/usr/bin/env bash
# Run a command (under mpirun) and check its exit status and output.
#
#   check-run.sh [--np N] [--workdir DIR] [--copy SRC]... [--template FILE --set KEY=VALUE...]
#                [--expect TEXT]... [--reject TEXT]... [--fail] -- COMMAND ARGS...
#
#   --np N        run COMMAND under `mpirun -np N` (0: run it directly)
#   --workdir DIR fresh working directory (emptied first), COMMAND runs there
#   --copy SRC    copy SRC (file or folder) into the working directory first
#   --template F  write F into the working directory as in.test, replacing
#                 each @KEY@ by the VALUE of --set KEY=VALUE (unset keys: empty)
#   --cwd SUB     after setting up the working directory, run everything in SUB
#   --pre CMD     run CMD (through bash, in the working directory) before COMMAND
#   --expect T    the output must contain T (fixed string)
#   --reject T    the output must not contain T
#   --fail        COMMAND must fail (non-zero exit); default: must succeed
# Tests run as root in CI, so Open MPI's root guard is lifted here.
set -uo pipefail

np=0; workdir=""; template=""; fail=0; cwd=""
copies=(); sets=(); expects=(); rejects=(); pres=()
while [ $# -gt 0 ]; do
  case "$1" in
    --np) np=$2; shift 2 ;;
    --workdir) workdir=$2; shift 2 ;;
    --copy) copies+=("$2"); shift 2 ;;
    --template) template=$2; shift 2 ;;
    --set) sets+=("$2"); shift 2 ;;
    --pre) pres+=("$2"); shift 2 ;;
    --cwd) cwd=$2; shift 2 ;;
    --expect) expects+=("$2"); shift 2 ;;
    --reject) rejects+=("$2"); shift 2 ;;
    --fail) fail=1; shift ;;
    --) shift; break ;;
    *) echo "check-run.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
done
[ $# -gt 0 ] || { echo "check-run.sh: no command given" >&2; exit 2; }

if [ -n "$workdir" ]; then
  rm -rf "$workdir"; mkdir -p "$workdir"
  for c in "${copies[@]}"; do cp -r "$c" "$workdir/"; done
  cd "$workdir"
fi

if [ -n "$template" ]; then
  content=$(cat "$template")
  declare -A values=()   # a later --set of the same key wins
  for kv in "${sets[@]}"; do values[${kv%%=*}]=${kv#*=}; done
  for key in "${!values[@]}"; do content=${content//@${key}@/${values[$key]}}; done
  # keys left without a value become empty
  printf '%s\n' "$content" | sed -E 's/@[A-Z_]+@//g' > in.test
fi

if [ -n "$cwd" ]; then cd "$cwd" || exit 1; fi
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
for p in "${pres[@]}"; do
  echo "+ $p"
  bash -c "$p" || { echo "check-run.sh: pre-step failed: $p"; exit 1; }
done

if [ "$np" -gt 0 ]; then
  cmd=(mpirun -np "$np" --oversubscribe -x OMPI_ALLOW_RUN_AS_ROOT -x OMPI_ALLOW_RUN_AS_ROOT_CONFIRM
       -x WM_PROJECT_DIR "$@")
else
  cmd=("$@")
fi
echo "+ ${cmd[*]}"
out=$("${cmd[@]}" 2>&1); rc=$?
printf '%s\n' "$out"

status=0
if [ "$fail" -eq 1 ] && [ "$rc" -eq 0 ]; then
  echo "check-run.sh: FAILED: the command was expected to fail but exited 0"; status=1
elif [ "$fail" -eq 0 ] && [ "$rc" -ne 0 ]; then
  echo "check-run.sh: FAILED: the command exited $rc"; status=1
fi
for t in "${expects[@]}"; do
  if ! grep -qF -- "$t" <<<"$out"; then echo "check-run.sh: FAILED: output lacks: $t"; status=1; fi
done
for t in "${rejects[@]}"; do
  if grep -qF -- "$t" <<<"$out"; then echo "check-run.sh: FAILED: output contains: $t"; status=1; fi
done
exit $status
