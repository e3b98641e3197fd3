"""Packaging: the setuptools configuration declares every package it installs (no build warnings)."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CONFIG = tomllib.loads((ROOT / "pyproject.toml").read_text())


def test_license_is_an_spdx_string():
    assert isinstance(CONFIG["project"]["license"], str)  # a table is deprecated by setuptools


def test_every_data_folder_is_a_declared_package():
    tool = CONFIG["tool"]["setuptools"]
    declared = set(tool["packages"])
    dirs = tool["package-dir"]
    assert all(dirs.get(p) for p in declared)
    for top in ("formulations", "solvers", "control", "sim", "studies", "data"):
        for d in [ROOT / top, *(p for p in (ROOT / top).rglob("*") if p.is_dir())]:
            if d.name == "__pycache__" or not any(f.is_file() for f in d.iterdir()):
                continue
            pkg = "hevptm." + ".".join(d.relative_to(ROOT).parts)
            assert pkg in declared, f"{d.relative_to(ROOT)} would be importable as {pkg} but is not in packages"
            assert dirs[pkg] == d.relative_to(ROOT).as_posix()


def test_package_data_covers_the_data_files():
    data = CONFIG["tool"]["setuptools"]["package-data"]
    for f in (ROOT / "data").rglob("*"):
        if not f.is_file() or f.suffix in (".py", ".pyc") or "__pycache__" in f.parts:
            continue
        pkg = "hevptm." + ".".join(f.parent.relative_to(ROOT).parts)
        assert any(f.match(pattern) for pattern in data.get(pkg, [])), f"{f.relative_to(ROOT)} is not installed"


# ---------------------------------------------------------------------------------------------
# the build itself: setuptools says nothing about the project's configuration

#: What setuptools prints about a project's configuration (deprecations, undeclared packages).
CONFIG_WARNING = re.compile(r"\b\w*(BuildBackend|Setuptools|Deprecation)\w*Warning\b|absent from the `packages`")
COPIED = ("pyproject.toml", "README.md", "formulations", "solvers", "control", "sim", "studies", "data")


def _build_wheel(src: Path, out: Path) -> str:
    """``pip wheel`` of the project at ``src`` (isolated build, as ``pip install -e .`` does); its output."""
    r = subprocess.run([sys.executable, "-m", "pip", "wheel", str(src), "--no-deps", "-v", "-w", str(out)],
                       capture_output=True, text=True, timeout=600, env=dict(os.environ, PIP_NO_INPUT="1"))
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    return r.stdout + r.stderr


def _copy_project(dst: Path) -> Path:
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc", "*.egg-info", "build")
    dst.mkdir(parents=True)
    for name in COPIED:
        src = ROOT / name
        (shutil.copytree(src, dst / name, ignore=ignore) if src.is_dir() else shutil.copy2(src, dst / name))
    return dst


def test_build_prints_no_warning_about_the_configuration(tmp_path):
    src = _copy_project(tmp_path / "src")
    log = _build_wheel(src, tmp_path / "wheel")
    assert [line for line in log.splitlines() if CONFIG_WARNING.search(line)] == []
    assert len(list((tmp_path / "wheel").glob("hevptm-*.whl"))) == 1
    # the check sees a warning when there is one: the license as a table is deprecated
    toml = src / "pyproject.toml"
    toml.write_text(re.sub(r'^license = ".*"$', 'license = {text = "BSD-3-Clause"}', toml.read_text(), flags=re.M))
    log = _build_wheel(src, tmp_path / "wheel2")
    assert any(CONFIG_WARNING.search(line) for line in log.splitlines())
