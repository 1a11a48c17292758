"""The package a user installs: one version across the wheel, the command
line and the crates, and the licences the metadata declares."""

import importlib.metadata
import os
import pathlib
import re
import subprocess

import scara

ROOT = pathlib.Path(__file__).resolve().parents[2]


def workspace_version():
    text = (ROOT / "Cargo.toml").read_text(encoding="utf-8")
    package = text[text.index("[workspace.package]"):]
    return re.search(r'^version = "([^"]+)"', package, re.M).group(1)


def test_the_wheel_the_cli_and_the_crates_have_one_version():
    version = workspace_version()
    assert scara.__version__ == version
    assert importlib.metadata.version("scara") == version
    cli = pathlib.Path(os.environ.get("SCARA_CLI", ROOT / "target" / "release" / "scara-cli"))
    out = subprocess.run([str(cli), "--version"], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == f"scara-cli {version}"


def test_the_installed_package_carries_both_licences():
    meta = importlib.metadata.metadata("scara")
    assert meta["License-Expression"] == "MIT OR Apache-2.0"
    files = {pathlib.PurePath(f).name for f in importlib.metadata.files("scara") or []}
    assert {"LICENSE-MIT", "LICENSE-APACHE"} <= files, sorted(files)
