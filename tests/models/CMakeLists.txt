# Tests for models/, the material file, laboratory records and export (issue 5).
# See tests/CMakeLists.txt for ratchet_add_test.
ratchet_add_test(NAME material_file_test SOURCES material_file_test.cc
                 LIBS ratchet_material LABELS unit)
ratchet_add_test(NAME models_test SOURCES models_test.cc
                 LIBS models Ceres::ceres LABELS unit verification)
ratchet_add_test(NAME coefficients_test SOURCES coefficients_test.cc
                 LIBS models ratchet_lab LABELS unit verification)
ratchet_add_test(NAME export_test SOURCES export_test.cc LIBS ratchet_export LABELS unit)
ratchet_add_test(NAME lab_test SOURCES lab_test.cc LIBS ratchet_lab LABELS unit)
add_dependencies(lab_test ratchet)  # LabCommand runs the program
