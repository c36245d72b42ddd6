# expect: missing_package_mesh.urdf | package://no_such_description/meshes/base.stl | robot.package_paths
robot: {urdf: assets/missing_package_mesh.urdf}
version: 1
