# liosam parameters. The file format is LIO-SAM's own params.yaml: everything lives under the
# top-level key `lio_sam:` with the original key names, so an existing LIO-SAM file works
# unchanged. Keys marked (liosam) are ours; LIO-SAM ignores them and we never require them.
# Unknown keys are reported with a warning; wrong types or impossible values stop the run
# with an error naming the key.
lio_sam:
  # --- Topics (a leading '/' is optional) ---
  pointCloudTopic: "points_raw"       # sensor_msgs/PointCloud2
  imuTopic: "imu_raw"                 # sensor_msgs/Imu, 6- or 9-axis
  gpsTopic: "odometry/gps"            # sensor_msgs/NavSatFix or nav_msgs/Odometry

  # --- Lidar ---
  sensor: velodyne                    # velodyne, ouster, hesai or livox (ring-free path)
  N_SCAN: 16                          # beams
  Horizon_SCAN: 1800                  # columns of the range image
  downsampleRate: 1                   # keep every k-th beam
  lidarMinRange: 1.0                  # m
  lidarMaxRange: 1000.0               # m
  scanPeriod: 0.1                     # (liosam) s; per-point time when the cloud has none

  # --- IMU (continuous-time noise densities; MicroStrain 3DM-GX5-25) ---
  imuAccNoise: 3.9939570888238808e-03   # m/s^2/sqrt(Hz)
  imuGyrNoise: 1.5636343949698187e-03   # rad/s/sqrt(Hz)
  imuAccBiasN: 6.4356659353532566e-05   # m/s^3/sqrt(Hz); 0 is clamped to 1e-6 with a warning
  imuGyrBiasN: 3.5640318696367613e-05   # rad/s^2/sqrt(Hz)
  imuGravity: 9.80511                   # m/s^2
  imuRate: 200.0                        # (liosam) Hz, nominal; used to detect gaps
  useImuOrientation: true               # (liosam) take roll/pitch from a 9-axis IMU at start
  imuRPYWeight: 0.01

  # --- Extrinsics ---
  # Our convention is one transform T_imu_lidar (lidar points -> IMU/body frame). Either give
  # it directly (liosam):
  #   T_imu_lidar: {rotation: [1,0,0, 0,1,0, 0,0,1], translation: [0,0,0]}
  # or LIO-SAM's keys, read as the original code uses them (docs/extrinsics.md):
  #   extrinsicRot   R_lidar_imu: rotates IMU measurements into the lidar frame
  #   extrinsicRPY   the same rotation for the IMU's orientation output
  #   extrinsicTrans position of the IMU origin in lidar-aligned axes
  # giving R_imu_lidar = extrinsicRot^T, t_imu_lidar = -extrinsicRot^T * extrinsicTrans.
  extrinsicTrans: [0.0, 0.0, 0.0]
  extrinsicRot: [1, 0, 0,
                 0, 1, 0,
                 0, 0, 1]
  extrinsicRPY: [1, 0, 0,
                 0, 1, 0,
                 0, 0, 1]

  # --- Features (LOAM) ---
  edgeThreshold: 1.0
  surfThreshold: 0.1
  edgeFeatureMinValidNum: 10
  surfFeatureMinValidNum: 100
  odometrySurfLeafSize: 0.4           # m, planar features of a scan
  mappingCornerLeafSize: 0.2          # m, edge map
  mappingSurfLeafSize: 0.4            # m, planar map

  # --- Keyframes and local map ---
  surroundingkeyframeAddingDistThreshold: 1.0   # m
  surroundingkeyframeAddingAngleThreshold: 0.2  # rad
  surroundingKeyframeDensity: 2.0               # m
  surroundingKeyframeSearchRadius: 50.0         # m
  subKeyframeCount: 25                # (liosam) n most recent sub-keyframes in the local map
  mappingProcessInterval: 0.0         # s; LIO-SAM uses 0.15 (throttle); 0 matches every scan
  maxIterations: 30                   # (liosam) scan-matching iterations
  slidingWindowSize: 10               # (liosam) states in the tightly-coupled window
  estimateGravityTilt: false          # (liosam) estimate gravity's direction in the map (the
                                      # start's tilt, which a still start cannot tell from a
                                      # horizontal accelerometer bias); see the README's status
  z_tollerance: 1000                  # m, LIO-SAM's 2-D robot constraint (off)
  rotation_tollerance: 1000           # rad (off)

  # --- Loop closure ---
  loopClosureEnableFlag: true
  scanContextEnableFlag: true         # (liosam) Scan Context candidates besides distance
  loopClosureFrequency: 1.0           # Hz of stream time (offline runs are deterministic)
  historyKeyframeSearchRadius: 15.0   # m
  historyKeyframeSearchTimeDiff: 30.0 # s
  historyKeyframeSearchNum: 12        # ±m sub-keyframes around a candidate (paper: 12)
  historyKeyframeFitnessScore: 0.3

  # --- GPS ---
  gpsEnableFlag: true                 # (liosam)
  useImuHeadingInitialization: false
  useGpsElevation: false
  gpsCovThreshold: 2.0                # m^2; noisier fixes are skipped
  poseCovThreshold: 25.0              # m^2; add a fix only when the estimate is less sure

  # --- Output ---
  mapSaveLeafSize: 0.2                # (liosam) m, global map voxel size
  saveKeyframeClouds: true            # (liosam)
