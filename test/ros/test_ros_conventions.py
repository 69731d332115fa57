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
ROS conventions, checked with the node as a process and on the installed files.

The polygon subscription (keep last 1, best effort, reached by best-effort and reliable
publishers, QoS overridable by parameters), interface comments above their fields, the launch
file's arguments and its optional RViz, the installed RViz config.
"""

import importlib.util
import re

from grasp3_core import DEFAULT_PART
import pytest
import ros_support
from ros_support import fresh_namespace, HANG, NodeProcess, REPO, spin_until

ros_support.require_ros()

from geometry_msgs.msg import PolygonStamped  # noqa: E402, I100
from grasp3.msg import Grasp  # noqa: E402
from grasp3_ros.conversions import polygon_msg_from_points  # noqa: E402
from grasp3_ros.qos import LATCHED_QOS  # noqa: E402
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy  # noqa: E402


def published_reaches_the_node(node, grasp3, reliability, frame_id) -> bool:  # noqa: F811
    """Publish the default part with ``reliability`` until a grasp comes back for it."""
    got = []
    sub = node.create_subscription(Grasp, grasp3.name('grasp'), got.append, LATCHED_QOS)
    pub = node.create_publisher(PolygonStamped, grasp3.name('polygon'),
                                QoSProfile(depth=1, reliability=reliability))
    try:
        msg = polygon_msg_from_points(DEFAULT_PART, frame_id)
        for _ in range(int(HANG / 0.5)):
            pub.publish(msg)
            if spin_until(node, lambda: any(g.header.frame_id == frame_id for g in got),
                          timeout=0.5):
                return True
        return False
    finally:
        node.destroy_subscription(sub)
        node.destroy_publisher(pub)


@pytest.mark.parametrize('reliability', [ReliabilityPolicy.BEST_EFFORT,
                                         ReliabilityPolicy.RELIABLE], ids=['best-effort',
                                                                           'reliable'])
def test_best_effort_and_reliable_publishers_reach_the_node(client_node, grasp3_node,  # noqa
                                                            reliability):
    assert published_reaches_the_node(client_node, grasp3_node, reliability,
                                      f'qos-{reliability.name.lower()}')


def subscription_qos(node, topic):  # noqa: F811
    assert spin_until(node, lambda: node.get_subscriptions_info_by_topic(topic), timeout=HANG)
    return node.get_subscriptions_info_by_topic(topic)[0].qos_profile


def override_parameters(node, grasp3):  # noqa: F811
    """Return the node's ``qos_overrides`` parameters of its polygon subscription."""
    from rcl_interfaces.srv import GetParameters
    prefix = f'qos_overrides.{grasp3.name("polygon")}.subscription.'
    names = [prefix + p for p in ('history', 'depth', 'reliability')]
    client = node.create_client(GetParameters, grasp3.name('grasp3/get_parameters'))
    values = ros_support.call(node, client, GetParameters.Request(names=names)).values
    node.destroy_client(client)
    return values[0].string_value, values[1].integer_value, values[2].string_value


def test_polygon_subscription_is_keep_last_1_best_effort(client_node, grasp3_node):  # noqa
    qos = subscription_qos(client_node, grasp3_node.name('polygon'))
    assert qos.reliability == ReliabilityPolicy.BEST_EFFORT
    assert override_parameters(client_node, grasp3_node) == ('keep_last', 1, 'best_effort')


def test_polygon_qos_is_overridable_by_parameters(client_node):  # noqa: F811
    namespace = fresh_namespace()      # the names are known before the node starts
    topic = f'{namespace}/polygon'
    node = NodeProcess('-p', f'qos_overrides.{topic}.subscription.reliability:=reliable',
                       '-p', f'qos_overrides.{topic}.subscription.depth:=5',
                       namespace=namespace)
    try:
        qos = subscription_qos(client_node, topic)
        assert qos.reliability == ReliabilityPolicy.RELIABLE
        assert override_parameters(client_node, node) == ('keep_last', 5, 'reliable')
    finally:
        assert node.stop() == 0, node.stderr


