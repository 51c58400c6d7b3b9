format: "flexroute-scenario/1"
name: "q"
component: {radius: "5", min_bend_radius: 40, min_straight_length: 10}
start: {position: [0, 0, 0], direction: [1, 0, 0]}
goal: {position: [1, 0, 0], direction: [1, 0, 0]}
