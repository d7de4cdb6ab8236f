<launch>
  <!-- Nodes on loopback unless the user set ROS_IP (a set ROS_HOSTNAME wins over ROS_IP anyway): ROS 1 has
       no authentication (README, "Security"). The master roslaunch starts follows the caller's own
       environment (`make demo` / `make test` set ROS_IP=127.0.0.1 through tools/ros_env.sh). -->
  <env name="ROS_IP" value="$(optenv ROS_IP 127.0.0.1)"/>
  <!-- make demo (foundation): costmap_node with a static map and the social layer; the demo script
       publishes a room map and two people and writes a PNG. rviz:=true opens the live view. -->
  <arg name="rviz" default="false"/>
  <arg name="output" default="$(dirname)/../out/costmap_demo.png"/>
  <node pkg="tf" type="static_transform_publisher" name="map_to_base_link" args="1 1 0 0 0 0 map base_link 50"/>
  <node pkg="social_layer" type="costmap_node" name="costmap" output="screen">
    <rosparam command="load" file="$(dirname)/../config/costmap_demo.yaml"/>
    <rosparam command="load" file="$(dirname)/../config/social_layer.yaml" ns="social_layer"/>
  </node>
  <node pkg="social_layer" type="costmap_demo" name="costmap_demo" output="screen" required="true"
        args="--output $(arg output)" unless="$(arg rviz)"/>
  <group if="$(arg rviz)">
    <node pkg="social_layer" type="costmap_demo" name="costmap_demo" output="screen" args="--output $(arg output) --timeout 3600 --keep-publishing"/>
    <node pkg="rviz" type="rviz" name="rviz" args="-d $(dirname)/../config/costmap_demo.rviz"/>
  </group>
</launch>
