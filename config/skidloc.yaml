# Pipeline configuration for `skidloc replay` (the default when --config is not given).

robot: robot.yaml           # robot description: a path relative to this file, or an inline map

estimator:
  class_name: skidloc::SlipAwareEKF    # any registered skidloc::Estimator (see --plugins):
                            # SlipAwareEKF, ConventionalEKF, ImuStrapdown, WheelOdometry
  params:                   # of SlipAwareEKF; every key optional (defaults shown where they differ
                            # from the code's, which are the paper's 9-state filter's)
    constraints: slip_aware # body-velocity pseudo-measurements: slip_aware (the paper's (5)-(10),
                            # as `scheme` selects), no_slip (a conventional EKF: v_Bx from the wheels
                            # without slip, v_Gy = 0; = skidloc::ConventionalEKF) or none (IMU-only
                            # strapdown; = skidloc::ImuStrapdown); keys without effect are errors
    scheme: 3               # measurement set of paper §V: 1, 2 or 3 (--scheme overrides)
    estimate_biases: true   # accelerometer and gyro biases as states (false: the paper's 9 states)
    model_errors: true      # 20 states: + the constraints' correlated errors e_x, e_y and the robot
                            # parameters of the online calibration (docs/equations.md)
    online_calibration: auto  # learn S_hat(0), S_hat(1) of eq. (10) and the wheel-radius scale
                            # online: true, false, or auto (the wheel scale always, S_hat when the robot file has no s_model)
    # s_anchor_std:         # prior sigma of ln S_hat(0), ln S_hat(1) [-], > 0 (default 0.3, i.e.
                            # +-35 %, around a fitted s_model; 1.5 without one, around a constant
                            # S at the paper's S_hat(1) = 7.46 cm: docs/equations.md)
    s_anchor_walk: 0.01     # their random walk [1/sqrt(s)], >= 0
    wheel_scale_std: 0.05   # prior sigma of the wheel-radius scale [-], > 0
    wheel_scale_walk: 1.0e-4  # its random walk [1/sqrt(s)], >= 0
    # track_width_std:      # prior sigma of the effective track width W_e, relative [-], > 0
                            # (default 0.1 around robot.yaml's effective_track_width, 0.5 around
                            # track_width without one); learned with the wheel scale, from steady
                            # turns, for wheel odometry (the EKF's yaw is the gyro's)
    track_width_walk: 1.0e-3  # its random walk, relative [1/sqrt(s)], >= 0
    track_width_spread: 0.1   # sigma of one turning sample's W_e, relative [-], > 0 (correlated
                            # over model_error_time: docs/equations.md "The effective track width")
    imu_pitch_std: 0.0      # prior sigma of the IMU's mounting pitch against the body [rad], learned
                            # from v_Bz (with model_errors; summary.json's calibration.imu_pitch_deg);
                            # while turning; 0: the IMU's axes are the body's. Set 0.035 (2 deg) when
                            # the IMU is not known to be level with the body to a few tenths of a
                            # degree: 0.5 deg unknown makes the height drift at 1 % of the speed
                            # (2.6x the 3-D ATE, 2 deg 10x); learning it costs ~1 mm/s of height drift
                            # where it is level, nothing horizontally (docs/results.md, "The IMU's
                            # mounting pitch")
    accel_noise_density: 0.003   # [m/s^2/sqrt(Hz)], > 0
    gyro_noise_density: 1.7e-4   # [rad/s/sqrt(Hz)], > 0
    accel_bias_walk: 1.0e-4      # [m/s^3/sqrt(Hz)], >= 0
    gyro_bias_walk: 1.0e-5       # [rad/s^2/sqrt(Hz)], >= 0
    init_accel_bias_std: 0.05    # turn-on bias of a low-cost MEMS part [m/s^2], > 0
    init_gyro_bias_std: 0.005    # ... [rad/s] (0.3 deg/s), > 0
    vx_std: 0.01            # sigma of the v_Bx constraint's error: vx_std + vx_rel*|v| [m/s] (with
    vx_rel: 0.01            #   model_errors: of its correlated part e_x) (vx_rel dimensionless)
    vy_std: 0.01            # sigma of v_By's error: vy_std + s_std*|yaw rate| [m/s]
    s_std: 0.04             # spread of S around S_hat(gamma) [m]
    model_error_time: 1.0   # correlation time of e_x, e_y [s], > 0
    constraint_white_std: 0.02  # the white part of the v_Bx, v_By constraints [m/s], > 0
    response_time: 0.15     # the body lags the wheels by about this: sigma grows by it times the
                            # rate of change of each constraint's value (starts, turn entries) [s]
    vy_huber: 1.0           # an innovation of v_By beyond this many sigmas counts as this many
                            # (Huber weight) [-], >= 0; 0: the paper's plain update
    vz_std: 0.02            # sigma of v_Bz = 0 [m/s]
    gate_raise: 9.0         # slide gate: the constraints' joint NIS, low-passed over gate_time, above
    gate_clear: 4.0         #   this starts a slide, below gate_clear it ends [-]; 0: no gate
    gate_time: 0.1          # [s]
    gate_max_time: 3.0      # a slide ends after this long at the latest [s]
    gate_holdoff: 1.0       # and no new one starts for this long after one ended [s]
    slide_error_std: 0.3    # sigma of the constraints' error while sliding [m/s]; with the two
                            # keys below (20 states) the speed a slide may add instead: over a
                            # slide of length t the position's variance grows by
                            # (slide_error_std t)^2
    gate_model_errors: true # the gate also counts e_x, e_y against their sigma (they absorb a slide
                            # a sample at a time, so the innovation alone never opens it; 20 states)
    slide_widens_position: true  # a slide widens only the position's covariance: the constraints
                            # stay (loosening them cost more than the slide, docs/equations.md
                            # "The slide gate"), the estimate is the one without the gate, and the
                            # covariance admits the slide (kin_strip's 10-run NEES on seeds
                            # 201-210: 145 -> 1.44, docs/results.md)
    constraints_correct: [position, velocity, tilt, accel_bias]  # what the constraints may correct
                            # (also: yaw, gyro_bias); the others are corrected only at standstill
    standstill_updates: true  # zero-velocity and zero-rate updates while the wheels stand still
    standstill_settle: 0.2  # ... after they have stood still this long [s]
    zupt_std: 0.01          # sigma of the zero velocity [m/s]
    imu_timestamp: end      # end: a sample is the mean over the interval ending at its stamp
                            # (MEMS parts, the simulator); start: eq. (13) as printed
    vx_slip: auto           # v_Bx of eq. (6) with the slip estimates (7): true (the paper), false,
                            # or auto: not while the wheel-radius scale is learned online, which
                            # then carries the slip common to both sides (docs/equations.md,
                            # "Slip and the wheel-radius scale"; the default since 2026-12-23:
                            # ahead of ConventionalEKF on the kinematic ICR data, docs/results.md)
    slip_time_constant: 3.0 # low-pass of the slip estimates [s], >= 0 (the raw estimate swings
                            # with the filter's forward-speed error; docs/results.md)
    min_rim_speed: 0.05     # no slip estimate below this rim speed [m/s]
    s_min_yaw_rate: 0.1     # measured S = -v_Gy/yaw_rate only above this [rad/s]
    wheel_timeout: 0.1      # wheel data older than this is not used [s]
    max_gap: 0.5            # an IMU gap longer than this inflates the covariance [s]
    alignment_time: 1.0     # static alignment while at rest at the start, at most [s]

