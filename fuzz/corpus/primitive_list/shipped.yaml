
  - {type: point, position: [0.5, 0.0, 0.5]}
  - {type: point_pair, first: [0.4, -0.2, 0.3], second: [0.4, 0.2, 0.3]}
  - {type: line, point: [0.5, 0.0, 0.2], direction: [0, 1, 0]}
  - {type: circle, center: [0.4, 0.0, 0.6], normal: [0, 0, 1], radius: 0.1}
  - {type: plane, normal: [0, 0, 1], distance: 0.05}
  - {type: sphere, center: [0.3, 0.3, 0.4], radius: 0.08}
