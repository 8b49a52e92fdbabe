# Round-up confrontation (MPE simple_tag): 3 slower pursuers catch a faster target among
# obstacles. Agents 0..pursuers-1 are the pursuers, then the targets.
mission: roundup
world:
  pursuers: 3
  targets: 1
  obstacles: 2
  pursuer: {size: 0.075, accel: 3.0, max_speed: 1.0}  # radius m, m/s^2, m/s
  target: {size: 0.05, accel: 4.0, max_speed: 1.3}
  obstacle_size: 0.2     # m; obstacles collide and never move
  obstacle_spawn: 0.9    # obstacles spawn in U[-a, a]^2, m
  agent_spawn: 1.0       # m
  dt: 0.1                # s
  damping: 0.25
  contact_force: 100.0
  contact_margin: 0.001  # m
  episode_length: 25     # steps
  reward: standard       # standard (MPE) | paper (the seed paper's Eq. 5 and 7)
