# Personal-space social layer (social_layer::SocialLayer and the costmap_2d adapter
# social_layer::Costmap2DSocialLayer). Load it into the layer's namespace, e.g.
#   <rosparam command="load" file="$(find social_layer)/../config/social_layer.yaml" ns="costmap/social_layer"/>
# Every key is validated at startup; a bad value stops the node naming the key. All but people_topic are
# also live-tunable with dynamic_reconfigure (rqt_reconfigure).

# Whether the layer writes into the costmap. bool, default true.
enabled: true
# human_tracker/People topic, relative to the costmap's namespace. default "people".
people_topic: /people
# People whose header stamp is older than this are dropped (also when the clock jumps back by more).
# s, > 0, default 1.0.
keep_time: 1.0
# Plausibility: people farther than this from the robot (robot_base_frame in the costmap) are not drawn,
# counted, with a throttled warning (a diverged track or a unit error would stretch the update box over
# the whole costmap). m, > 0, default 50.
max_person_range: 50.0
# Plausibility: people faster than this are not drawn (their egg would cover the costmap: sigma_h =
# velocity_scale * speed), counted, with a throttled warning. m/s, > 0, default 5.0.
max_person_speed: 5.0
# Draw walkers (speed >= static_speed_threshold). false: standing people only, for the global costmap of a
# navigator whose local planner predicts the walkers (a walker's zone where he is at planning time is not
# where he will be when the robot gets there; drawn, it swings the route from side to side in a crowd).
# Skipped walkers are counted, not warned about. bool, default true.
draw_moving_people: true
# Cost at the person's centre. cost units, (0, 252], default 252 (the highest non-obstacle cost).
amplitude: 252.0
# Rounded costs below this are not written; also sets the extent of the update box. cost units,
# [1, amplitude], default 10.
cutoff: 10.0
# Standard deviation of the round Gaussian of a standing person (the paper calls it a variance).
# m, > 0, default 0.5.
sigma_static: 0.5
# Below this speed a person is standing (round Gaussian), above it walking (egg). m/s, >= 0, default 0.1.
static_speed_threshold: 0.1
# sigma_h = max(velocity_scale * speed, sigma_min): how far the egg reaches ahead per m/s. s, > 0, default 2.0.
velocity_scale: 2.0
# Lower bound of sigma_h. m, > 0, default 0.5.
sigma_min: 0.5
# sigma_s = side_ratio * sigma_h (sideways). ratio, > 0, default 2/3.
side_ratio: 0.6666666666666666
# sigma_r = rear_ratio * sigma_h (behind). ratio, > 0, default 0.5.
rear_ratio: 0.5
# Cells whose centre is within this distance of a person are lethal (254). m, >= 0, default 0.25.
body_radius: 0.25
