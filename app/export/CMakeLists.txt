# ratchet_export: material files in the forms pavement design tools take (docs/export.md), and
# readers for those forms (used by the round-trip tests).
add_library(ratchet_export export.cc card_tree.cc read_back.cc)
target_include_directories(ratchet_export PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ratchet_export PUBLIC ratchet_material ratchet_lab ratchet_io models)
ratchet_warnings(ratchet_export)

# `ratchet export` (app/cmd_export.cc) is part of the program.
target_sources(ratchet PRIVATE ${PROJECT_SOURCE_DIR}/app/cmd_export.cc)
target_link_libraries(ratchet PRIVATE ratchet_export)
