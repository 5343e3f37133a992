# python/rodforge.pyi — type stub of the Python module rodforge (python/rodforge_module.cpp), for editors.
from typing import Callable, Dict, Iterator, List, Mapping, Optional, Tuple

import numpy as np
import numpy.typing as npt

class Error(RuntimeError):
    """A bad file, value or input name, or a failed step; the CLI's file:line:col messages."""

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
    def __getitem__(self, name: str) -> Frame | Joint: ...
    def __len__(self) -> int: ...
    def __contains__(self, name: str) -> bool: ...
    def __iter__(self) -> Iterator[str]: ...
    def keys(self) -> List[str]: ...
    def items(self) -> List[Tuple[str, Frame | Joint]]: ...

class NodesView:
    def __getitem__(self, index: int) -> Node: ...
    def __len__(self) -> int: ...

class Simulation:
    """A model or project file built as `rodforge run FILE --set NAME=VALUE` builds it, at t = 0."""
    def __init__(self, file: str, set: Mapping[str, float] = ..., allow_large: bool = False) -> None: ...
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
    def file(self) -> str: ...
    @property
    def warnings(self) -> List[str]: ...
    def step(self) -> bool: ...
    def run_until(self, t: float, callback: Optional[Callable[["Simulation"], None]] = None) -> int: ...
    def run(self, folder: str, callback: Optional[Callable[["Simulation"], None]] = None) -> None: ...
    def set_input(self, name: str, value: float) -> None: ...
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
    def nodes(self) -> NodesView: ...
    @property
    def beams(self) -> List[str]: ...
    def sections(self, beam: str) -> Dict[str, npt.NDArray[np.float64]]: ...  # 's' (n,), 'strain', 'stress' (n, 6)
