format: flexroute-scenario/1
name: bad
component: {radius: 2, min_bend_radius: 10
