"""Where the protean program is: inside the installed package (pip install ., a wheel), in
the build tree beside build/python (PYTHONPATH=build/python), or in the prefix of a
cmake --install (P/bin beside P/lib/python3/dist-packages)."""

import os

_HERE = os.path.dirname(os.path.abspath(__file__))


def program():
    """The path of the protean executable; FileNotFoundError saying how to get one."""
    for path in (os.path.join(_HERE, "bin", "protean"),
                 os.path.join(os.path.dirname(os.path.dirname(_HERE)), "bin", "protean"),
                 os.path.join(_HERE, "..", "..", "..", "..", "bin", "protean")):
        if os.access(path, os.X_OK):
            return path
    raise FileNotFoundError(
        "the protean program is not beside this package (" + _HERE + "): build it "
        "(cmake --build build --target protean) or install the package with pip install .")
