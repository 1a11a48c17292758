"""`robot.codegen`: the generated C, compiled by the system's `cc` into a
shared library and called through ctypes, equals the generic algorithms
(`robot.rnea`, `mass_matrix`, …) to 1e-12 relative at random states of the
seed SCARA, the Puma 560 and example-robot-data's UR5; its files are the bytes
`scara-cli codegen` writes ($SCARA_CLI, as in test_cli_states.py); bad
arguments raise a ValueError naming the argument."""

import ctypes
import doctest
import os
import pathlib
import shutil
import subprocess
import warnings

import numpy as np
import pytest

import scara
from conftest import UR5_URDF, example_robot_data_urdf, random_states

ROOT = pathlib.Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"
STATES = 25


def cli_path():
    path = pathlib.Path(os.environ.get("SCARA_CLI", ROOT / "target" / "release" / "scara-cli"))
    assert path.is_file(), f"scara-cli not found at {path}: build it with `cargo build --release -p scara-cli`"
    return path


def compiled(tmp_path, files, name):
    """The generated C of `files`, built into a shared library and loaded."""
    cc = shutil.which("cc")
    if cc is None:
        pytest.skip("no C compiler (cc) on PATH")
    for file_name, text in files.items():
        (tmp_path / file_name).write_text(text, encoding="utf-8")
    library = tmp_path / f"lib{name}.so"
    flags = ["-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-O1", "-fPIC", "-shared"]
    subprocess.run([cc, *flags, "-o", str(library), str(tmp_path / f"{name}.c"), "-lm"], check=True)
    return ctypes.CDLL(str(library))


def call(library, function, *arrays):
    """Calls `function` of the library on float64 arrays (C order, written in place)."""
    pointers = [a.ctypes.data_as(ctypes.POINTER(ctypes.c_double)) for a in arrays]
    f = getattr(library, function)
    f.restype = ctypes.c_int if function.endswith("forward_dynamics") else None
    return f(*pointers)


def assert_relative(actual, expected, rtol=1e-12):
    """Each entry to rtol of the largest entry's size (a zero of the generic
    code is a rounding of the generated code's, and the other way round)."""
    scale = max(1.0, float(np.max(np.abs(expected))))
    np.testing.assert_allclose(actual, expected, rtol=0, atol=rtol * scale)


def robots():
    yield "seed", scara.Robot.seed_scara
    yield "puma", scara.Robot.puma560
    yield "ur5", lambda: scara.Robot.from_urdf(example_robot_data_urdf(UR5_URDF))


@pytest.mark.parametrize("friction", [True, False])
@pytest.mark.parametrize("label, make", list(robots()), ids=[label for label, _ in robots()])
@pytest.mark.filterwarnings("ignore:the origins of joints .* within")
def test_generated_c_equals_the_generic_algorithms(tmp_path, rng, label, make, friction):
    robot = make()
    lib = compiled(tmp_path, robot.codegen("c", name="gen", friction=friction), "gen")
    n = robot.dof
    q, qd, qdd = random_states(rng, robot, STATES)
    for k in range(STATES):
        qk, qdk, qddk = (np.ascontiguousarray(a[k]) for a in (q, qd, qdd))
        tau = np.zeros(n)
        call(lib, "gen_rnea", qk, qdk, qddk, tau)
        assert_relative(tau, robot.rnea(qk, qdk, qddk, friction=friction))
        g = np.zeros(n)
        call(lib, "gen_gravity", qk, g)
        assert_relative(g, robot.gravity_torques(qk))
        m = np.zeros((n, n))
        call(lib, "gen_mass_matrix", qk, m)
        assert_relative(m, robot.mass_matrix(qk))
        accel = np.zeros(n)
        assert call(lib, "gen_forward_dynamics", qk, qdk, tau, accel) == 0
        assert_relative(accel, robot.forward_dynamics(qk, qdk, tau, friction=friction))
        dq, dqd = np.zeros((n, n)), np.zeros((n, n))
        call(lib, "gen_rnea_derivatives", qk, qdk, qddk, dq, dqd)
        ref_dq, ref_dqd, _ = robot.rnea_derivatives(qk, qdk, qddk, friction=friction)
        assert_relative(dq, ref_dq)
        assert_relative(dqd, ref_dqd)
        pose, jac = np.zeros((4, 4)), np.zeros((6, n))
        call(lib, "gen_fk", qk, pose)
        assert_relative(pose, robot.tool_pose(qk))
        call(lib, "gen_jacobian", qk, jac)
        assert_relative(jac, robot.jacobian(qk))


def test_a_function_asked_for_is_the_only_one_written(tmp_path):
    files = scara.Robot.seed_scara().codegen("c", name="arm", functions=["mass_matrix"])
    assert sorted(files) == ["arm.c", "arm.h"]
    assert "arm_mass_matrix" in files["arm.h"] and "arm_rnea" not in files["arm.h"]
    assert files == scara.Robot.seed_scara().codegen("c", name="arm", functions="mass_matrix")
    assert files == scara.Robot.seed_scara().codegen("c", name="arm", functions=("mass_matrix", "mass_matrix"))
    rust = scara.Robot.seed_scara().codegen("rust", scalar="f32", functions="rnea, fk")
    (name,) = rust
    assert name.endswith(".rs") and "pub const DOF: usize = 3;" in rust[name] and "f32" in rust[name]


