# The small arena (small.yaml) with the robot starting turned by 30 degrees (0.5236 rad):
# the session starts its maps at the world's start heading, so the map comes out in the
# world's frame and scores as well against it as small.yaml's.
name: small-turned
size: [1.2, 1.2]
walls: true
start: [0.6, 0.6, 0.5235987755982988]
obstacles:
  - {box: [0.82, 0.82, 0.16, 0.16]}
