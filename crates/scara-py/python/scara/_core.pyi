"""Type stubs of the native module scara._core (re-exported by scara)."""

from os import PathLike
from typing import Any, ClassVar, Iterable, Literal, Optional, Sequence, Union, final

import numpy as np
from numpy.typing import ArrayLike, NDArray
from typing_extensions import disjoint_base

__all__ = [
    "BaseParameters",
    "CAPACITY",
    "CartesianPath",
    "ComputedTorque",
    "ConstantAcceleration",
    "DHRow",
    "DimensionError",
    "Excitation",
    "FrameError",
    "Identification",
    "IkResult",
    "IntegrationError",
    "JOINT_PARAMETERS",
    "InternalError",
    "Joint",
    "Limits",
    "Link",
    "Motion",
    "MotionError",
    "NotApplicableError",
    "NumericalError",
    "PhysicalConsistencyWarning",
    "PrescribedResult",
    "Prismatic",
    "RecordedTorque",
    "Revolute",
    "Robot",
    "RobotError",
    "RobotFileError",
    "Samples",
    "ScaraError",
    "SimulationResult",
    "Summary",
    "Trajectory",
    "UNITS",
    "Waypoints",
    "__version__",
    "cuboid",
    "cylinder",
    "excitation",
    "identify",
    "identify_from_samples",
    "rod",
    "sphere",
]

__version__: str
CAPACITY: int
# The joint parameters, each a property of Joint and DHRow and a keyword of
# Revolute, Prismatic and Robot.replace_joint.
JOINT_PARAMETERS: tuple[str, ...]
# UNITS[quantity][joint type]: the SI unit of q, qd, qdd, tau and each joint parameter.
UNITS: dict[str, dict[Literal["revolute", "prismatic"], str]]

_Frame = Union[None, int, str]
_Path = Union[str, PathLike[str]]
_Pose = Optional[ArrayLike]  # a 4×4 homogeneous matrix, or an object with one as .A (spatialmath's SE3)
_Axis = Literal["x", "y", "z"]
_JointIndex = Union[int, str]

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

class MotionError(ScaraError, ValueError):
    quantity: Optional[str]

class IntegrationError(ScaraError, RuntimeError): ...

class PhysicalConsistencyWarning(UserWarning): ...

class NumericalError(ScaraError, ValueError):
    joint: Optional[int]
    joint_name: Optional[str]
    quantity: Optional[str]

_Sampled = tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]

@disjoint_base
class Motion:
    @property
    def dof(self) -> int: ...
    def sample(self, t: ArrayLike) -> _Sampled: ...

@final
class ConstantAcceleration(Motion):
    def __new__(cls, q0: ArrayLike, qd0: ArrayLike, qdd: ArrayLike) -> ConstantAcceleration: ...

@final
class Waypoints(Motion):
    def __new__(
        cls,
        times: ArrayLike,
        q: ArrayLike,
        qd: Optional[ArrayLike] = None,
        qdd: Optional[ArrayLike] = None,
        interpolation: Literal["quintic", "cubic"] = "quintic",
    ) -> Waypoints: ...

@final
class Samples(Motion):
    def __new__(
        cls, t: ArrayLike, q: ArrayLike, qd: Optional[ArrayLike] = None, qdd: Optional[ArrayLike] = None
    ) -> Samples: ...

@final
class CartesianPath(Motion):
    def __new__(
        cls,
        robot: Robot,
        waypoints: ArrayLike,
        *,
        speed: float,
        acceleration: float,
        angular_speed: Optional[float] = None,
        angular_acceleration: Optional[float] = None,
        via: Optional[Iterable[Optional[ArrayLike]]] = None,
        profile: Literal["trapezoidal", "quintic"] = "trapezoidal",
        frame: _Frame = None,
        q0: Optional[ArrayLike] = None,
        dt: float = ...,
        position_only: bool = False,
        min_manipulability: float = ...,
        payloads: Optional[Iterable[tuple[Any, ...]]] = None,
    ) -> CartesianPath: ...
    @property
    def duration(self) -> float: ...
    @property
    def payload_events(self) -> list[tuple[float, float, float]]: ...
    def joint_samples(
        self,
    ) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]: ...
    def cartesian(self, t: ArrayLike) -> _Sampled: ...

