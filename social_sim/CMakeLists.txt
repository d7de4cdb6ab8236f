cmake_minimum_required(VERSION 3.0.2)
project(social_sim)

find_package(catkin REQUIRED)

catkin_python_setup()

catkin_package(CATKIN_DEPENDS human_tracker social_common)

# Node entry points, scripts and rostest nodes: catkin writes devel-space relays that run them with
# PYTHON_EXECUTABLE (the project's venv), so `rosrun`/`roslaunch` never pick pyenv's python3.
file(GLOB SOCIAL_SIM_NODES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/nodes/*)
file(GLOB SOCIAL_SIM_SCRIPTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scripts/*)
file(GLOB SOCIAL_SIM_ROSTEST_NODES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/ros/*.py)
if(SOCIAL_SIM_NODES OR SOCIAL_SIM_SCRIPTS OR SOCIAL_SIM_ROSTEST_NODES)
  catkin_install_python(PROGRAMS ${SOCIAL_SIM_NODES} ${SOCIAL_SIM_SCRIPTS} ${SOCIAL_SIM_ROSTEST_NODES}
    DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endif()

install(DIRECTORY worlds config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  file(GLOB SOCIAL_SIM_ROSTESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/ros/*.test)
  foreach(t ${SOCIAL_SIM_ROSTESTS})
    add_rostest(${t})
  endforeach()
endif()
