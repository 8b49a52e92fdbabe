mission: m.yaml
train:
  algorithm: ddpg
  actor_hidden: [16]
  episodes: 2
  batch_size: 8
  shared_batch: true
  team_reward: 0.5
