# navigator (dwa_social): Debian's stand-in for move_base. Load into the node's private namespace:
#   <rosparam command="load" file="$(dirname)/../config/navigator.yaml"/>
# Every key is validated at startup; a bad or unknown key stops the node naming it (exit 1).

# --- navigator --------------------------------------------------------------------------------------
# DWA control rate; also the control period of the dynamic window V_d. Hz, [0.1, 100], default 10.
controller_frequency: 10.0
# cmd_vel rate between DWA cycles: each command is reached by a linear ramp from the previous one
# (a first-order hold; stops are never ramped). Hz, a whole multiple (1-20x) of controller_frequency
# (= controller_frequency holds each command for the period), default 20 (the tuning suites' angular
# jerk a third lower than holding: see dwa_social/README.md).
smoothing_frequency: 20.0
# Global replanning rate (also replans at once when the path becomes blocked). Hz, >= 0 (0 = only on
# a new goal or a blocked path), default 1.0.
planner_frequency: 1.0
# odom (nav_msgs/Odometry on `odom`) older than this stops the robot. s, > 0, default 0.5.
odom_timeout: 0.5
# scan (sensor_msgs/LaserScan on `scan`) older than this stops the robot. s, >= 0 (0 = no scan
# watchdog), default 0.5.
scan_timeout: 0.5
# local costmap not updated for this long (or a layer not current) stops the robot. s, > 0, default 1.0.
costmap_timeout: 1.0
# Time without a valid velocity command before the goal is aborted. s, > 0, default 5.0.
controller_patience: 5.0
# Time without a global plan before the goal is aborted. s, > 0, default 5.0.
planner_patience: 5.0
# Publish ~candidate_trajectories (only when someone subscribes). bool, default true.
publish_candidates: true
# human_tracker/People topic (resolved in the node's namespace) whose people the DWA predicts with
# constant velocity; use the same topic as the local costmap's social layer. default "people".
people_topic: people
# People whose message stamp is older than this (or in the future by more) are not predicted. s, > 0,
# default 1.0.
people_timeout: 1.0
# People watchdog: once a People message has arrived on people_topic, none for this long stops the robot
# (zero cmd_vel, "navigator: watchdog"), as stale odom or scan do: the tracker died or hangs and the robot
# would drive blind to people. human_tracker's fusion publishes at >= min_publish_rate_hz (5 Hz) also
# when it sees nobody. Before the first message nothing is checked (a navigator without a tracker). s,
# >= 0 (0 = off), default 0.5.
people_watchdog_timeout: 0.5
# Replanning hysteresis: a new global plan replaces the followed one only when it saves more than this
# fraction of what the followed plan's remaining cost (on the same costmap) exceeds the straight-line
# distance robot -> goal (no plan can cost less), or when the followed one is blocked; the robot does
# not swing between near-equal routes around people, yet takes the detour when a person steps onto a
# long straight plan. fraction, [0, 1), default 0.5.
replan_hysteresis: 0.5
# A tracked person this close to the goal (centre to goal) blocks it. When the global planner cannot
# reach the goal and a person blocks it, or any person is tracked (a body can close the only route, a
# person standing in a door), the robot waits (zero command, not a failure) instead of aborting after
# planner_patience, and replans at planner_frequency. m, >= 0 (0 = only the route test), default 0.8.
blocked_goal_radius: 0.8
# How long the robot waits while people block the goal or the route before the goal is aborted. s, > 0,
# default 60.
people_blocked_patience: 60.0
# Making room: after this long of such a wait (and again this long after each make-room drive), with a
# tracked person nearer than make_room_distance, the robot drives to a point farther from everybody and
# waits there (a walker who waits for the robot to leave his way, the robot waiting for him: both would
# stand until people_blocked_patience). s, >= 0 (0 = never), default 3.0.
make_room_after: 3.0
# Making room drives until the nearest person is this far (centre to centre). m, > 0, default 2.5.
make_room_distance: 2.5

