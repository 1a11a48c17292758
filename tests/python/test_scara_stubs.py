"""The type stubs (_core.pyi) match the built module: mypy's stubtest where
mypy is installed, and a check of names and signatures that always runs."""

import ast
import inspect
import pathlib
import shutil
import subprocess
import sys

import pytest

import scara
import scara._core as core

STUB = pathlib.Path(scara.__file__).with_name("_core.pyi")


def stub_tree():
    return ast.parse(STUB.read_text(encoding="utf-8"))


def public(names):
    return {n for n in names if not n.startswith("_") or n in ("__version__",)}


def test_the_package_ships_stubs_and_py_typed():
    assert STUB.is_file()
    assert STUB.with_name("py.typed").is_file()


def test_the_stub_names_the_modules_objects():
    tree = stub_tree()
    in_stub = set()
    for node in tree.body:
        if isinstance(node, (ast.ClassDef, ast.FunctionDef)):
            in_stub.add(node.name)
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            in_stub.add(node.target.id)
    in_module = public(name for name in dir(core) if not inspect.ismodule(getattr(core, name)))
    assert public(in_stub) == in_module
    assert set(scara.__all__) == in_module


def test_the_stub_gives_robots_methods_their_signatures():
    robot_stub = next(n for n in stub_tree().body if isinstance(n, ast.ClassDef) and n.name == "Robot")
    stub_methods = {}
    for node in robot_stub.body:
        if isinstance(node, ast.FunctionDef):
            args = [a.arg for a in node.args.args + node.args.kwonlyargs]
            if node.args.kwarg is not None:
                args.append(node.args.kwarg.arg)
            stub_methods[node.name] = args
    runtime = public(n for n in dir(core.Robot) if not n.startswith("__"))
    assert set(stub_methods) == runtime
    for name, args in stub_methods.items():
        member = inspect.getattr_static(core.Robot, name)
        if isinstance(member, staticmethod) or not callable(getattr(core.Robot, name)):
            continue
        signature = inspect.signature(getattr(core.Robot, name))
        assert list(signature.parameters) == args, name
        for node in robot_stub.body:
            if isinstance(node, ast.FunctionDef) and node.name == name:
                given = node.args.defaults + [d for d in node.args.kw_defaults if d is not None]
                defaults = [ast.literal_eval(d) for d in given]
                runtime_defaults = [p.default for p in signature.parameters.values() if p.default is not p.empty]
                assert defaults == runtime_defaults, name


def stub_class(name):
    return next(n for n in stub_tree().body if isinstance(n, ast.ClassDef) and n.name == name)


def stub_properties(name):
    return {n.name for n in stub_class(name).body if isinstance(n, ast.FunctionDef) and any(
        isinstance(d, ast.Name) and d.id == "property" for d in n.decorator_list)}


def stub_keywords(name):
    new = next(n for n in stub_class(name).body if isinstance(n, ast.FunctionDef) and n.name == "__new__")
    return {a.arg for a in new.args.kwonlyargs}


def test_the_stub_lists_every_joint_parameter_where_the_module_has_it():
    # The module's own list of parameters, from the one table every front end reads.
    parameters = set(core.JOINT_PARAMETERS)
    assert {"viscous", "coulomb", "gear_ratio", "motor_coulomb", "qlim", "effort_limit"} <= parameters
    for view in ("Joint", "DHRow"):
        assert parameters <= stub_properties(view), view
        runtime = getattr(core, view)
        for name in parameters:
            assert isinstance(inspect.getattr_static(runtime, name), property), (view, name)
            assert getattr(runtime, name).__doc__, (view, name)
    for row in ("Revolute", "Prismatic"):
        assert parameters <= stub_keywords(row), row
    joint = scara.Robot.puma560().joints[1]
    for name in parameters:
        getattr(joint, name)


def test_every_public_object_has_a_docstring():
    for name in public(dir(core.Robot)):
        if not name.startswith("__"):
            assert getattr(core.Robot, name).__doc__, name
    assert core.Robot.__doc__ and core.__doc__


@pytest.mark.skipif(shutil.which("stubtest") is None and not __import__("importlib").util.find_spec("mypy"),
                    reason="mypy is not installed")
def test_stubtest():
    result = subprocess.run(
        [sys.executable, "-m", "mypy.stubtest", "scara._core"], capture_output=True, text=True
    )
    assert result.returncode == 0, result.stdout + result.stderr


def test_the_stub_gives_the_summary_its_attributes_and_summary_its_keywords():
    summary_stub = next(n for n in stub_tree().body if isinstance(n, ast.ClassDef) and n.name == "Summary")
    in_stub = {node.name for node in summary_stub.body if isinstance(node, ast.FunctionDef)}
    assert in_stub == public(n for n in dir(core.Summary) if not n.startswith("__"))
    trajectory = next(n for n in stub_tree().body if isinstance(n, ast.ClassDef) and n.name == "Trajectory")
    method = next(n for n in trajectory.body if isinstance(n, ast.FunctionDef) and n.name == "summary")
    keywords = [a.arg for a in method.args.kwonlyargs]
    runtime = inspect.signature(core.Trajectory.summary).parameters
    assert keywords == [name for name, p in runtime.items() if p.kind is inspect.Parameter.KEYWORD_ONLY]
