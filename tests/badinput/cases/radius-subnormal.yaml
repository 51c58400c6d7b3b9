format: flexroute-scenario/1
name: bad
bounds: {min: [-50, -50, -50], max: [250, 50, 50]}
# the smallest positive double (subnormal): preparing the world once never ended
component: {radius: 5e-324, min_bend_radius: 10, min_straight_length: 4}
start: {position: [0, 0, 0], direction: [1, 0, 0]}
goal: {position: [200, 0, 0], direction: [1, 0, 0]}
routing: {grid_spacing: 10, direction_resolution: 1, time_limit: 4}
obstacles:
  - sphere: {center: [100, 20, 0], radius: 5}
