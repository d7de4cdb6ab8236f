<?xml version="1.0"?>
<package format="2">
  <name>social_common</name>
  <version>0.1.0</version>
  <description>
    Small ROS-free Python helpers every package of the social navigation workspace may import:
    strict parameter dataclasses from mappings (ParameterError naming the key), reading a YAML file
    as a mapping with the file named in every error, yaw/quaternion conversions and vectorised 2-D ray
    casting against segments and circles. Depends on nothing of the workspace.
  </description>
  <maintainer email="dev@social-nav.invalid">Social navigation team</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
</package>
