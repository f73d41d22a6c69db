"""setup.py for the libcpg Python package (metadata lives in pyproject.toml).

It only wires what pyproject.toml cannot express: the cffi modules (the
simulator's module only if its builder is present) and a copy of the bundled
gait demonstration (../data/gait) into the built package.
"""
from __future__ import annotations

import shutil
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

HERE = Path(__file__).resolve().parent
DATA_DIR = HERE.parent / "data" / "gait"


class BuildPyWithData(build_py):
    """build_py that also copies the gait CSVs, licence and NOTICE into cpg/data."""

    def run(self) -> None:
        super().run()
        if not DATA_DIR.is_dir():
            raise RuntimeError("bundled gait data not found at %s" % DATA_DIR)
        dst = Path(self.build_lib) / "cpg" / "data"
        dst.mkdir(parents=True, exist_ok=True)
        for f in sorted(DATA_DIR.iterdir()):
            if f.is_file():
                shutil.copy2(f, dst / f.name)


cffi_modules = ["cpg_build.py:ffibuilder"]
if (HERE / "cpg_sim_build.py").is_file():
    cffi_modules.append("cpg_sim_build.py:ffibuilder")

setup(cffi_modules=cffi_modules, cmdclass={"build_py": BuildPyWithData})
