# An outside project using an installed pmloci: configure with
#   cmake -S tests/consumer -B consumer-build -DCMAKE_PREFIX_PATH=<pmloci prefix>
cmake_minimum_required(VERSION 3.25)
project(pmloci_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(pmloci 0.1 REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE pmloci::loci)
# pmloci_DATA_DIR: the installed data (<prefix>/share/pmloci), set by pmlociConfig.cmake.
target_compile_definitions(consumer PRIVATE PMLOCI_EXAMPLE_DATA_DIR="${pmloci_DATA_DIR}")
