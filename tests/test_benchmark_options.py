"""Command-line options of the benchmark scripts that are refused with one line."""

import importlib.util
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _script(name: str):
    spec = importlib.util.spec_from_file_location(f"bench_{name}", ROOT / "benchmarks" / f"{name}.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_joint_benchmark_cycle_start_needs_the_cycle_only(capsys):
    """``--start cycle`` starts the joint solve from the cycle's own speed, which the corridor vehicle
    does not have: refused before any work, with one line naming the option."""
    with pytest.raises(SystemExit) as exc:
        _script("joint").main(["--start", "cycle"])
    assert exc.value.code == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "--start cycle needs --skip-corridor" in err
