# expect: empty.obj | obstacles[0].file | vertices
obstacles: [{type: mesh, file: assets/empty.obj}]
version: 1
