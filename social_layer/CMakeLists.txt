cmake_minimum_required(VERSION 3.0.2)
project(social_layer)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS
  roscpp pluginlib dynamic_reconfigure tf2 tf2_ros tf2_geometry_msgs
  geometry_msgs nav_msgs map_msgs sensor_msgs visualization_msgs human_tracker)

generate_dynamic_reconfigure_options(cfg/SocialLayer.cfg)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES social_layer_core social_layer_ros
  CATKIN_DEPENDS roscpp pluginlib dynamic_reconfigure tf2 tf2_ros geometry_msgs nav_msgs map_msgs
                 sensor_msgs visualization_msgs human_tracker)

# --- core: every algorithm, no ROS ------------------------------------------------------------------
add_library(social_layer_core
  src/core/costmap.cpp
  src/core/footprint.cpp
  src/core/layered_costmap.cpp
  src/core/personal_space.cpp
  src/core/social_layer.cpp
  src/core/static_layer.cpp
  src/core/observation.cpp
  src/core/obstacle_layer.cpp
  src/core/inflation_layer.cpp
  src/core/problem_counter.cpp)
target_include_directories(social_layer_core PUBLIC include)
set_target_properties(social_layer_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# --- ROS glue ---------------------------------------------------------------------------------------
include_directories(include ${catkin_INCLUDE_DIRS})
add_library(social_layer_ros
  src/ros/costmap_host.cpp
  src/ros/parameters.cpp
  src/ros/people_conversion.cpp
  src/ros/social_layer_reconfigure.cpp)
target_link_libraries(social_layer_ros social_layer_core ${catkin_LIBRARIES})
add_dependencies(social_layer_ros ${PROJECT_NAME}_gencfg ${catkin_EXPORTED_TARGETS})

add_library(social_layer_plugins
  src/ros/static_layer_plugin.cpp
  src/ros/obstacle_layer_plugin.cpp
  src/ros/inflation_layer_plugin.cpp
  src/ros/social_layer_plugin.cpp)
target_link_libraries(social_layer_plugins social_layer_ros social_layer_core ${catkin_LIBRARIES})
add_dependencies(social_layer_plugins ${PROJECT_NAME}_gencfg ${catkin_EXPORTED_TARGETS})

add_executable(costmap_node src/ros/costmap_node.cpp)
target_link_libraries(costmap_node social_layer_ros ${catkin_LIBRARIES})

# --- costmap_2d adapter: only where the navigation stack exists --------------------------------------
find_package(costmap_2d QUIET)
if(costmap_2d_FOUND)
  message(STATUS "social_layer: costmap_2d found, building the costmap_2d::Layer adapter")
  add_library(social_layer_costmap_2d src/ros/costmap_2d_social_layer.cpp)
  target_include_directories(social_layer_costmap_2d PRIVATE ${costmap_2d_INCLUDE_DIRS})
  target_link_libraries(social_layer_costmap_2d social_layer_ros social_layer_core ${costmap_2d_LIBRARIES} ${catkin_LIBRARIES})
  add_dependencies(social_layer_costmap_2d ${PROJECT_NAME}_gencfg ${catkin_EXPORTED_TARGETS})
  install(TARGETS social_layer_costmap_2d
    ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
    LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
else()
  message(STATUS "social_layer: costmap_2d not found, the costmap_2d::Layer adapter is not built")
endif()

# --- benchmark --------------------------------------------------------------------------------------
add_executable(bench_costmap bench/bench_costmap.cpp)
target_link_libraries(bench_costmap social_layer_core)

# --- install ----------------------------------------------------------------------------------------
install(TARGETS social_layer_core social_layer_ros social_layer_plugins costmap_node bench_costmap
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES layer_plugins.xml costmap_2d_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# Python tools and rostest nodes run with the venv interpreter through devel relays.
file(GLOB SOCIAL_LAYER_PY CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scripts/* ${CMAKE_CURRENT_SOURCE_DIR}/test/ros/*.py)
if(SOCIAL_LAYER_PY)
  catkin_install_python(PROGRAMS ${SOCIAL_LAYER_PY} DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endif()

# --- tests ------------------------------------------------------------------------------------------
if(CATKIN_ENABLE_TESTING)
  # Core unit tests: gtest, no ROS master, linked against the ROS-free core only.
  file(GLOB SOCIAL_LAYER_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/core/test_*.cpp)
  foreach(t ${SOCIAL_LAYER_CORE_TESTS})
    get_filename_component(name ${t} NAME_WE)
    catkin_add_gtest(social_layer_${name} ${t})
    target_link_libraries(social_layer_${name} social_layer_core ${GTEST_MAIN_LIBRARIES})
    target_compile_definitions(social_layer_${name} PRIVATE SOCIAL_NAV_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../config")
  endforeach()
  # ROS glue unit tests: gtest against social_layer_ros (roscpp linked, no ROS master: TF through a
  # hand-filled buffer, the generated reconfigure Config classes).
  file(GLOB SOCIAL_LAYER_GLUE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/ros_glue/test_*.cpp)
  foreach(t ${SOCIAL_LAYER_GLUE_TESTS})
    get_filename_component(name ${t} NAME_WE)
    catkin_add_gtest(social_layer_glue_${name} ${t})
    target_link_libraries(social_layer_glue_${name} social_layer_ros social_layer_core ${catkin_LIBRARIES}
                          ${GTEST_MAIN_LIBRARIES})
    add_dependencies(social_layer_glue_${name} ${PROJECT_NAME}_gencfg ${catkin_EXPORTED_TARGETS})
  endforeach()
  find_package(rostest REQUIRED)
  # The C++ rostest node of costmap_host_stress.test (CostmapHost's accessors under concurrency).
  add_executable(social_layer_costmap_host_stress EXCLUDE_FROM_ALL test/ros/test_costmap_host_stress.cpp)
  target_link_libraries(social_layer_costmap_host_stress social_layer_ros ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
  target_include_directories(social_layer_costmap_host_stress PRIVATE ${GTEST_INCLUDE_DIRS})
  add_dependencies(tests social_layer_costmap_host_stress)
  file(GLOB SOCIAL_LAYER_ROSTESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/ros/*.test)
  foreach(t ${SOCIAL_LAYER_ROSTESTS})
    add_rostest(${t} DEPENDENCIES costmap_node social_layer_plugins social_layer_costmap_host_stress)
  endforeach()
endif()
