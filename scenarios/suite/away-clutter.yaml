# Router suite (issue 14): the start port points away from the goal and the goal is entered from
# beyond, with three primitives of clutter between them.
format: flexroute-scenario/1
name: away-clutter
description: >-
  Start at the origin heading -x, goal 500 mm along +x, arriving heading -x (entered from beyond), so
  the route turns round at both ends; a sphere, a cylinder and a tilted box stand between the ports.

bounds:
  min: [-150, -200, -150]
  max: [650, 200, 150]

obstacles:
  - sphere: {center: [250, 0, 0], radius: 60}
  - cylinder: {center: [150, 70, 0], axis: [0, 0, 1], radius: 25, length: 200}
  - box: {center: [380, -50, 20], size: [40, 80, 120], rotation: {axis: [0, 0, 1], angle_deg: 25}}

component:
  radius: 5
  min_bend_radius: 40
  min_straight_length: 10

start:
  position: [0, 0, 0]
  direction: [-1, 0, 0]
goal:
  position: [500, 0, 0]
  direction: [-1, 0, 0]

routing:
  grid_spacing: 10
  direction_resolution: 2
  strategy: astar-sweep
  time_limit: 120
