format: flexroute-scenario/1
name: near-torus
obstacles:
  - torus: {center: [100, 0, 0], axis: [1, 0, 0], major_radius: 10, minor_radius: 20}
component: {radius: 5, min_bend_radius: 40, bend_radii: [30], min_straight_length: -1}
start: {position: [0, 0, 0], direction: [0, 0, 0]}
goal: {position: [.nan, 1e400, 0x10], direction: [1, 0, 0]}
routing: {grid_spacing: 0, direction_resolution: 99999999999, strategy: astar, sweep: maybe}
