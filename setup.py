"""The build step of pip install . and pip wheel .: this project's CMake build makes the
compiled module (_core) and the protean program, and they go into the package beside its
Python files, with the shipped worlds (protean/share/protean/worlds, where the program
and the module look for them), so that an installed package needs no clone.
PROTEAN_CMAKE_BUILD_DIR chooses the CMake build folder (default: build/, the one
tools/setup.sh makes, when it exists, else build/pip). The version is CMakeLists.txt's
project(VERSION), the one place it is set."""

import glob
import os
import re
import shutil
import subprocess
import sys

from setuptools import Distribution, setup
from setuptools.command.build_py import build_py

ROOT = os.path.dirname(os.path.abspath(__file__))


def cmake_version():
    with open(os.path.join(ROOT, "CMakeLists.txt")) as f:
        found = re.search(r"project\(protean VERSION ([0-9.]+)", f.read())
    if not found:
        raise RuntimeError("CMakeLists.txt has no project(protean VERSION ...)")
    return found.group(1)


class BinaryDistribution(Distribution):
    """The package holds a compiled module and program: its wheel is for this platform."""

    def has_ext_modules(self):
        return True


class BuildWithCMake(build_py):
    def run(self):
        super().run()
        # The build tools/setup.sh made, when there is one (nothing is compiled twice).
        default = os.path.join(ROOT, "build") if os.path.exists(os.path.join(ROOT, "build", "CMakeCache.txt")) \
            else os.path.join(ROOT, "build", "pip")
        build_dir = os.path.abspath(os.environ.get("PROTEAN_CMAKE_BUILD_DIR", default))
        # The interpreter the module is for: a virtual environment's base interpreter (its
        # headers and ABI are the environment's).
        python = getattr(sys, "_base_executable", sys.executable)
        configure = ["cmake", "-S", ROOT, "-B", build_dir, f"-DPython3_EXECUTABLE={python}"]
        if not os.path.exists(os.path.join(build_dir, "CMakeCache.txt")):
            configure.append("-DCMAKE_BUILD_TYPE=Release")
        subprocess.check_call(configure)
        subprocess.check_call(["cmake", "--build", build_dir, "-j", str(os.cpu_count() or 2),
                               "--target", "protean_python", "protean"])
        package = os.path.join(self.build_lib, "protean")
        built = os.path.join(build_dir, "python", "protean")
        for path in glob.glob(os.path.join(built, "_core*.so")) + [os.path.join(built, "_build_info.py")]:
            shutil.copy2(path, package)
        os.makedirs(os.path.join(package, "bin"), exist_ok=True)
        shutil.copy2(os.path.join(build_dir, "bin", "protean"), os.path.join(package, "bin", "protean"))
        worlds = os.path.join(package, "share", "protean", "worlds")
        shutil.rmtree(worlds, ignore_errors=True)
        shutil.copytree(os.path.join(ROOT, "worlds"), worlds)


# The environment's own "python3" Jupyter kernel: "python" in a kernel's command means the
# interpreter that starts it (jupyter_client), so a notebook server or nbclient started
# from the environment runs its notebooks where protean is installed, not on Debian's
# /usr/share/jupyter/kernels/python3 (/usr/bin/python3, which has no protean).
KERNEL = [("share/jupyter/kernels/python3", ["tools/python/kernel/kernel.json"])]

setup(version=cmake_version(), distclass=BinaryDistribution, cmdclass={"build_py": BuildWithCMake}, data_files=KERNEL)
