# A consumer of flexroute's state space alone: it needs OMPL, Eigen and Boost, nothing else.
# cmake -S . -B build -DCMAKE_PREFIX_PATH=<prefix>
cmake_minimum_required(VERSION 3.22)
project(flexroute_statespace_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(flexroute 0.1 REQUIRED COMPONENTS statespace)
add_executable(flexroute-statespace-consumer main.cpp)
target_link_libraries(flexroute-statespace-consumer PRIVATE flexroute::statespace)
