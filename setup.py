"""Builds the optional compiled kernel ``uaplan._kernel`` (everything else is in pyproject.toml).

The kernel (``uaplan/cpp/``, one file per concept) needs only Pinocchio's headers, which the
``pin`` wheel ships, plus Eigen's (``cmeel-eigen``) and pybind11: all are build requirements.
If they cannot be found or the compiler fails, uaplan installs without the kernel and runs its
Python reference kernel.
"""

import glob
import os
import sys
import warnings

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

DEFINES = [
    ("BOOST_MPL_CFG_NO_PREPROCESSED_HEADERS", None),
    ("BOOST_MPL_LIMIT_LIST_SIZE", "30"),
    ("BOOST_MPL_LIMIT_VECTOR_SIZE", "30"),
    ("BOOST_FUSION_INVOKE_MAX_ARITY", "12"),
]


def _include_dirs():
    for entry in sys.path:
        prefix = os.path.join(entry, "cmeel.prefix", "include")
        if os.path.isdir(os.path.join(prefix, "pinocchio")) and os.path.isdir(os.path.join(prefix, "eigen3")):
            try:
                import pybind11
            except ImportError:
                return None
            return [prefix, os.path.join(prefix, "eigen3"), pybind11.get_include()]
    return None


class OptionalBuildExt(build_ext):
    """Build the kernel when possible; otherwise warn and install the pure-Python package."""

    def run(self):
        if os.environ.get("UAPLAN_NO_KERNEL"):
            return
        include = _include_dirs()
        if include is None:
            warnings.warn("uaplan: Pinocchio/Eigen headers or pybind11 not found; building without the compiled kernel")
            return
        for extension in self.extensions:
            extension.include_dirs.extend(include)
        try:
            super().run()
        except Exception as e:  # a failed build must not fail the install
            warnings.warn(f"uaplan: the compiled kernel could not be built ({e}); using the Python kernel")

    def build_extension(self, ext):
        try:
            super().build_extension(ext)
        except Exception as e:
            warnings.warn(f"uaplan: the compiled kernel could not be built ({e}); using the Python kernel")


#: The kernel's sources, one file per concept named after its Python twin (uaplan/cpp/).
SOURCES = sorted(glob.glob(os.path.join("uaplan", "cpp", "*.cpp")))
HEADERS = sorted(glob.glob(os.path.join("uaplan", "cpp", "*.hpp")))

try:  # compile the files side by side (one job per core; UAPLAN_BUILD_JOBS=N to choose)
    from pybind11.setup_helpers import ParallelCompile

    ParallelCompile("UAPLAN_BUILD_JOBS", default=0).install()
except ImportError:  # without pybind11 there is no kernel to build
    pass

setup(
    ext_modules=[
        Extension(
            "uaplan._kernel",
            SOURCES,
            depends=HEADERS,
            define_macros=DEFINES,
            extra_compile_args=["-std=c++17", "-O3", "-DNDEBUG", "-fvisibility=hidden"],
            language="c++",
        )
    ],
    cmdclass={"build_ext": OptionalBuildExt},
)
