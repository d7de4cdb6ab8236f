"""Every catkin package the Python code of a package imports is declared in its package.xml.

A catkin package is one of the workspace (a directory with a package.xml) or an installed one
(``<prefix>/share/<name>/package.xml``: Debian's /usr, ROS's /opt/ros/<distro>). Code under
``test/`` may rely on ``test_depend``; everything else (src, nodes, scripts, bench) needs a run-time
declaration (``depend``, ``exec_depend``, ``run_depend`` or ``build_export_depend``). Lazy imports
inside functions count too: an undeclared optional import is how the old human_tracker -> social_sim
cycle hid.
"""
import ast
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Dict, Iterator, List, Set, Tuple

import pytest

ROOT = Path(__file__).resolve().parents[2]
PREFIXES = [Path("/usr/share")] + sorted(Path("/opt/ros").glob("*/share"))
RUNTIME_TAGS = ("depend", "exec_depend", "run_depend", "build_export_depend")
SKIP_DIRS = {"build", "devel", ".venv", "__pycache__", ".git"}


def workspace_packages(root: Path) -> Dict[str, Path]:
    """name -> directory of every package.xml directly below ``root``."""
    out = {}
    for xml in sorted(root.glob("*/package.xml")):
        out[ET.parse(xml).getroot().findtext("name").strip()] = xml.parent
    return out


def declared(package_dir: Path) -> Tuple[Set[str], Set[str]]:
    """(run-time dependencies, test-only dependencies) of a package.xml."""
    root = ET.parse(package_dir / "package.xml").getroot()
    runtime = {e.text.strip() for tag in RUNTIME_TAGS for e in root.iter(tag)}
    test = {e.text.strip() for e in root.iter("test_depend")}
    return runtime, test


def python_files(package_dir: Path) -> Iterator[Path]:
    """*.py files and extension-less Python scripts (shebang) of a package."""
    for path in sorted(package_dir.rglob("*")):
        if not path.is_file() or SKIP_DIRS & set(path.relative_to(package_dir).parts):
            continue
        if path.suffix == ".py":
            yield path
        elif not path.suffix:
            with path.open("rb") as f:
                if b"python" in f.readline():
                    yield path


def imported_modules(path: Path) -> Set[str]:
    """Top-level names of every absolute import in the file (function-level ones included)."""
    tree = ast.parse(path.read_text(encoding="utf-8"), str(path))
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names.update(a.name.split(".")[0] for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names.add(node.module.split(".")[0])
    return names


def is_catkin_package(name: str, workspace: Dict[str, Path]) -> bool:
    return name in workspace or any((p / name / "package.xml").is_file() for p in PREFIXES)


def undeclared_imports(root: Path) -> List[str]:
    """``"<package>: <file> imports <dependency> (not in package.xml[ as ...])"`` for every miss."""
    workspace = workspace_packages(root)
    problems = []
    for name, directory in workspace.items():
        runtime, test = declared(directory)
        for path in python_files(directory):
            in_test = "test" in path.relative_to(directory).parts
            allowed = runtime | test if in_test else runtime
            for module in sorted(imported_modules(path)):
                if module == name or module in allowed or not is_catkin_package(module, workspace):
                    continue
                need = "test_depend or a run-time dependency" if in_test else "a run-time dependency"
                problems.append(f"{name}: {path.relative_to(root)} imports {module} (needs {need})")
    return problems


def dependency_graph(root: Path) -> Dict[str, Set[str]]:
    """Workspace package -> the workspace packages it declares (any tag but test_depend)."""
    workspace = workspace_packages(root)
    graph = {}
    for name, directory in workspace.items():
        xml = ET.parse(directory / "package.xml").getroot()
        deps = {e.text.strip() for e in xml.iter() if e.tag.endswith("depend") and e.tag != "test_depend"}
        graph[name] = deps & set(workspace)
    return graph


def test_every_imported_catkin_package_is_declared():
    problems = undeclared_imports(ROOT)
    assert not problems, "\n".join(problems)


def test_workspace_packages_form_no_cycle():
    graph = dependency_graph(ROOT)
    done: Set[str] = set()

    def visit(name: str, path: Tuple[str, ...]) -> None:
        assert name not in path, "package cycle: " + " -> ".join(path + (name,))
        if name in done:
            return
        for dep in sorted(graph[name]):
            visit(dep, path + (name,))
        done.add(name)

    for name in sorted(graph):
        visit(name, ())


def test_tracker_and_simulator_do_not_depend_on_each_others_tools():
    graph = dependency_graph(ROOT)
    assert "social_sim" not in graph["human_tracker"] and "tracker_tools" not in graph["human_tracker"]
    assert graph["social_common"] == set()


def _fake_workspace(tmp_path: Path, xml_deps: str, code: str, where: str) -> Path:
    pkg = tmp_path / "pkg_a"
    (pkg / Path(where).parent).mkdir(parents=True)
    (pkg / "package.xml").write_text(f"<package format='2'><name>pkg_a</name>{xml_deps}</package>")
    (tmp_path / "pkg_b").mkdir()
    (tmp_path / "pkg_b" / "package.xml").write_text("<package format='2'><name>pkg_b</name></package>")
    (pkg / where).write_text(code)
    return tmp_path


@pytest.mark.parametrize("where", ["src/pkg_a/core/x.py", "scripts/tool"])
def test_checker_finds_an_undeclared_lazy_import(tmp_path, where):
    code = "#!/usr/bin/env python3\nimport numpy\n\ndef f():\n    from pkg_b.core import y\n    return y\n"
    root = _fake_workspace(tmp_path, "", code, where)
    assert undeclared_imports(root) == [f"pkg_a: pkg_a/{where} imports pkg_b (needs a run-time dependency)"]


def test_checker_accepts_declared_imports_and_test_depend_in_tests(tmp_path):
    root = _fake_workspace(tmp_path, "<test_depend>pkg_b</test_depend>", "import pkg_b\n", "test/unit/t.py")
    assert undeclared_imports(root) == []
    (root / "pkg_a" / "src").mkdir()
    (root / "pkg_a" / "src" / "m.py").write_text("import pkg_b.msg\n")
    assert len(undeclared_imports(root)) == 1           # test_depend does not cover run-time code


def test_checker_finds_a_cycle(tmp_path):
    root = _fake_workspace(tmp_path, "<depend>pkg_b</depend>", "", "src/x.py")
    (root / "pkg_b" / "package.xml").write_text(
        "<package format='2'><name>pkg_b</name><exec_depend>pkg_a</exec_depend></package>")
    assert dependency_graph(root) == {"pkg_a": {"pkg_b"}, "pkg_b": {"pkg_a"}}
