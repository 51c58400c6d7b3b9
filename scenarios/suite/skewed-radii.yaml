# Router suite (issue 14): skewed off-grid ports and three bend radii round a central block.
format: flexroute-scenario/1
name: skewed-radii
description: >-
  Off-grid ports whose directions are skewed against each other and against the grid (the start
  leaves sideways, the goal is entered from the side), a block and a cylinder between them; bends
  of radius 25, 40 or 60.

bounds:
  min: [-100, -150, -100]
  max: [400, 150, 120]

obstacles:
  - box: {center: [150, 0, 0], size: [60, 120, 140], rotation: {axis: [1, 1, 0], angle_deg: 20}}
  - cylinder: {center: [260, -60, 10], axis: [0.3, 1, 0.2], radius: 18, length: 120}

component:
  radius: 5
  min_bend_radius: 25
  bend_radii: [25, 40, 60]
  min_straight_length: 10

start:
  position: [1.3, -4.6, 2.2]
  direction: [0.3, 1, 0.2]
goal:
  position: [312.7, 8.1, -6.4]
  direction: [0.2, -0.9, 0.4]

routing:
  grid_spacing: 10
  direction_resolution: 2
  strategy: astar-sweep
  time_limit: 120
