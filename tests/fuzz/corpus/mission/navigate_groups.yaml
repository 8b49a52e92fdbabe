mission: navigate
world: {uavs: 9, landmarks: 9, group_size: 3, episode_length: 25}
