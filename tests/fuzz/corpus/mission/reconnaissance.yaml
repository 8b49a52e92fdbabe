mission: reconnaissance
reconnaissance:
  area: [[-1, -1], [1, -1], [1, 1], [-1, 1]]
  footprint: {radius: 0.6}
  grid: 20
  eval_grid: 40
  lloyd_iterations: 5
  search_iterations: 5
  seed: 1
  restarts: 2
  separation: 0.45
world: {uavs: 3, episode_length: 50}
success: {max_collisions: 0, count: avoidable}
shield: {enabled: true, margin: 0.15, horizon: 6}
run: {seed: 1, mode: lockstep, rate_hz: 10, steps: 0}
