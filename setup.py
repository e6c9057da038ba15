"""The build step of `pip install .` (pyproject.toml): CMake builds the compiled module `_garst`
for the Python that runs this, and setuptools puts it into the package beside python/garst/.

GARST_BUILD_DIR=DIR reuses an existing, configured CMake build of this clone instead of
build/pip (the tests do, so that installing compiles nothing); its module must be for the same
Python. docs/python.md#install.
"""
import os
import re
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))


def cmake_version():
    text = open(os.path.join(ROOT, "CMakeLists.txt"), encoding="utf-8").read()
    return re.search(r"project\(garst VERSION ([0-9.]+)", text).group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        given = os.environ.get("GARST_BUILD_DIR")
        build = os.path.abspath(given) if given else os.path.join(ROOT, "build", "pip")
        if not os.path.exists(os.path.join(build, "CMakeCache.txt")):
            if given:
                sys.exit(f"GARST_BUILD_DIR={given} is not a configured CMake build")
            subprocess.run(["cmake", "-S", ROOT, "-B", build, "-G", "Ninja",
                            "-DCMAKE_BUILD_TYPE=Release", "-DGARST_TESTS=OFF",
                            "-DGARST_BENCH=OFF", f"-DPython3_EXECUTABLE={sys.executable}"],
                           check=True)
        subprocess.run(["cmake", "--build", build, "--target", "_garst", "-j",
                        str(os.cpu_count() or 1)], check=True)
        package = os.path.join(build, "python", "garst")
        built = [f for f in os.listdir(package) if f.startswith("_garst") and f.endswith(".so")]
        if len(built) != 1:
            sys.exit(f"setup.py: expected one _garst*.so in {package}, found {built}")
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(os.path.join(package, built[0]), target)


os.makedirs(os.path.join(ROOT, "build", "setuptools"), exist_ok=True)
setup(
    version=cmake_version(),
    package_dir={"": "python"},
    packages=["garst"],
    package_data={"garst": ["__init__.pyi", "py.typed"]},
    ext_modules=[Extension("garst._garst", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    # setuptools' own build folder, apart from CMake's build/ trees.
    options={"build": {"build_base": "build/setuptools"},
             "egg_info": {"egg_base": "build/setuptools"}},
)
