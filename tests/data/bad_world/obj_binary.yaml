# expect: binary.obj | obstacles[0].file | vertices
obstacles: [{type: mesh, file: assets/binary.obj}]
version: 1
