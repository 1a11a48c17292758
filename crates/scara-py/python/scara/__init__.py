"""scara: robot dynamics for serial manipulators, NumPy in and out.

>>> import scara
>>> robot = scara.Robot.seed_scara()
>>> robot.rnea([0, 0, 0.5], [0.5, 0.25, 0.125], [1, 1, 1])  # N·m, N·m, N
array([ 2.83333333, -1.        , -4.405     ])

Every method of :class:`Robot` takes one state, shape ``(dof,)``, or a batch,
shape ``(N, dof)``, and returns float64 arrays. SI units throughout.
"""

from scara._core import (
    CAPACITY,
    DimensionError,
    FrameError,
    InternalError,
    NotApplicableError,
    Robot,
    RobotError,
    RobotFileError,
    ScaraError,
    __version__,
)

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
