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

cmake_minimum_required(VERSION 3.16)
project(grasp3)

# ON for colcon users: install grasp3_core, grasp3_cli and grasp3_ros into the install space.
# scripts/bootstrap.sh passes OFF because its venv uses an editable pip install instead.
option(GRASP3_INSTALL_PYTHON "Install the grasp3_core, grasp3_cli and grasp3_ros Python packages" ON)

# OFF (the default: colcon, every ROS user): every generator and type support installed runs
# (C, C++, Python; Fast DDS and introspection for both).  ON (scripts/bootstrap.sh): only what a
# Python node loads at run time: the C messages, their C type supports (Fast DDS,
# introspection, the dispatching rosidl_typesupport_c) and the Python bindings, about half the
# compile jobs (docs/kernels.md, "The interface build").
option(GRASP3_PYTHON_INTERFACES_ONLY
  "Generate only the C and Python interfaces and their C type supports" OFF)

find_package(ament_cmake REQUIRED)
find_package(ament_cmake_python REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(action_msgs REQUIRED)
find_package(geometry_msgs REQUIRED)
find_package(std_msgs REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

if(GRASP3_PYTHON_INTERFACES_ONLY)
  # the C++ generators registered themselves when found (by rosidl_default_generators and by
  # the message packages' dependencies): drop them from the extension point
  list(FILTER AMENT_EXTENSIONS_rosidl_generate_idl_interfaces EXCLUDE REGEX
    "^rosidl_(generator|typesupport|typesupport_fastrtps|typesupport_introspection)_cpp:")
endif()
rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/Grasp.msg"
  "msg/GripperGrasp.msg"
  "msg/GraspCheck.msg"
  "msg/PartScore.msg"
  "msg/PartLocation.msg"
  "srv/PlanGrasp.srv"
  "srv/PlanFixture.srv"
  "srv/PlanGripperGrasp.srv"
  "srv/PlanFingers.srv"
  "srv/LocatePart.srv"
  "action/PlanGrasp.action"
  "action/PlanFingers.action"
  "action/PlanFixture.action"
  "action/PlanGripperGrasp.action"
  "action/LocatePart.action"
  DEPENDENCIES action_msgs geometry_msgs std_msgs
)

# The PyPI wheels' stale include directories (a no-op on a real ROS install): cmake/.
include(cmake/drop_missing_include_dirs.cmake)
grasp3_drop_missing_include_dirs()

# The compiled kernels, grasp3_core._kernels (src/kernels/, pybind11): installed next to
# grasp3_core in the install space, or where GRASP3_KERNELS_DESTINATION says (the bootstrap's
# editable install: the source tree's grasp3_core/).  pybind11 from ROS's pybind11_vendor when
# there, else from the pybind11 Python package.
find_package(pybind11_vendor QUIET)
add_subdirectory(src/kernels)
if(GRASP3_INSTALL_PYTHON AND NOT GRASP3_KERNELS_DESTINATION)
  install(TARGETS grasp3_kernels LIBRARY DESTINATION "${PYTHON_INSTALL_DIR}/grasp3_core")
endif()

if(GRASP3_INSTALL_PYTHON)
  ament_python_install_package(grasp3_core)
  ament_python_install_package(grasp3_cli)
  ament_python_install_package(grasp3_ros)
endif()

# Executables get the shebang of the Python this package was built for, so that they run in a
# venv as well as with the system Python.
function(grasp3_install_script name destination)
  file(READ "${CMAKE_CURRENT_SOURCE_DIR}/scripts/${name}" _script)
  string(REGEX REPLACE "^#![^\n]*" "#!${Python3_EXECUTABLE}" _script "${_script}")
  file(GENERATE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/scripts/${name}" CONTENT "${_script}")
  install(PROGRAMS "${CMAKE_CURRENT_BINARY_DIR}/scripts/${name}" DESTINATION ${destination})
endfunction()

# The node (`ros2 run grasp3 grasp3_node`).
grasp3_install_script(grasp3_node lib/${PROJECT_NAME})
# The demo (`ros2 run grasp3 grasp3_demo`): the node on the default part, through its service.
grasp3_install_script(grasp3_demo lib/${PROJECT_NAME})
if(GRASP3_INSTALL_PYTHON)
  # The CLI, as pip's console script provides it in the venv.
  grasp3_install_script(grasp3 bin)
endif()

install(DIRECTORY launch config rviz DESTINATION share/${PROJECT_NAME})

if(BUILD_TESTING)
  find_package(ament_cmake_pytest QUIET)
  if(ament_cmake_pytest_FOUND)
    # One ctest per test directory (core, cli, ros) and per top-level test file (lint, mypy,
    # the install test), each timeout about three times its serial run on a 2-core machine
    # under load; pytest.ini leaves the slow marks out (docs/ros.md, "colcon test").
    ament_add_pytest_test(grasp3_core_tests test/core TIMEOUT 2400)
    ament_add_pytest_test(grasp3_cli_tests test/cli TIMEOUT 1200)
    ament_add_pytest_test(grasp3_ros_tests test/ros TIMEOUT 1800
      ENV ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST)
    file(GLOB _grasp3_top_tests RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}"
      "${CMAKE_CURRENT_SOURCE_DIR}/test/test_*.py")
    foreach(_test ${_grasp3_top_tests})
      get_filename_component(_name "${_test}" NAME_WE)
      ament_add_pytest_test(grasp3_${_name} "${_test}" TIMEOUT 900)
    endforeach()
  endif()
endif()

ament_export_dependencies(rosidl_default_runtime)
ament_package()