@final
class RecordedTorque:
    def __new__(cls, t: ArrayLike, tau: ArrayLike) -> RecordedTorque: ...
    @property
    def dof(self) -> int: ...

@final
class ComputedTorque:
    def __new__(
        cls, motion: Motion, kp: ArrayLike, kd: ArrayLike, model: Optional[Robot] = None
    ) -> ComputedTorque: ...
    @property
    def dof(self) -> int: ...

_Torque = Union[None, ArrayLike, RecordedTorque, ComputedTorque]

@disjoint_base
class Trajectory:
    @property
    def t(self) -> NDArray[np.float64]: ...
    @property
    def q(self) -> NDArray[np.float64]: ...
    @property
    def qd(self) -> NDArray[np.float64]: ...
    @property
    def qdd(self) -> NDArray[np.float64]: ...
    @property
    def tau(self) -> NDArray[np.float64]: ...
    @property
    def joint_names(self) -> list[str]: ...
    @property
    def joint_types(self) -> list[str]: ...
    @property
    def robot_name(self) -> str: ...
    @property
    def motion(self) -> str: ...
    def summary(
        self,
        *,
        motor_rated_torque: Optional[Sequence[float]] = None,
        motor_peak_torque: Optional[Sequence[float]] = None,
        motor_max_speed: Optional[Sequence[float]] = None,
    ) -> Summary: ...

@final
class IkResult:
    # For one pose: q of shape (dof,), a bool, floats and ints; for a batch
    # of N poses: q of shape (N, dof), the others arrays of shape (N,).
    @property
    def q(self) -> NDArray[np.float64]: ...
    @property
    def success(self) -> Union[bool, NDArray[np.bool_]]: ...
    @property
    def position_error(self) -> Union[float, NDArray[np.float64]]: ...
    @property
    def rotation_error(self) -> Union[float, NDArray[np.float64]]: ...
    @property
    def iterations(self) -> Union[int, NDArray[np.int64]]: ...
    @property
    def restarts(self) -> Union[int, NDArray[np.int64]]: ...

@final
class Summary:
    @property
    def joint_names(self) -> list[str]: ...
    @property
    def joint_types(self) -> list[str]: ...
    @property
    def peak_effort(self) -> NDArray[np.float64]: ...
    @property
    def rms_effort(self) -> NDArray[np.float64]: ...
    @property
    def peak_velocity(self) -> NDArray[np.float64]: ...
    @property
    def rms_velocity(self) -> NDArray[np.float64]: ...
    @property
    def peak_power(self) -> NDArray[np.float64]: ...
    @property
    def mean_power(self) -> NDArray[np.float64]: ...
    @property
    def rms_power(self) -> NDArray[np.float64]: ...
    @property
    def energy(self) -> NDArray[np.float64]: ...
    @property
    def regenerated_energy(self) -> NDArray[np.float64]: ...
    @property
    def effort_limit(self) -> NDArray[np.float64]: ...
    @property
    def velocity_limit(self) -> NDArray[np.float64]: ...
    @property
    def effort_share(self) -> NDArray[np.float64]: ...
    @property
    def velocity_share(self) -> NDArray[np.float64]: ...
    @property
    def effort_exceeded(self) -> NDArray[np.bool_]: ...
    @property
    def velocity_exceeded(self) -> NDArray[np.bool_]: ...
    @property
    def gear_ratio(self) -> NDArray[np.float64]: ...
    @property
    def peak_motor_torque(self) -> NDArray[np.float64]: ...
    @property
    def rms_motor_torque(self) -> NDArray[np.float64]: ...
    @property
    def peak_motor_speed(self) -> NDArray[np.float64]: ...
    @property
    def rms_motor_speed(self) -> NDArray[np.float64]: ...
    @property
    def motor_rated_torque(self) -> NDArray[np.float64]: ...
    @property
    def motor_peak_torque(self) -> NDArray[np.float64]: ...
    @property
    def motor_max_speed(self) -> NDArray[np.float64]: ...
    @property
    def rated_torque_share(self) -> NDArray[np.float64]: ...
    @property
    def peak_torque_share(self) -> NDArray[np.float64]: ...
    @property
    def max_speed_share(self) -> NDArray[np.float64]: ...
    @property
    def rated_torque_exceeded(self) -> NDArray[np.bool_]: ...
    @property
    def peak_torque_exceeded(self) -> NDArray[np.bool_]: ...
    @property
    def max_speed_exceeded(self) -> NDArray[np.bool_]: ...
    @property
    def total_peak_power(self) -> float: ...
    @property
    def total_mean_power(self) -> float: ...
    @property
    def total_rms_power(self) -> float: ...
    @property
    def total_energy(self) -> float: ...
    @property
    def total_regenerated_energy(self) -> float: ...

