# Thresholds of the social metrics of social_eval (run_scenarios, the episode recorder and the
# rostests). Mirrors social_eval.core.eval_params.EvalParams key for key; a unit test checks the
# defaults. Unknown keys or out-of-range values are refused with the key named. The personal-space
# model itself is read from config/social_layer.yaml (the same parameters the costmaps use).

# intrusion_cost_threshold: personal-space cost at the robot centre from which a step counts as a
# personal-space intrusion (the cost the social layer would put there, max over people; 254 inside a
# body radius). 64 = a quarter of the amplitude, reached 0.82 m from a standing person (sigma_static
# 0.5 m): 0.42 m between the robot's and the person's boundaries, the inner edge of Hall's personal
# zone. cost units, [1, 254]. Default 64.
intrusion_cost_threshold: 64.0
# discomfort_distance: a step whose robot-person boundary distance (centre distance - robot radius -
# person body radius, both from the scenario) is below this counts for the discomfort frequency.
# m, > 0. Default 0.2.
discomfort_distance: 0.2
# goal_tolerance: the robot's true (simulated) position must end this close to the goal for a
# success (the navigator's own xy_goal_tolerance is 0.15 m in odom). m, > 0. Default 0.3.
goal_tolerance: 0.3
# omega_deadband: commanded |omega| below this counts as straight, not as a sign, when counting
# omega sign flips. rad/s, >= 0. Default 0.05.
omega_deadband: 0.05
# stop_on_collision: end the episode at the first contact (wall, clutter or person). bool.
# Default true.
stop_on_collision: true
# time_limit: simulated seconds an episode may take; 0 = the scenario's time_limit. s, >= 0.
# Default 0.
time_limit: 0.0
# robot_collision_speed: a contact counts as the robot's (robot_collisions) when the robot drove faster
# than this at contact, or was moving toward the person, or touched a wall/clutter; a walker running
# into a robot standing still is a contact but not the robot's. m/s, > 0. Default 0.05.
robot_collision_speed: 0.05
# freeze_speed: below this speed (and below 0.1 rad/s) the robot counts as stopped for the freezing
# time: stopped while a collision-free way to the goal is open among the people present. m/s, > 0.
# Default 0.05.
freeze_speed: 0.05
# loop_angle, loop_window, loop_speed, loop_moving_fraction: a full-speed loop (the `loops` metric,
# social_eval.core.loops) is a window of at most loop_window in which the robot's true heading spans at
# least loop_angle while it drives faster than loop_speed in at least loop_moving_fraction of the
# samples. rad in [pi, 4 pi] (default 4.712 = 270 deg); s > 0 (default 12); m/s >= 0 (default 0.2);
# (0, 1] (default 0.7).
loop_angle: 4.71238898038469
loop_window: 12.0
loop_speed: 0.2
loop_moving_fraction: 0.7
