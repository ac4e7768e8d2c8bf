# Calibration run for the S(gamma) law (10): a slow sweep of turn ratios both ways on concrete,
# staying inside the stable region of (31). `scripts/calibrate_s_model.sh` fits a1..a3 to it;
# the evaluation datasets in rawlogs/ are never used for the fit.
name: calibration
description: sweep of wheel-speed ratios on concrete for fitting eq. (10)
duration: 60.0              # [s]
commands:                   # wheel speeds [rpm]
  - {t: 0.0, left_rpm: 0, right_rpm: 0}
  - {t: 1.0, left_rpm: 60, right_rpm: 60}
  - {t: 15.0, left_rpm: 85, right_rpm: 40}
  - {t: 16.0, left_rpm: 85, right_rpm: 40}
  - {t: 30.0, left_rpm: 60, right_rpm: 60}
  - {t: 44.0, left_rpm: 40, right_rpm: 85}
  - {t: 45.0, left_rpm: 40, right_rpm: 85}
  - {t: 59.0, left_rpm: 70, right_rpm: 55}
  - {t: 60.0, left_rpm: 0, right_rpm: 0}
terrain:
  default: concrete
sensors:
  lidar: {enabled: false}
