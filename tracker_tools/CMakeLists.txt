cmake_minimum_required(VERSION 3.0.2)
project(tracker_tools)

find_package(catkin REQUIRED)

# The tracker_tools Python package lives in src/ (ROS-free; see package.xml).
catkin_python_setup()

catkin_package()

file(GLOB TRACKER_TOOLS_SCRIPTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scripts/*)
if(TRACKER_TOOLS_SCRIPTS)
  catkin_install_python(PROGRAMS ${TRACKER_TOOLS_SCRIPTS} DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endif()
