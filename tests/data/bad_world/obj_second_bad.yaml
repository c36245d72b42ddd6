# expect: obstacles[1].file | face_index.obj
obstacles:
  - {type: box, position_m: [5, 5], size_m: [0.5, 0.5, 0.5]}
  - {type: mesh, file: assets/face_index.obj, position_m: [7, 7]}
version: 1
