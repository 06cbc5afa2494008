"""Type stubs of the compiled module springbok._springbok, which springbok
re-exports: scenes, runs and batches (python/scene_binding.cpp, frames.cpp,
simulate_binding.cpp, batch_binding.cpp), the simulation stepped from Python
(simulation_binding.cpp), run configs and their genomes (genome_binding.cpp)
and run files (run_binding.cpp). Units in brackets. tests/python/test_stubs.py
checks them against the module."""
import os
from typing import Any, Dict, List, Literal, Mapping, Optional, Sequence, TypedDict, Union

import numpy as np
import numpy.typing as npt

PathLike = Union[str, "os.PathLike[str]"]

__version__: str

class DivergedError(RuntimeError):
    """A simulation left its bounds and has no result; .time: when it was caught [s]."""
    time: float

class RunFileError(OSError):
    """A run file that cannot be read: not springbok's, another format version, or damaged."""

ArrayLike = npt.ArrayLike
Float = npt.NDArray[np.float64]
Float1D = npt.NDArray[np.float64]

class Scene:
    """A spring-mass scene (docs/SCENES.md). Immutable; array properties are copies."""
    @staticmethod
    def from_file(path: PathLike) -> Scene:
        """Reads a scene TOML file. OSError when unreadable; ValueError "file:line:col: key: problem"."""
    @staticmethod
    def from_toml(text: str, source: str = "<string>") -> Scene:
        """Parses a scene from TOML text; `source` names it in messages."""
    @staticmethod
    def from_arrays(positions: ArrayLike, masses: ArrayLike | float, springs: ArrayLike, *,
                    k: ArrayLike | float = ..., rest: ArrayLike | float = ..., b: ArrayLike | float = ...,
                    c: ArrayLike | float = ..., cable: ArrayLike | bool = ..., dashpot: ArrayLike | float = ...,
                    velocities: ArrayLike = ..., fixed: ArrayLike | bool = ..., locked: ArrayLike = ...,
                    ground: bool | Mapping[str, Any] = ..., dt: float | Literal["auto"], duration: float,
                    **simulation: Any) -> Scene:
        """A scene of arrays: positions (n, 3) [m], masses (n,) or one value [kg], springs (m, 2) mass
        indices; per spring k [N/m], rest [m], b [-], c [rad], cable, dashpot [N s/m] (arrays or one
        value); per mass velocities (n, 3) [m/s], fixed (n,), locked (n, 3); ground=True or a dict of
        [ground] keys; every other keyword a [simulation] key. Checked as its scene file would be."""
    def to_toml(self, name: str = "scene", description: str = "") -> str:
        """The scene as TOML that `springbok simulate` runs to the same bits."""
    source: str
    text: str
    warnings: list[str]
    n_masses: int
    n_springs: int
    dt: float
    """time step [s], resolved (dt = "auto" made a number)"""
    duration: float
    """[s]"""
    omega: float
    """breathing frequency [rad/s]"""
    integrator: str
    ground: bool
    stability_limit: float
    """the integrator's largest stable dt at the initial state [s]"""
    positions: Float
    """(n_masses, 3) [m]"""
    velocities: Float
    """(n_masses, 3) [m/s]"""
    mass: Float
    """(n_masses,) [kg]"""
    spring_ends: npt.NDArray[np.int64]
    """(n_springs, 2)"""
    k: Float
    """(n_springs,) stiffness [N/m]"""
    rest: Float
    """(n_springs,) L0_init [m]"""
    b: Float
    """(n_springs,) breathing amplitude, relative [-]"""
    c: Float
    """(n_springs,) breathing phase [rad]"""
    cable: Float
    """(n_springs,) 1 for tension-only springs"""
    dashpot: Float
    """(n_springs,) dashpot c [N s/m]"""

class Ledger(TypedDict):
    kinetic: Float
    gravity: Float
    spring: Float
    ground: Float
    total: Float
    dissipated: Float
    actuation: Float

class EnergyReport(TypedDict):
    initial: float
    final: float
    max_rel_drift: float
    max_created: float
    dissipated: float
    actuation: float

class Result:
    """What simulate returns: the run's report and its frames."""
    status: Literal["ok", "diverged", "interrupted"]
    diverged: bool
    cause: str
    diverged_at: float | None
    """simulated time the divergence was caught at [s]"""
    t_end: float
    steps: int
    force_evaluations: int
    dt: float
    integrator: str
    n_masses: int
    n_springs: int
    com_start: tuple[float, float, float]
    com_end: tuple[float, float, float] | None
    displacement: float | None
    """horizontal distance of the centre of mass [m]; None when diverged"""
    energy: EnergyReport
    momentum_drift: float
    wall_s: float
    spring_evals_per_s: float
    threads: int
    simd: str
    times: Float
    """(frames,) [s]"""
    positions: Float
    """(frames, n_masses, 3) [m]"""
    velocities: Float | None
    """(frames, n_masses, 3) [m/s] when velocities=True"""
    com: Float
    """(frames, 3) [m]"""
    ledger: Ledger
    """[J] per frame"""

