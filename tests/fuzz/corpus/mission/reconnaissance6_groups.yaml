mission: reconnaissance
reconnaissance:
  area: [[-1, -1], [1, -1], [1, 1], [-1, 1]]
  footprint: {radius: 0.45}
world: {uavs: 6, group_size: 3}
