# dem: the DEM engine and the virtual lab. No YAML, no Ceres (library boundary).
add_library(dem INTERFACE)
target_include_directories(dem INTERFACE ${PROJECT_SOURCE_DIR})