@final
class PrescribedResult(Trajectory):
    @property
    def tau_lagrange(self) -> Optional[NDArray[np.float64]]: ...
    @property
    def tau_closed_form(self) -> Optional[NDArray[np.float64]]: ...

@final
class SimulationResult(Trajectory):
    @property
    def steps(self) -> int: ...
    @property
    def rejected(self) -> int: ...
    @property
    def evaluations(self) -> int: ...

@final
class Link:
    def __new__(cls, mass: float = 0.0, com: Optional[ArrayLike] = None, inertia: Optional[ArrayLike] = None) -> Link: ...
    @property
    def mass(self) -> float: ...
    @property
    def com(self) -> NDArray[np.float64]: ...
    @property
    def inertia(self) -> NDArray[np.float64]: ...

def rod(mass: float, length: float, axis: _Axis = "z", com: Optional[ArrayLike] = None) -> Link: ...
def cylinder(
    mass: float, radius: float, length: float, axis: _Axis = "z", com: Optional[ArrayLike] = None
) -> Link: ...
def cuboid(mass: float, size: ArrayLike, com: Optional[ArrayLike] = None) -> Link: ...
def sphere(mass: float, radius: float, com: Optional[ArrayLike] = None) -> Link: ...

@disjoint_base
class DHRow:
    @property
    def type(self) -> Literal["revolute", "prismatic"]: ...
    @property
    def name(self) -> Optional[str]: ...
    @property
    def theta(self) -> float: ...
    @property
    def d(self) -> float: ...
    @property
    def a(self) -> float: ...
    @property
    def alpha(self) -> float: ...
    @property
    def offset(self) -> float: ...
    @property
    def link(self) -> Link: ...
    @property
    def viscous(self) -> float: ...
    @property
    def coulomb(self) -> tuple[float, float]: ...
    @property
    def armature(self) -> float: ...
    @property
    def gear_ratio(self) -> float: ...
    @property
    def motor_inertia(self) -> float: ...
    @property
    def motor_viscous(self) -> float: ...
    @property
    def motor_coulomb(self) -> tuple[float, float]: ...
    @property
    def qlim(self) -> Optional[tuple[float, float]]: ...
    @property
    def velocity_limit(self) -> Optional[float]: ...
    @property
    def effort_limit(self) -> Optional[float]: ...

@final
class Revolute(DHRow):
    def __new__(
        cls,
        d: float = 0.0,
        a: float = 0.0,
        alpha: float = 0.0,
        offset: float = 0.0,
        *,
        name: Optional[str] = None,
        mass: float = ...,
        com: ArrayLike = ...,
        inertia: Union[ArrayLike, Link] = ...,
        m: float = ...,
        r: ArrayLike = ...,
        I: Union[ArrayLike, Link] = ...,
        viscous: float = ...,
        coulomb: Union[float, ArrayLike] = ...,
        armature: float = ...,
        gear_ratio: float = ...,
        motor_inertia: float = ...,
        motor_viscous: float = ...,
        motor_coulomb: Union[float, ArrayLike] = ...,
        G: float = ...,
        Jm: float = ...,
        B: float = ...,
        Tc: Union[float, ArrayLike] = ...,
        qlim: Optional[ArrayLike] = ...,
        velocity_limit: Optional[float] = ...,
        effort_limit: Optional[float] = ...,
    ) -> Revolute: ...