def simulate(scene: Scene, *, duration: float | None = None, dt: float | None = None, integrator: str = "",
             allow_unstable_dt: bool = False, every: int | None = None, velocities: bool = False,
             energy: bool = True, out: PathLike = "", xdmf: bool = True, threads: int = 0, simd: str = "",
             raise_on_divergence: bool = False) -> Result:
    """Runs a scene as `springbok simulate` does, to the same bits; duration, dt [s] override the scene's."""

class BatchResult(TypedDict, total=False):
    displacement: Float
    """(n,) [m], NaN where diverged"""
    status: list[str]
    cause: list[str]
    steps: npt.NDArray[np.int64]
    lanes: npt.NDArray[np.int64]
    wall_s: float
    spring_evals_per_s: float
    positions: list[Float]
    velocities: list[Float]
    trajectories: list[Result]
    """one per robot, a frame every `every` steps (its ledger arrays zero)"""

def simulate_batch(scenes: Sequence[Scene], *, duration: float | None = None, dt: float | None = None,
                   integrator: str = "", allow_unstable_dt: bool = False, threads: int = 0, simd: str = "",
                   share_lanes: bool = True, final_state: bool = False, every: int | None = None,
                   raise_on_divergence: bool = False) -> BatchResult:
    """Runs every scene side by side in SIMD lanes with the GIL released; each to its bits alone.
    every: also keep each robot's frames (trajectories), each robot then running alone."""

class Simulation:
    """A scene stepped a few steps at a time, for a controller in the loop.

    Read the state (x, y, z, vx, vy, vz views; positions, velocities, com
    copies; energy()) and set each spring's actuation (set_actuation: rest
    length, breathing amplitude b, phase c) between calls of step(n). n steps
    give the bits springbok.simulate gives after n steps, whatever the
    chunks. The scene's duration plays no part.
    """

    def __init__(
        self,
        scene: Scene,
        *,
        dt: Optional[float] = None,         # [s]; None: the scene's (resolved)
        integrator: str = "",               # "": the scene's
        allow_unstable_dt: bool = False,
        threads: int = 0,                   # 0: OpenMP's default (large models only)
        simd: str = "",                     # "": SPRINGBOK_SIMD's, or the widest this CPU runs
        energy: bool = True,                # keep the energy ledger and its divergence check
        raise_on_divergence: bool = False,  # step() raises DivergedError instead of returning "diverged"
    ) -> None: ...

    def step(self, n: int = 1) -> Literal["ok", "diverged"]:
        """Advances n steps of dt (GIL released). A step that leaves the bounds ends
        the call: status "diverged", cause, t. Stepping a diverged simulation
        raises DivergedError."""
        ...

    def set_actuation(
        self,
        springs: Optional[ArrayLike] = None,          # spring indices (n,); None: all
        *,
        rest: Optional[Union[ArrayLike, float]] = None,  # L0_init [m], > 0
        b: Optional[Union[ArrayLike, float]] = None,     # breathing amplitude [-], |b| < 1
        c: Optional[Union[ArrayLike, float]] = None,     # breathing phase [rad]
    ) -> None:
        """From the next step on, L0(t) = rest (1 + ramp(t) b sin(omega t + c)) for the
        named springs; one value per named spring or one for all. Refused values
        (ValueError) change nothing."""
        ...

    # the state: read-only views that follow the steps (no copy)
    @property
    def x(self) -> Float1D: """positions along x [m] (n_masses,)"""
    @property
    def y(self) -> Float1D: """positions along y [m] (n_masses,)"""
    @property
    def z(self) -> Float1D: """positions along z [m] (n_masses,)"""
    @property
    def vx(self) -> Float1D: """velocities along x [m/s] (n_masses,)"""
    @property
    def vy(self) -> Float1D: """velocities along y [m/s] (n_masses,)"""
    @property
    def vz(self) -> Float1D: """velocities along z [m/s] (n_masses,)"""
    # the state: copies
    @property
    def positions(self) -> npt.NDArray[np.float64]: """positions [m] (n_masses, 3), a copy"""
    @property
    def velocities(self) -> npt.NDArray[np.float64]: """velocities [m/s] (n_masses, 3), a copy"""
    @property
    def com(self) -> Float1D: """centre of mass [m] (3,)"""
    @property
    def t(self) -> float: """simulated time [s]"""
    def energy(self) -> dict[str, float]:
        """kinetic, gravity, spring, ground, total [J] and t [s]; with energy=True also
        dissipated and actuation [J] since the start."""
        ...

    # the actuation as set (copies, (n_springs,))
    @property
    def rest(self) -> Float1D: """L0_init [m]"""
    @property
    def b(self) -> Float1D: """breathing amplitude [-]"""
    @property
    def c(self) -> Float1D: """breathing phase [rad]"""

    @property
    def status(self) -> Literal["ok", "diverged"]: ...
    @property
    def cause(self) -> str: """why it diverged; empty while it has not"""
    @property
    def steps(self) -> int: ...
    @property
    def dt(self) -> float: """[s]"""
    @property
    def omega(self) -> float: """breathing frequency [rad/s]"""
    @property
    def integrator(self) -> str: ...
    @property
    def simd(self) -> str: ...
    @property
    def n_masses(self) -> int: ...
    @property
    def n_springs(self) -> int: ...


