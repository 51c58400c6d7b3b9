format: flexroute-scenario/1
name: all-keys
description: every key of the format
bounds: {min: [-20, -100, -100], max: [420, 200, 100]}
obstacles:
  - box: {center: [100, 50, -60], size: [4, 300, 80], rotation: {axis: [0, 0, 1], angle_deg: 30}}
  - sphere: {center: [200, 0, 50], radius: 10}
  - cylinder: {center: [250, 0, 0], axis: [0, 1, 0], radius: 5, length: 40}
  - torus: {center: [300, 0, 0], axis: [1, 0, 0], major_radius: 20, minor_radius: 10}
  - mesh: {file: parts/engine.stl, scale: 1.0, translation: [1, 2, 3], rotation: {axis: [1, 1, 0], angle_deg: 45}}
component:
  radius: 5
  clearance: 0.5
  min_bend_radius: 40
  bend_radii: [40, 60]
  min_straight_length: 10
  material: {bending_stiffness: 0.48, torsional_stiffness: 0.37, axial_stiffness: 4.0e3, shear_stiffness: 1.5e3, mass_per_length: 0.49}
  preformed: false
start: {position: [0, 0, 0], direction: [1, 0, 0]}
goal: {position: [400, 0, 0], direction: [1, 0, 0]}
routing:
  grid_spacing: 10
  direction_resolution: 2
  strategy: bi-astar
  sweep: true
  weights: {length: 1.0, clearance: 0.0, segments: 0.0}
  time_limit: 60
refinement: {enabled: true, gravity: [0, 0, -9.81], optimizer: ipopt, elements: 100, feedback_iterations: 10, epsilon: 0.1}
extensions: {anything: [1, 2, {x: y}]}
