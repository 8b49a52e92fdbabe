# Reconnaissance with 6 UAVs flown by the one shared actor (issue 19): the area, footprint and
# plan of reconnaissance6.yaml; every UAV flies models/navigate_shared/shared.actor to the
# planned points, without groups and without one-UAV actors.
mission: reconnaissance
reconnaissance:
  # The area: a polygon, vertices in order (either sense), m. Here the 2 m x 2 m square the
  # navigate actors were trained in (landmarks spawn in [-1, 1]^2: world.landmark_spawn).
  area: [[-1, -1], [1, -1], [1, 1], [-1, 1]]
  # Each UAV's detection footprint on the ground: a disc of `radius` m, or the cone of a
  # camera at `altitude` m with a full field of view of `fov` degrees
  # (radius = altitude * tan(fov / 2)).
  footprint: {radius: 0.45}
  grid: 60               # cells per side of the planning grid
  eval_grid: 200         # cells per side of the grid the covered fractions are estimated on
  lloyd_iterations: 100  # Lloyd relaxation rounds (it stops earlier once the points settle)
  search_iterations: 400 # rounds of the local search on the covered fraction
  seed: 1                # k-means++ initialisation of the points
  restarts: 8            # starts (k-means++ draws) planned; the one covering most is flown
  separation: 0.45       # m kept between two points: 2 x uav.size + the shield margin
world:
  uavs: 6                # one point per UAV (landmarks = uavs)
  # UAVs take off from pads at least this far apart (m; 2 x uav.size + the shield margin):
  # with MPE's independent spawns, 6 UAVs in this square overlap at reset in about 2 of 3
  # episodes and bounce into each other (docs/world.md "Spawn separation").
  spawn_separation: 0.45
  episode_length: 50     # steps: the navigate actors settle on their points within ~25
# `observation:` the local observation of the shared actor (docs/shared.md): 5 nearest UAVs,
# 6 nearest places within 3 m. The planned points are its landmarks.
observation: {kind: local, neighbours: 5, landmarks: 6, range: 3.0}
success:
  max_collisions: 0
  count: avoidable
shield:
  enabled: true
  margin: 0.15           # m beyond the two radii; navigate.yaml has 0.1 (docs/missions.md)
  horizon: 6
  # Predict the contact forces too: a pair overlapping at reset bounces apart at full
  # speed, into a third UAV that took both as still (docs/shield.md, docs/missions.md).
  contacts: true
  # ... over the whole horizon (a spawn pair is kicked twice), and when no action is safe
  # escape from the first contact, sharing the escape with the UAV in the way
  # (docs/shield.md; 6 UAVs crowd the square).
  crowd: true
run:
  seed: 1
  mode: lockstep
  rate_hz: 10
  ready_timeout: 20
  action_timeout: 2
  steps: 0
