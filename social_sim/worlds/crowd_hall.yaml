# Ten people criss-crossing a hall with two pillars (the benchmark world).
name: crowd_hall
description: Hall 20 m x 14 m with two pillars; 10 social-force walkers loop between far-apart waypoints.
seed: 6
time_limit: 120.0
world:
  name: hall_20x14
  walls:
    - rectangle: {center: [0.0, 0.0], size: [20.0, 14.0]}
  clutter:
    - box: {center: [-3.0, 3.0], size: [0.6, 0.6], height: 3.0}
    - box: {center: [3.0, -3.0], size: [0.6, 0.6], height: 3.0}
robot:
  start: [-8.0, 0.0, 0.0]
  goal: [8.0, 0.0, 0.0]
pedestrian_params:
  start_jitter: 0.2
pedestrians:
  - {id: 1, start: [-8.0, 5.0], speed: 1.2, loop: true, waypoints: [[8.0, -5.0], [-8.0, 5.0]]}
  - {id: 2, start: [8.0, 5.0], speed: 1.1, loop: true, waypoints: [[-8.0, -5.0], [8.0, 5.0]]}
  - {id: 3, start: [0.0, 6.0], speed: 1.3, loop: true, waypoints: [[0.0, -6.0], [0.0, 6.0]]}
  - {id: 4, start: [-9.0, 0.5], speed: 1.0, loop: true, waypoints: [[9.0, 0.5], [-9.0, 0.5]]}
  - {id: 5, start: [9.0, -1.5], speed: 1.2, loop: true, waypoints: [[-9.0, -1.5], [9.0, -1.5]]}
  - {id: 6, start: [-5.0, -6.0], speed: 0.9, loop: true, waypoints: [[5.0, 6.0], [-5.0, -6.0]]}
  - {id: 7, start: [5.0, -6.0], speed: 1.4, loop: true, waypoints: [[-5.0, 6.0], [5.0, -6.0]]}
  - {id: 8, start: [-2.0, 0.0], speed: 1.0, loop: true,
     waypoints: [{point: [6.0, 3.0], wait: 3.0}, {point: [-6.0, -3.0], wait: 2.0}]}
  - {id: 9, start: [6.5, 4.0], speed: 1.2, loop: true, waypoints: [[-6.5, 4.0], [-6.5, -4.0], [6.5, -4.0], [6.5, 4.0]]}
  - {id: 10, start: [2.0, 2.0], speed: 0.8, behaviour: social_force}   # stands, steps aside when pushed
