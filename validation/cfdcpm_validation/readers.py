"""Readers for what the runs write: LIGGGHTS particle dumps (legacy VTK, ASCII),
MPPICFoam's lagrangian cloud and patch pressure (OpenFOAM ASCII), cpmFoam's
postProcessing/pressureDrop.dat, and the solvers' logs (ClockTime per step).

Every reader raises ValidationInputError with the file and what is wrong."""
import gzip
import glob
import os
import re
from dataclasses import dataclass

import numpy as np


class ValidationInputError(RuntimeError):
    """A run's file is missing or cannot be read as expected."""


@dataclass
class Frame:
    """Particles at one written time, in the case's frame (x depth, y width,
    z height, the box starting at 0)."""
    time: float
    position: np.ndarray   # (n, 3) [m]
    velocity: np.ndarray   # (n, 3) [m/s]
    radius: np.ndarray     # (n,) [m]
    weight: np.ndarray     # (n,) particles per parcel (1 for DEM and CPM)


# ---- LIGGGHTS legacy VTK ----------------------------------------------------

def read_liggghts_vtk(path):
    """Points, then the FIELD arrays of POINT_DATA: {'position': (n,3), name: array}."""
    try:
        return _read_liggghts_vtk(path)
    except ValueError as e:   # a number that is not one
        raise ValidationInputError(f"{path}: cannot read its numbers ({e})")


def _read_liggghts_vtk(path):
    try:
        with open(path) as f:
            text = f.read()
    except OSError as e:
        raise ValidationInputError(f"{path}: cannot read ({e.strerror})")
    head = text[:300].splitlines()
    if len(head) < 4 or not head[0].startswith("# vtk DataFile") or head[2].strip() != "ASCII":
        raise ValidationInputError(f"{path}: not an ASCII legacy VTK file (LIGGGHTS dump custom/vtk)")
    m = re.search(r"^POINTS (\d+) \w+\s*$", text, re.M)
    if not m:
        raise ValidationInputError(f"{path}: no POINTS section")
    n = int(m.group(1))
    rest = text[m.end():]
    # POINTS values end where the next section keyword starts
    stop = re.search(r"^[A-Z_]+ ", rest, re.M)
    pts = np.array(rest[:stop.start() if stop else len(rest)].split(), float)
    if pts.size != 3 * n:
        raise ValidationInputError(f"{path}: POINTS says {n} points but holds {pts.size} numbers (truncated file?)")
    out = {"position": pts.reshape(n, 3)}
    pd = re.search(r"^POINT_DATA (\d+)\s*$", rest, re.M)
    if not pd:
        return out
    body = rest[pd.end():]
    fd = re.search(r"^FIELD \S+ (\d+)\s*$", body, re.M)
    if not fd:
        raise ValidationInputError(f"{path}: POINT_DATA without a FIELD section (dump custom/vtk writes one)")
    tokens = body[fd.end():].split()
    i = 0
    for _ in range(int(fd.group(1))):
        if i + 4 > len(tokens):
            raise ValidationInputError(f"{path}: FIELD arrays end early (truncated file?)")
        name, ncomp, ntup = tokens[i], int(tokens[i + 1]), int(tokens[i + 2])
        i += 4
        count = ncomp * ntup
        vals = np.array(tokens[i:i + count], float)
        if vals.size != count:
            raise ValidationInputError(f"{path}: array '{name}' holds {vals.size} of {count} values (truncated file?)")
        if ntup != n:
            raise ValidationInputError(f"{path}: array '{name}' has {ntup} tuples for {n} points")
        out[name] = vals.reshape(ntup, ncomp) if ncomp > 1 else vals
        i += count
    return out


def liggghts_dump_files(folder, prefix="particles_"):
    """Dump files prefix<STEP>.vtk of a folder, by step (bounding boxes excluded)."""
    files = []
    for p in glob.glob(os.path.join(folder, prefix + "*.vtk")):
        m = re.fullmatch(re.escape(prefix) + r"(\d+)\.vtk", os.path.basename(p))
        if m:
            files.append((int(m.group(1)), p))
    return sorted(files)


def liggghts_timestep(script):
    """The last `timestep` of a LIGGGHTS input script."""
    try:
        with open(script) as f:
            steps = re.findall(r"^\s*timestep\s+(\S+)", f.read(), re.M)
    except OSError as e:
        raise ValidationInputError(f"{script}: cannot read ({e.strerror})")
    if not steps:
        raise ValidationInputError(f"{script}: no 'timestep' command")
    return float(steps[-1])


