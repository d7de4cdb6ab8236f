# Training world for the leg detector: people among things that look like legs to a naive detector
# (chair and table legs, bins, box corners, wall edges). Run it through
# social_sim.core.training_data.leg_training_samples for labelled scans.
name: leg_training_clutter
description: Office 12 m x 10 m with a partition, chairs, tables, bins and boxes; 6 people walk or stand.
seed: 7
time_limit: 120.0
world:
  name: office_clutter
  walls:
    - rectangle: {center: [0.0, 0.0], size: [12.0, 10.0]}
    - polyline: [[-6.0, 1.0], [-2.5, 1.0], [-2.5, 2.2]]      # partition with a corner
    - segment: [[2.0, -5.0], [2.0, -2.5]]
  clutter:
    - chair: {center: [-4.0, -2.0], yaw: 0.3}
    - chair: {center: [-3.2, -2.4], yaw: -0.2}
    - chair: {center: [3.5, 2.5], yaw: 1.2}
    - chair: {center: [4.4, 3.2], yaw: 0.7, size: 0.5, leg_radius: 0.02}
    - table: {center: [-3.6, -3.4], size: [1.4, 0.8]}
    - table: {center: [4.0, 1.4], yaw: 0.4, size: [1.2, 0.7], leg_radius: 0.04}
    - bin: {center: [5.4, -4.4], radius: 0.15}
    - bin: {center: [-5.5, 4.4], radius: 0.2}
    - circle: {center: [0.5, 3.8], radius: 0.06, height: 1.2}     # coat stand pole: a leg look-alike
    - circle: {center: [-1.0, -4.2], radius: 0.05, height: 0.9}   # floor lamp
    - box: {center: [1.0, -4.3], size: [0.6, 0.4], yaw: 0.2, height: 0.5}
    - box: {center: [-5.3, -0.2], size: [0.5, 0.5], height: 0.8}
robot:
  start: [0.0, 0.0, 0.0]
pedestrians:
  - {id: 1, start: [-4.5, 3.5], speed: 1.1, loop: true, waypoints: [[4.5, 3.8], [4.5, -1.0], [-4.5, 3.5]]}
  - {id: 2, start: [5.0, -3.0], speed: 0.9, loop: true, waypoints: [[-1.0, -1.5], {point: [0.0, 2.5], wait: 4.0}, [5.0, -3.0]]}
  - {id: 3, start: [-1.5, 2.5], heading: -0.5, behaviour: scripted}
  - {id: 4, start: [2.5, 0.5], speed: 0.6, loop: true, waypoints: [[-2.0, -0.8], [2.5, 0.5]]}
  - {id: 5, start: [-4.8, -1.0], heading: 0.0, behaviour: scripted}
  - {id: 6, start: [3.0, -1.5], speed: 1.4, loop: true, waypoints: [[3.0, 4.2], [-0.5, 4.2], [3.0, -1.5]]}
