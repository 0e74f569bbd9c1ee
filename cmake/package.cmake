# CPack: `cpack -G DEB` (in the build folder) makes emotionize_<version>_<arch>.deb of the
# install rules' "runtime" component: the executable, the shipped profiles, the man page and
# the Debian doc files. Its runtime dependencies come from dpkg-shlibdeps (the shared libraries
# the executable links: Assimp, spdlog, fmt, Cairo, tinygltf, libstdc++).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME emotionize)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "the emotionize developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "turns neutral character animation into emotional variants")
# The extended description (CPack puts the summary above it).
set(CPACK_DEBIAN_RUNTIME_DESCRIPTION
  "emotionize reads neutral character animation (BVH, glTF, FBX, Collada),
maps its joints onto a humanoid skeleton, segments it into periods and
writes angry, sad and happy variants as glTF (or BVH) with a JSON report
of what it found and did.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME emotionize)
set(CPACK_DEBIAN_RUNTIME_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "emotionize developers <emotionize-devel@example.org>")
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_COMPRESSION_TYPE xz)
include(CPack)
