format: flexroute-scenario/1
name: anchors
component: &c {radius: 5, min_bend_radius: 40, min_straight_length: 10, <<: {clearance: 1}}
start: &p {position: [0, 0, 0], direction: [1, 0, 0]}
goal: *p
bounds: {min: [0, 0, 0], max: [0, 1, 1]}
extra: !!binary aGVsbG8=
---
format: again
