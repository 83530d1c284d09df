"""The validation cases: geometry, material, the analysis grid and the windows.

A case here is what the pipeline needs to know about a bed that the files of
a run do not say. Values are the CPM paper's Table 3 (docs/validation.md,
"Cases") unless a comment says otherwise.
"""
from dataclasses import dataclass, field


@dataclass(frozen=True)
class Case:
    name: str
    source: str                # folder of cases/ (or the quick overlay's base)
    box: tuple                 # (depth, width, height) [m], box from 0
    cells: tuple               # analysis grid (the CPM grid) nx, ny, nz
    rho_p: float               # particle density [kg/m^3]
    u_inlet: float             # inlet gas velocity [m/s]
    u_mf: float                # minimum fluidisation velocity [m/s]
    eps_max: float
    profile_dz: float          # slab thickness of eps_s(z) [m]
    velocity_heights: tuple    # heights of the v_z profiles [m]
    end: float                 # simulated time of each run [s]
    window: tuple              # averaging window [s]
    reference_end: float       # DEM reference runs [s]
    reference_window: tuple
    blocks: int                # blocks of the block error bars
    snapshots: tuple           # times of the particle snapshots [s]
    mppic_end: float           # MPPICFoam end time [s] (0: no MP-PIC column)
    overlay: str = ""          # validation/cases/<overlay>: files over the copy (quick bed)
    mppic_offset: tuple = (0.0075, 0.075, 0.0)   # tutorial box centred on x = y = 0
    fine_cells: tuple = (2, 30, 90)              # the paper's CFD-DEM grid
    bubble_bin: float = 0.02   # height bins of the bubble statistics [m]
    extra: dict = field(default_factory=dict)


# Table 3: 2.5 mm glass beads, rho_p 2526; the inlet, 1.875 m/s, is 1.5 U_mf
# (Goldschmidt et al. 2004 give U_mf = 1.25 m/s for these beads).
GOLDSCHMIDT = Case(
    name="goldschmidt", source="goldschmidt",
    box=(0.015, 0.15, 0.45), cells=(3, 15, 45),
    rho_p=2526.0, u_inlet=1.875, u_mf=1.25, eps_max=0.64,
    profile_dz=0.005, velocity_heights=(0.06, 0.12),
    end=20.0, window=(2.0, 20.0), reference_end=10.0, reference_window=(2.0, 10.0),
    blocks=6, snapshots=(4.0, 7.0, 10.0), mppic_end=20.0,
)

# The quick bed (for tests): the Table 3 beads and inlet in a bed 6 cm wide
# and 18 cm high, 3 x 6 x 18 cells of 5 x 10 x 10 mm (validation/cases/quick),
# 3,450 particles: `--quick`, a second of simulated time for the tests.
QUICK = Case(
    name="quick", source="goldschmidt", overlay="quick",
    box=(0.015, 0.06, 0.18), cells=(3, 6, 18),
    rho_p=2526.0, u_inlet=1.875, u_mf=1.25, eps_max=0.64,
    profile_dz=0.005, velocity_heights=(0.03, 0.05),
    end=1.0, window=(0.3, 1.0), reference_end=1.0, reference_window=(0.3, 1.0),
    blocks=2, snapshots=(0.5, 0.75, 1.0), mppic_end=0.0,
)

CASES = {c.name: c for c in (GOLDSCHMIDT, QUICK)}


def get_case(name):
    if name not in CASES:
        raise KeyError(f"no validation case '{name}' (valid: {', '.join(sorted(CASES))})")
    return CASES[name]
