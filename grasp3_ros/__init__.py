"""grasp3_ros: the ROS 2 face of grasp3.

A thin rclpy node (:mod:`grasp3_ros.node`) that converts ``geometry_msgs`` polygons to arrays
(:mod:`grasp3_ros.conversions`), calls :func:`grasp3_core.plan`, and converts the result back
to ``grasp3/msg/Grasp`` and a ``visualization_msgs/MarkerArray`` (:mod:`grasp3_ros.markers`).
Parameters are declared in :mod:`grasp3_ros.params`; :mod:`grasp3_ros.demo` runs the node on the
embedded default part.
"""
