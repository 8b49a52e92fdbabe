# roundup, improved: the seed paper's improved MADDPG: 2x128 networks, its reward mechanism (world reward scheme 'paper'); openai/maddpg values where the paper is silent.
# All 4 agents learn: pursuers 0..2 and the target 3. Read by swarm-trainer train (trainer/include/swarm/trainer/config.hpp).
mission: m.yaml
train:
  algorithm: improved
  actor_hidden: [128, 128]
  critic_hidden: [128, 128]
  lr_actor: 0.01
  lr_critic: 0.01
  gamma: 0.95
  tau: 0.01              # Polyak rate per learning round
  batch_size: 1024
  buffer_size: 1000000   # transitions
  update_every: 100      # env steps between learning rounds
  updates_per_round: 1
  warmup: 25600          # transitions before learning (openai: batch x episode length)
  noise_std: 0.3         # Gaussian noise on u, per component
  noise_decay: 0.99994   # per episode: 0.3 -> 0.05 after ~30,000 episodes
  noise_min: 0.05
  grad_clip: 0.5         # global L2 norm (openai clips at 0.5)
  actor_reg: 0.001       # weight of mean(pre-tanh output^2) (openai's p_reg)
  reward: paper
  episodes: 60000
  episode_length: 25     # steps
  seed: 1
  checkpoint_every: 1000 # episodes
  threads: 1
#MISSION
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
# `run:` is read by swarm-groundstation (every key optional; command-line options override).
run:
  seed: 1                # episode seed: the world resets as `swarm-trainer eval --seed S`, episode 0
  mode: lockstep         # lockstep (wait for every action; bit-exact) | realtime (fixed rate)
  rate_hz: 10            # realtime: steps per second (1/dt flies in simulated real time)
  ready_timeout: 20      # s to wait for every UAV to accept the mission
  action_timeout: 2      # s, lockstep: wait for a step's actions, then the failsafe action
  steps: 0               # steps to fly; 0 = world.episode_length
