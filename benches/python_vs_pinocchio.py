"""Times scara's robot.rnea against pinocchio.rnea on the same robots, in one
process, side by side:

- one state per call, from Python, both sides, on the seed SCARA (rebuilt in
  Pinocchio from its DH table by tests/python/pinocchio_dh.py), the UR10 and
  the UR5 (example-robot-data's URDFs, loaded by both): µs per call, for the
  plain call and for scara's call with ``out=``;
- a batch of 100 000 UR10 states: scara's one batched call against a Python
  loop over pinocchio.rnea;
- the derivatives of forward dynamics of one state of example-robot-data's
  9-joint Panda (7 arm joints, two fingers), what model-predictive control
  asks for at every step: scara's forward_dynamics_derivatives (plain, and
  with return_qdd=True, giving q̈ too) against pinocchio.computeABADerivatives
  (which also gives q̈);
- batches given as strided views (a column slice of a wider array) and in
  Fortran order against the same batch in C order, for rnea,
  forward_dynamics, mass_matrix and forward_dynamics_derivatives of the UR10.

Both give the same τ before anything is timed. The timings alternate between
the two sides and the best of --repeat rounds is kept, so that a machine
shared with other work slows both alike.

Run: python benches/python_vs_pinocchio.py [--states N] [--calls C] [--repeat R]
It prints the times and the ratios: "scara / pinocchio" for single calls
(the goal is ≤ 0.5, for the RNEA and for the Panda's derivatives), "loop /
batch" for the batch (the goal is ≥ 20) and "layout / C order" for strided
batches (the goal is ≤ 1.2).
"""

import argparse
import importlib.metadata
import pathlib
import sys
import time

import numpy as np
import pinocchio as pin

import scara

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent / "tests" / "python"))
from pinocchio_dh import SEED_DH, pinocchio_from_dh  # noqa: E402


def urdf(name):
    return example_robot_data(f"ur_description/urdf/{name}_robot.urdf")


def example_robot_data(suffix):
    for f in importlib.metadata.files("example-robot-data") or []:
        if str(f).endswith(suffix):
            return str(f.locate())
    raise SystemExit(f"example-robot-data with {suffix} is needed")


def robots():
    """(label, scara robot, pinocchio model) of each robot timed."""
    yield "seed SCARA", scara.Robot.seed_scara(), pinocchio_from_dh(SEED_DH)[0]
    for name in ("ur10", "ur5"):
        path = urdf(name)
        yield name.upper(), scara.Robot.from_urdf(path), pin.buildModelFromUrdf(path)


def states(rng, robot, n):
    q = rng.uniform(-np.pi, np.pi, (n, robot.dof))
    for i, kind in enumerate(robot.joint_types):
        if kind == "prismatic":
            q[:, i] = rng.uniform(-0.5, 0.5, n)
    return q, rng.uniform(-2, 2, (n, robot.dof)), rng.uniform(-3, 3, (n, robot.dof))


def check_same(robot, model, q, qd, qdd):
    """scara's τ (friction off: Pinocchio has none) is Pinocchio's, state by state and batched."""
    data = model.createData()
    batch = robot.rnea(q, qd, qdd, friction=False)
    for k in range(len(q)):
        expected = pin.rnea(model, data, q[k], qd[k], qdd[k])
        np.testing.assert_allclose(robot.rnea(q[k], qd[k], qdd[k], friction=False), expected, rtol=1e-9, atol=1e-9)
        np.testing.assert_array_equal(batch[k], robot.rnea(q[k], qd[k], qdd[k], friction=False))


def best_of(repeat, timed):
    """The fastest of `repeat` rounds of each function of `timed` (a dict), in
    seconds; the functions take turns within each round."""
    best = dict.fromkeys(timed, float("inf"))
    for _ in range(repeat):
        for name, f in timed.items():
            start = time.perf_counter()
            f()
            best[name] = min(best[name], time.perf_counter() - start)
    return best


