# Teaching case for the routing loop (paper Fig. 2, Algorithm 2): a length-priority route that is
# collision-free as drawn but rests on an obstacle once the component sags under gravity.
format: flexroute-scenario/1
name: sag-contact
description: >-
  A soft cable (radius 3, EI 0.05 N m^2, 0.5 kg/m) spans 600 mm between two level ports heading +x.
  A long low bar (x 100..500, top at z = -4) lies 1 mm below the cable's surface, so the straight
  route found with w_L = 1, w_phi = 0 is free, but the cable sags a few millimetres onto the bar.
  Refinement and the feedback update of Algorithm 2 (w_phi += epsilon) must restore positive clearance.

bounds:
  min: [-20, -60, -40]
  max: [620, 60, 80]

obstacles:
  - box: {center: [300, 0, -14], size: [400, 60, 20]}   # x 100..500, y -30..30, z -24..-4

component:
  radius: 3
  clearance: 0
  min_bend_radius: 20
  min_straight_length: 0
  material:
    bending_stiffness: 0.05     # EI [N m^2]
    mass_per_length: 0.5        # [kg/m]
  preformed: true

start:
  position: [0, 0, 0]
  direction: [1, 0, 0]
goal:
  position: [600, 0, 0]
  direction: [1, 0, 0]

routing:
  grid_spacing: 20
  direction_resolution: 1
  strategy: astar-sweep
  sweep: true
  weights: {length: 1.0, clearance: 0.0, segments: 0.0}
  time_limit: 30

refinement:
  enabled: true
  gravity: [0, 0, -9.81]
  optimizer: nelder-mead
  elements: 50
  feedback_iterations: 10
  epsilon: 0.1
