# The orientation backends shared by iso's programs: one instantiation of method::orient per backend,
# each in its own translation unit (compile firewall, see orient_backends.hpp).
add_library(iso_example_orient STATIC orient_backends.cpp orient_lm_schur_auto.cpp orient_lm_schur_dense.cpp orient_lm_schur_sparse.cpp
                                      orient_gn_schur_dense.cpp)
target_include_directories(iso_example_orient PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(iso_example_orient PUBLIC iso::method iso_solve_instances)
