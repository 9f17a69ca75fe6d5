# calibration: Ceres-based fits. Links Ceres, Eigen and models; never dem, never YAML (file
# formats belong to app/).
add_library(calibration
  curve_fit.cc
  hysteresis_fit.cc
  linear_least_squares.cc
  loop_series.cc
  polynomial_fit.cc
  power_law.cc
  predictor_check.cc
  resilient_fit.cc)
target_include_directories(calibration PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(calibration PUBLIC Ceres::ceres Eigen3::Eigen models)
ratchet_warnings(calibration)
