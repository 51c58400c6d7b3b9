# Teaching case with no solution: the goal port sits inside a closed box.
format: flexroute-scenario/1
name: sealed-box
description: >-
  Impossible on purpose: the goal (200, 0, 0) lies inside a box closed by six 4 mm walls (inner region
  x 150..250, y and z -50..50), with 50 mm of free space around the goal port, while the start is
  outside. A correct router reports that no route exists.

bounds:
  min: [-20, -100, -100]
  max: [300, 100, 100]

obstacles:
  - box: {center: [148, 0, 0], size: [4, 108, 108]}    # x 146..150
  - box: {center: [252, 0, 0], size: [4, 108, 108]}    # x 250..254
  - box: {center: [200, -52, 0], size: [100, 4, 108]}  # y -54..-50
  - box: {center: [200, 52, 0], size: [100, 4, 108]}   # y 50..54
  - box: {center: [200, 0, -52], size: [100, 100, 4]}  # z -54..-50
  - box: {center: [200, 0, 52], size: [100, 100, 4]}   # z 50..54

component:
  radius: 5
  min_bend_radius: 40
  min_straight_length: 10

start:
  position: [0, 0, 0]
  direction: [1, 0, 0]
goal:
  position: [200, 0, 0]
  direction: [1, 0, 0]

routing:
  grid_spacing: 10
  direction_resolution: 2
  strategy: astar-sweep
  time_limit: 30
