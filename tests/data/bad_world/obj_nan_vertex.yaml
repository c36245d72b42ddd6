# expect: nan_vertex.obj:1 | finite vertex coordinates | 'nan'
obstacles: [{type: mesh, file: assets/nan_vertex.obj}]
version: 1
