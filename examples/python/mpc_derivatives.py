"""Model-predictive control's linear models: forward-dynamics derivatives
along a whole horizon in one batched call.

An MPC solver linearises the robot's dynamics x' = f(x, τ), x = (q, q̇), about
its reference at every step of the horizon. scara gives ∂q̈/∂q, ∂q̈/∂q̇ and
M⁻¹ = ∂q̈/∂τ for all the horizon's states at once (analytically, in Rust,
the GIL released); from them come the discrete-time A_k and B_k of
x_{k+1} ≈ A_k x_k + B_k τ_k (semi-implicit Euler, as many solvers use).

    pip install scara
    python examples/python/mpc_derivatives.py                 # Puma 560, 500 steps of 2 ms
    python examples/python/mpc_derivatives.py --horizon 50
"""

import argparse
import time

import numpy as np

import scara


def linear_models(robot, q, qd, tau, dt):
    """A (N, 2n, 2n) and B (N, 2n, n) of the semi-implicit Euler step
    q̇⁺ = q̇ + dt·q̈(q, q̇, τ), q⁺ = q + dt·q̇⁺, linearised at each state."""
    n = robot.dof
    dqdd_dq, dqdd_dqd, minv = robot.forward_dynamics_derivatives(q, qd, tau)
    eye = np.broadcast_to(np.eye(n), dqdd_dq.shape)
    # d(q̇⁺)/dx and d(q̇⁺)/dτ
    dv_dx = np.concatenate([dt * dqdd_dq, eye + dt * dqdd_dqd], axis=2)
    dv_dtau = dt * minv
    # d(q⁺)/dx = [I, 0] + dt·d(q̇⁺)/dx
    dp_dx = np.concatenate([eye, np.zeros_like(eye)], axis=2) + dt * dv_dx
    a = np.concatenate([dp_dx, dv_dx], axis=1)
    b = np.concatenate([dt * dv_dtau, dv_dtau], axis=1)
    return a, b


def euler_step(robot, q, qd, tau, dt):
    """The nonlinear step the linear models approximate."""
    qd_next = qd + dt * robot.forward_dynamics(q, qd, tau)
    return q + dt * qd_next, qd_next


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--horizon", type=int, default=500, help="steps in the horizon (500)")
    parser.add_argument("--dt", type=float, default=2e-3, help="s per step (0.002)")
    args = parser.parse_args()
    if args.horizon < 1 or not args.dt > 0:
        parser.error("--horizon must be at least 1 and --dt positive")

    robot = scara.Robot.puma560()
    n = robot.dof
    # The reference: a reach from rest, sampled at the horizon's steps, and
    # the torques that realise it (inverse dynamics).
    duration = args.horizon * args.dt
    reach = scara.Waypoints(times=[0, duration], q=[np.zeros(n), np.full(n, 0.8)])
    q, qd, qdd = reach.sample(np.arange(args.horizon) * args.dt)
    tau = robot.rnea(q, qd, qdd)

    start = time.perf_counter()
    a, b = linear_models(robot, q, qd, tau, args.dt)
    elapsed = time.perf_counter() - start
    print(f"{robot.name}: A {a.shape}, B {b.shape} for a horizon of {args.horizon} steps of {args.dt} s")
    print(f"linearised in {elapsed * 1e3:.2f} ms ({elapsed / args.horizon * 1e6:.2f} µs per step)")

    # What must hold: the batch is the same as one call per state ...
    k = args.horizon // 2
    one = robot.forward_dynamics_derivatives(q[k], qd[k], tau[k])
    for batched, single in zip(robot.forward_dynamics_derivatives(q, qd, tau), one):
        np.testing.assert_allclose(batched[k], single, rtol=1e-12, atol=1e-12)

    # ... and the linear model predicts a perturbed step to second order:
    # halving the perturbation quarters the error.
    rng = np.random.default_rng(1)
    dx, dtau = rng.normal(size=2 * n), rng.normal(size=n)
    errors = []
    for eps in (1e-3, 5e-4):
        q1, qd1 = euler_step(robot, q[k] + eps * dx[:n], qd[k] + eps * dx[n:], tau[k] + eps * dtau, args.dt)
        q0, qd0 = euler_step(robot, q[k], qd[k], tau[k], args.dt)
        actual = np.concatenate([q1 - q0, qd1 - qd0])
        predicted = a[k] @ (eps * dx) + b[k] @ (eps * dtau)
        errors.append(np.abs(actual - predicted).max())
        print(f"perturbation {eps:.0e}: state change {np.abs(actual).max():.3e}, linear model off by {errors[-1]:.3e}")
    ratio = errors[0] / errors[1]
    print(f"error ratio for half the perturbation: {ratio:.2f} (second order: 4)")
    assert 3.0 < ratio < 5.0, f"the linear model is not first-order exact: error ratio {ratio}"


if __name__ == "__main__":
    main()
