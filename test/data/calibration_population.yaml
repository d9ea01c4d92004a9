# A benchmark population with known parameters for the calibration recovery test
# (test/sumo/calibration_benchmark_test.cc): fixed-timing HRT in every group but rear ends,
# Markkula 2016 α for rear ends, a three-point jerk PMF and a truncated normal deceleration.
bins: 20
inattentive:
  weight: 0.0
  extra_delay: {values: [1.0], probs: [1.0]}
responders:
  passenger:
    default:
      hrt: {lognormal: [0.1, 0.35], clip: [0.3, 2.5]}
      jerk: {values: [6.0, 12.0, 23.0], probs: [0.25, 0.5, 0.25]}
      decel: {normal: [6.5, 1.3], clip: [3.0, 9.5]}
    rear_end:
      timing: markkula2016
      alpha: {normal: [0.2, 0.3], clip: [-0.5, 1.2]}