def single_calls(robot, model, calls, repeat, rng):
    """µs per call of one state: scara plain, scara with out=, pinocchio."""
    data = model.createData()
    q, qd, qdd = (np.ascontiguousarray(a[0]) for a in states(rng, robot, 1))
    out = np.empty(robot.dof)
    rnea, pin_rnea = robot.rnea, pin.rnea

    def scara_plain():
        for _ in range(calls):
            rnea(q, qd, qdd, friction=False)

    def scara_out():
        for _ in range(calls):
            rnea(q, qd, qdd, friction=False, out=out)

    def pinocchio():
        for _ in range(calls):
            pin_rnea(model, data, q, qd, qdd)

    timed = {"scara": scara_plain, "pinocchio": pinocchio}
    if supports_out(robot):
        timed["scara out="] = scara_out
    return {name: t / calls * 1e6 for name, t in best_of(repeat, timed).items()}


def supports_out(robot):
    try:
        robot.rnea(np.zeros(robot.dof), np.zeros(robot.dof), np.zeros(robot.dof), out=np.empty(robot.dof))
        return True
    except TypeError:
        return False


def batch(robot, model, q, qd, qdd, repeat):
    """µs per state: scara's batched call and a Python loop over pinocchio.rnea."""
    data = model.createData()
    n = len(q)
    pin_rnea = pin.rnea
    rows = [(q[k], qd[k], qdd[k]) for k in range(n)]

    def scara_batch():
        robot.rnea(q, qd, qdd, friction=False)

    def pinocchio_loop():
        for qk, qdk, qddk in rows:
            pin_rnea(model, data, qk, qdk, qddk)

    return {name: t / n * 1e6 for name, t in best_of(repeat, {"batch": scara_batch, "loop": pinocchio_loop}).items()}


def panda():
    path = example_robot_data("panda_description/urdf/panda.urdf")
    return scara.Robot.from_urdf(path), pin.buildModelFromUrdf(path)


def derivative_calls(robot, model, calls, repeat, rng):
    """µs per call of one state's forward-dynamics derivatives: scara plain,
    scara with q̈ (return_qdd=True), pinocchio.computeABADerivatives; the
    same numbers checked first."""
    data = model.createData()
    q, qd, qdd = (np.ascontiguousarray(a[0]) for a in states(rng, robot, 1))
    tau = robot.rnea(q, qd, qdd, friction=False)
    derivatives = robot.forward_dynamics_derivatives
    by_q, by_qd, accel = derivatives(q, qd, tau, friction=False, return_qdd=True)
    ref_q, ref_qd, _ = (np.array(m) for m in pin.computeABADerivatives(model, data, q, qd, tau))
    for ours, theirs in ((by_q, ref_q), (by_qd, ref_qd), (accel, data.ddq)):
        np.testing.assert_allclose(ours, theirs, rtol=1e-7, atol=1e-7 * np.abs(theirs).max())
    aba_derivatives = pin.computeABADerivatives
    one_call = {
        "scara": lambda: derivatives(q, qd, tau, friction=False),
        "scara return_qdd": lambda: derivatives(q, qd, tau, friction=False, return_qdd=True),
        "pinocchio": lambda: aba_derivatives(model, data, q, qd, tau),
    }

    def loop(call):
        # A lambda's call on each side alike: a few tens of ns against microseconds.
        def run():
            for _ in range(calls):
                call()

        return run

    timed = {name: loop(call) for name, call in one_call.items()}
    return {name: t / calls * 1e6 for name, t in best_of(repeat, timed).items()}


def column_view(a):
    """The same values as columns 1.. of a wider C-ordered array: rows a row stride apart."""
    wide = np.zeros((a.shape[0], a.shape[1] + 3))
    wide[:, 1 : 1 + a.shape[1]] = a
    return wide[:, 1 : 1 + a.shape[1]]


