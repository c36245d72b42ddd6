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


def _can_hide_folders():
    return shutil.which("unshare") and subprocess.run(["unshare", "--mount", "true"], capture_output=True).returncode == 0


def test_a_wheel_installed_elsewhere_runs_worlds_by_name_and_the_notebook_with_the_clone_hidden(tmp_path):
    # pip wheel ., then a virtual environment in another folder, and, in a mount namespace
    # where the clone is an empty folder: a run by world name, the program it installed,
    # and the tour notebook on the kernel that notebook servers started from the
    # environment use (its own interpreter). Where no namespace can be made the checks run
    # with the clone in view (the worlds must still come from the environment).
    hide = _can_hide_folders()
    # A Jupyter data folder of its own: no kernel a user installed in theirs takes part.
    env = dict(os.environ, PROTEAN_CMAKE_BUILD_DIR=BUILD, JUPYTER_DATA_DIR=str(tmp_path / "jupyter"))
    env.pop("PYTHONPATH", None)
    built = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-build-isolation", "--no-deps", "--no-index",
                            "--quiet", "-w", str(tmp_path / "wheels"), REPO], env=env, capture_output=True, text=True)
    assert built.returncode == 0, built.stdout + built.stderr
    wheels = list((tmp_path / "wheels").glob("protean-*.whl"))
    assert len(wheels) == 1 and "linux_x86_64" in wheels[0].name  # a platform wheel: it holds compiled code
    venv = tmp_path / "elsewhere" / "v"
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(venv)], check=True)
    done = subprocess.run([str(venv / "bin" / "pip"), "install", "--no-index", "--quiet", str(wheels[0])], env=env,
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr
    shutil.copy(os.path.join(REPO, "examples", "protean_tour.ipynb"), tmp_path / "elsewhere")
    script = tmp_path / "elsewhere" / "check.py"
    script.write_text(
        "import os, subprocess, sys\n"
        f"assert {not hide} or not os.listdir({REPO!r}), 'the clone is still visible'\n"
        "import protean\n"
        "run = protean.run('paper_empty', set={'mission.laps': 1, 'physics.engine': 'kinematic'})\n"
        "print('run', run.status, run.summary['laps_completed'], protean.__file__)\n"
        "shipped = os.path.join(os.path.dirname(protean.__file__), 'share', 'protean', 'worlds', 'paper_empty.yaml')\n"
        "by_path = protean.run(shipped, set={'mission.laps': 1, 'physics.engine': 'kinematic'})\n"
        "print('by path', by_path.status)\n"
        "print(subprocess.run([protean._program(), '--version'], capture_output=True, text=True, check=True).stdout)\n"
        "from jupyter_client.kernelspec import KernelSpecManager\n"
        "print('kernel', KernelSpecManager().get_kernel_spec('python3').resource_dir)\n"
        "print('notebook server', subprocess.run([sys.executable, '-m', 'notebook', '--version'],\n"
        "                                        capture_output=True, text=True).stdout.strip())\n"
        "import nbclient, nbformat\n"
        "notebook = nbformat.read('protean_tour.ipynb', as_version=4)\n"
        "nbclient.NotebookClient(notebook, timeout=120, kernel_name='python3').execute()\n"
        "errors = [o for c in notebook.cells if c.cell_type == 'code' for o in c.get('outputs', [])\n"
        "          if o.get('output_type') == 'error']\n"
        "print('notebook errors', len(errors))\n")
    checks = f"cd {tmp_path / 'elsewhere'} && {venv / 'bin' / 'python'} check.py"
    if hide:
        command = ["unshare", "--mount", "--propagation", "private", "bash", "-c",
                   f"mount -t tmpfs protean-hidden {REPO} && {checks}"]
    else:
        command = ["bash", "-c", checks]
    hidden = subprocess.run(command, env=env, capture_output=True, text=True, timeout=600)
    assert hidden.returncode == 0, hidden.stdout + hidden.stderr
    out = hidden.stdout
    assert "run completed 1 " + str(venv) in out
    assert "by path completed" in out
    assert "worlds: " + str(venv) in out  # the program found the worlds inside the environment
    assert "kernel " + str(venv / "share" / "jupyter" / "kernels" / "python3") in out  # the environment's
    assert "notebook errors 0" in out
    assert "notebook server 6." in out  # Debian's jupyter-notebook opens it: python -m notebook
