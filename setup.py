"""Builds the optional compiled kernel ``uaplan._kernel`` (everything else is in pyproject.toml).

The kernel (``uaplan/cpp/``, one file per concept) needs only Pinocchio's headers, which the
``pin`` wheel ships, plus Eigen's (``cmeel-eigen``) and pybind11: all are build requirements.
Pinocchio's algorithms come precompiled from the wheel's ``libpinocchio_default`` (declared
``extern`` by ``PINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION``) when the wheel has it, which cuts the
build from minutes to about a minute; the files compile side by side.  Where the wheel also has
``libpinocchio_parsers``, the kernel links it for its URDF reader (``cpp/body_tree.cpp``), so
that a plain solve needs no Pinocchio Python bindings.

If the headers cannot be found or the compiler fails, uaplan installs without the kernel and
runs its Python reference kernel, unless ``UAPLAN_REQUIRE_KERNEL=1``, which makes the install
fail instead.  Either way the build writes its outcome to ``uaplan/_kernel_build.json`` beside
the package (pip hides a build's output), and ``uaplan check`` prints it.
"""

import glob
import json
import os
import sys
import time
import types
import warnings

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

DEFINES = [
    ("BOOST_MPL_CFG_NO_PREPROCESSED_HEADERS", None),
    ("BOOST_MPL_LIMIT_LIST_SIZE", "30"),
    ("BOOST_MPL_LIMIT_VECTOR_SIZE", "30"),
    ("BOOST_FUSION_INVOKE_MAX_ARITY", "12"),
]


def _pinocchio():
    """(include dirs, the folder of libpinocchio_default or None) of the pin wheel, or None."""
    for entry in sys.path:
        prefix = os.path.join(entry, "cmeel.prefix")
        include = os.path.join(prefix, "include")
        if os.path.isdir(os.path.join(include, "pinocchio")) and os.path.isdir(os.path.join(include, "eigen3")):
            try:
                import pybind11
            except ImportError:
                return None
            lib = os.path.join(prefix, "lib")
            has_lib = glob.glob(os.path.join(lib, "libpinocchio_default.so*"))
            return [include, os.path.join(include, "eigen3"), pybind11.get_include()], (lib if has_lib else None)
    return None


def _required() -> bool:
    return os.environ.get("UAPLAN_REQUIRE_KERNEL", "") not in ("", "0")


class OptionalBuildExt(build_ext):
    """Build the kernel when possible; otherwise warn (or, required, fail) and record why."""

    def run(self):
        started = time.time()
        if os.environ.get("UAPLAN_NO_KERNEL"):
            return self._record("skipped", "UAPLAN_NO_KERNEL is set", started)
        found = _pinocchio()
        if found is None:
            return self._failed("Pinocchio/Eigen headers or pybind11 not found", started)
        include, lib = found
        reader = lib is not None and bool(glob.glob(os.path.join(lib, "libpinocchio_parsers.so*")))
        for extension in self.extensions:
            extension.include_dirs.extend(include)
            if lib is not None:  # Pinocchio's algorithms from the wheel's library, not compiled again
                extension.define_macros.append(("PINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION", None))
                extension.library_dirs.append(lib)
                # found beside the installed package (site-packages/cmeel.prefix/lib), else where it was
                extension.runtime_library_dirs.extend(["$ORIGIN/../cmeel.prefix/lib", lib])
                extension.libraries.append("pinocchio_default")
                if reader:  # the URDF reader (body_tree.cpp)
                    extension.define_macros.append(("UAPLAN_WITH_URDF_READER", None))
                    extension.libraries.append("pinocchio_parsers")
        try:
            super().run()
        except Exception as e:
            return self._failed(f"{type(e).__name__}: {e}", started)
        linked = "libpinocchio_default and libpinocchio_parsers linked (the URDF reader)" if reader else \
            "libpinocchio_default linked"
        return self._record("built", linked if lib else "Pinocchio instantiated in the kernel", started)

    def build_extensions(self):
        """The kernel's files compiled side by side, one job per core (UAPLAN_BUILD_JOBS=N to
        choose): pybind11's parallel compile, bound to this compiler (its global install misses
        the compiler classes of setuptools >= 80)."""
        try:
            from pybind11.setup_helpers import ParallelCompile
        except ImportError:
            pass
        else:
            self.compiler.compile = types.MethodType(ParallelCompile("UAPLAN_BUILD_JOBS", default=0).function(),
                                                     self.compiler)
        super().build_extensions()  # a failure reaches run(), which reports it

    def _failed(self, reason: str, started: float):
        self._record("failed", reason, started)
        if _required():
            raise RuntimeError(f"uaplan: the compiled kernel could not be built ({reason}) and UAPLAN_REQUIRE_KERNEL "
                               "is set")
        warnings.warn(f"uaplan: the compiled kernel could not be built ({reason}); using the Python kernel")

    def _record(self, outcome: str, reason: str, started: float):
        """uaplan/_kernel_build.json beside the built module (in the source tree for --inplace)."""
        target = os.path.join(os.path.dirname(self.get_ext_fullpath("uaplan._kernel")), "_kernel_build.json")
        os.makedirs(os.path.dirname(target), exist_ok=True)
        record = {"outcome": outcome, "reason": reason[:2000], "seconds": round(time.time() - started, 1),
                  "date": time.strftime("%Y-%m-%d %H:%M:%S"), "compiler": os.environ.get("CXX", "c++"),
                  "python": sys.version.split()[0]}
        with open(target, "w") as f:
            json.dump(record, f, indent=1)


#: The kernel's sources, one file per concept named after its Python twin (uaplan/cpp/).
SOURCES = sorted(glob.glob(os.path.join("uaplan", "cpp", "*.cpp")))
HEADERS = sorted(glob.glob(os.path.join("uaplan", "cpp", "*.hpp")))

setup(
    ext_modules=[
        Extension(
            "uaplan._kernel",
            SOURCES,
            depends=HEADERS,
            define_macros=DEFINES,
            extra_compile_args=["-std=c++17", "-O3", "-DNDEBUG", "-fvisibility=hidden", "-g0"],
            language="c++",
        )
    ],
    cmdclass={"build_ext": OptionalBuildExt},
)
