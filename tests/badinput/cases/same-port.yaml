# Issue 20 item 2: the goal is the start port (same position and direction).
format: flexroute-scenario/1
name: bad
bounds: {min: [-50, -50, -50], max: [250, 50, 50]}
component: {radius: 2, min_bend_radius: 10, min_straight_length: 4}
start: {position: [0, 0, 0], direction: [1, 0, 0]}
goal: {position: [0, 0, 0], direction: [2, 0, 0]}
