# Router suite (issue 14): a 2 m haul through eight staggered walls.
format: flexroute-scenario/1
name: haul-2m
description: >-
  Ports 2 m apart on the x axis, both heading +x; eight 4 mm walls at x = 220, 440, ..., 1760 span
  the bounds, each with a 60 x 60 opening alternately at y = +50 and y = -50.

bounds:
  min: [-50, -150, -100]
  max: [2050, 150, 100]

obstacles:
  # x = 220, opening y 20..80, z -30..30
  - box: {center: [220, 0, -70], size: [4, 320, 80]}
  - box: {center: [220, 0, 70], size: [4, 320, 80]}
  - box: {center: [220, -70, 0], size: [4, 180, 60]}
  - box: {center: [220, 120, 0], size: [4, 80, 60]}
  # x = 440, opening y -80..-20, z -30..30
  - box: {center: [440, 0, -70], size: [4, 320, 80]}
  - box: {center: [440, 0, 70], size: [4, 320, 80]}
  - box: {center: [440, -120, 0], size: [4, 80, 60]}
  - box: {center: [440, 70, 0], size: [4, 180, 60]}
  # x = 660, opening y 20..80, z -30..30
  - box: {center: [660, 0, -70], size: [4, 320, 80]}
  - box: {center: [660, 0, 70], size: [4, 320, 80]}
  - box: {center: [660, -70, 0], size: [4, 180, 60]}
  - box: {center: [660, 120, 0], size: [4, 80, 60]}
  # x = 880, opening y -80..-20, z -30..30
  - box: {center: [880, 0, -70], size: [4, 320, 80]}
  - box: {center: [880, 0, 70], size: [4, 320, 80]}
  - box: {center: [880, -120, 0], size: [4, 80, 60]}
  - box: {center: [880, 70, 0], size: [4, 180, 60]}
  # x = 1100, opening y 20..80, z -30..30
  - box: {center: [1100, 0, -70], size: [4, 320, 80]}
  - box: {center: [1100, 0, 70], size: [4, 320, 80]}
  - box: {center: [1100, -70, 0], size: [4, 180, 60]}
  - box: {center: [1100, 120, 0], size: [4, 80, 60]}
  # x = 1320, opening y -80..-20, z -30..30
  - box: {center: [1320, 0, -70], size: [4, 320, 80]}
  - box: {center: [1320, 0, 70], size: [4, 320, 80]}
  - box: {center: [1320, -120, 0], size: [4, 80, 60]}
  - box: {center: [1320, 70, 0], size: [4, 180, 60]}
  # x = 1540, opening y 20..80, z -30..30
  - box: {center: [1540, 0, -70], size: [4, 320, 80]}
  - box: {center: [1540, 0, 70], size: [4, 320, 80]}
  - box: {center: [1540, -70, 0], size: [4, 180, 60]}
  - box: {center: [1540, 120, 0], size: [4, 80, 60]}
  # x = 1760, opening y -80..-20, z -30..30
  - box: {center: [1760, 0, -70], size: [4, 320, 80]}
  - box: {center: [1760, 0, 70], size: [4, 320, 80]}
  - box: {center: [1760, -120, 0], size: [4, 80, 60]}
  - box: {center: [1760, 70, 0], size: [4, 180, 60]}

component:
  radius: 5
  min_bend_radius: 40
  min_straight_length: 10

start:
  position: [0, 0, 0]
  direction: [1, 0, 0]
goal:
  position: [2000, 0, 0]
  direction: [1, 0, 0]

routing:
  grid_spacing: 10
  direction_resolution: 2
  strategy: astar-sweep
  time_limit: 120
