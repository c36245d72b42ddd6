# expect: flat_line.obj | non-zero area
obstacles: [{type: mesh, file: assets/flat_line.obj}]
version: 1
