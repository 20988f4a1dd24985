# A harder area: boxes, two cans, a triangular block, a thin angled board and a soft
# cushion (which often gives no echo), several of them inside the explored area.
name: cluttered
size: [1.6, 1.6]
walls: true
start: [0.8, 0.8, 0.0]
obstacles:
  - {box: [0.20, 0.20, 0.15, 0.15]}
  - {box: [1.20, 1.20, 0.20, 0.15]}
  - {box: [0.95, 0.45, 0.10, 0.10]}
  - {circle: [0.60, 0.95, 0.033]}
  - {circle: [1.05, 0.90, 0.033]}
  - {polygon: [[0.25, 1.20], [0.45, 1.40], [0.30, 1.45]]}
  - {segment: [[1.25, 0.20], [1.45, 0.55]]}
  - {box: [0.60, 0.55, 0.06, 0.06], material: soft}