def publisher_qos(node, topic, namespace):  # noqa: F811
    """Give the QoS of the publisher on ``topic`` of the node in ``namespace``."""
    def mine():
        return [i for i in node.get_publishers_info_by_topic(topic)
                if i.node_namespace == namespace]
    assert spin_until(node, mine, timeout=HANG), topic
    return mine()[0].qos_profile


def test_every_publisher_takes_qos_overrides(client_node):  # noqa: F811
    from rcl_interfaces.srv import GetParameters
    ns = fresh_namespace()
    topics = [f'{ns}/grasp', f'{ns}/grasp_markers', f'{ns}/outline', '/diagnostics']
    args = ['-p', 'cloud_enabled:=true']
    for topic in topics:
        args += ['-p', f'qos_overrides.{topic}.publisher.reliability:=best_effort',
                 '-p', f'qos_overrides.{topic}.publisher.depth:=3']
    node = NodeProcess(*args, namespace=ns)
    try:
        for topic in topics:        # what discovery shows: the reliability (not the depth)
            assert publisher_qos(client_node, topic, ns).reliability == \
                ReliabilityPolicy.BEST_EFFORT, topic
        assert publisher_qos(client_node, f'{ns}/grasp', ns).durability == \
            DurabilityPolicy.TRANSIENT_LOCAL                              # the default kept
        names = [f'qos_overrides.{t}.publisher.depth' for t in topics]
        client = client_node.create_client(GetParameters, node.name('grasp3/get_parameters'))
        values = ros_support.call(client_node, client, GetParameters.Request(names=names))
        client_node.destroy_client(client)
        assert [v.integer_value for v in values.values] == [3] * len(topics)
    finally:
        assert node.stop() == 0, node.stderr
    assert 'unknown parameters' not in node.stderr, node.stderr


@pytest.mark.parametrize('path', sorted(str(p.relative_to(REPO)) for folder in (
    'msg', 'srv', 'action') for p in (REPO / folder).iterdir()))
def test_interface_comments_stand_above_their_fields(path):
    # `ros2 interface show` attaches a trailing comment's continuation lines to the next
    # field: comments go on lines of their own.
    for number, line in enumerate((REPO / path).read_text().splitlines(), start=1):
        code = line.split('#', 1)[0].strip()
        assert not (code and '#' in line), f'{path}:{number}: trailing comment: {line!r}'


def _launch_module():
    pytest.importorskip('launch_ros', reason='launch_ros is not on PyPI; needs a ROS install')
    spec = importlib.util.spec_from_file_location('grasp3_launch',
                                                  REPO / 'launch' / 'grasp3.launch.py')
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_launch_arguments_include_log_level_use_sim_time_and_rviz():
    source = (REPO / 'launch' / 'grasp3.launch.py').read_text()
    names = set(re.findall(r"DeclareLaunchArgument\(\s*'(\w+)'", source))
    assert {'log_level', 'use_sim_time', 'rviz', 'rviz_frame'} <= names
    assert 'emulate_tty=True' not in source


def test_rviz_true_builds_and_skips_rviz_cleanly_without_rviz2(monkeypatch):
    module = _launch_module()       # skips first without launch_ros (a fresh clone)
    from launch import LaunchContext
    from launch.actions import LogInfo
    description = module.generate_launch_description()
    assert description.entities
    monkeypatch.setattr(module.shutil, 'which', lambda name: None)
    monkeypatch.setenv('AMENT_PREFIX_PATH', str(REPO / 'build' / 'nothing-here'))
    context = LaunchContext()
    for arg in ('namespace', 'rviz_frame', 'use_sim_time'):
        context.launch_configurations[arg] = {'rviz_frame': 'part',
                                              'use_sim_time': 'false'}.get(arg, '')
    actions = module.rviz_actions(context)
    assert len(actions) == 1 and isinstance(actions[0], LogInfo)


def test_rviz_config_shows_the_latched_markers():
    text = (REPO / 'rviz' / 'grasp3.rviz').read_text()
    assert 'rviz_default_plugins/MarkerArray' in text
    assert re.search(r'Value: grasp_markers', text)
    assert 'Durability Policy: Transient Local' in text
    installed = ros_support.node_executable().parents[2] / 'share' / 'grasp3' / 'rviz'
    assert (installed / 'grasp3.rviz').read_text() == text
