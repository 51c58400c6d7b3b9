# Teaching case: an L-shaped square duct that forces one 90-degree bend in 3D.
format: flexroute-scenario/1
name: l-duct
description: >-
  An L-shaped duct of square inner section 40 x 40 (walls 4 mm): the first leg runs along +x from
  x = -20 to 220 at z = 0, the second rises along +z from z = -20 to 220 at x = 200. The hose enters
  heading +x at (0, 0, 0) and leaves heading +z at (200, 0, 200), so the route needs one 90-degree
  bend in the x-z plane near the corner. The duct leaves 15 mm of lateral play around the hose; the
  bend of radius 40 fits (its centre-line passes 11.7 mm from the inner corner edge).

bounds:
  min: [-40, -60, -60]
  max: [260, 60, 260]

obstacles:
  - box: {center: [102, -22, 100], size: [244, 4, 248]}   # side plate y -24..-20, x -20..224, z -24..224
  - box: {center: [102, 22, 100], size: [244, 4, 248]}    # side plate y 20..24
  - box: {center: [102, 0, -22], size: [244, 40, 4]}      # floor z -24..-20, x -20..224
  - box: {center: [80, 0, 22], size: [200, 40, 4]}        # ceiling of the first leg z 20..24, x -20..180
  - box: {center: [178, 0, 120], size: [4, 40, 200]}      # inner wall of the second leg x 176..180, z 20..220
  - box: {center: [222, 0, 98], size: [4, 40, 244]}       # outer wall x 220..224, z -24..220

component:
  radius: 5
  min_bend_radius: 40
  min_straight_length: 10

start:
  position: [0, 0, 0]
  direction: [1, 0, 0]
goal:
  position: [200, 0, 200]
  direction: [0, 0, 1]

routing:
  grid_spacing: 10
  direction_resolution: 2
  strategy: astar-sweep
