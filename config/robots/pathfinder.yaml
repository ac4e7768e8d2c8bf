# WVU Pathfinder rover (four-wheel skid-steer): the robot of the corenav-GP recordings
# (../shared/realdata/pathfinder/). Wheel radius and track from CoreNav's INS parameters; the
# wheelbase, mass and inertia are not published and are estimates for a rover of its size
# (chosen: 0.5 m, 30 kg). Frames: body frame B at the geometric centre G, x forward, y left,
# z up.

wheel_radius: 0.11          # r [m]; in [0.01, 2]
track_width: 0.555          # W [m] (CoreNav's INS::wheelbase, used as the track); in [0.05, 10]
wheelbase: 0.50             # L [m] (estimate); in [0.02, 10]
mass: 30.0                  # m [kg] (estimate); in [0.1, 10000]
yaw_inertia: 1.9            # I_G [kg m^2]: solid box m(l^2 + w^2)/12, l = 0.8, w = 0.7 (estimates)
max_wheel_speed: 20.0       # [rad/s] (2.2 m/s at r = 0.11); in [0.1, 500]
encoder_ticks_per_rev: 4096 # not used (the data are wheel speeds); integer in [1, 1e8]

imu:                        # IMU location (x_M, y_M, z_M) in B [m]: CoreNav's lever arm is
  x: 0.0                    # (-T_r/2, 0, -2r) to the wheel, i.e. the IMU is not at G; unknown
  y: 0.0
  z: 0.0
