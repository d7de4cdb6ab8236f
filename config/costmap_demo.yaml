# costmap_node of `make demo`: a static map and the social layer (costmap_2d parameter names).
# Frame in which the costmap is kept. default "map".
global_frame: map
# Robot frame; the node waits (and warns) until global_frame -> robot_base_frame is in TF.
robot_base_frame: base_link
# Maximum age of the robot pose. s, default 0.3.
transform_tolerance: 0.5
# Costmap update rate. Hz, default 5.
update_frequency: 10.0
# Rate of ~costmap / ~costmap_updates / ~footprint. Hz, 0 = off, default 0.
publish_frequency: 5.0
# Publish the whole grid every time instead of updates. default false.
always_send_full_costmap: true
# Size (m) and resolution (m/cell) until the static map sets them; origin of cell (0,0) in m.
width: 8.0
height: 6.0
resolution: 0.05
origin_x: 0.0
origin_y: 0.0
# Keep the robot in the centre of a moving window. default false.
rolling_window: false
# Master default NO_INFORMATION (255) instead of FREE_SPACE (0). default false.
track_unknown_space: false
# Robot footprint: circle of robot_radius (m) unless `footprint: [[x, y], ...]` is given (then
# footprint_padding, m, grows it).
robot_radius: 0.25
# Layers, in update order.
plugins:
  - {name: static_layer, type: "social_layer::StaticLayer"}
  - {name: social_layer, type: "social_layer::SocialLayer"}
  - {name: inflation_layer, type: "social_layer::InflationLayer"}
static_layer:
  # nav_msgs/OccupancyGrid topic (latched). default "map".
  map_topic: /map
inflation_layer:
  # Inflate out to this distance from lethal cells. m, > 0, default 0.55.
  inflation_radius: 0.5
  # Exponential decay rate of the inflation cost. 1/m, >= 0, default 10.
  cost_scaling_factor: 10.0
