# cmake --install: the executable, the shipped profiles (share/emotionize/emotions, where
# emotion/library.cpp looks relative to the installed executable), the man page (generated
# from --help by help2man), libemotionize with the public headers, a CMake package config
# (find_package(emotionize CONFIG) -> emotionize::emotionize) and a pkg-config file. The
# Debian package (cmake/package.cmake) holds the "runtime" component only: the executable,
# profiles, man page and the Debian documentation files.

file(GLOB shipped_emotions CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/emotions/*.json")
install(TARGETS emotionize RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
install(FILES ${shipped_emotions} DESTINATION ${CMAKE_INSTALL_DATADIR}/emotionize/emotions
  COMPONENT runtime)

find_program(HELP2MAN help2man)
if(HELP2MAN)
  set(man_page "${PROJECT_BINARY_DIR}/emotionize.1")
  add_custom_command(OUTPUT "${man_page}"
    COMMAND "${HELP2MAN}" --no-info --no-discard-stderr
            "--name=turn neutral character animation into emotional variants"
            "--output=${man_page}" "$<TARGET_FILE:emotionize>"
    DEPENDS emotionize
    COMMENT "Generating the man page from emotionize --help"
    VERBATIM)
  add_custom_command(OUTPUT "${man_page}.gz"
    COMMAND gzip -9nkf "${man_page}"
    DEPENDS "${man_page}"
    VERBATIM)
  add_custom_target(emotionize_man_page ALL DEPENDS "${man_page}.gz")
  install(FILES "${man_page}.gz" DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT runtime)
else()
  message(WARNING "help2man not found (scripts/install-deps installs it): no man page is "
                  "built or installed")
endif()

# Debian wants a copyright file and a compressed changelog in the package's doc folder.
configure_file(packaging/changelog.in "${PROJECT_BINARY_DIR}/changelog" @ONLY)
set(changelog_gz "${PROJECT_BINARY_DIR}/changelog.gz")
add_custom_command(OUTPUT "${changelog_gz}"
  COMMAND gzip -9nc "${PROJECT_BINARY_DIR}/changelog" > "${changelog_gz}"
  DEPENDS "${PROJECT_BINARY_DIR}/changelog"
  VERBATIM)
add_custom_target(emotionize_changelog ALL DEPENDS "${changelog_gz}")
install(FILES "${PROJECT_SOURCE_DIR}/packaging/copyright" "${changelog_gz}"
  DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT runtime)

# The library, for programs built against the installed package.
if(BUILD_SHARED_LIBS)
  set_target_properties(emotionize PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
endif()
install(TARGETS emotionize_library EXPORT emotionizeTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime
  NAMELINK_COMPONENT development)
install(DIRECTORY "${PROJECT_SOURCE_DIR}/include/emotionize"
  "${PROJECT_BINARY_DIR}/generated-public/emotionize"
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT development)

include(CMakePackageConfigHelpers)
set(config_dir "${CMAKE_INSTALL_LIBDIR}/cmake/emotionize")
install(EXPORT emotionizeTargets NAMESPACE emotionize:: DESTINATION "${config_dir}"
  COMPONENT development)
configure_package_config_file(cmake/emotionizeConfig.cmake.in
  "${PROJECT_BINARY_DIR}/emotionizeConfig.cmake" INSTALL_DESTINATION "${config_dir}")
# 0.x: a new minor version may change the API (semantic versioning), so only the same minor
# version is compatible.
write_basic_package_version_file("${PROJECT_BINARY_DIR}/emotionizeConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/emotionizeConfig.cmake"
  "${PROJECT_BINARY_DIR}/emotionizeConfigVersion.cmake"
  DESTINATION "${config_dir}" COMPONENT development)

if(BUILD_SHARED_LIBS)
  set(pc_libs_private "")
else()
  set(pc_libs_private "-ltinygltf")
  set(pc_requires_private "cairo spdlog assimp")
endif()
# The prefix relative to the .pc file, so an installed tree can move (pkg-config's pcfiledir).
file(RELATIVE_PATH pc_prefix "/root/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/root")
configure_file(cmake/emotionize.pc.in "${PROJECT_BINARY_DIR}/emotionize.pc" @ONLY)
install(FILES "${PROJECT_BINARY_DIR}/emotionize.pc"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/pkgconfig" COMPONENT development)

include(cmake/package.cmake)
