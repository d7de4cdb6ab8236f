<library path="lib/libsocial_layer_plugins">
  <class type="social_layer::StaticLayer" base_class_type="social_layer::Layer">
    <description>Occupancy map (nav_msgs/OccupancyGrid) as costs, costmap_2d's StaticLayer rules.</description>
  </class>
  <class type="social_layer::ObstacleLayer" base_class_type="social_layer::Layer">
    <description>LaserScan marking and ray-trace clearing, costmap_2d's ObstacleLayer rules.</description>
  </class>
  <class type="social_layer::InflationLayer" base_class_type="social_layer::Layer">
    <description>costmap_2d's exponential inflation around lethal cells.</description>
  </class>
  <class type="social_layer::SocialLayer" base_class_type="social_layer::Layer">
    <description>Personal space of people (human_tracker/People): round Gaussian when standing, Kirby's egg when walking.</description>
  </class>
</library>
