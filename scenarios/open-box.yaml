# Teaching case: a square tunnel open at both ends, with a few clutter items off the axis.
# The straight line from start to goal is free, so the best route is that straight line.
format: flexroute-scenario/1
name: open-box
description: >-
  A straight route: the ports face each other along the x axis inside an open-ended square tunnel
  (inner half-width 50, walls 4 mm thick) with three clutter items well off the axis. The straight
  segment from start to goal (300 mm) keeps at least 25 mm of free space around the hose.

bounds:
  min: [-20, -45, -45]
  max: [320, 45, 45]

obstacles:
  # Tunnel walls, x -20..320 (inner faces at |y| = 50 and |z| = 50).
  - box: {center: [150, -52, 0], size: [340, 4, 108]}
  - box: {center: [150, 52, 0], size: [340, 4, 108]}
  - box: {center: [150, 0, -52], size: [340, 100, 4]}
  - box: {center: [150, 0, 52], size: [340, 100, 4]}
  # Clutter off the axis.
  - sphere: {center: [80, 30, 30], radius: 8}
  - cylinder: {center: [160, -40, 0], axis: [0, 0, 1], radius: 6, length: 90}
  - box: {center: [240, 0, -40], size: [30, 30, 12], rotation: {axis: [0, 0, 1], angle_deg: 45}}

component:
  radius: 5
  min_bend_radius: 40
  min_straight_length: 10

start:
  position: [0, 0, 0]
  direction: [1, 0, 0]
goal:
  position: [300, 0, 0]
  direction: [1, 0, 0]

routing:
  grid_spacing: 10
  direction_resolution: 2
  strategy: astar-sweep
