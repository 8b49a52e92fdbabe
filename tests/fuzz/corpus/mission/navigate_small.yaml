mission: navigate
world:
  uavs: 5
  landmarks: 2
  reward: paper
  episode_length: 1
run:
  seed: 3