# --- DWA local planner (same keys as the nav_core plugin dwa_social/DWASocialPlannerROS) -------------
DWASocialPlannerROS:
  # Lowest forward speed sampled; negative allows reversing. m/s, <= max_vel_x, default 0.0.
  min_vel_x: 0.0
  # Highest forward speed (V_s). m/s, > 0, default 0.5. Live-tunable.
  max_vel_x: 0.5
  # Highest turn rate, |w| <= this (V_s). rad/s, > 0, default 1.0. Live-tunable.
  max_vel_theta: 1.0
  # Speed-up limit for V_d. m/s^2, > 0, default 1.0.
  acc_lim_x: 1.0
  # Angular speed-up limit for V_d. rad/s^2, > 0, default 2.0.
  acc_lim_theta: 2.0
  # Braking limit for V_d and the admissibility v <= sqrt(2 dist decel_lim_x). m/s^2, > 0, default 1.0.
  decel_lim_x: 1.0
  # Angular braking limit for V_d and |w| <= sqrt(2 dist decel_lim_theta). rad/s^2, > 0, default 2.0.
  decel_lim_theta: 2.0
  # Rollout horizon. s, (0, 30], default 1.7. Live-tunable.
  sim_time: 1.7
  # Largest translation between simulated poses. m, > 0, default 0.025.
  sim_granularity: 0.025
  # Largest rotation between simulated poses. rad, > 0, default 0.1.
  angular_sim_granularity: 0.1
  # Largest time between simulated poses (nav2 DWB's time_granularity): a standing or slow trajectory
  # gets a pose every this many s, so predicted_social sees a walker passing through the robot between
  # two poses (standing still has one pose, at sim_time). s, >= 0, 0 = off (distance and angle only, as
  # base_local_planner), default 0: 0.1 did not help on the crowd tuning worlds (dwa_social/README.md).
  time_granularity: 0.0
  # Samples of v across the window. count, [1, 1000], default 6. Live-tunable.
  vx_samples: 6
  # Samples of w across the window. count, [1, 1000], default 20. Live-tunable.
  vth_samples: 20
  # The critics scored, by name, in scoring order (DWB's `critics`): drop one to switch it off, reorder
  # them, add none but these (an unknown name is a startup error naming it). Each critic's weight is its
  # `<critic>/scale`, its own parameters `<critic>/<param>`. Default: all ten in this order (the rows of
  # ~critic_scores). The scales are live-tunable by dynamic_reconfigure under their legacy flat names
  # `<critic>_weight` (cfg/DWASocial.cfg), which are also read when `<critic>/scale` is absent.
  critics: [oscillation, heading, clearance, velocity, social, path, predicted_social, smoothness, passing, progress]
  oscillation:
    # After a sign flip of v or w, flipping back is refused until the robot moved this far. m, > 0,
    # default 0.05.
    reset_dist: 0.05
    # ... or turned this far. rad, > 0, default 0.2.
    reset_angle: 0.2
  heading:
    # alpha: heading, 180 deg - angle to the carrot at the predicted pose. >= 0, default 0.5. Live-tunable.
    scale: 0.5
    # Heading target this far along the global plan (or the goal when nearer). m, > 0, default 1.0.
    carrot_distance: 1.0
    # Line-of-sight carrot: aim at the farthest point up to carrot_distance along the plan that the
    # footprint can reach in a straight line (checked every half cell against the local costmap), not at a
    # carrot behind a corner (a door's jamb reached at an angle), whose straight line points into the
    # jamb. bool, default true since session 15 (with social/count_wall_halo false; dwa_social/README.md,
    # "Session 15").
    line_of_sight: true
    # Loop guard: a forward trajectory whose end faces farther than this from the route's direction (robot ->
    # heading target, seen from the robot), and farther than the robot faces now, is rejected: no full-speed
    # loops among people. Turning in place, reversing and arcing back toward the route are always allowed,
    # nothing is refused within 0.05 m of the target, and an evasion of a walker may still take such a
    # trajectory. rad, [0, pi), 0 = off, default 2.0 (115 deg; session 14).
    max_angle: 2.0
  clearance:
    # beta: dist, clearance to the nearest lethal cell along the trajectory. >= 0, default 0.2. Live-tunable.
    scale: 0.2
  velocity:
    # gamma: forward speed. >= 0, default 1.0. Live-tunable.
    scale: 1.0
  social:
    # delta: social cost (per pose the centre cell's cost below 253, or a higher non-inflation cost below 253
    # under the footprint, i.e. a personal space; x time, summed over the trajectory), subtracted. >= 0,
    # default 8.0. Live-tunable.
    scale: 8.0
    # Social term normalised by max(largest among candidates, this): keeps small costs small. cost*s,
    # >= 0, default 150.
    norm_floor: 150.0
    # Does the centre cell's wall halo (a cost the local costmap's inflation explains at its distance to
    # the nearest lethal cell) count as social cost? true: every cost below 253 at the centre counts, so a
    # wall's halo weighs like a personal space at this critic's weight; false: only costs the inflation
    # does not explain (personal spaces), walls being the clearance critic's. bool, default false since
    # session 15 (with heading/line_of_sight true: 121 against 115 successes on fresh tuning worlds;
    # dwa_social/README.md, "Session 15").
    count_wall_halo: false
  path:
    # epsilon: distance of the predicted pose to the global plan, subtracted. >= 0, default 0.6. Live-tunable.
    scale: 0.6
    # Path term normalised by max(largest among candidates, this). m, >= 0, default 0.5.
    norm_floor: 0.5
  predicted_social:
    # zeta: predicted social cost: every tracked person advanced (constant velocity) to the time of each
    # rollout pose, its personal-space cost there (the social layer's model and parameters, read from the
    # local costmap's social layer) x dt, summed; subtracted. Also rejects trajectories that come within
    # body_radius + predicted_social_margin of a predicted person. >= 0 (0 = off, no rejection either),
    # default 8.0. Live-tunable.
    scale: 8.0
    # Predicted social term normalised by max(largest among candidates, this). cost*s, >= 0, default 150.
    norm_floor: 150.0
    # The egg's velocity_scale around each predicted position (sigma_h = max(velocity_scale * speed,
    # sigma_min); sigma_s, sigma_r in proportion). The prediction already moves the walker along the
    # rollout, so the paper's 2 s egg around every predicted position counted his future twice: a 1.2 m/s
    # walker's egg reached 6 m ahead of where he would be. 0 = the social layer's velocity_scale. s,
    # >= 0, default 1.0.
    velocity_scale: 1.0
  smoothness:
    # eta: smoothness, the cost of reversing the turn direction: max(0, -w * sign(w_ref)) (rad/s), w_ref the
    # last commanded w with |w| >= 0.05 (kept through up to 10 commands nearer zero; 0 after that: no cost).
    # Subtracted; normalised by max(largest, acc_lim_theta / controller_frequency). Damps the sign flips of w.
    # >= 0, default 0.5, 0 = off.
    scale: 0.5
  passing:
    # kappa: passing side, keep to the right of an oncoming person (walking against the robot's heading):
    # sum over the poses in front of the predicted person of max(0, passing_offset - offset to the person's
    # left) x dt (m*s), subtracted; normalised by max(largest, passing_offset x sim_time). Oncoming: walking
    # at >= 0.3 m/s more than 120 deg against the robot's heading, ahead of it. Where the costmap leaves
    # no room on the person's left (body_radius + predicted_social_margin + robot radius beside his line)
    # but does on his right, his right is asked for instead. >= 0, default 2.5, 0 = off.
    scale: 2.5
    # Wanted lateral offset of the robot centre to the left of an oncoming person (the robot's right side
    # when they face each other). m, (0, 10], default 1.0.
    offset: 1.0
  progress:
    # Progress (lambda): advance of the trajectory's end along the global plan (m, negative when it falls
    # back), added to G; normalised by max(largest |progress|, norm_floor). With a small
    # velocity/scale it makes slowing down beat driving circles when people block the way. >= 0
    # (0 = off), default 0 (off: see dwa_social/README.md).
    scale: 0.0
    # m, >= 0, default 0.25.
    norm_floor: 0.25
  # Distance to the goal that counts as reached. m, > 0, default 0.15.
  xy_goal_tolerance: 0.15
  # Yaw error that counts as reached. rad, (0, pi], default 0.2.
  yaw_goal_tolerance: 0.2
  # Once within xy_goal_tolerance, only rotate in place (never drive off again). bool, default true.
  latch_xy_goal_tolerance: true
  # In-place rotation at the goal: w = rotate_gain * yaw error, then limited. 1/s, > 0, default 1.5.
  rotate_gain: 1.5
  # dist when no obstacle is nearer (Fox's "large constant"). m, > 0, default 1.0.
  clearance_max: 1.0
  # NO_INFORMATION cells and poses off the local costmap stop a trajectory. bool, default true.
  unknown_is_lethal: true
  # People are extrapolated at most this long after their stamp (age + rollout time); later poses are not
  # scored by the predicted social critic. s, (0, 60], default 3.0.
  prediction_horizon: 3.0
  # Clearance added to the person's body_radius (and the robot's circumscribed radius) below which a
  # trajectory is rejected by predicted_social. m, >= 0, default 0.1.
  predicted_social_margin: 0.1
  # When every trajectory is rejected and a tracked person is within this distance of the robot (or a
  # rejection is predicted_social's), the robot stops and waits (status waiting_for_people): not counted
  # against controller_patience. m, >= 0, default 2.0, 0 = never wait (abort after controller_patience).
  yield_distance: 2.0
  # Angular jerk limit of the command: each cycle the sampled w stays within the window the last two
  # commands' angular acceleration allows (its change <= jerk_lim_theta x control period), unless that
  # leaves no admissible trajectory (then the whole dynamic window is sampled). rad/s^3, >= 0 (0 = off),
  # default 0 (off: see dwa_social/README.md, "Tried on the dev suite").
  jerk_lim_theta: 0.0
  # Command hysteresis: the best trajectory keeping the last commanded turn rate wins unless another scores
  # more than this higher (objective G: the weighted sum of the normalised critic terms). Near-ties between
  # neighbouring turn rates then no longer flip the command for one cycle: the robot commits to a turn
  # (dev suite: 26/27 against 22/27 without). G units, >= 0 (0 = off), default 0.02.
  command_hysteresis: 0.02
  # Evasion: when the chosen command (or standing still) would let a person, predicted with constant
  # velocity, come within body_radius + predicted_social_margin + the robot's radius, take instead the
  # trajectory refused by nothing but predicted_social (no obstacle, admissible) that keeps the largest
  # predicted distance, if it keeps >= 0.05 m more: the robot gets out of the way of a walker who will
  # not yield (an inattentive overtaker) instead of stopping in its line. Needs
  # predicted_social/scale > 0. bool, default true.
  evade_people: true
  # How far ahead the evasion judges predicted distances, each trajectory continued straight past its
  # rollout (3 s: a walker closing at 1 m/s is seen 3 s before contact, not sim_time's 1.7 s). s, [0, 60],
  # 0 = the rollout only; default 3 (head_on tuning seeds 3 and 5: 24/24 against 19/24 with 0, the robot
  # steps aside instead of standing in an inattentive walker's line; see dwa_social/README.md).
  evasion_look_ahead: 3.0
  # The evasion may also back away at up to this speed: a walker crossing just in front of a robot that
  # stands or creeps, where every forward way out leads across his path. Reversing trajectories must be
  # free of the footprint and admissible like the others (the 360 deg LiDAR sees behind). m/s, [0, 2],
  # 0 = forward only; default 0; within the base's reverse limit (social_sim: 0.2).
  evasion_reverse_speed: 0.0
  # The evasion samples each trajectory's predicted distances at least this often, between rollout poses
  # farther apart in time (standing still is one pose at sim_time: a walker crossing through the robot
  # before then is missed). s, [0, 10], 0 = at the poses only; default 0 (0.1: session 10, more successes
  # and fewer contacts but more of them the robot's; session 15, 121 against 115 successes and 3 against 4
  # robot's, tied with the new defaults, which won on fewer robot's contacts; see dwa_social/README.md).
  evasion_time_step: 0.0
  # Hysteresis of the evasion: once evading, the robot returns to the normal command only when that keeps
  # every predicted person beyond the too-close distance + this margin (starting an evasion is unchanged).
  # m, [0, 2], 0 = none; default 0 (the evasion flaps: of 155 evasions on session 14's tuning worlds, 78
  # lasted one control cycle; 0.2 steadied it in session 15 but won fewer episodes; dwa_social/README.md).
  evasion_release_margin: 0.0
  # Social speed limit (V_s near people): the forward speed limit falls linearly with the centre distance
  # to the nearest tracked person ahead (not behind the robot), from max_vel_x at people_slow_distance to
  # people_slow_speed at contact (robot circumscribed radius + body_radius). m, [0, 20], 0 = off, default 0.
  people_slow_distance: 0.0
  # The forward limit at contact distance. m/s, >= 0, default 0.2.
  people_slow_speed: 0.2
  # Stall relaxation: while following a plan the robot commanded |v| < 0.05 m/s for this long (standing
  # at the edge of a standing group's personal space, every forward trajectory costing more than it
  # earns), the weights of social, predicted_social and passing are scaled by stall_relax_factor, again
  # after each further stall_time, down to stall_min_scale; restored once the robot moved
  # stall_resume_distance (or a new goal). Bodies, predicted_social's body + margin rejection and
  # admissibility stay. Not while waiting for people (every trajectory refused) nor with a person on the
  # goal (blocked_goal_radius). s, >= 0 (0 = off), default 5.0.
  stall_time: 5.0
  # (0, 1), default 0.5.
  stall_relax_factor: 0.5
  # The floor of that scale. 0.125 (three halvings) left the robot standing at doors beside standing people:
  # the social term is normalised by the largest among the candidates, so at x0.125 the best moving
  # trajectory still scored below standing still (session 12, fresh doorway tuning worlds: 4 freezes of 40+ s
  # ended by 0.03125). (0, 1], default 0.03125 (five halvings, reached after 25 s of standing).
  stall_min_scale: 0.03125
  # m, > 0, default 0.5.
  stall_resume_distance: 0.5
  # Its moving form: following a plan this long without the length left along the global plan falling
  # stall_progress_distance below its last mark (the robot loops among walkers whose personal spaces
  # sweep the room) also relaxes one step (x stall_relax_factor, same floor), again after each further
  # stall_progress_time; each later stall_progress_distance of progress undoes one step. Multiplies with
  # the standstill form; same exceptions. Off: 8 s gave 3/12 -> 6/12 on a crowd dev set but nothing on
  # the held-out suite (crowd_hall 7/17 as before; dwa_social/README.md, session 6). s, >= 0 (0 = off),
  # default 0.
  stall_progress_time: 0.0
  # m, > 0, default 0.5.
  stall_progress_distance: 0.5
  # Back-up recovery: while following a plan the robot commanded |v| < 0.05 m/s and every forward
  # trajectory (v >= 0.05 m/s) ran into an obstacle that is not a tracked person's body (a jamb it reached
  # at an angle, a corner) for this long, it backs up straight at back_up_speed for back_up_distance, each
  # cycle only while the reversing rollout is free of the footprint, admissible and keeps predicted people
  # beyond body_radius + predicted_social_margin; then it plans again (nav2's BackUp behaviour). s, >= 0
  # (0 = off), default 0: 2.0 did not pass its rule on the tuning worlds (session 13, dwa_social/README.md;
  # it fired in 2 of 63 episodes and did not get the robot through the door in either).
  back_up_after: 0.0
  # m, (0, 5], default 0.3.
  back_up_distance: 0.3
  # m/s, (0, 2], default 0.1; within the base's reverse limit (social_sim: 0.2).
  back_up_speed: 0.1
  # Back-ups per goal. count, [1, 1000], default 3.
  back_up_max: 3

