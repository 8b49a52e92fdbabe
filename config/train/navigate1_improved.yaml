# navigate1, improved: the improved MADDPG settings of navigate_improved.yaml for one UAV (with one agent
# the centralised critic sees what the actor sees: it is DDPG). The actor of models/navigate1.
mission: ../missions/navigate1.yaml   # relative to this file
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
  noise_decay: 0.99982   # per episode: 0.3 -> 0.05 after ~10,000 episodes
  noise_min: 0.05
  grad_clip: 0.5         # global L2 norm (openai clips at 0.5)
  actor_reg: 0.001       # weight of mean(pre-tanh output^2) (openai's p_reg)
  reward: paper
  episodes: 10000
  episode_length: 25     # steps
  seed: 1
  checkpoint_every: 1000 # episodes
  threads: 1
