# Experiment (docs/results.md, "What we tried"): navigate6_alloc_lr3.yaml for 80,000 episodes (at 30,000 its R was still rising; issue 11 part 3).
mission: ../../missions/navigate6.yaml   # relative to this file
train:
  algorithm: improved
  actor_hidden: [128, 128]
  critic_hidden: [128, 128]
  lr_actor: 0.001
  lr_critic: 0.001
  gamma: 0.95
  tau: 0.01              # Polyak rate per learning round
  batch_size: 1024
  buffer_size: 1000000   # transitions
  update_every: 100      # env steps between learning rounds
  updates_per_round: 1
  warmup: 25600          # transitions before learning (openai: batch x episode length)
  noise_std: 0.3         # Gaussian noise on u, per component
  noise_decay: 0.99994   # per episode: 0.3 -> 0.05 after ~30,000 episodes (as for 3 UAVs)
  noise_min: 0.05
  grad_clip: 0.5         # global L2 norm (openai clips at 0.5)
  actor_reg: 0.001       # weight of mean(pre-tanh output^2) (openai's p_reg)
  reward: alloc
  reward_margin: 0       # m: none (6 UAVs in the same 2 m x 2 m field: a margin crowds them)
  episodes: 80000
  episode_length: 25     # steps
  seed: 1
  checkpoint_every: 1000 # episodes
  threads: 1