def read_liggghts_frames(folder, dt, t_from=None, t_to=None, every=1):
    """Frames of the dumps in folder with step*dt in [t_from, t_to]."""
    files = liggghts_dump_files(folder)
    if not files:
        raise ValidationInputError(f"{folder}: no particle dumps particles_<step>.vtk")
    frames = []
    for k, (step, path) in enumerate(files):
        t = step * dt
        if (t_from is not None and t < t_from - 1e-9) or (t_to is not None and t > t_to + 1e-9) or k % every:
            continue
        d = read_liggghts_vtk(path)
        for key in ("v", "radius"):
            if key not in d:
                raise ValidationInputError(f"{path}: no '{key}' array (dump ... id x y z vx vy vz radius)")
        frames.append(Frame(t, d["position"], d["v"], d["radius"], np.ones(len(d["radius"]))))
    return frames


# ---- OpenFOAM ASCII (MPPICFoam) ---------------------------------------------

def _open_foam(path):
    for p in (path, path + ".gz"):
        if os.path.exists(p):
            opener = gzip.open if p.endswith(".gz") else open
            with opener(p, "rt") as f:
                return f.read()
    raise ValidationInputError(f"{path}: missing")


def _strip_foam_header(text):
    """Text after the FoamFile { ... } header, comments removed."""
    text = re.sub(r"//.*", "", text)
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    m = re.search(r"FoamFile\s*\{.*?\}", text, re.S)
    return text[m.end():] if m else text


def read_foam_list(path, width):
    try:
        return _read_foam_list(path, width)
    except ValueError as e:
        raise ValidationInputError(f"{path}: cannot read its numbers ({e})")


def _read_foam_list(path, width):
    """An OpenFOAM ASCII list of scalars (width 1) or of tuples of `width`
    numbers, '(...)' per entry, or the uniform form N{value}. Extra numbers on
    a line (the cell label of v1706 'positions') are dropped."""
    body = _strip_foam_header(_open_foam(path)).strip()
    m = re.match(r"(\d+)\s*\{\s*([^}]*)\}", body)
    if m:   # uniform list
        n = int(m.group(1))
        v = np.array(m.group(2).replace("(", " ").replace(")", " ").split(), float)
        return np.tile(v, (n, 1)) if width > 1 else np.full(n, v[0])
    m = re.match(r"(\d+)\s*\(", body)
    if not m:
        raise ValidationInputError(f"{path}: not an OpenFOAM list")
    n = int(m.group(1))
    inner = body[m.end():body.rfind(")")]
    if width == 1:
        vals = np.array(inner.split(), float)
        if vals.size != n:
            raise ValidationInputError(f"{path}: {vals.size} of {n} values")
        return vals
    rows = re.findall(r"\(([^()]*)\)([^()\n]*)", inner)
    if len(rows) != n:
        raise ValidationInputError(f"{path}: {len(rows)} of {n} entries")
    vals = np.array(" ".join(r[0] for r in rows).split(), float)
    if vals.size != n * width:
        raise ValidationInputError(f"{path}: entries are not {width} numbers each")
    return vals.reshape(n, width)


def foam_time_folders(case):
    """(time, folder) of the case's time folders above 0, by time."""
    out = []
    for name in os.listdir(case):
        try:
            t = float(name)
        except ValueError:
            continue
        if t > 0 and os.path.isdir(os.path.join(case, name)):
            out.append((t, os.path.join(case, name)))
    return sorted(out)


def read_mppic_frames(case, offset, cloud="kinematicCloud", t_from=None, t_to=None):
    """MPPICFoam parcels of each time folder as Frames, shifted by `offset` into
    the case frame (the tutorial's box is centred on x = y = 0)."""
    frames = []
    for t, folder in foam_time_folders(case):
        if (t_from is not None and t < t_from - 1e-9) or (t_to is not None and t > t_to + 1e-9):
            continue
        lag = os.path.join(folder, "lagrangian", cloud)
        if not os.path.isdir(lag):
            continue   # a time before injection, or a field-only write
        pos = read_foam_list(os.path.join(lag, "positions"), 3) + np.asarray(offset, float)
        vel = read_foam_list(os.path.join(lag, "U"), 3)
        d = read_foam_list(os.path.join(lag, "d"), 1)
        npart = read_foam_list(os.path.join(lag, "nParticle"), 1)
        frames.append(Frame(t, pos, vel, 0.5 * d, npart))
    if not frames:
        raise ValidationInputError(f"{case}: no time folder with lagrangian/{cloud}")
    return frames


