# How a robot's recording is laid out, for `skidloc import --format FILE`. Every key is
# optional; the values shown are the defaults (the CSV layout of ../shared/realdata/README.md
# and the usual ROS topic names). The import command's flags override these keys.

csv:
  time_unit: s              # the time column's unit: s, ms, us or ns (since the epoch or any origin,
                            # the same for every file)
  imu_columns: [t, gx, gy, gz, ax, ay, az]   # IMU file: time, angular rates, specific force
  wheel_columns: [t, w_left, w_right]        # wheel file: time, left and right side

imu:
  gyro_unit: rad/s          # rad/s or deg/s
  accel_unit: m/s2          # m/s2 or g; the specific force (about +9.8 m/s^2 on z at rest), not
                            # gravity-compensated acceleration
  frame: flu                # flu: x forward, y left, z up (ROS REP 103); frd: x forward, y right,
                            # z down (turned to flu: y and z negated)

wheels:
  unit: rad/s               # rad/s, deg/s, rpm, m/s (rim speed: needs wheel_radius or --robot),
                            # rad or deg (accumulated joint angle), ticks (needs ticks_per_rev)
  left_sign: 1              # -1 for a side whose forward rotation is recorded negative
  right_sign: 1
  ticks_per_rev: 0          # encoder ticks per wheel revolution, for unit ticks
  wheel_radius: 0           # [m], for unit m/s (default: robot.yaml's with --robot)
  left_joints: []           # JointState joint names of the left side (several: averaged); empty:
  right_joints: []          #   every joint whose name contains "left" / "right"
  positions: false          # JointState: use the joints' positions (speeds over each interval)
                            # instead of their velocities

reference:
  frame: flu                # flu, or frd: an FRD body in an NED world (turned to z up)

bag:                        # ROS 1 (.bag) and ROS 2 (rosbag2 sqlite3) bags
  imu_topic: ""             # sensor_msgs/Imu; "": /imu/data, else the bag's only Imu topic
  joints_topic: ""          # sensor_msgs/JointState; "": /joint_states, else the only one
  reference_topic: ""       # nav_msgs/Odometry or geometry_msgs/PoseStamped; "": no reference
  cloud_topic: ""           # sensor_msgs/PointCloud2 (x, y, z FLOAT32), for mapping; "": none
  cloud_pose: []            # [x, y, z, roll, pitch, yaw] of the cloud sensor on the body [m, rad],
                            # when /tf_static does not mount its frame
  stamps: header            # header: the messages' stamps; bag: the bag's receive times

repeats:                    # a logger that records the latest message again and again
  mode: auto                # auto: dropped in a stream found to be held (docs/howto-import.md,
                            # "Sample-and-hold loggers"); drop; keep
  max_hold: 0.25            # a held value is kept once this long after the last kept one [s], > 0
