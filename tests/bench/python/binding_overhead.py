#!/usr/bin/env python3
"""Per-call overhead of nanobind vs pybind11, the figure rlbridge._native's choice rests on.

    build/venv/bin/python tests/bench/python/binding_overhead.py

Builds two tiny extensions with the same three functions (no-op, add two ints, read a float64
NumPy array of 4 elements as an env step would) in a temporary folder: nanobind from this venv
(python/requirements.txt) and pybind11 (PYBIND11_VERSION) installed into a temporary venv by this
script. Prints ns per call side by side (best of 5 timeit repeats). Needs cmake, ninja, a compiler."""

import os
import subprocess
import sys
import sysconfig
import tempfile
import textwrap
import timeit
from pathlib import Path

PYBIND11_VERSION = "3.1.0"
CALLS = 200_000

SOURCE = """
#include <cstdint>
#if BINDING_NANOBIND
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
namespace py = nanobind;
using Array = nanobind::ndarray<const double, nanobind::c_contig, nanobind::device::cpu>;
#define MODULE(name, m) NB_MODULE(name, m)
static double first(Array a) { return a.size() ? a.data()[0] : 0.0; }
#else
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
namespace py = pybind11;
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
#define MODULE(name, m) PYBIND11_MODULE(name, m)
static double first(Array a) { return a.size() ? a.data()[0] : 0.0; }
#endif
MODULE(NAME, m) {
  m.def("noop", []() {});
  m.def("add", [](std::int64_t a, std::int64_t b) { return a + b; });
  m.def("first", &first);
}
"""

CMAKE = """
cmake_minimum_required(VERSION 3.18)
project(binding_overhead LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(nanobind CONFIG REQUIRED)
find_package(pybind11 CONFIG REQUIRED)
nanobind_add_module(nb_bench NB_STATIC bench.cc)
target_compile_definitions(nb_bench PRIVATE BINDING_NANOBIND=1 NAME=nb_bench)
pybind11_add_module(pb_bench bench.cc)
target_compile_definitions(pb_bench PRIVATE BINDING_NANOBIND=0 NAME=pb_bench)
"""

MEASURE = """
import sys, timeit, numpy as np
sys.path.insert(0, sys.argv[1])
import nb_bench, pb_bench
array = np.zeros(4)
calls = int(sys.argv[2])
print(f"{'call':<28}{'nanobind ns':>14}{'pybind11 ns':>14}")
for label, stmt in (("noop()", "m.noop()"), ("add(1, 2)", "m.add(1, 2)"), ("first(float64[4])", "m.first(array)")):
    row = []
    for m in (nb_bench, pb_bench):
        best = min(timeit.repeat(stmt, globals={"m": m, "array": array}, number=calls, repeat=5))
        row.append(best / calls * 1e9)
    print(f"{label:<28}{row[0]:>14.1f}{row[1]:>14.1f}")
"""


def run(argv, **kwargs):
    subprocess.run(argv, check=True, **kwargs)


def main() -> None:
    with tempfile.TemporaryDirectory(prefix="binding-overhead-") as tmp:
        tmp = Path(tmp)
        venv = tmp / "venv"
        run([sys.executable, "-m", "venv", str(venv)])
        python = str(venv / "bin" / "python")
        site = subprocess.run([python, "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                              check=True, capture_output=True, text=True).stdout.strip()
        Path(site, "project-venv.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")  # nanobind, numpy
        run([python, "-m", "pip", "install", "--quiet", "--disable-pip-version-check", f"pybind11=={PYBIND11_VERSION}"])
        (tmp / "bench.cc").write_text(SOURCE)
        (tmp / "CMakeLists.txt").write_text(CMAKE)
        dirs = [subprocess.run([python, "-m", m, "--cmake_dir" if m == "nanobind" else "--cmakedir"], check=True,
                               capture_output=True, text=True).stdout.strip() for m in ("nanobind", "pybind11")]
        run(["cmake", "-S", str(tmp), "-B", str(tmp / "build"), "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
             f"-DPython_EXECUTABLE={python}", f"-Dnanobind_DIR={dirs[0]}", f"-Dpybind11_DIR={dirs[1]}"],
            stdout=subprocess.DEVNULL)
        run(["cmake", "--build", str(tmp / "build")], stdout=subprocess.DEVNULL)
        run([python, "-c", MEASURE, str(tmp / "build"), str(CALLS)])


if __name__ == "__main__":
    main()
