# Paper scenario 2: a person walks across the robot's path and reaches it about when the robot does.
name: crossing_person
description: Hall 16 m x 10 m; robot drives +x along y = 0, a person crosses x = 5 m from -y to +y.
seed: 2
time_limit: 60.0
world:
  name: hall_16x10
  walls:
    - rectangle: {center: [5.0, 0.0], size: [16.0, 10.0]}
robot:
  start: [0.0, 0.0, 0.0]
  goal: [10.0, 0.0, 0.0]
pedestrians:
  - id: 1
    start: [5.0, -4.0]
    heading: 1.5708
    behaviour: social_force
    speed: 1.0
    start_time: 5.0
    waypoints: [[5.0, 4.0]]