monitor:                    # slide alerts (every key optional; defaults shown)
  min_yaw_rate: 0.3         # S = -v_Gy/yaw rate is only used above this |yaw rate| [rad/s]
  min_speed: 0.1            # ... and this forward speed [m/s]
  full_yaw_rate: 0.6        # below this |yaw rate| the S residual counts with weight |yaw rate|/this:
                            # a lateral-velocity error grows in S as 1/|yaw rate| [rad/s] (>= min_yaw_rate)
  smoothing: 0.05           # low-pass of the evidence [s]
  baseline: 1.0             # slow baseline subtracted from it [s]: slides are fast, drift is slow
  residual_raise: 0.04      # alert when S - S_hat(gamma) rises this much above its baseline [m]
  residual_clear: 0.02      # ... and clear below this [m] (<= residual_raise)
  residual_fall_raise: 0.0325  # or when it falls this much below its recent high or below 0,
                            # whichever is lower (front wheels washing out on sand) [m]; 0: falls
                            # are ignored
  residual_fall_clear: 0.02 # [m] (<= residual_fall_raise)
  fall_reference_up: 0.2    # that recent high follows S up with this time constant, and down with
                            # the baseline's [s] (<= baseline)
  fall_holdoff: 1.5         # falls are ignored for this long after S last rose: S undershoots
                            # the model as a slide ends [s]
  innovation_raise: 0.06    # or when the v_By innovation rises this much [m/s]
  innovation_clear: 0.03    # [m/s]
  innovation_min_residual: 0.02  # the innovation counts only while S - S_hat has risen this much too [m]
  slip_raise: 0.35          # alert when |slip| exceeds this [-]
  slip_clear: 0.25          # [-]
  slip_settle: 1.0          # slip counts only after this long in motion (the estimate overshoots
                            # while the wheels spin up from rest) [s]
  transient_accel: 0.0      # S is ignored while the wheels' mean rim speed changes faster than this
                            # (starting, stopping: the body lags the wheels) [m/s^2]; 0: never.
                            # 0.5 silences the two stops of 12 figure8 seeds where S falls 9 cm
                            # below the model, but also the second robot's braking slide on sand
  transient_hold: 0.2       # ... and this long after [s]
  margin_raise: 0.1         # warn when |commanded radius|/R_min - 1 drops below this [-]: 0.1 warns
                            # 1.8-2.0 s before the spiral slides with the derived R_min (both robots)
  margin_clear: 0.15        # [-] (>= margin_raise)
  stability_model: derived  # R_min of that margin [m]: derived = the smallest no-slip radius whose
                            # steady turn at the commanded speed keeps every wheel within its
                            # friction peak on stability_terrain (docs/equations.md); paper = eq. (31),
                            # one radius per robot (0.50 m for robot.yaml; with margin_raise 0 and
                            # margin_clear 0.05 the earlier default). Against the simulator's
                            # steady-turn sweeps (scripts/stability_map.sh, docs/results.md) derived
                            # classifies 100 % of the runs on every terrain when it knows the terrain,
                            # 94-100 % on concrete, grass, gravel and 63-65 % on sand assuming
                            # concrete; (31) 93-96 % and 64-69 %
  stability_terrain: concrete  # built-in material the derived R_min assumes: concrete, grass,
                            # gravel or sand
  min_duration: 0.1         # evidence must last this long to raise [s]
  min_wheel_intervals: 2.0  # ... and S_spike and slip evidence this many of the data's own wheel
                            # intervals (a running mean) [-]: at 6.5 Hz that is 0.31 s, so one or
                            # two wheel readings raise nothing; 0: min_duration alone
  start_settle: 2.0         # no slide or slip alert in the estimate's first seconds: a recording
                            # that starts in motion leaves the filter converging from a guess [s]
  clear_duration: 0.3       # and stay below the clear level this long to end [s]
  merge_gap: 0.5            # events of one cause closer than this are one event [s]
  slide_detector: s_spike   # what raises slide alerts: s_spike (S - S_hat and the v_By innovation in
                            # metres, the thresholds above), cusum (the lateral residual in units of
                            # the filter's own sigma, the keys below), or both
  cusum_reference: 1.0      # k [sigma]: lateral residual below this counts against a slide, >= 0
  cusum_threshold: 0.5      # h [sigma s]: raise when the sum of (z - k) dt or of (-z - k) dt exceeds it, > 0
  cusum_clear: 0.3          # the sums at 0 this long clear the alert [s], >= 0

