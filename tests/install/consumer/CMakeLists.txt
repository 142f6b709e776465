# A planner-like outside project: finds the installed core and links it.
cmake_minimum_required(VERSION 3.22)
project(cdecom_consumer LANGUAGES CXX)
find_package(cdecom REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE cdecom::core)