@final
class Prismatic(DHRow):
    def __new__(
        cls,
        theta: float = 0.0,
        a: float = 0.0,
        alpha: float = 0.0,
        offset: float = 0.0,
        *,
        name: Optional[str] = None,
        mass: float = ...,
        com: ArrayLike = ...,
        inertia: Union[ArrayLike, Link] = ...,
        m: float = ...,
        r: ArrayLike = ...,
        I: Union[ArrayLike, Link] = ...,
        viscous: float = ...,
        coulomb: Union[float, ArrayLike] = ...,
        armature: float = ...,
        gear_ratio: float = ...,
        motor_inertia: float = ...,
        motor_viscous: float = ...,
        motor_coulomb: Union[float, ArrayLike] = ...,
        G: float = ...,
        Jm: float = ...,
        B: float = ...,
        Tc: Union[float, ArrayLike] = ...,
        qlim: Optional[ArrayLike] = ...,
        velocity_limit: Optional[float] = ...,
        effort_limit: Optional[float] = ...,
    ) -> Prismatic: ...

@final
class Joint:
    @property
    def index(self) -> int: ...
    @property
    def name(self) -> str: ...
    @property
    def type(self) -> Literal["revolute", "prismatic"]: ...
    @property
    def parent(self) -> Optional[int]: ...
    @property
    def link(self) -> Link: ...
    @property
    def viscous(self) -> float: ...
    @property
    def coulomb(self) -> tuple[float, float]: ...
    @property
    def armature(self) -> float: ...
    @property
    def gear_ratio(self) -> float: ...
    @property
    def motor_inertia(self) -> float: ...
    @property
    def motor_viscous(self) -> float: ...
    @property
    def motor_coulomb(self) -> tuple[float, float]: ...
    @property
    def qlim(self) -> Optional[tuple[float, float]]: ...
    @property
    def velocity_limit(self) -> Optional[float]: ...
    @property
    def effort_limit(self) -> Optional[float]: ...
    @property
    def dh(self) -> Optional[Union[Revolute, Prismatic]]: ...
    @property
    def placement(self) -> NDArray[np.float64]: ...
    @property
    def link_frame(self) -> NDArray[np.float64]: ...

@final
class Limits:
    @property
    def position(self) -> NDArray[np.float64]: ...
    @property
    def velocity(self) -> NDArray[np.float64]: ...
    @property
    def effort(self) -> NDArray[np.float64]: ...

