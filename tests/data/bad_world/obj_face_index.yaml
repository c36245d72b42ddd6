# expect: face_index.obj | faces that index existing vertices
obstacles: [{type: mesh, file: assets/face_index.obj}]
version: 1
