cmake_minimum_required(VERSION 3.0.2)
project(human_tracker)

find_package(catkin REQUIRED COMPONENTS message_generation std_msgs geometry_msgs)

catkin_python_setup()

add_message_files(FILES Detection.msg Detections.msg Person.msg People.msg)
generate_messages(DEPENDENCIES std_msgs geometry_msgs)

catkin_package(CATKIN_DEPENDS message_runtime std_msgs geometry_msgs)

# Node entry points and scripts: catkin writes devel-space relays that run them with
# PYTHON_EXECUTABLE (the project's venv), so `rosrun`/`roslaunch` never pick pyenv's python3.
file(GLOB HUMAN_TRACKER_NODES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/nodes/*)
file(GLOB HUMAN_TRACKER_SCRIPTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scripts/*)
file(GLOB HUMAN_TRACKER_ROSTEST_NODES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/ros/*.py)
if(HUMAN_TRACKER_NODES OR HUMAN_TRACKER_SCRIPTS OR HUMAN_TRACKER_ROSTEST_NODES)
  catkin_install_python(PROGRAMS ${HUMAN_TRACKER_NODES} ${HUMAN_TRACKER_SCRIPTS} ${HUMAN_TRACKER_ROSTEST_NODES}
    DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endif()

install(DIRECTORY models config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION} OPTIONAL)

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  file(GLOB HUMAN_TRACKER_ROSTESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/ros/*.test)
  foreach(t ${HUMAN_TRACKER_ROSTESTS})
    add_rostest(${t})
  endforeach()
endif()
