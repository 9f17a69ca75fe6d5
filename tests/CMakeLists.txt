find_package(GTest REQUIRED)
include(GoogleTest)

# ratchet_add_test(NAME <name> SOURCES <files...> LIBS <targets...> [LABELS unit|verification|slow ...])
# One executable per test file (Ceres' ceres_test), each test case discovered into CTest with the
# labels given. `make test` runs everything but the `slow` label.
function(ratchet_add_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gmock GTest::gtest_main)
  target_include_directories(${T_NAME} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${T_NAME} PRIVATE
    RATCHET_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    RATCHET_BINARY_DIR="${PROJECT_BINARY_DIR}")
  ratchet_warnings(${T_NAME})
  gtest_discover_tests(${T_NAME}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    PROPERTIES LABELS "${T_LABELS}"
    DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(models)
add_subdirectory(dem)
add_subdirectory(dem/biaxial)
add_subdirectory(calibration)
add_subdirectory(app)
