# Router suite (issue 14): the counterpart of sealed-slit that has a route: a wall across the whole
# space with a slit 1 mm wider than the tube.
format: flexroute-scenario/1
name: slit-just-wider
description: >-
  An 800 x 400 x 400 mm space, 5 mm grid. A 4 mm wall at x = 398..402 spans the bounds; its only
  opening is a slit 7 mm wide (y 196.5..203.5) and 60 mm high (z 170..230); the tube is 6 mm across.
  The ports lie in the slit's mid-plane y = 200 at different heights, so the route bends in that
  plane and threads the slit.

bounds:
  min: [0, 0, 0]
  max: [800, 400, 400]

obstacles:
  - box: {center: [400, 93.25, 200], size: [4, 206.5, 420]}   # y -10..196.5
  - box: {center: [400, 306.75, 200], size: [4, 206.5, 420]}  # y 203.5..410
  - box: {center: [400, 200, 80], size: [4, 7, 180]}          # z -10..170
  - box: {center: [400, 200, 320], size: [4, 7, 180]}         # z 230..410

component:
  radius: 3
  min_bend_radius: 20
  min_straight_length: 6

start:
  position: [50, 200, 120]
  direction: [1, 0, 0]
goal:
  position: [750, 200, 280]
  direction: [1, 0, 0]

routing:
  grid_spacing: 5
  direction_resolution: 2
  strategy: astar-sweep
  time_limit: 120