@pytest.mark.parametrize(
    "path, options, keywords",
    [
        (EXAMPLES / "scara.toml", ["--lang", "c"], {"lang": "c"}),
        (
            EXAMPLES / "puma560.toml",
            ["--lang", "rust", "--name", "puma", "--scalar", "f32", "--functions", "rnea,jacobian", "--no-friction"],
            {"lang": "rust", "name": "puma", "scalar": "f32", "functions": ["rnea", "jacobian"], "friction": False},
        ),
        (EXAMPLES / "gripper.urdf", ["--lang", "c", "--name", "grip"], {"lang": "c", "name": "grip"}),
    ],
)
def test_the_files_are_the_bytes_the_cli_writes(tmp_path, path, options, keywords):
    loaded = scara.Robot.from_urdf(path) if path.suffix == ".urdf" else scara.Robot.from_toml(path)
    files = loaded.codegen(**keywords)
    out = tmp_path / "out"
    done = subprocess.run([str(cli_path()), "codegen", str(path), *options, "-o", str(out)], capture_output=True)
    assert done.returncode == 0, done.stderr
    assert sorted(p.name for p in out.iterdir()) == sorted(files)
    for name, text in files.items():
        assert (out / name).read_bytes() == text.encode("utf-8")


def test_generating_twice_gives_the_same_texts():
    robot = scara.Robot.puma560()
    assert robot.codegen("c") == robot.codegen("c")


@pytest.mark.parametrize(
    "keywords, argument, words",
    [
        ({"lang": "fortran"}, "lang", '"c" or "rust"'),
        ({"lang": "C"}, "lang", '"c" or "rust"'),
        ({"lang": "c", "scalar": "f16"}, "scalar", '"f64" or "f32"'),
        ({"lang": "c", "functions": ["rnea", "inverse_kinematics"]}, "functions", "unknown function"),
        ({"lang": "c", "functions": "rnea,,fk"}, "functions", "empty entry"),
        ({"lang": "c", "functions": ["rnea", " "]}, "functions", "empty entry"),
        ({"lang": "c", "functions": []}, "functions", "no function"),
        ({"lang": "c", "functions": ""}, "functions", "no function"),
        ({"lang": "c", "functions": [1, 2]}, "functions", "list of function names"),
        ({"lang": "c", "functions": 3}, "functions", "list of function names"),
        ({"lang": "c", "name": "1arm"}, "name", "starts with a letter"),
        ({"lang": "c", "name": "my arm"}, "name", "C identifier"),
        ({"lang": "c", "name": ""}, "name", "empty"),
        ({"lang": "rust", "name": "type"}, "name", "Rust keyword"),
        ({"lang": "c", "name": "a" * 41}, "name", "at most 40"),
    ],
)
def test_bad_arguments_raise_a_value_error_naming_them(seed, keywords, argument, words):
    with pytest.raises(ValueError, match=f"^{argument}: ") as raised:
        seed.codegen(**keywords)
    assert words in str(raised.value)


def test_a_list_of_functions_reads_as_the_same_names_in_a_string(seed):
    assert seed.codegen("c", functions=[" fk", "rnea ", "fk"]) == seed.codegen("c", functions="rnea, fk")


def test_arguments_after_lang_are_keywords(seed):
    with pytest.raises(TypeError):
        seed.codegen("c", "arm")


def test_a_robot_beyond_f32_is_refused_for_f32_code(seed):
    seed.gravity = [0.0, 0.0, -1e39]
    with pytest.raises(ValueError, match="exceed f32"):
        seed.codegen("c", scalar="f32")
    assert "double" in seed.codegen("c", name="arm", functions="rnea")["arm.c"]


def test_a_robot_past_the_generators_joints_is_refused():
    robot = scara.Robot.dh([scara.Revolute(a=0.1, mass=1.0) for _ in range(65)])
    with pytest.raises(ValueError, match="65 joints: code is generated for robots of at most 64"):
        robot.codegen("rust")


def test_rounded_quarter_turns_warn_as_the_cli_does(tmp_path):
    """The UR5's URDF turns two joints' frames by 1.57079632679 rad, 4.9e-12
    from π/2: the code computes with it as given, and says what exact turns
    would save, in the words `scara-cli codegen` prints."""
    path = example_robot_data_urdf(UR5_URDF)
    ur5 = scara.Robot.from_urdf(path)
    with pytest.warns(UserWarning, match=r"joints \"shoulder_lift_joint\", \"wrist_1_joint\" turn within 4\.9e-12 rad"):
        files = ur5.codegen("c", name="ur5", functions=["mass_matrix"])
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        ur5.codegen("c", name="ur5", functions=["mass_matrix"])
    (message,) = [str(w.message) for w in caught]
    assert "mass_matrix " in message and " instead of " in message
    out = tmp_path / "out"
    options = ["--lang", "c", "--name", "ur5", "--functions", "mass_matrix", "-o", str(out)]
    done = subprocess.run([str(cli_path()), "codegen", str(path), *options], capture_output=True)
    assert done.returncode == 0, done.stderr
    assert f"warning: {message}\n" in done.stderr.decode("utf-8")
    assert (out / "ur5.c").read_text(encoding="utf-8") == files["ur5.c"]
    exact = [scara.Robot.seed_scara(), scara.Robot.puma560()]
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for robot in exact:
            robot.codegen("rust")


def test_the_docstring_example_runs():
    finder = doctest.DocTestFinder()
    (test,) = finder.find(scara.Robot.codegen, "codegen", globs={"scara": scara})
    assert test.examples
    result = doctest.DocTestRunner().run(test)
    assert result.failed == 0 and result.attempted == len(test.examples)
