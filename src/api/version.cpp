#include <emotionize/version.hpp>

namespace emotionize::api {

const char* libraryVersion() {
  return kVersion; // compiled into the library: the version of the headers it was built with
}

} // namespace emotionize::api
