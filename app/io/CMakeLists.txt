# ratchet_io: file formats shared by the subcommands (strict YAML, CSV with diagnostics, atomic
# writes, plots), the error a command throws and the program version. Links yaml-cpp; the engine
# and the fitter never do.
add_library(ratchet_io
  diagnostics.cc
  range.cc
  number.cc
  yaml_reader.cc
  csv.cc
  atomic_file.cc
  output_path.cc
  plot.cc
  quoted.cc
  version.cc)
target_include_directories(ratchet_io PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(ratchet_io PRIVATE RATCHET_VERSION_STRING="${RATCHET_VERSION}")
target_link_libraries(ratchet_io PUBLIC yaml-cpp)
ratchet_warnings(ratchet_io)
