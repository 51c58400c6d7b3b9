format: flexroute-scenario/1
name: bad
bounds: {min: [-1e6, -1e6, -1e6], max: [1e6, 1e6, 1e6]}
component: {radius: 2, min_bend_radius: 10, min_straight_length: 4}
start: {position: [0, 0, 0], direction: [1, 0, 0]}
goal: {position: [200, 0, 0], direction: [1, 0, 0]}
routing: {grid_spacing: 0.01, direction_resolution: 1, time_limit: 4}
