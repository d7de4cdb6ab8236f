# A group of three people standing in conversation (facing each other) next to the robot's path.
name: standing_group
description: Hall 12 m x 8 m; three people stand on a 0.6 m circle centred 1.1 m left of the path at x = 5 m.
seed: 5
time_limit: 60.0
world:
  name: hall_12x8
  walls:
    - rectangle: {center: [5.0, 0.0], size: [12.0, 8.0]}
robot:
  start: [0.0, 0.0, 0.0]
  goal: [10.0, 0.0, 0.0]
pedestrians:
  - {id: 1, start: [4.4, 1.1], heading: 0.0, behaviour: scripted}
  - {id: 2, start: [5.3, 1.62], heading: -2.0944, behaviour: scripted}
  - {id: 3, start: [5.3, 0.58], heading: 2.0944, behaviour: scripted}
