# Bounds of 2e9 mm and a 1e-9 mm grid: 2e18 grid points per axis, beyond what the router indexes (1e7).
# `route` refused it only once routing started and `validate` called it valid (issue 20): both must
# refuse it before any work, naming routing.grid_spacing.
format: flexroute-scenario/1
name: bad
bounds: {min: [-1e9, -1e9, -1e9], max: [1e9, 1e9, 1e9]}
component: {radius: 2, min_bend_radius: 10, min_straight_length: 4}
start: {position: [0, 0, 0], direction: [1, 0, 0]}
goal: {position: [200, 0, 0], direction: [1, 0, 0]}
routing: {grid_spacing: 1e-9, direction_resolution: 1, time_limit: 4}
