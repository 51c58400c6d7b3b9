# Router suite (issue 14): a meshed wall and a meshed torus grommet (about 9,200 triangles), skewed
# off-grid ports. The meshes are written by tools/bench/router_suite.py (make_meshes) next to a copy
# of this file, so the suite keeps no mesh files.
format: flexroute-scenario/1
name: meshed-grommet
description: >-
  A 4 mm plate at x = 148..152 (a closed triangle surface) with a 44 x 44 hole at (y, z) = (25, -15)
  and a torus grommet mesh (R 16, r 6, axis tilted off x, 96 x 48 quads) in the hole; both ports off
  the grid with skewed directions; bends of radius 30 or 45.

bounds:
  min: [-40, -120, -120]
  max: [340, 120, 120]

obstacles:
  - mesh: {file: meshes/wall.stl}
  - mesh: {file: meshes/grommet.stl}

component:
  radius: 4
  min_bend_radius: 30
  bend_radii: [30, 45]
  min_straight_length: 8

start:
  position: [2.3, -30.7, 18.1]
  direction: [1, 0.4, -0.3]
goal:
  position: [297.6, 41.2, -36.9]
  direction: [0.9, -0.3, 0.45]

routing:
  grid_spacing: 8
  direction_resolution: 2
  strategy: astar-sweep
  time_limit: 120
