# Sample move_base costmap configuration for a ROS Noetic robot WITH the navigation stack, using the
# costmap_2d adapter of the social layer (built only when costmap_2d is found; Debian's ROS has none).
# Load it into move_base:  <rosparam file="$(find ...)/move_base_social_layer_sample.yaml" command="load" ns="global_costmap"/>
# (and again with ns="local_costmap" plus rolling_window: true). The adapter's plugin type string is
#   social_layer::Costmap2DSocialLayer
# and it reads the same keys as config/social_layer.yaml under its own name.
plugins:
  - {name: static_layer,    type: "costmap_2d::StaticLayer"}
  - {name: obstacle_layer,  type: "costmap_2d::ObstacleLayer"}
  - {name: social_layer,    type: "social_layer::Costmap2DSocialLayer"}
  - {name: inflation_layer, type: "costmap_2d::InflationLayer"}
social_layer:
  enabled: true
  people_topic: /people
  keep_time: 1.0
  amplitude: 252.0
  cutoff: 10.0
  sigma_static: 0.5
  static_speed_threshold: 0.1
  velocity_scale: 2.0
  sigma_min: 0.5
  side_ratio: 0.6666666666666666
  rear_ratio: 0.5
  body_radius: 0.25
obstacle_layer:
  observation_sources: scan
  scan: {topic: /scan, data_type: LaserScan, marking: true, clearing: true, inf_is_valid: true}
inflation_layer:
  inflation_radius: 0.55
  cost_scaling_factor: 10.0
