"""scara: robot dynamics for serial manipulators, NumPy in and out.

>>> import scara
>>> robot = scara.Robot.seed_scara()
>>> robot.rnea([0, 0, 0.5], [0.5, 0.25, 0.125], [1, 1, 1])  # N·m, N·m, N
array([ 2.83333333, -1.        , -4.405     ])

Every method of :class:`Robot` takes one state, shape ``(dof,)``, or a batch,
shape ``(N, dof)``, and returns float64 arrays. SI units throughout.

Motion over time: ``robot.prescribed(motion, duration, dt)`` gives the torques
along a prescribed motion (:class:`ConstantAcceleration`, :class:`Waypoints`,
:class:`Samples`); ``robot.simulate(q0, qd0, duration, dt, torque=...)``
integrates forward dynamics under no torque, a constant one, a
:class:`RecordedTorque` or a :class:`ComputedTorque` controller. Plots of the
results are in :mod:`scara.plot` (``pip install scara[plot]`` for matplotlib).
"""

from scara import _core
from scara import plot  # no matplotlib until a plot is drawn
from scara._core import *  # noqa: F403 (the names of _core.__all__, listed in _core.pyi)

__all__ = list(_core.__all__)
