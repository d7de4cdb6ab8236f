<!-- The whole system in the built-in simulated world:
       social_sim (clock, TF, /odom, /scan, /map, /camera_people = camera emulation, /sim/* ground truth)
       -> human_tracker leg_detector (/scan -> /legs) + fusion (/legs + /camera_people -> /people, odom)
       -> dwa_social navigator (action move_base, cmd_vel) with the social layer in both costmaps.
     roslaunch launch/sim_demo.launch scenario:=$(rospack find social_sim)/worlds/crossing_person.yaml rviz:=true
     Send a goal with rviz's "2D Nav Goal" (move_base_simple/goal) or the move_base action;
     social_eval's run_scenarios sends the scenario's goal and records the episode.
     With rviz:=true the people stand at their start until that goal (hold_people_until_goal), so a
     crossing person crosses in front of the robot however long the user takes to give the goal.
     The simulator starts (through social_eval's start_gate) only once the nodes in `start_after` are
     registered, so a scenario's timing does not depend on how long the others take to load. -->
<launch>
  <!-- Nodes on loopback unless the user set ROS_IP (a set ROS_HOSTNAME wins over ROS_IP anyway): ROS 1 has
       no authentication (README, "Security"). The master roslaunch starts follows the caller's own
       environment (`make demo` / `make test` set ROS_IP=127.0.0.1 through tools/ros_env.sh). -->
  <env name="ROS_IP" value="$(optenv ROS_IP 127.0.0.1)"/>
  <arg name="scenario" default="$(find social_sim)/worlds/corridor_standing_person.yaml" doc="scenario YAML"/>
  <arg name="real_time_factor" default="1.0" doc="simulated s per wall s; 0 = as fast as possible"/>
  <arg name="seed" default="-1" doc="random seed; -1 = the scenario's"/>
  <arg name="social" default="true" doc="false: the social layer is disabled in both costmaps (ablation)"/>
  <arg name="draw_moving_people" default="false"
       doc="true: the navigator's costmaps draw walkers' eggs too; false: standing people only, walkers left to the DWA's prediction"/>
  <arg name="use_tracker" default="true"
       doc="false: no leg detector / fusion; the social layer draws the ground truth /sim/people"/>
  <arg name="rviz" default="false" doc="open rviz with config/sim_demo.rviz"/>
  <arg name="start_after" default="$(eval '/navigator /leg_detector /fusion' if use_tracker else '/navigator')"
       doc="nodes that must be registered before the simulator (the clock) starts"/>
  <arg name="exit_at_time_limit" default="false" doc="stop the simulator at the scenario's time limit"/>
  <arg name="hold_people_until_goal" default="$(arg rviz)"
       doc="people stand at their start until the first goal (move_base/goal or move_base_simple/goal); their
            script times count from it. Default: on with rviz, off headless (run_scenarios, rostests, soak)"/>
  <arg name="fault_injection" default="false"
       doc="true (social_eval's faults, fault_injection.test): the simulator publishes its sensors on sim/raw/{scan,odom,camera_people}
            and one social_eval fault_relay per topic forwards them to scan, odom, camera_people, so each sensor
            driver can be killed alone; the relays, leg_detector and fusion respawn (respawn_delay)"/>
  <arg name="respawn_delay" default="1.0" doc="wall s before a killed respawning node is restarted (fault_injection)"/>

  <param name="/use_sim_time" value="true"/>

  <node pkg="social_sim" type="simulator" name="simulator" output="screen" required="true"
        launch-prefix="rosrun social_eval start_gate $(arg start_after) --">
    <rosparam command="load" file="$(find social_sim)/config/simulator.yaml"/>
    <param name="scenario" value="$(arg scenario)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="exit_at_time_limit" value="$(arg exit_at_time_limit)"/>
    <param name="hold_people_until_goal" value="$(arg hold_people_until_goal)"/>
    <remap if="$(arg fault_injection)" from="scan" to="sim/raw/scan"/>
    <remap if="$(arg fault_injection)" from="odom" to="sim/raw/odom"/>
    <remap if="$(arg fault_injection)" from="camera_people" to="sim/raw/camera_people"/>
  </node>

  <!-- Stand-ins for the sensor drivers (LD19, base, camera detector): killable one at a time. -->
  <group if="$(arg fault_injection)">
    <node pkg="social_eval" type="fault_relay" name="scan_driver" respawn="true" respawn_delay="$(arg respawn_delay)">
      <remap from="in" to="sim/raw/scan"/>
      <remap from="out" to="scan"/>
    </node>
    <node pkg="social_eval" type="fault_relay" name="odom_driver" respawn="true" respawn_delay="$(arg respawn_delay)">
      <remap from="in" to="sim/raw/odom"/>
      <remap from="out" to="odom"/>
    </node>
    <node pkg="social_eval" type="fault_relay" name="camera_driver" respawn="true" respawn_delay="$(arg respawn_delay)">
      <remap from="in" to="sim/raw/camera_people"/>
      <remap from="out" to="camera_people"/>
    </node>
  </group>

  <include if="$(arg use_tracker)" file="$(dirname)/human_tracker.launch">
    <arg name="use_pose_detector" value="false"/>  <!-- the simulator emulates its /camera_people -->
    <arg name="scan_topic" value="scan"/>
    <arg name="camera_people_topic" value="camera_people"/>
    <arg name="people_topic" value="people"/>
    <arg name="fixed_frame" value="odom"/>
    <arg name="respawn" value="$(arg fault_injection)"/>
    <arg name="respawn_delay" value="$(arg respawn_delay)"/>
  </include>

  <include file="$(find social_eval)/launch/social_navigation.launch">
    <arg name="social" value="$(arg social)"/>
    <arg name="people_topic" value="$(eval '/people' if use_tracker else '/sim/people')"/>
    <arg name="markers" value="$(arg rviz)"/>
    <arg name="draw_moving_people" value="$(arg draw_moving_people)"/>
  </include>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(dirname)/../config/sim_demo.rviz"/>
</launch>
