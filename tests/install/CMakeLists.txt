# A program outside the project, built against an installed Versor
# (tests/install_check.cmake): find_package(versor) and versor::kernel are
# all it needs.
cmake_minimum_required(VERSION 3.20)
project(versor_consumer LANGUAGES CXX)
find_package(versor 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE versor::kernel)
