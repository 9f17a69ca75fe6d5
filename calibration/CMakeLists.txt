# calibration: Ceres-based fits. Links Ceres, Eigen and models; never dem, never YAML (file
# formats belong to app/).
add_library(calibration
  curve_fit.cc
  predictor_check.cc
  resilient_fit.cc)
target_include_directories(calibration PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(calibration PUBLIC Ceres::ceres Eigen3::Eigen models)
ratchet_warnings(calibration)
