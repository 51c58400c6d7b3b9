# Router suite (issue 14): four stacked bulkheads whose grommets turn about the vertical, sideways exit.
format: flexroute-scenario/1
name: stacked-grommets
description: >-
  Four horizontal 4 mm bulkheads at z = 100, 200, 300, 400 span the bounds. Each has a 50 x 50
  opening on a circle of radius 60 about the z axis, at 0, 90, 180 and 270 degrees, holding a torus
  grommet (R 18, r 6) whose axis leans 20 degrees from the vertical towards the next opening. The
  start points up under the first; the goal above the last is left sideways.

bounds:
  min: [-150, -150, -20]
  max: [200, 150, 500]

obstacles:
  # z = 100, opening centred at (60, 0): x 35..85, y -25..25
  - box: {center: [-52.5, 0, 100], size: [195, 320, 4]}     # x -160..35
  - box: {center: [147.5, 0, 100], size: [125, 320, 4]}     # x 85..210
  - box: {center: [60, -92.5, 100], size: [50, 135, 4]}     # y -160..-25
  - box: {center: [60, 92.5, 100], size: [50, 135, 4]}      # y 25..160
  - torus: {center: [60, 0, 100], axis: [-0.25, 0.25, 1], major_radius: 18, minor_radius: 6}
  # z = 200, opening centred at (0, 60): x -25..25, y 35..85
  - box: {center: [0, -47.5, 200], size: [370, 165, 4]}     # y -160..35
  - box: {center: [0, 122.5, 200], size: [370, 75, 4]}      # y 85..160
  - box: {center: [-92.5, 60, 200], size: [135, 50, 4]}     # x -160..-25
  - box: {center: [117.5, 60, 200], size: [185, 50, 4]}     # x 25..210
  - torus: {center: [0, 60, 200], axis: [-0.25, -0.25, 1], major_radius: 18, minor_radius: 6}
  # z = 300, opening centred at (-60, 0): x -85..-35, y -25..25
  - box: {center: [-122.5, 0, 300], size: [75, 320, 4]}     # x -160..-85
  - box: {center: [87.5, 0, 300], size: [245, 320, 4]}      # x -35..210
  - box: {center: [-60, -92.5, 300], size: [50, 135, 4]}
  - box: {center: [-60, 92.5, 300], size: [50, 135, 4]}
  - torus: {center: [-60, 0, 300], axis: [0.25, -0.25, 1], major_radius: 18, minor_radius: 6}
  # z = 400, opening centred at (0, -60): x -25..25, y -85..-35
  - box: {center: [0, -122.5, 400], size: [370, 75, 4]}     # y -160..-85
  - box: {center: [0, 62.5, 400], size: [370, 195, 4]}      # y -35..160
  - box: {center: [-92.5, -60, 400], size: [135, 50, 4]}
  - box: {center: [117.5, -60, 400], size: [185, 50, 4]}
  - torus: {center: [0, -60, 400], axis: [0.25, 0.25, 1], major_radius: 18, minor_radius: 6}

component:
  radius: 5
  min_bend_radius: 40
  min_straight_length: 10

start:
  position: [60, 0, 0]
  direction: [0, 0, 1]
goal:
  position: [120, -60, 470]
  direction: [1, 0, 0]

routing:
  grid_spacing: 10
  direction_resolution: 2
  strategy: astar-sweep
  time_limit: 120
