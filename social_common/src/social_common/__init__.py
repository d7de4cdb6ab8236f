"""ROS-free helpers shared by every Python package of the workspace (params, YAML files, rotations, ray casting)."""