Genome = Union[npt.NDArray[np.float64], Dict[str, Any]]
Genomes = Union[npt.NDArray[np.float64], Sequence[Genome]]

class Config:
    """A run config (docs/EVOLUTION.md) and its genome space: random genomes, decoding and
    evaluation with the run's fitness. From load_config or Run.config."""
    @property
    def source(self) -> str:
        """The config file."""
    @property
    def kind(self) -> str:
        """gait, materials, morphology (direct), morphology (spheres) or morphology (cppn)."""
    @property
    def genome_length(self) -> Optional[int]:
        """A gait genome's length, 3 n_springs + 1; None for the kinds whose genome is a dict."""
    @property
    def seed(self) -> int: ...
    @property
    def islands(self) -> int: ...
    @property
    def population(self) -> int:
        """Members per island."""
    @property
    def generations(self) -> int:
        """After generation 0."""
    @property
    def settle(self) -> float:
        """Simulated before measuring, breathing ramping in [s]."""
    @property
    def duration(self) -> float:
        """The measured time [s]."""
    @property
    def fitness_unit(self) -> str:
        """"m" or "body lengths"."""
    @property
    def robust(self) -> List[str]:
        """The robust fitness's perturbations (dt/2, dt/4, integrator, spring_noise, friction_normal)."""
    @property
    def robust_rule(self) -> str:
        """least or symmetric."""
    def random_genomes(self, n: int, *, seed: Optional[int] = None, island: int = 0) -> Union[npt.NDArray[np.float64], List[Dict[str, Any]]]:
        """The first n random genomes of island `island`'s generation 0 in a run of `seed`
        (None: the config's), as evolve draws them: an (n, genome_length) array for a gait,
        a list of dicts for the other kinds."""
    def check(self, genome: Genome) -> None:
        """Raises ValueError naming the first problem of a genome that is not one of this
        space's (wrong shape, dtype or key, NaN, a gene out of its range)."""
    def decode(self, genome: Genome) -> Scene:
        """The genome's robot as a Scene running its evaluation in one go: settle + duration s,
        breathing ramping in over the settle time. ValueError for an invalid genome."""
    def evaluate(self, genomes: Genomes, *, threads: int = 0) -> Dict[str, Any]:
        """Evaluates a batch as evolve's workers do (the same figure, bit for bit, whatever
        `threads`; the GIL released). Returns fitness (n,) [fitness_unit], NaN where invalid;
        valid (n,) bool; cause list[str] ("" when valid); distance (n,) [m], NaN where invalid;
        body_length (n,) [m]; steps (n,) int64; thread_s (n,) [s]; wall_s [s]."""

def load_config(path: PathLike) -> Config:
    """Reads a run config TOML file. OSError (FileNotFoundError, ...) when it cannot be opened,
    ValueError ("file:line:column: key: problem") when it is not a valid config."""

class Run:
    """A run read from its run file, or from every job's file of a split run, as of its last checkpoint."""
    @property
    def files(self) -> List[str]:
        """Its run files, in group order."""
    @property
    def document(self) -> Dict[str, Any]:
        """What `springbok inspect --json` prints for it."""
    @property
    def complete(self) -> bool:
        """Whether it reached its last generation."""
    @property
    def generations_done(self) -> int: ...
    @property
    def config(self) -> Config:
        """Its config as run (command-line overrides applied)."""
    @property
    def evaluations(self) -> np.ndarray:
        """Every evaluation up to the last checkpoint, a structured array in the order made
        (generation by generation, each in id order): id u8, generation u4, island u4,
        parents (2,) u8 (2**64 - 1: none), age u4 [generations], valid ?, fitness f8
        [fitness_unit] and distance f8 [m] (NaN where invalid), body_length f8 [m], cause O
        (str), worker u4 (MPI rank; 0: the master's process), thread_s f8 [s], steps u8."""
    def genomes(self) -> List[Genome]:
        """Every evaluation's genome, in the evaluations' row order."""
    @property
    def champion(self) -> Dict[str, Any]:
        """id, name, parents, valid, fitness [fitness_unit] (None when invalid), distance [m],
        body_length [m], cause, genome."""
    def champion_scene(self) -> Scene:
        """The champion as the Scene evolve --champion-scene writes."""

def open_run(paths: Union[PathLike, Sequence[PathLike]]) -> Run:
    """A run file, or the run files of every job of one split run, read as `springbok inspect`
    reads them, also while the run is being written. FileNotFoundError for a missing file,
    RunFileError (an OSError) for one that is not a run file, of another version or damaged,
    ValueError for files that do not make one run."""

