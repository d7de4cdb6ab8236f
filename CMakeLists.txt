# Top-level CMakeLists.txt of the catkin workspace: the repository root is the catkin source space.
# It is catkin's own toplevel.cmake, found wherever catkin is installed (Debian: /usr/share/catkin,
# ROS Noetic: /opt/ros/noetic/share/catkin), so the same tree builds on both.
cmake_minimum_required(VERSION 3.0.2)
project(Project)
find_file(SOCIAL_NAV_CATKIN_TOPLEVEL catkin/cmake/toplevel.cmake
  PATHS ENV CMAKE_PREFIX_PATH /opt/ros/noetic /usr
  PATH_SUFFIXES share
  NO_DEFAULT_PATH)
if(NOT SOCIAL_NAV_CATKIN_TOPLEVEL)
  message(FATAL_ERROR "catkin's toplevel.cmake was not found: install Debian's 'catkin' package (make setup) "
                      "or source /opt/ros/<distro>/setup.bash first.")
endif()
include(${SOCIAL_NAV_CATKIN_TOPLEVEL})
