# Clearpath Warthog, wheeled configuration (four wheels on two side rockers, one motor per
# side): the robot of Université Laval's DRIVE recordings (../shared/realdata/warthog/).
# Geometry from DRIVE's configuration and Clearpath's URDF; mass and inertia from the
# datasheet (280 kg, 1.52 x 1.38 m). Frames: body frame B at the geometric centre G, x forward,
# y left, z up. `skidloc calibrate` learns what skidding changes (effective_track_width,
# s_model, the effective wheel radius) from a drive.

wheel_radius: 0.30          # r [m], nominal (DRIVE's wheel_radius); in [0.01, 2]
track_width: 1.08           # W [m], DRIVE's wheel_baseline (the URDF puts the wheels 1.165 m apart); in [0.05, 10]
wheelbase: 0.915            # L [m], axle to axle (2 x 0.457 m rocker arm in the URDF); in [0.02, 10]
mass: 280.0                 # m [kg], datasheet; in [0.1, 10000]
yaw_inertia: 98.0           # I_G [kg m^2]: solid box m(l^2 + w^2)/12, l = 1.52, w = 1.38; in [0.0001, 100000]
max_wheel_speed: 15.0       # motor limit [rad/s] (4.5 m/s at r = 0.30); in [0.1, 500]
encoder_ticks_per_rev: 4096 # not used by the DRIVE data (wheel speeds, no ticks); integer in [1, 1e8]

imu:                        # IMU location (x_M, y_M, z_M) in B [m]: not published for this robot
  x: 0.0
  y: 0.0
  z: 0.0