def layouts(robot, q, qd, tau, repeat):
    """µs per state of batch methods on the same states in C order, as a
    column view and in Fortran order."""
    methods = {
        "rnea": lambda q, qd, x: robot.rnea(q, qd, x, friction=False),
        "forward_dynamics": lambda q, qd, x: robot.forward_dynamics(q, qd, x, friction=False),
        "mass_matrix": lambda q, qd, x: robot.mass_matrix(q),
        "forward_dynamics_derivatives": lambda q, qd, x: robot.forward_dynamics_derivatives(q, qd, x, friction=False),
    }
    forms = {"C order": lambda a: a, "column view": column_view, "Fortran": np.asfortranarray}
    results = {}
    for name, method in methods.items():
        # The slow methods on a tenth of the states.
        n = len(q) if name in ("rnea", "mass_matrix") else len(q) // 10
        args = {form: [make(a[:n]) for a in (q, qd, tau)] for form, make in forms.items()}
        expected = method(*args["C order"])
        for form in forms:
            np.testing.assert_array_equal(method(*args[form]), expected)
        timed = {form: (lambda a=a: method(*a)) for form, a in args.items()}
        results[name] = (n, {form: t / n * 1e6 for form, t in best_of(repeat, timed).items()})
    return results


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--states", type=int, default=100_000, help="batch size (default 100000)")
    parser.add_argument("--calls", type=int, default=20_000, help="single calls per timing (default 20000)")
    parser.add_argument("--repeat", type=int, default=7, help="rounds, the best is kept (default 7)")
    args = parser.parse_args()
    rng = np.random.default_rng(1)

    print(f"pinocchio {pin.__version__}, scara {scara.__version__}, NumPy {np.__version__}, Python {sys.version.split()[0]}")
    print("one state per call, friction off (µs per call; ratio = scara time / pinocchio time, goal ≤ 0.5)")
    ur10 = None
    for label, robot, model in robots():
        check_same(robot, model, *states(rng, robot, 200))
        t = single_calls(robot, model, args.calls, args.repeat, rng)
        line = f"  {label:<11} scara {t['scara']:6.3f}  pinocchio {t['pinocchio']:6.3f}  ratio {t['scara'] / t['pinocchio']:5.2f}"
        if "scara out=" in t:
            line += f"   | out= {t['scara out=']:6.3f}  ratio {t['scara out='] / t['pinocchio']:5.2f}"
        print(line, flush=True)
        if label == "UR10":
            ur10 = robot, model

    robot, model = ur10
    n = args.states
    q, qd, qdd = states(rng, robot, n)
    t = batch(robot, model, q, qd, qdd, max(3, args.repeat // 2))
    print(f"batch of {n} UR10 states (µs per state; ratio = loop / batch, goal ≥ 20)")
    print(f"  scara.rnea(Q, QD, QDD) {t['batch']:6.3f}  Python loop of pinocchio.rnea {t['loop']:6.3f}  "
          f"ratio {t['loop'] / t['batch']:5.1f}")

    print("forward-dynamics derivatives of one Panda state, friction off (µs per call; ratio = scara / pinocchio, "
          "goal ≤ 0.5)")
    robot_p, model_p = panda()
    t = derivative_calls(robot_p, model_p, max(1, args.calls // 4), args.repeat, rng)
    print(f"  forward_dynamics_derivatives {t['scara']:6.3f}  ratio {t['scara'] / t['pinocchio']:5.2f}   "
          f"| return_qdd=True {t['scara return_qdd']:6.3f}  ratio {t['scara return_qdd'] / t['pinocchio']:5.2f}   "
          f"| pinocchio.computeABADerivatives {t['pinocchio']:6.3f}")

    print("UR10 batches by memory layout (µs per state; ratio = layout / C order, goal ≤ 1.2)")
    tau = robot.rnea(q, qd, qdd, friction=False)
    for name, (count, t) in layouts(robot, q, qd, tau, max(3, args.repeat // 2)).items():
        c = t["C order"]
        print(f"  {name:<29} N = {count:<7} C order {c:7.3f}  column view {t['column view']:7.3f} "
              f"ratio {t['column view'] / c:4.2f}  Fortran {t['Fortran']:7.3f} ratio {t['Fortran'] / c:4.2f}")


if __name__ == "__main__":
    main()
