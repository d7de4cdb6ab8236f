cmake_minimum_required(VERSION 3.0.2)
project(dwa_social)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS
  roscpp actionlib move_base_msgs geometry_msgs nav_msgs sensor_msgs visualization_msgs std_msgs
  tf2 tf2_ros tf2_geometry_msgs dynamic_reconfigure social_layer human_tracker)

generate_dynamic_reconfigure_options(cfg/DWASocial.cfg)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES dwa_social_core
  CATKIN_DEPENDS roscpp actionlib move_base_msgs geometry_msgs nav_msgs sensor_msgs visualization_msgs std_msgs
                 tf2 tf2_ros tf2_geometry_msgs dynamic_reconfigure social_layer human_tracker)

# --- core: the DWA, critics and the global planner, no ROS (social_layer_core for grids/footprints) ----
file(GLOB DWA_SOCIAL_CORE_SRC CONFIGURE_DEPENDS src/core/*.cpp src/critics/*.cpp)
add_library(dwa_social_core ${DWA_SOCIAL_CORE_SRC})
# Headers of social_layer's core come through catkin_INCLUDE_DIRS; of its libraries only
# social_layer_core is linked, so the core (and its tests) never link roscpp.
target_include_directories(dwa_social_core PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(dwa_social_core social_layer_core)
set_target_properties(dwa_social_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
set(DWA_SOCIAL_CORE_LIBS dwa_social_core social_layer_core)

# --- ROS glue shared by the navigator and the nav_core adapter (the only roscpp translation units) -----
include_directories(include ${catkin_INCLUDE_DIRS})
add_library(dwa_social_ros src/ros/parameters.cpp src/ros/plan_transform.cpp src/ros/planner_reconfigure.cpp
                           src/ros/visualization.cpp)
target_link_libraries(dwa_social_ros ${DWA_SOCIAL_CORE_LIBS} ${catkin_LIBRARIES})
add_dependencies(dwa_social_ros ${PROJECT_NAME}_gencfg ${catkin_EXPORTED_TARGETS})

add_executable(navigator src/ros/navigator.cpp src/ros/navigator_node.cpp)
target_link_libraries(navigator dwa_social_ros ${DWA_SOCIAL_CORE_LIBS} ${catkin_LIBRARIES})
add_dependencies(navigator ${PROJECT_NAME}_gencfg ${catkin_EXPORTED_TARGETS})

# --- nav_core::BaseLocalPlanner adapter: only where the navigation stack exists ----------------------
find_package(nav_core QUIET)
find_package(costmap_2d QUIET)
find_package(pluginlib QUIET)
if(nav_core_FOUND AND costmap_2d_FOUND AND pluginlib_FOUND)
  message(STATUS "dwa_social: nav_core and costmap_2d found, building the nav_core::BaseLocalPlanner adapter")
  add_library(dwa_social_nav_core src/ros/dwa_social_planner_ros.cpp)
  target_include_directories(dwa_social_nav_core PRIVATE ${nav_core_INCLUDE_DIRS} ${costmap_2d_INCLUDE_DIRS}
                                                         ${pluginlib_INCLUDE_DIRS})
  target_link_libraries(dwa_social_nav_core dwa_social_ros ${DWA_SOCIAL_CORE_LIBS} ${costmap_2d_LIBRARIES}
                        ${nav_core_LIBRARIES} ${catkin_LIBRARIES})
  add_dependencies(dwa_social_nav_core ${PROJECT_NAME}_gencfg ${catkin_EXPORTED_TARGETS})
  install(TARGETS dwa_social_nav_core
    ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
    LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
else()
  message(STATUS "dwa_social: nav_core/costmap_2d not found, the nav_core adapter is not built")
endif()

# --- benchmark (not a test) ----------------------------------------------------------------------------
add_executable(bench_dwa bench/bench_dwa.cpp)
target_link_libraries(bench_dwa ${DWA_SOCIAL_CORE_LIBS})

# --- install -------------------------------------------------------------------------------------------
install(TARGETS dwa_social_core dwa_social_ros navigator bench_dwa
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES nav_core_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

file(GLOB DWA_SOCIAL_PY CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/ros/*.py)
if(DWA_SOCIAL_PY)
  catkin_install_python(PROGRAMS ${DWA_SOCIAL_PY} DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endif()

# --- tests ---------------------------------------------------------------------------------------------
if(CATKIN_ENABLE_TESTING)
  # Core unit tests: gtest, no ROS master, linked against the ROS-free cores only.
  file(GLOB DWA_SOCIAL_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/core/test_*.cpp)
  foreach(t ${DWA_SOCIAL_CORE_TESTS})
    get_filename_component(name ${t} NAME_WE)
    catkin_add_gtest(dwa_social_${name} ${t})
    target_compile_definitions(dwa_social_${name} PRIVATE DWA_SOCIAL_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../config")
    target_link_libraries(dwa_social_${name} ${DWA_SOCIAL_CORE_LIBS} ${GTEST_MAIN_LIBRARIES})
  endforeach()
  # ROS glue unit tests: gtest against dwa_social_ros (roscpp linked, no ROS master: TF through
  # social_layer's FakeBuffer, the generated reconfigure Config class).
  file(GLOB DWA_SOCIAL_GLUE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/ros_glue/test_*.cpp)
  foreach(t ${DWA_SOCIAL_GLUE_TESTS})
    get_filename_component(name ${t} NAME_WE)
    catkin_add_gtest(dwa_social_glue_${name} ${t})
    target_compile_definitions(dwa_social_glue_${name} PRIVATE DWA_SOCIAL_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../config")
    target_link_libraries(dwa_social_glue_${name} dwa_social_ros ${DWA_SOCIAL_CORE_LIBS} ${catkin_LIBRARIES}
                          ${GTEST_MAIN_LIBRARIES})
    add_dependencies(dwa_social_glue_${name} ${PROJECT_NAME}_gencfg ${catkin_EXPORTED_TARGETS})
  endforeach()
  find_package(rostest REQUIRED)
  file(GLOB DWA_SOCIAL_ROSTESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/ros/*.test)
  foreach(t ${DWA_SOCIAL_ROSTESTS})
    add_rostest(${t} DEPENDENCIES navigator)
  endforeach()
endif()
