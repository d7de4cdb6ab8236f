# A slow walker ahead of the robot in the same direction: the robot has to overtake.
name: overtaking
description: Corridor 20 m x 3 m; a person walks +x at 0.35 m/s starting 3 m ahead of the robot.
seed: 4
time_limit: 60.0
world:
  name: corridor_3m
  walls:
    - polygon: [[-1.0, -1.5], [19.0, -1.5], [19.0, 1.5], [-1.0, 1.5]]
robot:
  start: [0.0, 0.0, 0.0]
  goal: [16.0, 0.0, 0.0]
pedestrian_params:
  speed_variation: 0.0      # keep the walker slow
pedestrians:
  - id: 1
    start: [3.0, 0.0]
    heading: 0.0
    behaviour: social_force
    speed: 0.35
    waypoints: [[18.5, 0.0]]
