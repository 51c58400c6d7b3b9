# A consumer of an installed flexroute: cmake -S . -B build -DCMAKE_PREFIX_PATH=<prefix>
cmake_minimum_required(VERSION 3.22)
project(flexroute_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(flexroute 0.1 REQUIRED COMPONENTS benchmark)
add_executable(flexroute-consumer main.cpp)
target_link_libraries(flexroute-consumer PRIVATE flexroute::benchmark)
