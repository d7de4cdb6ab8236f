# Sample move_base configuration using dwa_social's nav_core plugin (ROS Noetic/Melodic with the
# navigation stack; the plugin is not built on Debian, where the `navigator` node replaces move_base).
# Load into move_base's namespace:
#   <node pkg="move_base" type="move_base" name="move_base">
#     <rosparam command="load" file="$(find dwa_social)/../config/move_base_nav_core_sample.yaml"/>
#   </node>

# The local planner: dwa_social's DWA core behind nav_core::BaseLocalPlanner.
base_local_planner: dwa_social/DWASocialPlannerROS
# Any nav_core global planner works; global_planner/GlobalPlanner is the stock one.
base_global_planner: global_planner/GlobalPlanner
# Rate of computeVelocityCommands; also the control period of the dynamic window V_d. Hz.
controller_frequency: 10.0
planner_frequency: 1.0

# Same keys (and meaning) as the navigator's DWASocialPlannerROS block in config/navigator.yaml; every
# key is validated (unknown keys refused). Four adapter-only keys:
DWASocialPlannerROS:
  # nav_msgs/Odometry topic for the current (v, w). default "odom".
  odom_topic: odom
  # Older odom makes computeVelocityCommands fail (move_base then stops and recovers). s, > 0, default 0.5.
  odom_timeout: 0.5
  # human_tracker/People for the people prediction (predicted_social, passing critics, evasion): the same
  # topic as the local costmap's social layer. default "people".
  people_topic: people
  # People older than this (or from the future by more) are not predicted. s, > 0, default 1.0.
  people_timeout: 1.0
  max_vel_x: 0.5
  max_vel_theta: 1.0
  acc_lim_x: 1.0
  acc_lim_theta: 2.0
  sim_time: 1.7
  vx_samples: 6
  vth_samples: 20
  critics: [oscillation, heading, clearance, velocity, social, path, predicted_social, smoothness, passing, progress]
  heading: {scale: 0.5}
  clearance: {scale: 0.2}
  velocity: {scale: 1.0}
  social: {scale: 8.0}
  path: {scale: 0.6}
  xy_goal_tolerance: 0.15
  yaw_goal_tolerance: 0.2

# costmap_2d costmaps with social_layer's costmap_2d adapter for the personal space (see social_layer).
local_costmap:
  global_frame: odom
  robot_base_frame: base_link
  rolling_window: true
  width: 6.0
  height: 6.0
  resolution: 0.05
  update_frequency: 5.0
  robot_radius: 0.2
  footprint_padding: 0.05  # one cell: see config/navigator.yaml
  plugins:
    - {name: obstacle_layer, type: "costmap_2d::ObstacleLayer"}
    - {name: social_layer, type: "social_layer::Costmap2DSocialLayer"}
    - {name: inflation_layer, type: "costmap_2d::InflationLayer"}
  # Walkers are left to the planner's prediction (predicted_social), standing people drawn: as the
  # navigator's launch does (social_eval/launch/social_navigation.launch, draw_moving_people).
  social_layer: {draw_moving_people: false}
  inflation_layer:
    inflation_radius: 0.35
global_costmap:
  global_frame: map
  robot_base_frame: base_link
  update_frequency: 2.0
  robot_radius: 0.2
  footprint_padding: 0.05  # one cell: see config/navigator.yaml
  plugins:
    - {name: static_layer, type: "costmap_2d::StaticLayer"}
    - {name: social_layer, type: "social_layer::Costmap2DSocialLayer"}
    - {name: inflation_layer, type: "costmap_2d::InflationLayer"}
  social_layer: {draw_moving_people: false}
