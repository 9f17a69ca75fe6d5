# dem_biaxial: the virtual biaxial laboratory on top of the engine (paper Secs. II-IV). No YAML, no
# Ceres: scenes arrive as BiaxialDef structs (app/formats/scene_file.cc reads them from files).
add_library(dem_biaxial
  definition.cc
  sample.cc
  estimate.cc
  rate_trend.cc
  cycle_analysis.cc
  monotonic_analysis.cc
  protocol_stage.cc
  driver.cc)
target_include_directories(dem_biaxial PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dem_biaxial PUBLIC dem GSL::gsl)
ratchet_warnings(dem_biaxial)
