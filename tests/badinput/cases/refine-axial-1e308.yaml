format: flexroute-scenario/1
name: bad
bounds: {min: [-50, -50, -50], max: [250, 50, 50]}
start: {position: [0, 0, 0], direction: [1, 0, 0]}
goal: {position: [200, 0, 0], direction: [1, 0, 0]}
routing: {grid_spacing: 10, direction_resolution: 1, time_limit: 4}
component: {radius: 2, min_bend_radius: 10, min_straight_length: 4, material: {bending_stiffness: 0.5, axial_stiffness: 1e308, mass_per_length: 0.5}}
refinement: {gravity: [0, 0, -9.81], elements: 4, feedback_iterations: 0}
