mission: reconnaissance
reconnaissance:
  area: [[0, -1], [1, 0.5], [-0.5, 1], [-1, -0.2]]
  footprint: {altitude: 1.2, fov: 53.1}
world: {uavs: 6}
