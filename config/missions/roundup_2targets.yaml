# Round-up of two targets: 6 pursuers in two groups of three (docs/world.md, "Strikes and
# groups"), each group flying the trained 3-pursuer actors (models/roundup) on its own
# target; a capture strikes that target and its group is reassigned to the remaining one.
# 100 steps; the rest of the world as in roundup.yaml. Agents 0..5 pursuers, 6..7 targets.
mission: roundup
world:
  pursuers: 6
  targets: 2
  group_size: 3          # pursuers per target: each observes its two group mates and its target
  strike: true           # a capture ends that target (the paper's "suicidal destruction")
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
  episode_length: 100    # steps
  reward: standard       # standard (MPE) | paper (the seed paper's Eq. 5 and 7)
# `success:` when a flown mission counts as succeeded: the goal (here: every target struck)
# AND at most these many collisions, summed over the steps (a collision is a lost aircraft: the default is 0).
success:
  max_collisions: 0          # UAV-UAV overlapping pairs (pursuer pairs)
  max_obstacle_contacts: 0   # (pursuer, obstacle) overlapping pairs
  count: avoidable           # all | avoidable: the limits apply to collisions beyond the spawn floor
                             # (pairs overlapping at reset must overlap a few steps, whatever anyone does)
# `shield:` the collision shield between each UAV's actor and its motors (docs/shield.md);
# swarm-trainer eval --shield on|off overrides `enabled`.
shield:
  enabled: true              # fly with it (swarm-trainer eval and swarm-onboard alike)
  margin: 0.05               # m kept beyond the sum of the two radii (tuned: docs/shield.md)
  horizon: 4                 # steps predicted
# `run:` is read by swarm-groundstation (every key optional; command-line options override).
run:
  seed: 1                # episode seed: the world resets as `swarm-trainer eval --seed S`, episode 0
  mode: lockstep         # lockstep (wait for every action; bit-exact) | realtime (fixed rate)
  rate_hz: 10            # realtime: steps per second (1/dt flies in simulated real time)
  ready_timeout: 20      # s to wait for every UAV to accept the mission
  action_timeout: 2      # s, lockstep: wait for a step's actions, then the failsafe action
  steps: 0               # steps to fly; 0 = world.episode_length
