# Copyright 2026 grasp3 maintainers
#
# Redistribution and use in source and binary forms, with or without
# modification, are permitted provided that the following conditions are met:
#
#    * Redistributions of source code must retain the above copyright
#      notice, this list of conditions and the following disclaimer.
#
#    * Redistributions in binary form must reproduce the above copyright
#      notice, this list of conditions and the following disclaimer in the
#      documentation and/or other materials provided with the distribution.
#
#    * Neither the name of the grasp3 maintainers nor the names of its
#      contributors may be used to endorse or promote products derived from
#      this software without specific prior written permission.
#
# THIS SOFTWARE IS PROVIDED BY THE COPYRIGHT HOLDERS AND CONTRIBUTORS "AS IS"
# AND ANY EXPRESS OR IMPLIED WARRANTIES, INCLUDING, BUT NOT LIMITED TO, THE
# IMPLIED WARRANTIES OF MERCHANTABILITY AND FITNESS FOR A PARTICULAR PURPOSE
# ARE DISCLAIMED. IN NO EVENT SHALL THE COPYRIGHT HOLDER OR CONTRIBUTORS BE
# LIABLE FOR ANY DIRECT, INDIRECT, INCIDENTAL, SPECIAL, EXEMPLARY, OR
# CONSEQUENTIAL DAMAGES (INCLUDING, BUT NOT LIMITED TO, PROCUREMENT OF
# SUBSTITUTE GOODS OR SERVICES; LOSS OF USE, DATA, OR PROFITS; OR BUSINESS
# INTERRUPTION) HOWEVER CAUSED AND ON ANY THEORY OF LIABILITY, WHETHER IN
# CONTRACT, STRICT LIABILITY, OR TORT (INCLUDING NEGLIGENCE OR OTHERWISE)
# ARISING IN ANY WAY OUT OF THE USE OF THIS SOFTWARE, EVEN IF ADVISED OF THE
# POSSIBILITY OF SUCH DAMAGE.

# grasp3_core._kernels, the sweep's compiled kernels (docs/kernels.md): needs only a C++17
# compiler, Python (Interpreter, Development.Module) and pybind11, so that it builds
# standalone (setup.py's build_ext for pip, wheels) as well as inside the package's ament
# build (the top-level CMakeLists.txt adds this directory).
#
#   GRASP3_KERNELS_DESTINATION  where `cmake --install` puts the module (a grasp3_core/ dir)
#   GRASP3_KERNELS_OUTPUT_DIR   where the build leaves it (setup.py copies it from there)
cmake_minimum_required(VERSION 3.16)
project(grasp3_kernels LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

if(NOT TARGET Python3::Module)
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
endif()
if(NOT pybind11_FOUND)
  # pybind11's CMake package: installed on the prefix path (ROS's pybind11_vendor, a system
  # package), else the pybind11 Python package's own copy
  find_package(pybind11 CONFIG QUIET)
  if(NOT pybind11_FOUND)
    execute_process(COMMAND "${Python3_EXECUTABLE}" -m pybind11 --cmakedir
      OUTPUT_VARIABLE _grasp3_pybind11_dir OUTPUT_STRIP_TRAILING_WHITESPACE
      RESULT_VARIABLE _grasp3_pybind11_rc ERROR_QUIET)
    if(NOT _grasp3_pybind11_rc EQUAL 0)
      message(FATAL_ERROR "pybind11 not found: pip install pybind11 (or ROS's pybind11_vendor)")
    endif()
    find_package(pybind11 CONFIG REQUIRED PATHS "${_grasp3_pybind11_dir}" NO_DEFAULT_PATH)
  endif()
endif()

# No link-time optimisation (pybind11's default in Release): it doubles the build for no
# measurable gain here, the hot loops being within single files.
if(NOT DEFINED CMAKE_INTERPROCEDURAL_OPTIMIZATION)
  set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
endif()
pybind11_add_module(grasp3_kernels MODULE
  band_classes.cpp
  bounds.cpp
  clearance.cpp
  intervals.cpp
  bindings.cpp
  listing.cpp
  parallel.cpp
  threshold_heap.cpp
  ties.cpp
  walk.cpp
  zones.cpp
)
set_target_properties(grasp3_kernels PROPERTIES OUTPUT_NAME _kernels)
target_compile_features(grasp3_kernels PRIVATE cxx_std_17)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  # The same arithmetic as the Python reference: no fused multiply-adds, no fast-math.
  target_compile_options(grasp3_kernels PRIVATE -O2 -ffp-contract=off -fno-fast-math
    -Wall -Wextra)
endif()
if(GRASP3_KERNELS_OUTPUT_DIR)
  set_target_properties(grasp3_kernels PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY "${GRASP3_KERNELS_OUTPUT_DIR}")
endif()
if(GRASP3_KERNELS_DESTINATION)
  install(TARGETS grasp3_kernels LIBRARY DESTINATION "${GRASP3_KERNELS_DESTINATION}")
endif()
