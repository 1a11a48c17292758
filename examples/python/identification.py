"""Identification end to end: excite, record, identify, validate.

A known robot (the Puma 560) stands in for the real one. An exciting motion
is planned, the "recording" is the true robot's torques along it with
measurement noise, and the base parameters are fitted from the sampled
positions and torques alone, starting from a wrong guess of the masses. A
second, different recording then checks the fit: the identified model
predicts its torques to within the noise. The steps are explained in
docs/identification.md.

    pip install scara
    python examples/python/identification.py                      # 10 s, 5 harmonics, 2 ms samples
    python examples/python/identification.py --output identified.toml
"""

import argparse

import numpy as np

import scara

# The torque sensors' noise, a standard deviation: 1 % of each joint's range,
# and never below a sensor's resolution (the Puma's wrist needs mN·m).
NOISE, RESOLUTION = 0.01, 0.005  # -, N·m


def record(robot, motion, duration, dt, rng):
    """The robot's prescribed run along motion: its times, positions and
    torques with the sensors' noise added, and the noise's σ per joint."""
    run = robot.prescribed(motion, duration, dt)
    sigma = np.maximum(NOISE * np.ptp(run.tau, axis=0), RESOLUTION)
    return run, run.tau + rng.normal(0.0, sigma, run.tau.shape), sigma


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--period", type=float, default=10.0, help="s, the exciting motion's period (10)")
    parser.add_argument("--harmonics", type=int, default=5, help="of the Fourier series per joint (5)")
    parser.add_argument("--dt", type=float, default=2e-3, help="s between samples (0.002)")
    parser.add_argument("--evaluations", type=int, default=400, help="of the motion's optimisation (400)")
    parser.add_argument("--output", help="write the identified robot to this TOML file")
    args = parser.parse_args()
    if args.harmonics < 1 or args.evaluations < 0:
        parser.error("--harmonics must be at least 1 and --evaluations at least 0")

    truth = scara.Robot.puma560()
    prior = truth.replace_link(1, mass=30.0)  # a wrong guess: only the kinematics must be right
    rng = np.random.default_rng(0)
    try:
        # 1. Excite: a motion whose base regressor is well conditioned.
        excite = scara.excitation(truth, args.period, args.harmonics, seed=0, evaluations=args.evaluations)
        # 2. Record, and 3. identify from positions and torques, as a controller logs them.
        run, tau, sigma = record(truth, excite.motion, args.period, args.dt, rng)
        fit = scara.identify_from_samples(prior, run.t, run.q, tau, cutoff_hz=10.0)
        # 4. Validate on another motion the fit has not seen.
        check = scara.excitation(truth, args.period, args.harmonics, seed=1, evaluations=args.evaluations)
        run2, tau2, sigma2 = record(truth, check.motion, args.period, args.dt, rng)
    except (scara.ScaraError, ValueError) as err:
        parser.error(str(err))  # exit code 2, as for any bad argument

    print(f"{truth.name}: {len(fit.names)} base parameters from {fit.samples} samples")
    print(f"excitation's condition number {excite.condition_number:.1f}, the fit's {fit.condition_number:.1f}")
    for name, value, std in list(zip(fit.names, fit.estimates, fit.std_devs))[:5]:
        print(f"  {name:>40} = {value:10.4f} ± {std:.4f}")
    print(f"  ... ({len(fit.names) - 5} more)")
    for warning in fit.warnings:
        print(f"warning: {warning}")

    rms = fit.validate(run2.q, run2.qd, run2.qdd, tau2)
    model_error = np.sqrt(np.mean((fit.predict(run2.q, run2.qd, run2.qdd) - run2.tau) ** 2, axis=0))
    print("joint   noise σ   RMS error vs recording   vs true torques")
    for j, name in enumerate(truth.joint_names):
        print(f"{name:>5} {sigma2[j]:9.4f} {rms[j]:16.4f} {model_error[j]:20.4f}")
    # What must hold: the identified model predicts the second recording to
    # within its noise, and the true torques better than the sensors do.
    assert np.all(rms < 1.2 * sigma2), f"validation RMS {rms} exceeds the noise {sigma2}"
    assert np.all(model_error < sigma2), f"prediction error {model_error} is not below the noise {sigma2}"
    print("the identified model predicts the validation recording to within the noise")

    if args.output:
        text = fit.robot.to_toml()
        try:
            with open(args.output, "w", encoding="utf-8") as out:
                out.write(text)
        except OSError as err:
            parser.error(f"cannot write the identified robot: {err}")
        # The robot file holds the physically consistent robot nearest the
        # prior that reproduces the base parameters (within their standard
        # deviations): as a model it predicts the validation recording too.
        identified = scara.Robot.from_toml(args.output)
        error = np.sqrt(np.mean((identified.rnea(run2.q, run2.qd, run2.qdd) - tau2) ** 2, axis=0))
        print(f"identified robot written to {args.output}; its RMS error on the validation recording:")
        print("  " + np.array2string(error, precision=4))
        assert np.all(error < 1.2 * sigma2), f"the identified robot's RMS {error} exceeds the noise {sigma2}"


if __name__ == "__main__":
    main()
