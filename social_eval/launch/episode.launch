<!-- One evaluation episode (run_scenarios starts one roslaunch of this per scenario, seed and variant):
     launch/sim_demo.launch headless plus the episode recorder, which sends the scenario's goal through
     the move_base action, records the ground truth to `output` and exits; being required, it ends the
     launch. -->
<launch>
  <arg name="scenario"/>
  <arg name="output" doc="episode trace (.npz) to write"/>
  <arg name="real_time_factor" default="2.0"/>
  <arg name="seed" default="-1"/>
  <arg name="social" default="true"/>
  <arg name="use_tracker" default="true"/>
  <arg name="eval_config" default="$(dirname)/../../config/social_eval.yaml"/>
  <arg name="cycle_time_topic" default="/navigator/cycle_time" doc="std_msgs/Float64 controller cycle durations (s); empty = not recorded"/>
  <arg name="latency_topic" default="/navigator/cmd_latency" doc="std_msgs/Float64 scan -> cmd_vel latencies (s); empty = not recorded"/>

  <include file="$(dirname)/../../launch/sim_demo.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="social" value="$(arg social)"/>
    <arg name="use_tracker" value="$(arg use_tracker)"/>
    <arg name="start_after"
         value="$(eval '/navigator /episode_recorder' + (' /leg_detector /fusion' if use_tracker else ''))"/>
  </include>

  <node pkg="social_eval" type="episode_recorder" name="episode_recorder" output="screen" required="true">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="output" value="$(arg output)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="social" value="$(arg social)"/>
    <param name="use_tracker" value="$(arg use_tracker)"/>
    <param name="eval_config" value="$(arg eval_config)"/>
    <param name="cycle_time_topic" value="$(arg cycle_time_topic)"/>
    <param name="latency_topic" value="$(arg latency_topic)"/>
    <!-- the fused tracks the navigator sees (judging contacts: was the person tracked?) -->
    <param name="tracked_topic" value="$(eval '/people' if use_tracker else '')"/>
  </node>
</launch>
