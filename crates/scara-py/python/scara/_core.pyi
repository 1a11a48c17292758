"""Type stubs of the native module scara._core (re-exported by scara)."""

from os import PathLike
from typing import Optional, Union, final

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "CAPACITY",
    "DimensionError",
    "FrameError",
    "InternalError",
    "NotApplicableError",
    "Robot",
    "RobotError",
    "RobotFileError",
    "ScaraError",
    "__version__",
]

__version__: str
CAPACITY: int

_Frame = Union[None, int, str]
_Path = Union[str, PathLike[str]]

class ScaraError(Exception): ...

class DimensionError(ScaraError, ValueError):
    quantity: Optional[str]
    expected: Optional[str]
    found: Optional[tuple[int, ...]]

class RobotError(ScaraError, ValueError):
    joint: Optional[int]
    joint_name: Optional[str]
    quantity: Optional[str]

class RobotFileError(RobotError):
    file: Optional[str]
    line: Optional[int]
    column: Optional[int]
    kind: Optional[str]
    help: Optional[str]

class NotApplicableError(ScaraError, ValueError): ...
class FrameError(ScaraError, ValueError, IndexError): ...
class InternalError(ScaraError, RuntimeError): ...

@final
class Robot:
    @staticmethod
    def seed_scara() -> Robot: ...
    @staticmethod
    def puma560() -> Robot: ...
    @property
    def name(self) -> str: ...
    @property
    def dof(self) -> int: ...
    @property
    def joint_names(self) -> list[str]: ...
    @property
    def joint_types(self) -> list[str]: ...
    @property
    def gravity(self) -> NDArray[np.float64]: ...
    @gravity.setter
    def gravity(self, value: ArrayLike) -> None: ...
    def rnea(self, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike, friction: bool = True) -> NDArray[np.float64]: ...
    def lagrange(self, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike, friction: bool = True) -> NDArray[np.float64]: ...
    def closed_form(
        self, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike, friction: bool = True
    ) -> NDArray[np.float64]: ...
    def mass_matrix(self, q: ArrayLike) -> NDArray[np.float64]: ...
    def velocity_terms(self, q: ArrayLike, qd: ArrayLike) -> NDArray[np.float64]: ...
    def gravity_torques(self, q: ArrayLike) -> NDArray[np.float64]: ...
    def coriolis_matrix(self, q: ArrayLike, qd: ArrayLike) -> NDArray[np.float64]: ...
    def forward_kinematics(self, q: ArrayLike) -> NDArray[np.float64]: ...
    def tool_pose(self, q: ArrayLike) -> NDArray[np.float64]: ...
    def jacobian(self, q: ArrayLike, frame: _Frame = None) -> NDArray[np.float64]: ...
    def kinetic_energy(self, q: ArrayLike, qd: ArrayLike) -> Union[float, NDArray[np.float64]]: ...
    def potential_energy(self, q: ArrayLike) -> Union[float, NDArray[np.float64]]: ...
