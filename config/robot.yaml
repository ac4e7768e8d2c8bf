# Robot description for skidloc: a four-wheel skid-steered platform of the paper's size class,
# and the robot `skidloc sim` simulates. Values approximate a Pioneer 3-AT (Adept MobileRobots
# P3-AT operations manual / datasheet: body 50.8 x 49.7 cm, 12 kg, 21.5 cm diameter wheels);
# quantities the datasheet does not give are derived or chosen as noted.
# Frames: body frame B at the geometric centre G, x forward, y left, z up.

wheel_radius: 0.1075        # r [m], effective wheel radius (21.5 cm wheel diameter); in [0.01, 2]
track_width: 0.40           # W [m], lateral distance between left and right wheel centres (body width 49.7 cm minus a tyre width); in [0.05, 10]
wheelbase: 0.27             # L [m], longitudinal distance between front and rear axles (P3-AT axle spacing, about 27 cm); in [0.02, 10]
mass: 12.0                  # m [kg], robot mass without payload; in [0.1, 10000]
yaw_inertia: 0.50           # I_G [kg m^2] about G; solid box m(l^2 + w^2)/12 with l = 0.508, w = 0.497; in [0.0001, 100000]
mass_centre_x: 0.03         # x of the mass centre ahead of G [m] (battery and electronics forward); in [-L/2, L/2], default 0
max_wheel_speed: 15.0       # motor limit [rad/s] (about 143 rpm); in [0.1, 500], default 15
encoder_ticks_per_rev: 19150  # encoder ticks per WHEEL revolution; integer in [1, 1e8] (Pioneer-class drive, approximately: 500-tick motor encoders behind a 38.3:1 gearbox)
# effective_track_width: 0.43  # optional: W_e [m], the width for which r (w_R - w_L)/W_e is the
                            # yaw rate of wheel odometry (WheelOdometry); a skid-steered robot's is
                            # 1 to about 2.5 W. `skidloc calibrate` writes it; in [W/2, 5 W]

imu:                        # IMU location (x_M, y_M, z_M) in B [m], each in [-10, 10]
  x: 0.0
  y: 0.0
  z: 0.20

s_model:                    # eq. (10): S_hat(gamma) = a1 / (a2 |gamma| + a3); optional
  # Fitted to this robot's simulated calibration run (scripts/calibrate_s_model.sh, RMS
  # residual 0.41 cm), as the paper fitted its own robot. Without this block the paper's
  # coefficients apply: a1 = 2.148 cm, a2 = 0.249, a3 = 0.039.
  a1: 0.02148               # [m], in [0.0001, 1] (normalisation: (10) only fixes a2/a1 and a3/a1)
  a2: 0.036537              # dimensionless; in [0, 1000]
  a3: 0.276097              # dimensionless; in [0.0001, 1000]
