cmake_minimum_required(VERSION 3.22)
project(emotionize VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(EMOTIONIZE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(EMOTIONIZE_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(EMOTIONIZE_TESTS "Build the test suite" ON)
option(EMOTIONIZE_BENCH "Build the benchmarks" ON)
option(EMOTIONIZE_WERROR "Treat compiler warnings as errors (CI)" OFF)
option(BUILD_SHARED_LIBS "Build libemotionize as a shared library (default: static)" OFF)
# The modules' objects go into libemotionize too, so they must be position independent for a
# shared one.
set(CMAKE_POSITION_INDEPENDENT_CODE ${BUILD_SHARED_LIBS})
include(GNUInstallDirs)

find_package(glm REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(assimp REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(EMOTIONIZE_WERROR)
  add_compile_options(-Werror)
endif()
# GCC 12 takes std::string concatenations inlined at -O3 for overlapping copies (a -Wrestrict
# false positive, GCC bug 105329, fixed in 13).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(EMOTIONIZE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Where the shipped emotion profiles live; the executable also looks next to itself.
set(EMOTIONIZE_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

include(cmake/modules.cmake)

# One static library per src/ folder, in data-flow order; each links the ones it builds on.
# These lines are the layers: scripts/check-layering reads them.
emotionize_module(core)
target_link_libraries(emotionize_core PUBLIC glm::glm)
# build_config.hpp: the version and the source tree's emotions/ folder, for the files that
# need them (not compile definitions on every file, which a new checkout path would rebuild).
configure_file(cmake/build_config.hpp.in "${PROJECT_BINARY_DIR}/generated/build_config.hpp" @ONLY)
target_include_directories(emotionize_core PUBLIC "${PROJECT_BINARY_DIR}/generated")
# The public API's headers (include/emotionize/, plus the generated version.hpp): Result and
# Error are the public ones (core/result.hpp includes them).
configure_file(cmake/version.hpp.in
  "${PROJECT_BINARY_DIR}/generated-public/emotionize/version.hpp" @ONLY)
target_include_directories(emotionize_core PUBLIC
  "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>"
  "$<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated-public>")
emotionize_module(io core)
target_link_libraries(emotionize_io PUBLIC TinyGLTF::TinyGLTF spdlog::spdlog assimp::assimp)
target_link_libraries(emotionize_io PRIVATE nlohmann_json::nlohmann_json)
emotionize_module(mapping core)
# The mapping and character files are JSON, and so is everything read or written above them.
target_link_libraries(emotionize_mapping PUBLIC nlohmann_json::nlohmann_json)
emotionize_module(segment mapping)
emotionize_module(emotion segment)
emotionize_module(modify emotion)
emotionize_module(quality modify)
emotionize_module(analysis io modify)
# The preview (PNG with Cairo, HTML player with three.js) after the pipeline's results.
emotionize_module(preview io modify)
target_link_libraries(emotionize_preview PUBLIC PkgConfig::CAIRO)
include(cmake/preview_assets.cmake)
emotionize_module(pipeline io modify quality preview analysis)
target_link_libraries(emotionize_pipeline PUBLIC spdlog::spdlog)

# The public API (include/emotionize/) over the modules, and libemotionize: every module's
# objects in one library, the one thing the executable, the examples and other programs link.
emotionize_module(api pipeline analysis)
include(cmake/library.cmake)

# The executable sees the public headers and its own folder only (cli/, as "cli/file.hpp").
add_executable(emotionize src/cli/main.cpp)
file(GLOB EMOTIONIZE_CLI_SOURCES CONFIGURE_DEPENDS src/cli/*.cpp)
list(REMOVE_ITEM EMOTIONIZE_CLI_SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/src/cli/main.cpp")
target_sources(emotionize PRIVATE ${EMOTIONIZE_CLI_SOURCES})
file(MAKE_DIRECTORY "${PROJECT_BINARY_DIR}/include-surface/cli")
file(CREATE_LINK "${PROJECT_SOURCE_DIR}/src/cli" "${PROJECT_BINARY_DIR}/include-surface/cli/cli"
  SYMBOLIC)
target_include_directories(emotionize PRIVATE "${PROJECT_BINARY_DIR}/include-surface/cli")
target_link_libraries(emotionize PRIVATE emotionize::emotionize CLI11::CLI11 spdlog::spdlog)
# The commands not yet rebuilt on the API (scripts/check-layering lists them) still include the
# modules' headers. libemotionize comes first on the link line and holds every module's
# objects, so nothing is taken from the modules' own archives twice.
target_link_libraries(emotionize PRIVATE emotionize_pipeline emotionize_analysis)

include(cmake/install.cmake)

# Prints emotions/REFERENCE.md (every emotion profile key) from the profile schema.
add_executable(emotionize-profile-reference src/emotion/reference_tool/main.cpp)
target_link_libraries(emotionize-profile-reference PRIVATE emotionize_emotion)

if(EMOTIONIZE_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(EMOTIONIZE_BENCH)
  add_subdirectory(bench)
endif()
if(EMOTIONIZE_FUZZ)
  add_subdirectory(fuzz)
endif()
