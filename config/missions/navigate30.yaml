# Cooperative navigation, 30 UAVs (issue 19): 30 UAVs cover 30 landmarks without colliding, at
# the density of navigate.yaml: agents and landmarks spawn in a square of half-width
# sqrt(N/3) = 3.1623 m. Flown by the one shared actor on the local observation
# (models/navigate_shared); per-N actors of MPE's full observation do not exist for it.
mission: navigate
world:
  uavs: 30              # UAVs (agents)
  landmarks: 30         # landmarks to cover
  uav: {size: 0.15, accel: 5.0, max_speed: 0}  # radius m, m/s^2 per unit action, m/s (0 = no cap)
  landmark_size: 0.05    # m; landmarks never collide
  occupy_radius: 0.1     # m; a landmark counts as occupied when its nearest UAV is closer
  agent_spawn: 3.1623     # UAVs spawn in U[-a, a]^2, m
  landmark_spawn: 3.1623  # landmarks spawn in U[-a, a]^2, m
  dt: 0.1                # s
  damping: 0.25          # velocity fraction lost per step
  contact_force: 100.0
  contact_margin: 0.001  # m
  episode_length: 25     # steps
  reward: standard       # standard (MPE) | paper (the seed paper's Eq. 3 and collision penalty) | alloc (its section 5.1 allocation, docs/world.md)
  reward_margin: 0       # m; alloc only: penalise UAVs closer than 2 x uav.size + this (training safety margin)
# `success:` when a flown mission counts as succeeded: the goal (navigate: every landmark
# occupied at the last step; roundup: a capture) AND at most these many collisions, summed
# over the steps (a collision is a lost aircraft: the default is 0).
# `observation:` what each UAV observes (docs/world.md "Local observation"): its own velocity
# and position, the 5 nearest other UAVs and the 6 nearest landmarks within 3 m, sorted by
# distance, each slot with a presence flag: the same 47 floats for any swarm size, so the
# shared actor (models/navigate_shared/shared.actor) flies it. Absent = MPE's full observation.
observation: {kind: local, neighbours: 5, landmarks: 6, range: 3.0}
success:
  max_collisions: 0          # UAV-UAV overlapping pairs
  max_obstacle_contacts: 0   # (pursuer, obstacle) overlapping pairs
  count: avoidable           # all | avoidable: the limits apply to collisions beyond the spawn floor
                             # (pairs overlapping at reset must overlap a few steps, whatever anyone does)
# `shield:` the collision shield between each UAV's actor and its motors (docs/shield.md);
# swarm-trainer eval --shield on|off overrides `enabled`.
shield:
  enabled: true              # fly with it (swarm-trainer eval and swarm-onboard alike)
  margin: 0.1                # m kept beyond the sum of the two radii (tuned: docs/shield.md)
  horizon: 6                 # steps predicted
  # The world's contact forces predicted too, over the whole horizon with the crowd escape
  # (docs/shield.md), as the reconnaissance missions do: a swarm packs more UAVs around each
  # one than navigate.yaml's 3, and without them the shield let about ten times more avoidable
  # collisions through at N = 6 and 30 (hand runs on a shared actor in development, not kept).
  contacts: true
  crowd: true
# `run:` is read by swarm-groundstation (every key optional; command-line options override).
run:
  seed: 1                # episode seed: the world resets as `swarm-trainer eval --seed S`, episode 0
  mode: lockstep         # lockstep (wait for every action; bit-exact) | realtime (fixed rate)
  rate_hz: 10            # realtime: steps per second (1/dt flies in simulated real time)
  ready_timeout: 60      # s to wait for every UAV to accept the mission
  action_timeout: 2      # s, lockstep: wait for a step's actions, then the failsafe action
  steps: 0               # steps to fly; 0 = world.episode_length
