# Clearpath Husky A200: the robot of the BorealTC recordings (../shared/realdata/husky_borealtc/).
# Geometry from BorealTC and Clearpath's datasheet (50 kg, 0.99 x 0.67 m). Frames: body frame
# B at the geometric centre G, x forward, y left, z up.

wheel_radius: 0.165         # r [m]; in [0.01, 2]
track_width: 0.555          # W [m]; in [0.05, 10]
wheelbase: 0.512            # L [m]; in [0.02, 10]
mass: 50.0                  # m [kg], datasheet; in [0.1, 10000]
yaw_inertia: 5.96           # I_G [kg m^2]: solid box m(l^2 + w^2)/12, l = 0.99, w = 0.67; in [0.0001, 100000]
max_wheel_speed: 6.1        # motor limit [rad/s] (1.0 m/s at r = 0.165); in [0.1, 500]
encoder_ticks_per_rev: 78000  # Husky encoder (the BorealTC data are rim speeds, no ticks); integer in [1, 1e8]

imu:                        # IMU location (x_M, y_M, z_M) in B [m]: not published
  x: 0.0
  y: 0.0
  z: 0.0
