# The HTML player's scripts, embedded into emotionize_preview at build time: three.js (npm
# package `three`, installed into node_modules/ by scripts/install-deps) and our own player
# files in src/preview/. Embedding keeps the executable self-contained: a user's machine needs
# neither node_modules nor an installed data folder to write a working player page.
set(three_dir "${PROJECT_SOURCE_DIR}/node_modules/three")
if(NOT EXISTS "${three_dir}/build/three.module.js")
  message(FATAL_ERROR "${three_dir} is missing: run scripts/install-deps (npm ci) first")
endif()
set(preview_assets
  "three.core.js=${three_dir}/build/three.core.js"
  "three.module.js=${three_dir}/build/three.module.js"
  "BufferGeometryUtils.js=${three_dir}/examples/jsm/utils/BufferGeometryUtils.js"
  "SkeletonUtils.js=${three_dir}/examples/jsm/utils/SkeletonUtils.js"
  "GLTFLoader.js=${three_dir}/examples/jsm/loaders/GLTFLoader.js"
  "OrbitControls.js=${three_dir}/examples/jsm/controls/OrbitControls.js"
  "three.LICENSE=${three_dir}/LICENSE"
  "player.js=${PROJECT_SOURCE_DIR}/src/preview/player.js"
  "player.css=${PROJECT_SOURCE_DIR}/src/preview/player.css")
set(asset_files "")
foreach(asset IN LISTS preview_assets)
  string(REGEX REPLACE "^[^=]*=" "" path "${asset}")
  list(APPEND asset_files "${path}")
endforeach()
list(JOIN preview_assets "|" asset_argument)
set(assets_source "${PROJECT_BINARY_DIR}/generated/preview_assets.cpp")
add_custom_command(OUTPUT "${assets_source}"
  COMMAND "${CMAKE_COMMAND}" "-DOUTPUT=${assets_source}" "-DASSETS=${asset_argument}"
          -P "${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake"
  DEPENDS ${asset_files} "${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake"
  COMMENT "Embedding the preview player's scripts"
  VERBATIM)
target_sources(emotionize_preview PRIVATE "${assets_source}")
# One literal per file, far beyond the 64 KiB that ISO C++ asks compilers to support (GCC and
# Clang have no limit).
set_source_files_properties("${assets_source}" PROPERTIES COMPILE_OPTIONS "-Wno-overlength-strings")
