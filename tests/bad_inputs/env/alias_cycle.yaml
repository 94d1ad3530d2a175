name: bad
arena: {x_min: -1.6, x_max: 1.6, y_min: -1, y_max: 1}
leader: {pose: [0.5, -0.3, 0]}
agents:
  - {pose: [0.8, -0.1, 0]}
  - {pose: [0.8, -0.6, 0]}
  - {pose: [0.3, -0.6, 0]}
  - {pose: [0.3, -0.1, 0]}
threats: &t
  - [-1.4, -0.8]
  - *t
obstacles:
  - [-1.1, -0.8]
waypoints:
  - [0.5, 0.6]
  - [-1.2, 0.2]
