cmake_minimum_required(VERSION 3.16)
project(grasp3)

# ON for colcon users: install grasp3_core and grasp3_ros into the install space.
# scripts/bootstrap.sh passes OFF because its venv uses an editable pip install instead.
option(GRASP3_INSTALL_PYTHON "Install the grasp3_core and grasp3_ros Python packages" ON)

find_package(ament_cmake REQUIRED)
find_package(ament_cmake_python REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(geometry_msgs REQUIRED)
find_package(std_msgs REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/Grasp.msg"
  "srv/PlanGrasp.srv"
  DEPENDENCIES geometry_msgs std_msgs
)

# ROS wheels from PyPI export CMake targets whose INTERFACE_INCLUDE_DIRECTORIES name
# directories of the machine that built them; CMake's generate step rejects missing ones.
# Keep only existing directories (and generator expressions). On a normal ROS install every
# directory exists, so this changes nothing.
get_directory_property(_grasp3_imported IMPORTED_TARGETS)
foreach(_target IN LISTS _grasp3_imported)
  get_target_property(_dirs ${_target} INTERFACE_INCLUDE_DIRECTORIES)
  if(NOT _dirs)
    continue()
  endif()
  set(_kept "")
  foreach(_dir IN LISTS _dirs)
    if(_dir MATCHES "^\\$<" OR EXISTS "${_dir}")
      list(APPEND _kept "${_dir}")
    endif()
  endforeach()
  if(NOT "${_kept}" STREQUAL "${_dirs}")
    set_property(TARGET ${_target} PROPERTY INTERFACE_INCLUDE_DIRECTORIES "${_kept}")
  endif()
endforeach()

if(GRASP3_INSTALL_PYTHON)
  ament_python_install_package(grasp3_core)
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
if(GRASP3_INSTALL_PYTHON)
  # The CLI, as pip's console script provides it in the venv.
  grasp3_install_script(grasp3 bin)
endif()

install(DIRECTORY launch config DESTINATION share/${PROJECT_NAME})

if(BUILD_TESTING)
  find_package(ament_cmake_pytest QUIET)
  if(ament_cmake_pytest_FOUND)
    ament_add_pytest_test(grasp3_pytest test TIMEOUT 600)
  endif()
endif()

ament_export_dependencies(rosidl_default_runtime)
ament_package()
