cmake_minimum_required(VERSION 3.0.2)
project(social_common)

find_package(catkin REQUIRED)

# The social_common Python package lives in src/ (ROS-free helpers; see package.xml).
catkin_python_setup()

catkin_package()