@final
class Robot:
    # Equal robots have equal numbers, names, gravity, state and motion; the
    # gravity can change, so a Robot is not hashable.
    __hash__: ClassVar[None]  # type: ignore[assignment]
    @staticmethod
    def from_toml(path: _Path, *, strict: bool = False, tool: Optional[str] = None) -> Robot: ...
    @staticmethod
    def from_toml_str(text: str, *, strict: bool = False, tool: Optional[str] = None) -> Robot: ...
    @staticmethod
    def from_urdf(path: _Path, *, strict: bool = False, tool: Optional[str] = None) -> Robot: ...
    @staticmethod
    def from_urdf_str(text: str, *, strict: bool = False, tool: Optional[str] = None) -> Robot: ...
    @staticmethod
    def from_mjcf(path: _Path, *, strict: bool = False, tool: Optional[str] = None) -> Robot: ...
    @staticmethod
    def seed_scara() -> Robot: ...
    @staticmethod
    def puma560() -> Robot: ...
    @staticmethod
    def dh(
        rows: Iterable[DHRow],
        *,
        name: str = "robot",
        gravity: Optional[ArrayLike] = None,
        base: _Pose = None,
        tool: _Pose = None,
        strict: bool = False,
    ) -> Robot: ...
    @staticmethod
    def mdh(
        rows: Iterable[DHRow],
        *,
        name: str = "robot",
        gravity: Optional[ArrayLike] = None,
        base: _Pose = None,
        tool: _Pose = None,
        strict: bool = False,
    ) -> Robot: ...
    @staticmethod
    def from_rtb(robot: Any, *, strict: bool = False) -> Robot: ...
    @property
    def joints(self) -> tuple[Joint, ...]: ...
    @property
    def links(self) -> tuple[Link, ...]: ...
    @property
    def limits(self) -> Limits: ...
    @property
    def base(self) -> NDArray[np.float64]: ...
    @property
    def tool(self) -> NDArray[np.float64]: ...
    @property
    def convention(self) -> Optional[Literal["dh", "mdh"]]: ...
    def replace_link(self, joint: _JointIndex, **link: Any) -> Robot: ...
    def replace_joint(self, joint: _JointIndex, **params: Any) -> Robot: ...
    def to_toml(self) -> str: ...
    def to_urdf(self) -> str: ...
    def to_mjcf(self) -> str: ...
    def codegen(
        self,
        lang: Literal["c", "rust"],
        *,
        name: Optional[str] = None,
        scalar: Literal["f64", "f32"] = "f64",
        functions: Union[str, Sequence[str], None] = None,
        friction: bool = True,
    ) -> dict[str, str]: ...
    @property
    def name(self) -> str: ...
    @property
    def dof(self) -> int: ...
    @property
    def joint_names(self) -> list[str]: ...
    @property
    def joint_types(self) -> list[str]: ...
    @property
    def frames(self) -> list[str]: ...
    @property
    def state(self) -> Optional[tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]]: ...
    @property
    def motion(self) -> Optional[Motion]: ...
    @property
    def gravity(self) -> NDArray[np.float64]: ...
    @gravity.setter
    def gravity(self, value: ArrayLike) -> None: ...
    def rnea(
        self,
        q: ArrayLike,
        qd: ArrayLike,
        qdd: ArrayLike,
        friction: bool = True,
        tool_wrench: Optional[ArrayLike] = None,
        link_wrenches: Optional[ArrayLike] = None,
        *, out: Optional[NDArray[np.float64]] = None,
    ) -> NDArray[np.float64]: ...
    def with_payload(
        self,
        mass: float,
        com: tuple[float, float, float] = (0.0, 0.0, 0.0),
        inertia: tuple[float, float, float, float, float, float] = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
    ) -> Robot: ...
    @property
    def payload(self) -> tuple[float, list[float], list[float]]: ...
    def lagrange(
        self, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike, friction: bool = True, *, out: Optional[NDArray[np.float64]] = None
    ) -> NDArray[np.float64]: ...
    def closed_form(
        self, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike, friction: bool = True, *, out: Optional[NDArray[np.float64]] = None
    ) -> NDArray[np.float64]: ...
    def mass_matrix(self, q: ArrayLike, *, out: Optional[NDArray[np.float64]] = None) -> NDArray[np.float64]: ...
    def lagrange_terms(
        self, q: ArrayLike, qd: ArrayLike
    ) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]: ...
    def velocity_terms(self, q: ArrayLike, qd: ArrayLike, *, out: Optional[NDArray[np.float64]] = None) -> NDArray[np.float64]: ...
    def gravity_torques(self, q: ArrayLike, *, out: Optional[NDArray[np.float64]] = None) -> NDArray[np.float64]: ...
    def coriolis_matrix(self, q: ArrayLike, qd: ArrayLike, *, out: Optional[NDArray[np.float64]] = None) -> NDArray[np.float64]: ...
    def forward_kinematics(self, q: ArrayLike, frame: _Frame = None, *, out: Optional[NDArray[np.float64]] = None) -> NDArray[np.float64]: ...
    def tool_pose(self, q: ArrayLike, *, out: Optional[NDArray[np.float64]] = None) -> NDArray[np.float64]: ...
    def jacobian(self, q: ArrayLike, frame: _Frame = None, *, out: Optional[NDArray[np.float64]] = None) -> NDArray[np.float64]: ...
    def ik(
        self,
        pose: Any,
        frame: _Frame = None,
        *,
        seed: Optional[ArrayLike] = None,
        position_only: bool = False,
        mask: Optional[Iterable[bool]] = None,
        position_tolerance: float = 1e-6,
        rotation_tolerance: float = 1e-6,
        max_iterations: int = 100,
        restarts: int = 100,
        timeout: Optional[float] = None,
        random_seed: int = 0,
        path: bool = False,
    ) -> IkResult: ...
    def ik_all(
        self, pose: Any, frame: _Frame = None, *, reference: Optional[ArrayLike] = None
    ) -> NDArray[np.float64]: ...
    def kinetic_energy(self, q: ArrayLike, qd: ArrayLike) -> Union[float, NDArray[np.float64]]: ...
    def potential_energy(self, q: ArrayLike) -> Union[float, NDArray[np.float64]]: ...
    def forward_dynamics(
        self,
        q: ArrayLike,
        qd: ArrayLike,
        tau: ArrayLike,
        friction: bool = True,
        method: Literal["crba", "aba", "auto"] = "crba",
        *, out: Optional[NDArray[np.float64]] = None,
    ) -> NDArray[np.float64]: ...
    def rnea_derivatives(
        self, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike, friction: bool = True
    ) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]: ...
    def forward_dynamics_derivatives(
        self, q: ArrayLike, qd: ArrayLike, tau: ArrayLike, friction: bool = True, return_qdd: bool = False
    ) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]: ...
    def jacobian_dot(self, q: ArrayLike, qd: ArrayLike, frame: _Frame = None) -> NDArray[np.float64]: ...
    def prescribed(
        self,
        motion: Motion,
        duration: float,
        dt: float,
        friction: bool = True,
        methods: Literal["rnea", "all"] = "rnea",
    ) -> PrescribedResult: ...
    def simulate(
        self,
        q0: ArrayLike,
        qd0: ArrayLike,
        duration: float,
        dt: float,
        torque: _Torque = None,
        integrator: Literal["rk4", "euler", "dopri"] = "rk4",
        rtol: Optional[float] = None,
        atol: Optional[float] = None,
        friction: bool = True,
        method: Literal["auto", "crba", "aba"] = "auto",
    ) -> SimulationResult: ...
    def regressor(self, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike, friction: bool = True) -> NDArray[np.float64]: ...
    def parameters(self, friction: bool = True) -> NDArray[np.float64]: ...
    def parameter_names(self, friction: bool = True) -> list[str]: ...
    def base_parameters(self, friction: bool = True) -> BaseParameters: ...