def read_patch_value_average(field_path, patch):
    """Average of a scalar field's `value` on a patch of uniform faces."""
    text = _strip_foam_header(_open_foam(field_path))
    m = re.search(r"\b" + re.escape(patch) + r"\s*\{(.*?)\n\s*\}", text, re.S)
    if not m:
        raise ValidationInputError(f"{field_path}: no patch '{patch}'")
    block = m.group(1)
    u = re.search(r"\bvalue\s+uniform\s+([-+0-9.eE]+)\s*;", block)   # a float by its pattern
    if u:
        return float(u.group(1))
    nu = re.search(r"\bvalue\s+nonuniform\s+List<scalar>\s*(\d+)\s*\((.*?)\)\s*;", block, re.S)
    if not nu:
        raise ValidationInputError(f"{field_path}: patch '{patch}' has no 'value' entry")
    return float(np.mean(np.array(nu.group(2).split(), float)))


def read_mppic_pressure_drop(case, rho, inlet="bottom", outlet="top", field="p"):
    """(t, dp [Pa]) from the kinematic p of each time folder: rho (p_in - p_out)."""
    t, dp = [], []
    for time, folder in foam_time_folders(case):
        path = os.path.join(folder, field)
        if not (os.path.exists(path) or os.path.exists(path + ".gz")):
            continue
        t.append(time)
        dp.append(rho * (read_patch_value_average(path, inlet) - read_patch_value_average(path, outlet)))
    if not t:
        raise ValidationInputError(f"{case}: no time folder with {field}")
    return np.array(t), np.array(dp)


# ---- cpmFoam ----------------------------------------------------------------

def read_pressure_drop(path):
    """postProcessing/pressureDrop.dat: (t, dp extrapolated to the faces,
    dp from the patch values or None for files written before that column)."""
    try:
        data = np.loadtxt(path, comments="#", ndmin=2)
    except (OSError, ValueError) as e:
        raise ValidationInputError(f"{path}: cannot read ({e})")
    if data.size == 0:
        raise ValidationInputError(f"{path}: no rows")
    patch = data[:, 2] if data.shape[1] >= 4 else None
    return data[:, 0], data[:, 1], patch


def read_clock_times(log, which="ClockTime"):
    """(t, ClockTime) of every step of an OpenFOAM solver log (or ExecutionTime,
    the process's CPU time, which other processes on the machine do not inflate)."""
    try:
        with open(log, errors="replace") as f:
            text = f.read()
    except OSError as e:
        raise ValidationInputError(f"{log}: cannot read ({e.strerror})")
    t, clock = [], []
    current = None
    for line in text.splitlines():
        if line.startswith("Time = "):
            try:
                current = float(line.split()[2])
            except (IndexError, ValueError):
                current = None
        elif "ClockTime =" in line and current is not None:
            m = re.search(which + r" = ([0-9.eE+-]+)", line)
            if m:
                t.append(current)
                clock.append(float(m.group(1)))
                current = None
    if not t:
        raise ValidationInputError(f"{log}: no 'Time = ' / 'ClockTime =' lines")
    return np.array(t), np.array(clock)


def wall_per_simulated_second(log, t_from, t_to, which="ClockTime"):
    """Wall (or CPU, which="ExecutionTime") seconds per simulated second
    between the steps nearest t_from and t_to. A resumed run appends to its
    log with the clock from 0 again: such a step counts its own clock (the
    resumed process's start-up and first step) instead of a difference."""
    t, clock = read_clock_times(log, which)
    i, j = np.searchsorted(t, t_from), np.searchsorted(t, t_to, side="right") - 1
    i = min(max(i, 0), len(t) - 1)
    j = min(max(j, 0), len(t) - 1)
    if t[j] <= t[i]:
        return float("nan"), (float(t[i]), float(t[j]))
    step = np.diff(clock[i:j + 1])
    step = np.where(step < 0, clock[i + 1:j + 1], step)
    return float(step.sum() / (t[j] - t[i])), (float(t[i]), float(t[j]))
