# expect: missing_mesh.yaml:4:11: | obstacles[0].file | an existing file
obstacles:
  - type: mesh
    file: meshes/nope.obj
version: 1