mapping:                    # OctoMap of every range observation at the estimated pose (--no-map: off)
  enabled: true
  resolution: 0.1           # voxel edge [m], in [0.02, 10]
  max_range: 30.0           # longer rays only clear free space up to here [m], at most 1000 and 5000 voxels; < 0: no limit
  prob_hit: 0.7             # occupancy probability of an endpoint's voxel, in (0.5, 1)
  prob_miss: 0.4            # of a voxel a ray crosses, in (0, 0.5)
  clamping_min: 0.1192      # probabilities stay within [clamping_min, clamping_max]
  clamping_max: 0.971
  occupancy_threshold: 0.5  # occupied above this probability
  z_min: -1.0e9             # points below this world height are dropped [m]
  z_max: 1.0e9              # ... and above this [m]
  decimation: 1             # use every n-th point of a scan [-], >= 1
  # sensor_labels: [lidar]  # only these sensors (default: every range observation)
  snapshot_period: 0        # also write snapshots/map_<t>.bt every this many seconds of data [s]; 0: none
  occupancy_box: 2.0        # occupancy.csv: half-size in x and y of the box around the robot [m], in (0, 50]
  occupancy_z_min: 0.1      # ... its bottom and top above the robot's frame [m], in [-50, 50]
  occupancy_z_max: 2.0
  threads: 2                # ray-tracing threads of the insertion, in [1, 64]
  fast_insertion: true      # false: OctoMap's own insertPointCloud (the same map, slower)
  queue_size: 64            # scans waiting for the mapping thread [-]

