"""Builds the Python module `wmr` with CMake for pip (pyproject.toml): configures this
source tree in a temporary folder with the libraries and the module only (no apps,
tests, examples or firmware), builds the target wmr_python and puts the module, with
the default robot beside it (wmr_data/wmr.urdf), where pip installs it. The version is
CMakeLists.txt's project(VERSION)."""
import os
import re
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))


def version():
    with open(os.path.join(ROOT, "CMakeLists.txt")) as f:
        m = re.search(r"project\(wmr VERSION (\d+\.\d+\.\d+)", f.read())
    if not m:
        raise RuntimeError("CMakeLists.txt: no project(wmr VERSION x.y.z)")
    return m.group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = os.path.join(os.path.abspath(self.build_temp), "cmake")
        os.makedirs(build, exist_ok=True)
        jobs = str(max(1, min(os.cpu_count() or 1, 4)))
        subprocess.check_call(["cmake", "-S", ROOT, "-B", build, "-DCMAKE_BUILD_TYPE=Release",
                               "-DWMR_BUILD_TESTS=OFF", "-DWMR_BUILD_EXAMPLES=OFF", "-DWMR_BUILD_APPS=ON",
                               "-DWMR_BUILD_PYTHON=ON", "-DWMR_INSTALL=OFF",
                               f"-DPython_EXECUTABLE={sys.executable}"])
        subprocess.check_call(["cmake", "--build", build, "--target", "wmr_python", "-j", jobs])
        built = [f for f in os.listdir(os.path.join(build, "python")) if f.startswith("wmr.") and f.endswith(".so")]
        if len(built) != 1:
            raise RuntimeError(f"the CMake build made {built!r}, not one module")
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(os.path.join(build, "python", built[0]), target)
        data = os.path.join(os.path.dirname(target), "wmr_data")
        os.makedirs(data, exist_ok=True)
        shutil.copyfile(os.path.join(ROOT, "data", "wmr.urdf"), os.path.join(data, "wmr.urdf"))


setup(version=version(), ext_modules=[Extension("wmr", sources=[])], cmdclass={"build_ext": CMakeBuild},
      zip_safe=False)
