<!-- Built only where costmap_2d is installed (a ROS Noetic/Melodic robot). -->
<library path="lib/libsocial_layer_costmap_2d">
  <class type="social_layer::Costmap2DSocialLayer" base_class_type="costmap_2d::Layer">
    <description>The project's personal-space social layer as a costmap_2d plugin (same core code).</description>
  </class>
</library>
