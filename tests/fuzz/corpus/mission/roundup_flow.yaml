mission: roundup
world: {pursuers: 2, targets: 2, obstacles: 0, pursuer: {size: 0.1}, target: {max_speed: 1.3}}
