"""Launch the grasp3 node.

Arguments:
  namespace      namespace of the node (default: none)
  params_file    parameters file (default: share/grasp3/config/grasp3.yaml)
  polygon_topic  topic the node subscribes to for polygons (default: polygon)

Example: ros2 launch grasp3 grasp3.launch.py namespace:=cell1 polygon_topic:=/vision/part_outline
"""
import os

from ament_index_python.packages import get_package_share_directory
from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node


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
        Node(
            package='grasp3',
            executable='grasp3_node',
            name='grasp3',
            namespace=LaunchConfiguration('namespace'),
            parameters=[LaunchConfiguration('params_file')],
            remappings=[('polygon', LaunchConfiguration('polygon_topic'))],
            output='screen',
            emulate_tty=True,
        ),
    ])
