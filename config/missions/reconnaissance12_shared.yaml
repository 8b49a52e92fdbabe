# Reconnaissance with 12 UAVs flown by the one shared actor (issue 19): a 4 m x 4 m area (the
# density of navigate12.yaml) covered by 12 footprints of 0.45 m; every UAV flies
# models/navigate_shared/shared.actor to the planned points, without groups.
mission: reconnaissance
reconnaissance:
  # The area: a polygon, vertices in order (either sense), m. Here a 4 m x 4 m square, the
  # spawn square of navigate12.yaml (12 UAVs at navigate's density).
  area: [[-2, -2], [2, -2], [2, 2], [-2, 2]]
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
  uavs: 12               # one point per UAV (landmarks = uavs)
  agent_spawn: 2.0       # m: the area of 12 UAVs at navigate's density (half-width sqrt(N / 3))
  landmark_spawn: 2.0    # m: the square the planned points lie in
  # UAVs take off from pads at least this far apart (m; 2 x uav.size + the shield margin):
  # with MPE's independent spawns UAVs overlap at reset and bounce into each other
  # (docs/world.md "Spawn separation").
  spawn_separation: 0.45
  episode_length: 60     # steps: a larger area than reconnaissance6.yaml's, so 10 more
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
