#!/usr/bin/python3
"""Runs the bad-input table (tests/bad-inputs/cases.txt): each case must stop
with its error, or run with its warning, in the piped output and in the log
file; a run that ends on a signal (a crash) fails, whatever it printed.

    bad_inputs.py BUILD_BIN WORK [--only NAME ...] [--jobs N]

BUILD_BIN holds liggghts and cpmFoam; WORK gets one folder per case.
"""
import argparse
import concurrent.futures
import os
import re
import shlex
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
TABLE = os.path.join(ROOT, "tests", "bad-inputs", "cases.txt")
TEMPLATE = os.path.join(ROOT, "tests", "inputs", "in.cpm_box.template")
BOX_DEFAULTS = {"BOUNDARY": "f f f", "GROUP": "all", "FILL_HEIGHT": "0.008", "DIAMETER": "0.001",
                "RUN_STEPS": "0", "FIX_CPM_ARGS": "cells 4 4 8"}
# what a crash leaves in a log when the exit status was lost on the way
# (mpirun's report, OpenFOAM's stack trace on a signal, the shell's)
CRASH_MARKS = ("exited on signal", "Segmentation fault", "printStack",
               "signal 11", "Aborted (core dumped)")
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
           WM_PROJECT_DIR=os.environ.get("WM_PROJECT_DIR", "/usr/share/openfoam"))


def read_table(path):
    cases = []
    for number, line in enumerate(open(path), 1):
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        fields = [f.strip() for f in line.split("|")]
        if len(fields) != 4:
            sys.exit(f"{path}:{number}: expected NAME | TARGET | SETTINGS | EXPECT, got {len(fields)} fields")
        name, target, settings, expect = fields
        kind, _, text = expect.partition(":")
        if kind not in ("error", "warning") or not text.strip():
            sys.exit(f"{path}:{number}: EXPECT must be 'error: TEXT' or 'warning: TEXT', got '{expect}'")
        cases.append({"name": name, "target": target, "settings": settings, "kind": kind, "text": text.strip()})
    return cases


def box_script(settings):
    values, seds = dict(BOX_DEFAULTS), []
    for item in filter(None, (s.strip() for s in settings.split(";;"))):
        key, _, value = item.partition("=")
        if key == "SED":
            _, old, new, _ = value.split("/")
            seds.append((old, new))
        else:
            values[key] = value.replace("\\n", "\n")   # several commands in one placeholder
    text = open(TEMPLATE).read()
    for key, value in values.items():
        text = text.replace(f"@{key}@", value)
    text = re.sub(r"@[A-Z_]+@", "", text)
    for old, new in seds:
        text = re.sub(old, new, text, flags=re.M)
    return text


def run_box(case, bin_dir, work, np):
    os.makedirs(work, exist_ok=True)
    with open(os.path.join(work, "in.test"), "w") as f:
        f.write(box_script(case["settings"]))
    command = ["mpirun", "-np", str(np), "--oversubscribe", os.path.join(bin_dir, "liggghts"), "-in", "in.test",
               "-echo", "screen"]
    # piped, as a batch job runs it: what is not flushed before an abort is lost
    done = subprocess.run(command, cwd=work, env=ENV, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          timeout=120)
    log_path = os.path.join(work, "log.liggghts")
    log = open(log_path, errors="replace").read() if os.path.exists(log_path) else ""
    return done.returncode, done.stdout.decode(errors="replace"), log


def run_case(case, bin_dir, work, name, np=1):
    script = os.path.join(HERE, "run-coupled-case.sh")
    source = os.path.join(ROOT, "cases", "tests", name)
    settings = shlex.split(case["settings"])
    if not any(s.startswith("endTime=") for s in settings):
        settings.append("endTime=0.002")
    done = subprocess.run(["bash", script, bin_dir, source, work, str(np)] + settings, env=ENV,
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=300)
    log_path = os.path.join(work, "CFD", "log.cpmFoam")
    log = open(log_path, errors="replace").read() if os.path.exists(log_path) else ""
    return done.returncode, done.stdout.decode(errors="replace"), log


def check(case, bin_dir, work_root):
    work = os.path.join(work_root, case["name"])
    subprocess.run(["rm", "-rf", work])
    start = time.time()
    target = case["target"]
    if target in ("box", "box-np2"):
        rc, output, log = run_box(case, bin_dir, work, 2 if target == "box-np2" else 1)
        # the piped screen and log.liggghts must both say it
        places = {"piped output": output, "log.liggghts": log}
    elif target == "command":
        # a command line of ours (scripts/...), from the checkout's root; {WORK} is the case's folder
        os.makedirs(work, exist_ok=True)
        command = case["settings"].replace("{WORK}", work)
        done = subprocess.run(["bash", "-c", command], cwd=ROOT, env=dict(ENV, PATH=f"{bin_dir}:{ENV['PATH']}"),
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=120)
        rc, output = done.returncode, done.stdout.decode(errors="replace")
        log = ""
        places = {"output": output}
    elif target == "settling" or target.startswith("case:") or target.startswith("case-np2:"):
        name = "settling" if target == "settling" else target.split(":", 1)[1]
        rc, output, log = run_case(case, bin_dir, work, name, 2 if target.startswith("case-np2:") else 1)
        # log.cpmFoam is cpmFoam's piped output (run-app.sh)
        places = {"log.cpmFoam": log}
    else:
        return False, f"unknown target '{target}'"
    problems = []
    if rc < 0 or rc > 128:   # killed (Python's -N), or a shell's/mpirun's 128 + N
        problems.append(f"ended on signal {-rc if rc < 0 else rc - 128} (exit {rc})")
    for mark in CRASH_MARKS:
        if mark in output + log:
            problems.append(f"crashed: '{mark}' in its output")
    if case["kind"] == "error" and rc == 0:
        problems.append("ran to the end (exit 0); an error was expected")
    if case["kind"] == "warning" and rc != 0:
        problems.append(f"failed (exit {rc}); only a warning was expected")
    for where, text in places.items():
        if case["text"] not in text:
            problems.append(f"'{case['text']}' is not in its {where}")
    seconds = time.time() - start
    if problems:
        tail = "\n".join((log or output).splitlines()[-15:])
        return False, f"{'; '.join(problems)} ({seconds:.1f} s)\n    --- last lines:\n    " + tail.replace("\n", "\n    ")
    return True, f"{case['kind']} as expected ({seconds:.1f} s)"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("bin_dir")
    parser.add_argument("work")
    parser.add_argument("--only", nargs="*", default=None, help="run only these cases")
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args()
    cases = read_table(TABLE)
    if args.only:
        unknown = set(args.only) - {c["name"] for c in cases}
        if unknown:
            sys.exit(f"bad_inputs: no case named {', '.join(sorted(unknown))} in {TABLE}")
        cases = [c for c in cases if c["name"] in args.only]
    bin_dir = os.path.abspath(args.bin_dir)
    work = os.path.abspath(args.work)
    failed = 0
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        results = pool.map(lambda c: (c, check(c, bin_dir, work)), cases)
        for case, (ok, message) in results:
            failed += not ok
            print(f"{'ok  ' if ok else 'FAIL'} {case['name']:<22} {case['target']:<8} {message}", flush=True)
    print(f"bad_inputs: {len(cases) - failed} of {len(cases)} cases as expected")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
