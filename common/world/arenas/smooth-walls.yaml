# The sonar's worst case (seed 3.2): smooth walls and blocks that reflect sound away at
# steep incidence, an angled smooth block, a soft cushion and one ordinary can. The walls
# are smooth segments, so the built-in normal walls are off.
name: smooth-walls
size: [1.6, 1.6]
walls: false
start: [0.8, 0.8, 0.0]
obstacles:
  - {segment: [[0.0, 0.0], [1.6, 0.0]], material: smooth}
  - {segment: [[1.6, 0.0], [1.6, 1.6]], material: smooth}
  - {segment: [[1.6, 1.6], [0.0, 1.6]], material: smooth}
  - {segment: [[0.0, 1.6], [0.0, 0.0]], material: smooth}
  - {box: [0.30, 0.35, 0.20, 0.12], material: smooth}
  - {polygon: [[1.05, 0.30], [1.35, 0.45], [1.15, 0.65]], material: smooth}
  - {circle: [1.10, 1.10, 0.06], material: soft}
  - {circle: [0.60, 1.05, 0.033]}
