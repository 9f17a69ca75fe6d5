# ratchet_io: file formats shared by the subcommands (strict YAML, CSV with diagnostics, atomic
# writes). Links yaml-cpp; the engine and the fitter never do.
add_library(ratchet_io
  io/diagnostics.cc
  io/range.cc
  io/yaml_reader.cc
  io/csv.cc
  io/atomic_file.cc
  io/plot.cc)
target_include_directories(ratchet_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ratchet_io PUBLIC yaml-cpp)
ratchet_warnings(ratchet_io)

# The command-line program. Each subcommand lives in its own cmd_<name>.cc.
add_executable(ratchet
  main.cc)
target_compile_definitions(ratchet PRIVATE RATCHET_VERSION_STRING="${RATCHET_VERSION}")
target_link_libraries(ratchet PRIVATE ratchet_io models CLI11::CLI11)
ratchet_warnings(ratchet)
# Put the program at build/ratchet, where README and DESIGN §9 say it is.
set_target_properties(ratchet PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
add_subdirectory(material)  # ratchet_material (issue 5)
