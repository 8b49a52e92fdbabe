mission: roundup
world:
  pursuers: 6
  targets: 2
  group_size: 3
  strike: true
  obstacles: 2
  episode_length: 100
success: {max_collisions: 0, max_obstacle_contacts: 0, count: avoidable}
shield: {enabled: true, margin: 0.05, horizon: 4}
