# expect: negative_mass.urdf | a positive mass for link 'base_link'
robot: {urdf: assets/negative_mass.urdf}
version: 1
