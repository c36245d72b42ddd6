# expect: wheels_differ.urdf | two wheels of the same radius
robot: {urdf: assets/wheels_differ.urdf}
version: 1
