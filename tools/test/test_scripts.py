"""Every executable Python file of the workspace starts with a shebang, and every script answers --help.

An executable Python file without ``#!`` is run by the shell (``./train_leg_classifier`` printed
"import: command not found" until session 15), and test_package_manifests.py, which finds
extension-less scripts by their shebang, silently skipped it. Scripts are the files under a package's
``scripts/`` and ``bench/``; ROS nodes (``nodes/``) take ROS arguments and are started by roslaunch.
"""
import os
import subprocess
import sys
from pathlib import Path
from typing import List

import pytest

ROOT = Path(__file__).resolve().parents[2]


def tracked_files() -> List[Path]:
    """The workspace's git-tracked files; empty outside a git checkout (the tests then skip)."""
    try:
        out = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True)
    except OSError:
        return []
    return [ROOT / line for line in out.stdout.splitlines() if line] if out.returncode == 0 else []


def is_python(path: Path) -> bool:
    if path.suffix == ".py":
        return True
    if path.suffix or not path.is_file():
        return False
    head = path.read_bytes()[:4096]
    return b"import " in head or b'"""' in head[:8]


def executable_python_files() -> List[Path]:
    return [p for p in tracked_files() if p.is_file() and os.access(p, os.X_OK) and is_python(p)]


def scripts() -> List[Path]:
    return sorted(p for p in executable_python_files()
                  if p.parent.name in ("scripts", "bench") and p.parent.parent.parent == ROOT)


def test_every_executable_python_file_has_a_python_shebang():
    files = executable_python_files()
    if not files:
        pytest.skip("not a git checkout: the tracked files are not known")
    assert len(files) > 20, "the workspace's executable Python files were not found"
    missing = [str(p.relative_to(ROOT)) for p in files
               if not p.read_text(errors="replace").startswith("#!/usr/bin/env python3")]
    assert not missing, f"executable Python files without '#!/usr/bin/env python3': {missing}"


def test_is_python_recognises_a_script_without_shebang(tmp_path):
    # The failure this file exists for: a docstring first, no shebang.
    f = tmp_path / "tool"
    f.write_text('"""A tool."""\nimport sys\n')
    assert is_python(f)
    g = tmp_path / "run"
    g.write_text("#!/usr/bin/env bash\necho hi\n")
    assert not is_python(g)


@pytest.mark.parametrize("script", scripts(), ids=lambda p: str(p.relative_to(ROOT)))
def test_script_answers_help(script):
    env = dict(os.environ, MPLBACKEND="Agg")
    out = subprocess.run([sys.executable, str(script), "--help"], cwd=ROOT, env=env,
                         capture_output=True, text=True, timeout=120)
    if out.returncode != 0 and "ModuleNotFoundError" in out.stderr and "ROS_PACKAGE_PATH" not in os.environ:
        pytest.skip(f"{script.name} needs the catkin devel space (source devel/setup.bash): "
                    f"{out.stderr.strip().splitlines()[-1]}")
    assert out.returncode == 0, f"{script.name} --help exited {out.returncode}:\n{out.stderr[-2000:]}"
    assert "usage:" in out.stdout.lower(), f"{script.name} --help printed no usage line:\n{out.stdout[:500]}"
