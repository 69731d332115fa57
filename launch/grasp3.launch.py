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
Launch the grasp3 node (and, with rviz:=true, RViz on its markers).

The launch arguments:
  namespace      namespace of the node (default: none)
  params_file    parameters file (default: share/grasp3/config/grasp3.yaml)
  polygon_topic  topic the node subscribes to for polygons (default: polygon)
  cloud_topic    topic of its point clouds, with the parameter cloud_enabled (default: cloud)
  log_level      the node's log level: debug, info, warn, error, fatal (default: info)
  use_sim_time   use the /clock topic as time source (default: false)
  rviz           also start rviz2 with share/grasp3/rviz/grasp3.rviz, in the node's namespace,
                 when rviz2 is installed; otherwise say so and go on (default: false)
  rviz_frame     RViz's fixed frame: the polygons' frame (default: part)
  lifecycle      start the managed node (grasp3_node --lifecycle), unconfigured until a
                 lifecycle manager or `ros2 lifecycle set` moves it (default: false)

If the node exits with a non-zero status while the launch runs (a bad parameter at start-up:
its own error line is just above), the launch logs which status and stops with status 1.

Output goes to the screen; it is coloured only when this terminal is a tty (a redirected
launch log has no ANSI escapes).

Example: ros2 launch grasp3 grasp3.launch.py namespace:=cell1 polygon_topic:=/vision/outline

"""

import os
import shutil
import sys

from ament_index_python.packages import get_package_share_directory
from launch import LaunchDescription
from launch.actions import (DeclareLaunchArgument, LogInfo, OpaqueFunction,
                            RegisterEventHandler)
from launch.conditions import IfCondition
from launch.event_handlers import OnProcessExit
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node


def rviz_actions(context, *args, **kwargs):
    """Start rviz2 when it is installed; otherwise log one line and start nothing."""
    if shutil.which('rviz2') is None:
        try:
            from ament_index_python.packages import get_package_prefix
            get_package_prefix('rviz2')
        except (ImportError, LookupError, KeyError, OSError):
            return [LogInfo(msg='rviz:=true but rviz2 is not installed: not starting RViz')]
    config = os.path.join(get_package_share_directory('grasp3'), 'rviz', 'grasp3.rviz')
    return [Node(
        package='rviz2', executable='rviz2', name='rviz2',
        namespace=LaunchConfiguration('namespace'),
        arguments=['-d', config, '-f', LaunchConfiguration('rviz_frame')],
        parameters=[{'use_sim_time': LaunchConfiguration('use_sim_time')}],
        output='screen')]


def node_exited(event, context):
    """Fail the launch, with one line, when the node exits non-zero while the launch runs."""
    if event.returncode == 0 or context.is_shutdown:
        return None

    def fail(context):
        raise RuntimeError(f'{event.action.name} exited with status {event.returncode} '
                           '(its error line is above): stopping the launch')
    return [OpaqueFunction(function=fail)]


def node_actions(context, *args, **kwargs):
    """Give the grasp3 node (plain, or managed with lifecycle:=true) and its exit watch."""
    lifecycle = LaunchConfiguration('lifecycle').perform(context).lower() in ('true', '1')
    node = Node(
        package='grasp3',
        executable='grasp3_node',
        name='grasp3',
        namespace=LaunchConfiguration('namespace'),
        parameters=[LaunchConfiguration('params_file'),
                    {'use_sim_time': LaunchConfiguration('use_sim_time')}],
        remappings=[('polygon', LaunchConfiguration('polygon_topic')),
                    ('cloud', LaunchConfiguration('cloud_topic'))],
        arguments=[*(['--lifecycle'] if lifecycle else []),
                   '--ros-args', '--log-level', LaunchConfiguration('log_level')],
        output='screen',
        # A pty only for a terminal: piped into a file, the log has no colour escapes.
        emulate_tty=sys.stdout.isatty(),
    )
    return [node, RegisterEventHandler(OnProcessExit(target_action=node, on_exit=node_exited))]


def generate_launch_description() -> LaunchDescription:
    default_params = os.path.join(
        get_package_share_directory('grasp3'), 'config', 'grasp3.yaml')
    return LaunchDescription([
        DeclareLaunchArgument(
            'namespace', default_value='', description='Namespace of the grasp3 node'),
        DeclareLaunchArgument(
            'params_file', default_value=default_params,
            description='Parameters file for the grasp3 node'),
        DeclareLaunchArgument(
            'polygon_topic', default_value='polygon',
            description='Topic of the input polygons (geometry_msgs/msg/PolygonStamped)'),
        DeclareLaunchArgument(
            'cloud_topic', default_value='cloud',
            description='Topic of the input point clouds (sensor_msgs/msg/PointCloud2; '
                        'with the parameter cloud_enabled: true)'),
        DeclareLaunchArgument(
            'log_level', default_value='info',
            description='Log level of the node: debug, info, warn, error or fatal'),
        DeclareLaunchArgument(
            'use_sim_time', default_value='false',
            description='Use the /clock topic as the time source'),
        DeclareLaunchArgument(
            'lifecycle', default_value='false',
            description='Start the managed (lifecycle) node: unconfigured until a lifecycle '
                        'manager or `ros2 lifecycle set` configures and activates it'),
        DeclareLaunchArgument(
            'rviz', default_value='false',
            description='Also start rviz2 on the grasp markers (when rviz2 is installed)'),
        DeclareLaunchArgument(
            'rviz_frame', default_value='part',
            description="RViz's fixed frame: the frame of the polygons"),
        OpaqueFunction(function=node_actions),
        OpaqueFunction(function=rviz_actions, condition=IfCondition(LaunchConfiguration('rviz'))),
    ])
