# libFuzzer targets for the readers of untrusted files: BVH, glTF, FBX and the JSON configuration
# files (emotion profile, mapping file, character file). Configure the whole project with
# clang: CC=clang CXX=clang++ cmake -DEMOTIONIZE_FUZZ=ON .... The readers' libraries are
# instrumented for coverage (fuzzer-no-link) and every fuzz target runs under AddressSanitizer
# and UndefinedBehaviorSanitizer, so a crash, leak or undefined behaviour stops the run with
# the input that caused it. scripts/fuzz builds and runs them.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "EMOTIONIZE_FUZZ needs clang (configure with CXX=clang++), got "
                      "${CMAKE_CXX_COMPILER_ID}")
endif()

set(EMOTIONIZE_FUZZ_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer -g)
foreach(library IN ITEMS emotionize_core emotionize_io emotionize_mapping emotionize_segment
                        emotionize_emotion)
  target_compile_options(${library} PRIVATE -fsanitize=fuzzer-no-link ${EMOTIONIZE_FUZZ_FLAGS})
endforeach()

set(fuzz_libraries_fuzz_bvh emotionize_io)
set(fuzz_libraries_fuzz_gltf emotionize_io)
set(fuzz_libraries_fuzz_fbx emotionize_io)
set(fuzz_libraries_fuzz_profile emotionize_emotion)
set(fuzz_libraries_fuzz_mapping emotionize_mapping)
set(fuzz_libraries_fuzz_character emotionize_mapping)
foreach(target IN ITEMS fuzz_bvh fuzz_gltf fuzz_fbx fuzz_profile fuzz_mapping fuzz_character)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE ${fuzz_libraries_${target}})
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer ${EMOTIONIZE_FUZZ_FLAGS})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer ${EMOTIONIZE_FUZZ_FLAGS})
endforeach()
