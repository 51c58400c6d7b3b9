# Teaching case: one wall across the whole routing region with a single off-centre square hole.
format: flexroute-scenario/1
name: wall-hole
description: >-
  One 10 mm wall at x = 145..155 spanning the whole bounds (y and z -100..100) with a 40 x 40 hole
  centred at (y, z) = (40, -30). The ports sit on the x axis, so the route must offset by about 50 mm
  (two S-bends of radius >= 40) to pass through the hole and come back.

bounds:
  min: [-20, -100, -100]
  max: [320, 100, 100]

obstacles:
  # The wall, built from four boxes around the hole y 20..60, z -50..-10.
  # The boxes reach 10 mm beyond the bounds so that no centre-line on the bounds' faces slips past.
  - box: {center: [150, 0, -80], size: [10, 220, 60]}     # z -110..-50
  - box: {center: [150, 0, 50], size: [10, 220, 120]}     # z -10..110
  - box: {center: [150, -45, -30], size: [10, 130, 40]}   # y -110..20
  - box: {center: [150, 85, -30], size: [10, 50, 40]}     # y 60..110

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
