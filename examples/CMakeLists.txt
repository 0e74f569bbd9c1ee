# The library's example, built against an installed emotionize (not the build tree):
#   cmake -S examples -B build-example -DCMAKE_PREFIX_PATH=<install prefix>
#   cmake --build build-example
cmake_minimum_required(VERSION 3.22)
project(emotionize_examples LANGUAGES CXX)

find_package(emotionize 0.1 CONFIG REQUIRED)

add_executable(apply-emotion apply_emotion.cpp)
target_link_libraries(apply-emotion PRIVATE emotionize::emotionize)
