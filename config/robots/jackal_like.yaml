# A second robot, to check that the slide monitor's thresholds carry over from the first: a
# four-wheel skid-steered platform of Clearpath Jackal size (datasheet: 50.8 x 43.0 cm, 17 kg,
# 20 cm wheels; wheelbase 26.2 cm, track 37.6 cm). Heavier, narrower and with the mass centre
# behind G, unlike config/robot.yaml; quantities the datasheet does not give are chosen as noted.
# Frames: body frame B at the geometric centre G, x forward, y left, z up.

wheel_radius: 0.098         # r [m]; in [0.01, 2]
track_width: 0.376          # W [m]; in [0.05, 10]
wheelbase: 0.262            # L [m]; in [0.02, 10]
mass: 17.0                  # m [kg]; in [0.1, 10000]
yaw_inertia: 0.63           # I_G [kg m^2]: solid box m(l^2 + w^2)/12, l = 0.508, w = 0.430; in [0.0001, 100000]
mass_centre_x: -0.02        # x of the mass centre ahead of G [m] (battery at the back; chosen)
max_wheel_speed: 20.0       # motor limit [rad/s] (2 m/s at r = 0.098); in [0.1, 500]
encoder_ticks_per_rev: 78000  # encoder ticks per wheel revolution (chosen); integer in [1, 1e8]

imu:                        # IMU location (x_M, y_M, z_M) in B [m]
  x: 0.05
  y: 0.0
  z: 0.15

s_model:                    # eq. (10), fitted to this robot's simulated calibration run
  # (skidloc sim --scenario calibration --seed 99 --robot config/robots/jackal_like.yaml, then
  # skidloc fit: 7018 samples, RMS residual 0.34 cm), as for config/robot.yaml.
  a1: 0.02148               # [m], in [0.0001, 1] (normalisation: (10) only fixes a2/a1 and a3/a1)
  a2: 0.532268                # in [0, 1000]
  a3: 1.085300                # in [0.0001, 1000]
