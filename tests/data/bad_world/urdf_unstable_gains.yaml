# expect: robot.motor.kp_nm_per_radps | stable when wheel 'wheel_left_link' slips | kp below
robot: {urdf: ../../../worlds/robots/burger_bot.urdf, motor: {kp_nm_per_radps: 0.08, ki_nm_per_rad: 1.0}}
version: 1
