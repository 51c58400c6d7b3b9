# Router suite (issue 14): the goal inside a closed cage.
format: flexroute-scenario/1
name: sealed-cage
description: >-
  A 450 x 200 x 200 mm space, 5 mm grid; the goal lies in a closed cage (4 mm walls, inner x 300..400,
  y and z 50..150).

bounds:
  min: [0, 0, 0]
  max: [450, 200, 200]

obstacles:
  - box: {center: [298, 100, 100], size: [4, 108, 108]}   # x 296..300
  - box: {center: [402, 100, 100], size: [4, 108, 108]}   # x 400..404
  - box: {center: [350, 48, 100], size: [100, 4, 108]}    # y 46..50
  - box: {center: [350, 152, 100], size: [100, 4, 108]}   # y 150..154
  - box: {center: [350, 100, 48], size: [100, 108, 4]}    # z 46..50
  - box: {center: [350, 100, 152], size: [100, 108, 4]}   # z 150..154

component:
  radius: 4
  min_bend_radius: 25
  min_straight_length: 8

start:
  position: [30, 100, 100]
  direction: [1, 0, 0]
goal:
  position: [350, 100, 100]
  direction: [0, 1, 0]

routing:
  grid_spacing: 5
  direction_resolution: 2
  strategy: astar-sweep
  time_limit: 120