dds:                        # `replay --dds`, `play`, `live`, `echo` (every key optional; defaults shown)
  # profile: dds/loopback.xml   # Fast DDS XML profiles [path]; default: config/dds/loopback.xml
                            # (loopback only). For a real network: dds/lan.xml or
                            # dds/discovery_server.xml (edit the addresses first). --dds-profile overrides.
  participant_profile: skidloc  # the <participant profile_name=...> used
  # domain_id: 0            # DDS domain, 0..232 (default: $ROS_DOMAIN_ID, else 0); --domain overrides
  robot_id: skidloc         # key of the slide alerts (one instance per robot); --robot-id overrides
  odom_frame: odom          # frame_id of odometry, pose and alerts
  base_frame: base_link     # child_frame_id of the odometry
  imu_frame: imu_link       # frame_id of the IMU messages `play` publishes
  left_joint: wheel_left_joint    # JointState names of the wheels `live` reads and `play` writes
  right_joint: wheel_right_joint
  sensor_queue_depth: 2000  # reliable keep-last depth of rt/imu/data and rt/joint_states [samples]
  fleet_size: 1000          # alert instances (robots) a reader or writer keeps [-]

reorder_window: 0.05        # samples of different sensors are put in time order within this [s]
live_reorder_window: 0.0    # the same for `skidloc live` [s]: 0 = each sample at once (lowest
                            # latency); a sample older than one already used is still passed on
                            # (a late wheel reading stays the newest the estimator has) and counted
fallback_estimator: skidloc::WheelOdometry   # used, with a warning, when the data has no IMU
wheel_speeds:               # wheel speeds from encoder tick counts (every key optional; defaults shown)
  quantisation_std: 0.005   # the counts' rounding may add at most this sigma to a rim speed [m/s]:
                            # an encoder coarser than that over one reading (robot.yaml's ticks, or
                            # steps the counts show, reported in summary.json and warned about) has
                            # its speeds taken over a longer window; 1.0: always one reading
  max_window: 0.25          # ... of at most this [s]

# plugins: [path/to/libother.so]   # extra libraries to load (same as --plugins); an entry of
#                           # estimator:, pipeline: or stages: may name its own with plugin:
# pipeline:                 # the run's own stages, in order (absent: these four); drop or
#   - class_name: skidloc::SlideMonitorStage    # reorder them. Alerts, states.csv's slide flag
#   - class_name: skidloc::EstimateFilesStage   # trajectory.tum, states.csv, estimates.rawlog
#   - class_name: skidloc::AlertFileStage       # alerts.jsonl
#   - class_name: skidloc::OccupancyMapStage    # map.ot, map.bt, occupancy.csv (--no-map: off)
#                           # the monitor's and mapper's params: `monitor:`, `mapping:` above, or
#                           # `params:` of their entry (not both)
# stages:                   # more stages after those of `pipeline:`, by class name
#   - class_name: skidloc::DdsPublisher   # = replay --dds: odometry, pose, alerts over DDS
#     params: {flush_timeout: 2.0}        # wait this long for acknowledgements at the end [s]
#   - class_name: acme::EstimateCounter   # another library's, loaded from its entry's
#     plugin: /opt/acme/lib/libacme.so    # plugin: (a relative path: to this file's folder) or plugins:
