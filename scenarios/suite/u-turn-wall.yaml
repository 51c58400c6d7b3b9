# Router suite (issue 14): the goal sits beside the start facing back, behind a long wall.
format: flexroute-scenario/1
name: u-turn-wall
description: >-
  Start at the origin heading +x, goal 120 mm to the side heading -x; a wall (y 58..62) runs from
  x = -200 to x = 400 over the full height, so the route runs 400 mm out, turns round the wall's end
  and runs back.

bounds:
  min: [-150, -100, -100]
  max: [550, 220, 100]

obstacles:
  - box: {center: [100, 60, 0], size: [600, 4, 220]}

component:
  radius: 5
  min_bend_radius: 40
  min_straight_length: 10

start:
  position: [0, 0, 0]
  direction: [1, 0, 0]
goal:
  position: [0, 120, 0]
  direction: [-1, 0, 0]

routing:
  grid_spacing: 10
  direction_resolution: 2
  strategy: astar-sweep
  time_limit: 120