@final
class BaseParameters:
    def __len__(self) -> int: ...
    @property
    def names(self) -> list[str]: ...
    @property
    def values(self) -> NDArray[np.float64]: ...
    @property
    def independent(self) -> list[int]: ...
    @property
    def regrouping(self) -> NDArray[np.float64]: ...
    @property
    def undetermined(self) -> list[str]: ...
    def regressor(self, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike) -> NDArray[np.float64]: ...

@final
class Identification:
    @property
    def estimates(self) -> NDArray[np.float64]: ...
    @property
    def std_devs(self) -> NDArray[np.float64]: ...
    @property
    def covariance(self) -> NDArray[np.float64]: ...
    @property
    def names(self) -> list[str]: ...
    @property
    def base(self) -> BaseParameters: ...
    @property
    def residual_rms(self) -> NDArray[np.float64]: ...
    @property
    def condition_number(self) -> float: ...
    @property
    def weights(self) -> NDArray[np.float64]: ...
    @property
    def samples(self) -> int: ...
    @property
    def weakly_identified(self) -> list[str]: ...
    @property
    def warnings(self) -> list[str]: ...
    @property
    def robot(self) -> Robot: ...
    def predict(self, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike) -> NDArray[np.float64]: ...
    def validate(self, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike, tau: ArrayLike) -> NDArray[np.float64]: ...

@final
class Excitation:
    @property
    def motion(self) -> Waypoints: ...
    @property
    def coefficients(self) -> NDArray[np.float64]: ...
    @property
    def offsets(self) -> NDArray[np.float64]: ...
    @property
    def condition_number(self) -> float: ...
    @property
    def period(self) -> float: ...
    @property
    def harmonics(self) -> int: ...
    def sample(self, t: ArrayLike) -> _Sampled: ...

def identify(
    robot: Robot,
    q: ArrayLike,
    qd: ArrayLike,
    qdd: ArrayLike,
    tau: ArrayLike,
    friction: bool = True,
    weights: Union[None, Literal["auto", "ols"], ArrayLike] = None,
) -> Identification: ...
def identify_from_samples(
    robot: Robot,
    t: ArrayLike,
    q: ArrayLike,
    tau: ArrayLike,
    cutoff_hz: float,
    friction: bool = True,
    weights: Union[None, Literal["auto", "ols"], ArrayLike] = None,
) -> Identification: ...
def excitation(
    robot: Robot,
    period: float = 10.0,
    harmonics: int = 5,
    seed: Optional[int] = None,
    friction: bool = True,
    max_velocity: Union[None, float, ArrayLike] = None,
    max_acceleration: Union[None, float, ArrayLike] = None,
    evaluations: int = 400,
) -> Excitation: ...