# --- global planner (A* over the global costmap) ---------------------------------------------------------
global_planner:
  # Cost of a free step (per cell length). > 0, default 50.
  neutral_cost: 50.0
  # Weight of the cell cost (0..252): step cost = length * (neutral_cost + cost_factor * cost) /
  # neutral_cost. >= 0, default 0.8.
  cost_factor: 0.8
  # Plan through NO_INFORMATION cells. bool, default false.
  allow_unknown: false
  # Straighten the 8-connected grid path: runs replaced by straight segments that cross no blocked cell
  # and cost no more with the step cost above (string pulling), so the robot does not follow a
  # staircase (fewer turn reversals). bool, default true.
  shortcut_path: true

# --- global costmap: the static map, people and inflation, in `map` ------------------------------------
global_costmap:
  # Frame of the costmap. default "map".
  global_frame: map
  # Robot frame (pose from TF). default "base_link".
  robot_base_frame: base_link
  # Maximum age of the robot pose. s, default 0.3.
  transform_tolerance: 0.5
  # Costmap update rate. Hz, default 5.
  update_frequency: 2.0
  # Rate of ~global_costmap/costmap for rviz. Hz, 0 = off, default 0.
  publish_frequency: 0.5
  # Size until the static map sets it. m; resolution m/cell; origin of cell (0, 0) in m.
  width: 10.0
  height: 10.0
  resolution: 0.05
  origin_x: 0.0
  origin_y: 0.0
  # The global costmap is fixed in the map frame. default false.
  rolling_window: false
  # Unknown map cells are NO_INFORMATION (the planner avoids them). default false.
  track_unknown_space: true
  # Robot footprint: circle of robot_radius (m) unless `footprint: [[x, y], ...]` is given.
  robot_radius: 0.2
  # Grows the footprint (circle or polygon, as costmap_2d does) for the collision test and the inscribed
  # radius of the inflation. One cell: a wall's face lies anywhere in its lethal cell and the robot's
  # centre anywhere in its own, so the centre-cell test of a round robot is exact only to ~a cell; without
  # it the body overlapped a door jamb by 3-4 cm (gtest PaddingTheRoundFootprintByACell...). m, >= 0,
  # default 0.01.
  footprint_padding: 0.05
  # Layers in update order; the social layer is here so the route keeps away from people.
  plugins:
    - {name: static_layer, type: "social_layer::StaticLayer"}
    - {name: social_layer, type: "social_layer::SocialLayer"}
    - {name: inflation_layer, type: "social_layer::InflationLayer"}
  static_layer:
    # nav_msgs/OccupancyGrid topic (latched). default "map".
    map_topic: /map
  social_layer:
    # human_tracker/People topic. default "people".
    people_topic: /people
  inflation_layer:
    # Inflate out to this distance from lethal cells. m, > 0, default 0.55.
    inflation_radius: 0.55
    # Exponential decay of the inflation cost. 1/m, >= 0, default 10.
    cost_scaling_factor: 10.0

