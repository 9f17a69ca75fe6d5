# models: header-only, dependency-free constitutive equations, templated on the scalar so
# Ceres' Jet can differentiate them.
add_library(models INTERFACE)
target_include_directories(models INTERFACE ${PROJECT_SOURCE_DIR})
target_compile_features(models INTERFACE cxx_std_20)
