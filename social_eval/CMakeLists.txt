cmake_minimum_required(VERSION 3.0.2)
project(social_eval)

find_package(catkin REQUIRED)

catkin_python_setup()

catkin_package()

# Nodes, offline scripts and rostest nodes: catkin writes devel-space relays that run them with
# PYTHON_EXECUTABLE (the project's venv), never pyenv's python3.
file(GLOB SOCIAL_EVAL_PROGRAMS CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/nodes/*
  ${CMAKE_CURRENT_SOURCE_DIR}/scripts/*
  ${CMAKE_CURRENT_SOURCE_DIR}/test/ros/*.py)
if(SOCIAL_EVAL_PROGRAMS)
  catkin_install_python(PROGRAMS ${SOCIAL_EVAL_PROGRAMS} DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endif()

install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  file(GLOB SOCIAL_EVAL_ROSTESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/ros/*.test)
  foreach(t ${SOCIAL_EVAL_ROSTESTS})
    add_rostest(${t})
  endforeach()
endif()
