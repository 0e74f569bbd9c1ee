# libemotionize (target emotionize_library, emotionize::emotionize): the objects of every
# emotionize_module in one library, static by default, shared with -DBUILD_SHARED_LIBS=ON. Its
# interface is the public API alone (include/emotionize/): the modules' headers stay private,
# and the third-party libraries they use are link dependencies only (found again by the
# installed package config, cmake/emotionizeConfig.cmake.in).
get_property(modules GLOBAL PROPERTY EMOTIONIZE_MODULES)
set(module_objects "")
foreach(module IN LISTS modules)
  list(APPEND module_objects "$<TARGET_OBJECTS:emotionize_${module}>")
endforeach()
add_library(emotionize_library ${module_objects})
add_library(emotionize::emotionize ALIAS emotionize_library)
set_target_properties(emotionize_library PROPERTIES
  OUTPUT_NAME emotionize
  EXPORT_NAME emotionize
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR})
target_compile_features(emotionize_library PUBLIC cxx_std_20)
target_include_directories(emotionize_library PUBLIC
  "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>"
  "$<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated-public>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
target_link_libraries(emotionize_library PRIVATE glm::glm TinyGLTF::TinyGLTF spdlog::spdlog
  assimp::assimp nlohmann_json::nlohmann_json PkgConfig::CAIRO)
