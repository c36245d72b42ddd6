"""The Python examples in README.md and docs/python.md run as written."""
import os
import re
import subprocess
import sys

import pytest

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def python_blocks(markdown):
    with open(os.path.join(REPO, markdown)) as f:
        return re.findall(r"```python\n(.*?)```", f.read(), re.S)


def run_example(code, cwd):
    # The examples name files relative to the repository; they run in a scratch folder.
    code = code.replace('"worlds/', f'"{REPO}/worlds/').replace('"tests/', f'"{REPO}/tests/')
    import protean  # the module under test, wherever it was found
    env = dict(os.environ, MPLBACKEND="Agg", PYTHONPATH=os.path.dirname(os.path.dirname(os.path.abspath(protean.__file__))))
    return subprocess.run([sys.executable, "-c", code], cwd=cwd, env=env, capture_output=True, text=True, timeout=300)


def test_the_readme_example_runs_case_1_and_plots_the_crossings(tmp_path):
    (code,) = python_blocks("README.md")
    assert len(code.strip().splitlines()) <= 10
    done = run_example(code, tmp_path)
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith("completed RMSD at P:")
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        assert "no matplotlib" in done.stdout
    else:
        assert (tmp_path / "crossings.png").exists()


@pytest.mark.parametrize("index", range(len(python_blocks("docs/python.md"))))
def test_the_examples_in_docs_python_md_run(tmp_path, index):
    blocks = python_blocks("docs/python.md")
    # Each block builds on the module import of the first.
    code = ("import protean\n" if index > 0 else "") + blocks[index]
    done = run_example(code, tmp_path)
    assert done.returncode == 0, done.stderr
