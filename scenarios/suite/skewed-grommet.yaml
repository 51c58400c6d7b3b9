# Router suite (issue 14): a bulkhead with an off-centre grommet, off-grid ports with skewed
# directions, two bend radii, 8 mm grid.
format: flexroute-scenario/1
name: skewed-grommet
description: >-
  A 4 mm bulkhead at x = 150 spans the bounds; its 50 x 50 opening at (y, z) = (40, -30) holds a
  torus grommet (R 18, r 6, axis tilted off x). Both ports are off the grid with skewed directions;
  the hose may bend at radius 30 or 50.

bounds:
  min: [-30, -100, -100]
  max: [330, 120, 100]

obstacles:
  # The bulkhead around the opening y 15..65, z -55..-5, reaching 10 mm beyond the bounds.
  - box: {center: [150, 10, -82.5], size: [4, 240, 55]}     # z -110..-55
  - box: {center: [150, 10, 52.5], size: [4, 240, 115]}     # z -5..110
  - box: {center: [150, -47.5, -30], size: [4, 125, 50]}    # y -110..15
  - box: {center: [150, 97.5, -30], size: [4, 65, 50]}      # y 65..130
  - torus: {center: [150, 40, -30], axis: [1, 0.12, -0.08], major_radius: 18, minor_radius: 6}

component:
  radius: 4
  min_bend_radius: 30
  bend_radii: [30, 50]
  min_straight_length: 8

start:
  position: [3.7, -11.2, 7.9]
  direction: [1, 0.35, -0.2]
goal:
  position: [302.4, 17.3, -21.6]
  direction: [0.8, -0.5, 0.3]

routing:
  grid_spacing: 8
  direction_resolution: 2
  strategy: astar-sweep
  time_limit: 120
