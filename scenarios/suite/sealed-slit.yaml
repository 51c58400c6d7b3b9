# Router suite (issue 14): the goal inside a cage whose only opening is a slit narrower than the tube,
# in a large open space.
format: flexroute-scenario/1
name: sealed-slit
description: >-
  An 800 x 400 x 400 mm space, 5 mm grid. The goal lies in a closed 100 mm cage (4 mm walls, inner
  x 600..700, y and z 150..250) whose wall facing the start has a 3 mm x 60 mm slit; the tube is
  6 mm across, so no route exists.

bounds:
  min: [0, 0, 0]
  max: [800, 400, 400]

obstacles:
  # The wall facing the start (x 596..600) around the slit y 198.5..201.5, z 170..230.
  - box: {center: [598, 172.25, 200], size: [4, 52.5, 108]}   # y 146..198.5
  - box: {center: [598, 227.75, 200], size: [4, 52.5, 108]}   # y 201.5..254
  - box: {center: [598, 200, 158], size: [4, 3, 24]}          # z 146..170
  - box: {center: [598, 200, 242], size: [4, 3, 24]}          # z 230..254
  - box: {center: [702, 200, 200], size: [4, 108, 108]}       # x 700..704
  - box: {center: [650, 148, 200], size: [100, 4, 108]}       # y 146..150
  - box: {center: [650, 252, 200], size: [100, 4, 108]}       # y 250..254
  - box: {center: [650, 200, 148], size: [100, 108, 4]}       # z 146..150
  - box: {center: [650, 200, 252], size: [100, 108, 4]}       # z 250..254

component:
  radius: 3
  min_bend_radius: 20
  min_straight_length: 6

start:
  position: [50, 200, 200]
  direction: [1, 0, 0]
goal:
  position: [650, 200, 200]
  direction: [1, 0, 0]

routing:
  grid_spacing: 5
  direction_resolution: 2
  strategy: astar-sweep
  time_limit: 120
