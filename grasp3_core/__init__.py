"""grasp3_core: exact three-finger frictionless planar grasp planning (no ROS)."""
