# calibration: Ceres-based fits. Links Ceres, Eigen and models; never dem.
add_library(calibration INTERFACE)
target_include_directories(calibration INTERFACE ${PROJECT_SOURCE_DIR})
