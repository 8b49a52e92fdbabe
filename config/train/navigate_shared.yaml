# One actor shared by every UAV, trained over a curriculum of swarm sizes (issue 19,
# docs/shared.md): the same actor and critic at N = 3, 6, 12 and 30 UAVs, each stage
# continuing from the last, then all four in turn (so the last stages do not make it
# forget the small swarms). Every UAV observes locally (the stages' missions have
# `observation: {kind: local, ...}`, the same for all); the critic pools the other UAVs'
# observations and actions through a learned embedding, so neither network depends on N.
# Read by swarm-trainer train; --resume DIR continues a stopped run from its checkpoint.
stages:                  # in order; paths relative to this file
  - {mission: ../missions/navigate_local.yaml, episodes: 20000}   # 3 UAVs, MPE's 1 m square
  - {mission: ../missions/navigate6_local.yaml, episodes: 20000}  # 6 UAVs, MPE's 1 m square
  - {mission: ../missions/navigate12.yaml, episodes: 10000}       # 12 UAVs, navigate's density
  - {mission: ../missions/navigate30.yaml, episodes: 3000}        # 30 UAVs, navigate's density
  - {missions: [../missions/navigate_local.yaml, ../missions/navigate6_local.yaml,
                ../missions/navigate12.yaml, ../missions/navigate30.yaml], episodes: 8000}  # in turn
train:
  algorithm: improved
  reward: alloc          # the paper's section 5.1 allocation (docs/world.md), per UAV
  reward_margin: 0       # m
  actor_hidden: [64, 64]
  critic_hidden: [128, 128]
  critic_embed: 64       # width of the embedding of each other UAV's observation and action
  lr_actor: 0.01
  lr_critic: 0.01
  gamma: 0.95
  tau: 0.01              # Polyak rate per learning round
  batch_size: 1024       # single-UAV samples per round (ceil(1024 / N) joint transitions)
  buffer_size: 1000000   # single-UAV transitions (a stage keeps 1,000,000 / N joint ones)
  update_every: 100      # single-UAV transitions between learning rounds
  updates_per_round: 1
  warmup: 25600          # single-UAV transitions before learning, per stage
  noise_std: 0.3         # Gaussian noise on u, per component; each stage starts here
  noise_decay: 0.9995    # per episode: 0.3 -> 0.05 in about 3,600 episodes
  noise_min: 0.05
  grad_clip: 0.5         # global L2 norm per network
  actor_reg: 0.001       # weight of mean(pre-tanh output^2)
  episode_length: 25     # steps
  seed: 1
  checkpoint_every: 2000 # episodes (and at every stage's end)
