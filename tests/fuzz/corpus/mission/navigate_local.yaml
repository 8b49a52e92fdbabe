mission: navigate
world:
  uavs: 7
  episode_length: 2
observation: {kind: local, neighbours: 3, landmarks: 16, range: 0.5}
run:
  seed: 2
