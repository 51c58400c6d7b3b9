# Issue 20 item 2: the goal 1e-9 mm from the start, same direction: the same port.
format: flexroute-scenario/1
name: bad
bounds: {min: [-50, -50, -50], max: [250, 50, 50]}
component: {radius: 2, min_bend_radius: 10, min_straight_length: 4}
start: {position: [0, 0, 0], direction: [1, 0, 0]}
goal: {position: [0, 0, 1.0e-9], direction: [1, 0, 0]}
