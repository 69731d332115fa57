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

"""
The ROS package as built and installed: manifest, installed files, interfaces, launch file.

Also the parameters file. The launch description needs launch_ros, which PyPI does not have
(CI installs it from ../shared/ros2-tools); running the launch file: test_launch.py.
"""

import ast
from pathlib import Path
import sys

import pytest
from ros_support import node_executable, REPO, require_ros2_tools

#: The install prefix: the venv (scripts/bootstrap.sh) or a colcon install space.
PREFIX = node_executable().parents[2]


def test_package_xml_is_a_valid_format_3_interface_package():
    catkin_pkg = pytest.importorskip('catkin_pkg.package')
    pkg = catkin_pkg.parse_package(str(REPO / 'package.xml'))
    pkg.validate()
    assert pkg.name == 'grasp3' and pkg.package_format == 3
    assert pkg.get_build_type() == 'ament_cmake'
    assert 'rosidl_interface_packages' in [g.name for g in pkg.member_of_groups]
    assert {'rclpy', 'visualization_msgs', 'rosidl_default_runtime'} <= {
        d.name for d in pkg.exec_depends}


@pytest.mark.parametrize('path', [
    'lib/grasp3/grasp3_node',
    'share/grasp3/package.xml',
    'share/grasp3/config/grasp3.yaml',
    'share/grasp3/launch/grasp3.launch.py',
    'share/grasp3/msg/Grasp.msg',
    'share/grasp3/srv/PlanGrasp.srv',
    'share/grasp3/msg/GripperGrasp.msg',
    'share/grasp3/srv/PlanGripperGrasp.srv',
    'share/ament_index/resource_index/packages/grasp3',
])
def test_installed_into_the_prefix(path):
    assert (PREFIX / path).is_file()


@pytest.mark.parametrize('path', sorted(
    f'{kind}/{p.name}' for kind in ('action', 'msg', 'srv')
    for p in (Path(__file__).resolve().parents[2] / kind).glob(f'*.{kind}')))
def test_every_interface_file_is_installed(path):
    assert (PREFIX / 'share' / 'grasp3' / path).is_file()


def test_node_executable_runs_this_python():
    first = (PREFIX / 'lib' / 'grasp3' / 'grasp3_node').read_text().splitlines()[0]
    assert first.startswith('#!') and Path(first[2:]).resolve() == Path(sys.executable).resolve()


def test_generated_interfaces_have_the_documented_fields():
    from grasp3.msg import Grasp
    from grasp3.srv import PlanGrasp
    assert set(Grasp.get_fields_and_field_types()) == {
        'header', 'force_closure', 'contacts', 'edges', 'center', 'forces', 'alpha_max',
        'rho_con', 'rho_max', 'tolerance',
        'mu', 'friction_quality', 'friction_lower_bound', 'friction_paper_bound',
        'torque_length'}
    assert Grasp.get_fields_and_field_types()['contacts'] == 'sequence<geometry_msgs/Pose>'
    assert Grasp.get_fields_and_field_types()['edges'] == 'sequence<uint32>'
    assert PlanGrasp.Request.get_fields_and_field_types() == {
        'polygon': 'geometry_msgs/PolygonStamped',
        'keep_out': 'sequence<geometry_msgs/Polygon>', 'finger_radius': 'double',
        'use_center': 'boolean', 'center': 'geometry_msgs/Point', 'all_optimal': 'boolean',
        'eps': 'double', 'top_k': 'uint32', 'mu': 'double', 'torque_length': 'double',
        'publish': 'boolean'}
    assert PlanGrasp.Response.get_fields_and_field_types() == {
        'success': 'boolean', 'message': 'string', 'grasp': 'grasp3/Grasp',
        'grasps': 'sequence<grasp3/Grasp>'}


def test_config_file_equals_the_node_defaults():
    yaml = pytest.importorskip('yaml')
    from grasp3_ros.params import DEFAULTS
    config = yaml.safe_load((REPO / 'config' / 'grasp3.yaml').read_text())
    assert list(config) == ['/**']
    assert config['/**']['ros__parameters'] == DEFAULTS


def launch_arguments(source: str) -> dict:
    """Read the DeclareLaunchArgument names of a launch file without importing launch."""
    names = {}
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Call) and getattr(node.func, 'id', '') == 'DeclareLaunchArgument':
            names[node.args[0].value] = node
    return names


def test_launch_file_declares_namespace_params_file_and_polygon_remap():
    source = (REPO / 'launch' / 'grasp3.launch.py').read_text()
    assert {'namespace', 'params_file', 'polygon_topic'} <= set(launch_arguments(source))
    assert "('polygon', LaunchConfiguration('polygon_topic'))" in source
    assert "executable='grasp3_node'" in source


def test_launch_description_builds(ament_index):
    require_ros2_tools()                    # launch_ros: from ../shared/ros2-tools in CI
    import importlib.util
    spec = importlib.util.spec_from_file_location(
        'grasp3_launch', PREFIX / 'share' / 'grasp3' / 'launch' / 'grasp3.launch.py')
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    description = module.generate_launch_description()
    declared = {a.name for a in description.get_launch_arguments()}
    assert declared == {'namespace', 'params_file', 'polygon_topic', 'cloud_topic', 'log_level',
                        'use_sim_time', 'lifecycle', 'rviz', 'rviz_frame'}
