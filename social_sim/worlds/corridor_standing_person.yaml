# Paper scenario 1: a 2.4 m wide corridor with a person standing beside the robot's straight path.
name: corridor_standing_person
description: Corridor 20 m x 2.4 m; a person stands still 0.7 m left of the centre line at x = 8 m.
seed: 1
time_limit: 60.0
dt: 0.05
world:
  name: corridor
  walls:
    - polyline: [[-1.0, 1.2], [19.0, 1.2]]
    - polyline: [[-1.0, -1.2], [19.0, -1.2]]
    - segment: [[-1.0, -1.2], [-1.0, 1.2]]
    - segment: [[19.0, -1.2], [19.0, 1.2]]
robot:
  start: [0.0, 0.0, 0.0]
  goal: [16.0, 0.0, 0.0]
pedestrians:
  - id: 1
    start: [8.0, 0.7]
    heading: -1.5708          # facing the corridor centre
    behaviour: scripted       # does not step aside
