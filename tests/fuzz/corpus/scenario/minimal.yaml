format: flexroute-scenario/1
name: minimal
component: {radius: 5, min_bend_radius: 40, min_straight_length: 10}
start: {position: [0, 0, 0], direction: [1, 0, 0]}
goal: {position: [400, 0, 0], direction: [1, 0, 0]}
