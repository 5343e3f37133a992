# python/rodforge.pyi — type stub of the Python module rodforge (python/rodforge_module.cpp), for editors.
from typing import Any, Callable, Dict, Iterator, List, Mapping, Optional, Tuple, overload

import numpy as np
import numpy.typing as npt

class Error(RuntimeError):
    """A bad file, value or input name, or a failed step; the CLI's file:line:col messages (key paths for a model
    built in code)."""

class Frame:
    """A frame in world at the current time."""
    @property
    def position(self) -> npt.NDArray[np.float64]: ...  # (3,) [m]
    @property
    def rotation(self) -> npt.NDArray[np.float64]: ...  # (3, 3) R_WF
    @property
    def quaternion(self) -> npt.NDArray[np.float64]: ...  # (4,) [w, x, y, z]
    @property
    def velocity(self) -> npt.NDArray[np.float64]: ...  # (3,) [m/s] world
    @property
    def angular_velocity(self) -> npt.NDArray[np.float64]: ...  # (3,) [rad/s] world

class Joint:
    """A joint at the current time."""
    name: str
    type: str
    q: float
    q_dot: float
    q_ddot: float
    drive_force: float
    @property
    def wrench(self) -> npt.NDArray[np.float64]: ...  # (6,) [force; moment] on the child, child's joint frame

class Controller:
    """A model-file controller at its last sample (a row of tables/controllers.csv)."""
    name: str
    input: str
    sampled_at: float  # [s] NaN before the first sample
    target: float
    measurement: float
    error: float
    command: float
    saturated: bool

class Node:
    name: str
    frame: Frame
    @property
    def position(self) -> npt.NDArray[np.float64]: ...
    @property
    def rotation(self) -> npt.NDArray[np.float64]: ...
    @property
    def twist(self) -> npt.NDArray[np.float64]: ...  # (6,) body twist [v; w]

class NamedView:
    def __getitem__(self, name: str) -> Frame | Joint | Controller: ...
    def __len__(self) -> int: ...
    def __contains__(self, name: str) -> bool: ...
    def __iter__(self) -> Iterator[str]: ...
    def keys(self) -> List[str]: ...
    def items(self) -> List[Tuple[str, Frame | Joint | Controller]]: ...

class NodesView:
    def __getitem__(self, index: int) -> Node: ...
    def __len__(self) -> int: ...

class Simulation:
    """A model or project file (or its tree built in code: model={...}) built as `rodforge run FILE --set NAME=VALUE`
    builds it, at t = 0."""
    @overload
    def __init__(self, file: str, set: Mapping[str, float] = ..., allow_large: bool = False) -> None: ...
    @overload
    def __init__(self, *, model: Mapping[str, Any], set: Mapping[str, float] = ..., allow_large: bool = False,
                 base_dir: str = "") -> None: ...  # the file's tree; messages name key paths
    @property
    def t(self) -> float: ...
    @property
    def time(self) -> float: ...
    @property
    def duration(self) -> float: ...
    @property
    def steps(self) -> int: ...
    @property
    def analysis(self) -> str: ...
    @property
    def file(self) -> str: ...  # '' for a model built in code
    @property
    def warnings(self) -> List[str]: ...
    def step(self) -> bool: ...
    def run_until(self, t: float, callback: Optional[Callable[["Simulation"], None]] = None) -> int: ...
    def run(
        self, folder: str, callback: Optional[Callable[["Simulation"], None]] = None, realtime: float = 0.0
    ) -> None: ...
    def set_input(self, name: str, value: float) -> None: ...  # NaN or inf: rodforge.Error
    def clear_input(self, name: str) -> None: ...  # the model's profile again
    def input(self, name: str) -> float: ...
    @property
    def input_names(self) -> List[str]: ...
    @property
    def points(self) -> NamedView: ...  # values are Frame
    @property
    def bodies(self) -> NamedView: ...  # values are Frame
    @property
    def joints(self) -> NamedView: ...  # values are Joint
    @property
    def controllers(self) -> NamedView: ...  # values are Controller
    @property
    def nodes(self) -> NodesView: ...
    @property
    def node_positions(self) -> npt.NDArray[np.float64]: ...  # (n_nodes, 3) read-only view, updated by each step
    @property
    def beams(self) -> List[str]: ...
    def sections(self, beam: str) -> Dict[str, npt.NDArray[np.float64]]: ...  # 's' (n,), 'strain', 'stress' (n, 6)

class Modes:
    """The modes of a modal analysis file, by increasing eigenvalue (read-only array views of this object)."""
    about: str  # 'reference' or 'static'
    kinds: List[str]  # 'regular', 'rigid' or 'unstable'
    node_names: List[str]
    @property
    def frequencies(self) -> npt.NDArray[np.float64]: ...  # (n_modes,) [Hz]
    @property
    def damping_ratios(self) -> npt.NDArray[np.float64]: ...  # (n_modes,)
    @property
    def damped_frequencies(self) -> npt.NDArray[np.float64]: ...  # (n_modes,) [Hz]
    @property
    def shapes(self) -> npt.NDArray[np.float64]: ...  # (n_modes, n_nodes, 6) world [ux, uy, uz, rx, ry, rz]
    def __len__(self) -> int: ...

class LinearModel:
    """M z'' + Dmp z' + K z = Bu u, y = Cz z + Cv z' + D u; x' = A x + B u, y = C x + D u, x = [z; z']."""
    about: str
    first_order: bool
    first_order_note: str
    state_names: List[str]
    state_units: List[str]
    input_names: List[str]
    input_units: List[str]
    output_names: List[str]
    output_units: List[str]
    @property
    def A(self) -> npt.NDArray[np.float64]: ...
    @property
    def B(self) -> npt.NDArray[np.float64]: ...
    @property
    def C(self) -> npt.NDArray[np.float64]: ...
    @property
    def D(self) -> npt.NDArray[np.float64]: ...
    @property
    def M(self) -> npt.NDArray[np.float64]: ...
    @property
    def Dmp(self) -> npt.NDArray[np.float64]: ...
    @property
    def K(self) -> npt.NDArray[np.float64]: ...
    @property
    def Bu(self) -> npt.NDArray[np.float64]: ...
    @property
    def Cz(self) -> npt.NDArray[np.float64]: ...
    @property
    def Cv(self) -> npt.NDArray[np.float64]: ...

@overload
def modes(file: str, set: Mapping[str, float] = ..., allow_large: bool = False) -> Modes: ...
@overload
def modes(*, model: Mapping[str, Any], set: Mapping[str, float] = ..., allow_large: bool = False,
          base_dir: str = "") -> Modes: ...
@overload
def linearize(file: str, set: Mapping[str, float] = ..., allow_large: bool = False) -> LinearModel: ...
@overload
def linearize(*, model: Mapping[str, Any], set: Mapping[str, float] = ..., allow_large: bool = False,
              base_dir: str = "") -> LinearModel: ...
