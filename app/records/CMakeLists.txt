# ratchet_records: laboratory (or DEM) repeated-load records reduced like a laboratory (AASHTO
# T 307): cycles from a time series, M_R per sequence, resilient fits, the shakedown range, the
# material file and plots of `ratchet lab`.
add_library(ratchet_records records.cc lab_run.cc)
target_include_directories(ratchet_records PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ratchet_records PUBLIC ratchet_formats ratchet_io models calibration)
ratchet_warnings(ratchet_records)
