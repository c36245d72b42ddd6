# expect: not_xml.urdf | robot.urdf | a valid URDF robot
robot: {urdf: assets/not_xml.urdf}
version: 1
