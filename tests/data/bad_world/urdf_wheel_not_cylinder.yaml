# expect: wheel_not_cylinder.urdf | a cylinder or sphere collision on wheel link 'left_wheel'
robot: {urdf: assets/wheel_not_cylinder.urdf}
version: 1
