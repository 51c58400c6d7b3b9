# Router suite (issue 14): the start inside a cage whose only opening holds a grommet too tight for
# the tube.
format: flexroute-scenario/1
name: sealed-grommet
description: >-
  A 700 x 300 x 300 mm space, 5 mm grid. The start lies in a closed cage (4 mm walls, inner
  x 50..150, y and z 100..200); its +x wall has a 24 x 24 opening plugged by a torus (R 9, r 6):
  the torus hole has radius 3, the tube radius 4.5, so no route exists.

bounds:
  min: [0, 0, 0]
  max: [700, 300, 300]

obstacles:
  - box: {center: [48, 150, 150], size: [4, 108, 108]}     # x 46..50
  # The +x wall (x 150..154) around the opening y 138..162, z 138..162.
  - box: {center: [152, 150, 119], size: [4, 108, 38]}     # z 100..138
  - box: {center: [152, 150, 181], size: [4, 108, 38]}     # z 162..200
  - box: {center: [152, 119, 150], size: [4, 38, 24]}      # y 100..138
  - box: {center: [152, 181, 150], size: [4, 38, 24]}      # y 162..200
  - torus: {center: [152, 150, 150], axis: [1, 0, 0], major_radius: 9, minor_radius: 6}
  - box: {center: [100, 98, 150], size: [100, 4, 108]}     # y 96..100
  - box: {center: [100, 202, 150], size: [100, 4, 108]}    # y 200..204
  - box: {center: [100, 150, 98], size: [100, 108, 4]}     # z 96..100
  - box: {center: [100, 150, 202], size: [100, 108, 4]}    # z 200..204

component:
  radius: 4.5
  min_bend_radius: 30
  min_straight_length: 10

start:
  position: [100, 150, 150]
  direction: [1, 0, 0]
goal:
  position: [600, 150, 150]
  direction: [1, 0, 0]

routing:
  grid_spacing: 5
  direction_resolution: 2
  strategy: astar-sweep
  time_limit: 120
