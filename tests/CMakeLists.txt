find_package(GTest REQUIRED)
include(GoogleTest)

# Every tests/<module>/<name>_test.cpp is its own executable, linked against the module it
# tests (and the readers, which most tests use to load real files).
set(EMOTIONIZE_TEST_DEFINITIONS
  EMOTIONIZE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  EMOTIONIZE_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
  EMOTIONIZE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  EMOTIONIZE_BINARY="$<TARGET_FILE:emotionize>")

file(GLOB test_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*/*_test.cpp")
foreach(source IN LISTS test_sources)
  get_filename_component(test_name "${source}" NAME_WE)
  get_filename_component(module_dir "${source}" DIRECTORY)
  get_filename_component(module "${module_dir}" NAME)
  set(drives_executable OFF)
  if(NOT TARGET emotionize_${module})
    set(module pipeline) # tests/cli drives the whole program
    set(drives_executable ON)
  endif()
  add_executable(${test_name} "${source}")
  target_include_directories(${test_name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(${test_name} PRIVATE emotionize_${module} emotionize_io GTest::gtest_main)
  target_compile_definitions(${test_name} PRIVATE ${EMOTIONIZE_TEST_DEFINITIONS})
  if(drives_executable)
    add_dependencies(${test_name} emotionize)
  endif()
  # *_slow_test files (minutes, not seconds) get the label "slow": ctest -LE slow skips them.
  set(label ${module})
  if(test_name MATCHES "_slow_test$")
    set(label slow)
  endif()
  gtest_discover_tests(${test_name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${label})
endforeach()
