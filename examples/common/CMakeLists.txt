# The orientation backends shared by iso's programs: a name -> method::AnyBackend table; the
# adjustment engine itself is compiled once in iso_instances (method/instantiate.hpp).
add_library(iso_example_orient STATIC orient_backends.cpp)
target_include_directories(iso_example_orient PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(iso_example_orient PUBLIC iso::method iso_instances)
