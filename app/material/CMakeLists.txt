# ratchet_material: the material file of DESIGN §9 (read strictly, written atomically).
add_library(ratchet_material material_file.cc)
target_include_directories(ratchet_material PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ratchet_material PUBLIC ratchet_io models)
ratchet_warnings(ratchet_material)
