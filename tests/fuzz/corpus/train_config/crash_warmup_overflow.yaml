mission: m.yaml
train:
  batch_size: 65536
  episode_length: 100000