# --- local costmap: a rolling window around the robot in `odom` --------------------------------------
local_costmap:
  # Frame of the costmap (odom: smooth, drifts slowly). default "map".
  global_frame: odom
  # Robot frame. default "base_link".
  robot_base_frame: base_link
  # Maximum age of the robot pose. s, default 0.3.
  transform_tolerance: 0.5
  # Costmap update rate (>= controller_frequency / 2 keeps costmap_timeout happy). Hz, default 5.
  update_frequency: 5.0
  # Rate of ~local_costmap/costmap for rviz. Hz, 0 = off, default 0.
  publish_frequency: 2.0
  # Window size (m) and resolution (m/cell); the window follows the robot.
  width: 6.0
  height: 6.0
  resolution: 0.05
  rolling_window: true
  # Cells never seen are free (the static layer still marks walls). default false.
  track_unknown_space: false
  robot_radius: 0.2
  footprint_padding: 0.05
  plugins:
    - {name: static_layer, type: "social_layer::StaticLayer"}
    - {name: obstacle_layer, type: "social_layer::ObstacleLayer"}
    - {name: social_layer, type: "social_layer::SocialLayer"}
    - {name: inflation_layer, type: "social_layer::InflationLayer"}
  static_layer:
    map_topic: /map
  obstacle_layer:
    # Sensors feeding the layer (names of the sub-namespaces below).
    observation_sources: scan
    # Only returns nearer than this mark obstacles. m, default 2.5.
    obstacle_range: 2.5
    # Rays clear free space out to this range. m, default 3.0.
    raytrace_range: 3.0
    scan:
      # sensor_msgs/LaserScan topic.
      topic: /scan
      data_type: LaserScan
      marking: true
      clearing: true
      # +inf = no return within range_max (REP 117; social_sim and the LD19 driver): clear the ray to
      # raytrace_range. Without it, cells a person left on a side with no wall within range_max (a long
      # corridor) are never cleared and the robot stays blocked by the stale marks.
      inf_is_valid: true
  social_layer:
    people_topic: /people
  inflation_layer:
    # Narrower than the global one: the DWA's clearance term already keeps distance from walls, and
    # the social term should see personal space rather than wall halos. m, > 0, default 0.55.
    inflation_radius: 0.35
    cost_scaling_factor: 10.0
