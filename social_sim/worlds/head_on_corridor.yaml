# A person walks towards the robot in a 3 m corridor; one of the two has to give way.
name: head_on_corridor
description: Corridor 20 m x 3 m; a person starts at the far end and walks towards the robot.
seed: 3
time_limit: 60.0
world:
  name: corridor_3m
  walls:
    - polygon: [[-1.0, -1.5], [19.0, -1.5], [19.0, 1.5], [-1.0, 1.5]]
robot:
  start: [0.0, 0.0, 0.0]
  goal: [16.0, 0.0, 0.0]
pedestrians:
  - id: 1
    start: [17.0, 0.1]
    heading: 3.1416
    behaviour: social_force
    speed: 1.1
    waypoints: [[-0.5, 0.0]]
