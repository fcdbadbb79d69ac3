# Fixture for the self-contained-header test: one header that forgets an include. Building its
# verify target must fail; the CTest test 'headers: fixture with a non-self-contained header fails'
# asserts that it does, proving that the real check would catch the same mistake.
cmake_minimum_required(VERSION 3.24)
project(iso_header_fixture LANGUAGES CXX)
set(CMAKE_VERIFY_INTERFACE_HEADER_SETS ON)
add_library(fixture INTERFACE)
target_sources(fixture INTERFACE FILE_SET HEADERS BASE_DIRS include FILES include/fixture/needs_vector.hpp)
