# navigate, maddpg: openai/maddpg settings.
# 6 UAVs learn (issue 11 part 3: navigate with N = 6, config/missions/navigate6.yaml). Read by swarm-trainer train (trainer/include/swarm/trainer/config.hpp).
mission: ../missions/navigate6.yaml   # relative to this file
train:
  algorithm: maddpg
  actor_hidden: [64, 64]
  critic_hidden: [64, 64]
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
  noise_decay: 0.99988   # per episode: 0.3 -> 0.07 at the last of the 12,000 episodes
  noise_min: 0.05
  grad_clip: 0.5         # global L2 norm (openai clips at 0.5)
  actor_reg: 0.001       # weight of mean(pre-tanh output^2) (openai's p_reg)
  reward: standard
  episodes: 12000        # what this 2-core machine, shared with 5 other helpers, could train by the deadline (docs/results.md)
  episode_length: 25     # steps
  seed: 1
  checkpoint_every: 1000 # episodes
  threads: 1
