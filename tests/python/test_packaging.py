# The package the way its users get it: pip install . into a virtual environment (offline,
# reusing this build so nothing is compiled twice), the protean command it installs, and
# the errors of an interpreter the module does not fit.
import ast
import os
import shutil
import subprocess
import sys

import pytest

import protean
from protean import _core

from conftest import REPO, WORLDS

BUILD = os.environ.get("PROTEAN_BUILD_DIR", os.path.join(REPO, "build"))
PACKAGE = os.path.dirname(protean.__file__)


def test_pip_install_into_a_venv_gives_the_module_and_the_command(tmp_path):
    venv = tmp_path / "v"
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(venv)], check=True)
    env = dict(os.environ, PROTEAN_CMAKE_BUILD_DIR=BUILD)
    env.pop("PYTHONPATH", None)  # the installed package, not the build tree's
    done = subprocess.run([str(venv / "bin" / "pip"), "install", "--no-build-isolation", "--no-index", "--quiet", REPO],
                          env=env, capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr
    lap = ("import protean; r = protean.run(%r, set={'mission.laps': 1, 'physics.engine': 'kinematic'}); "
           "print(protean.__file__); print(r.status, r.summary['laps_completed'])" % os.path.join(WORLDS, "paper_empty.yaml"))
    ran = subprocess.run([str(venv / "bin" / "python"), "-c", lap], env=env, cwd=tmp_path, capture_output=True, text=True)
    assert ran.returncode == 0, ran.stderr
    assert str(venv) in ran.stdout  # imported from the environment
    assert "completed 1" in ran.stdout
    command = subprocess.run([str(venv / "bin" / "protean"), "run", os.path.join(WORLDS, "paper_empty.yaml"), "--set",
                              "physics.engine=kinematic", "--quiet", "--no-render", "--out", str(tmp_path / "run")],
                             env=env, capture_output=True, text=True)
    assert command.returncode == 0, command.stderr
    assert (tmp_path / "run" / "summary.json").exists()
    module = subprocess.run([str(venv / "bin" / "python"), "-m", "protean", "--help"], env=env, capture_output=True, text=True)
    assert module.returncode == 0 and "sweep" in module.stdout
    # The stubs and the marker travel with the package.
    installed = ran.stdout.splitlines()[0]
    assert os.path.exists(os.path.join(os.path.dirname(installed), "_core.pyi"))
    assert os.path.exists(os.path.join(os.path.dirname(installed), "py.typed"))


def _import_in(package_parent, *python_flags):
    code = "import sys; sys.path.insert(0, %r); import protean" % str(package_parent)
    return subprocess.run([sys.executable, *python_flags, "-c", code], capture_output=True, text=True,
                          env={k: v for k, v in os.environ.items() if k != "PYTHONPATH"})


def test_a_module_built_for_another_python_says_which_and_what_to_do(tmp_path):
    copy = tmp_path / "protean"
    shutil.copytree(PACKAGE, copy, ignore=shutil.ignore_patterns("__pycache__"))
    for name in os.listdir(copy):
        if name.startswith("_core.") and name.endswith(".so"):
            os.rename(copy / name, copy / "_core.cpython-399-x86_64-linux-gnu.so")  # as if built for 3.99
    done = _import_in(tmp_path)
    assert done.returncode != 0
    message = done.stderr.strip().splitlines()[-1]
    assert "built for " + protean._build_info.PYTHON_EXECUTABLE in message
    assert "this is " + sys.executable in message
    assert "-DPython3_EXECUTABLE=" in message and "pip install ." in message


def test_missing_numpy_is_named_with_the_fix(tmp_path):
    # -S: no site-packages, so no numpy (Debian's is in dist-packages).
    done = _import_in(os.path.dirname(PACKAGE), "-S")
    assert done.returncode != 0
    message = done.stderr.strip().splitlines()[-1]
    assert "numpy is missing" in message and "python3-numpy" in message and "built for" in message


def _stub_names(tree):
    names = {}
    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            names[node.name] = {n.name for n in node.body if isinstance(n, ast.FunctionDef) and not n.name.startswith("_")}
        elif isinstance(node, ast.FunctionDef):
            names[node.name] = None
    return names


def test_the_stubs_name_what_the_compiled_module_has():
    with open(os.path.join(PACKAGE, "_core.pyi")) as f:
        stubs = _stub_names(ast.parse(f.read()))
    public = {name for name in dir(_core) if not name.startswith("_")}
    assert set(stubs) == public
    for name, members in stubs.items():
        if members is None:
            assert callable(getattr(_core, name))
            continue
        actual = {m for m in dir(getattr(_core, name)) if not m.startswith("_")}
        assert members == actual, name


def test_every_public_function_and_class_has_a_docstring():
    for name in protean.__all__:
        item = getattr(protean, name)
        assert (item.__doc__ or "").strip(), name
    for cls in (protean.Run, protean.Team, protean.Simulation, protean.Sweep):
        for member, value in vars(cls).items():
            if member.startswith("_"):
                continue
            assert (getattr(value, "__doc__", None) or "").strip(), f"{cls.__name__}.{member}"


def test_mypy_stubtest_finds_the_stubs_consistent_with_the_module():
    pytest.importorskip("mypy")
    allowlist = os.path.join(REPO, "tools", "python", "stubtest_allowlist.txt")
    env = dict(os.environ, PYTHONPATH=os.path.dirname(PACKAGE))
    done = subprocess.run([sys.executable, "-m", "mypy.stubtest", "protean._core", "--allowlist", allowlist],
                          env=env, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stdout + done.stderr
