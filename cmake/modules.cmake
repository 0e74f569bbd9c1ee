# emotionize_module(NAME [DEPENDENCIES...])
# Builds src/NAME/*.cpp into the static library emotionize_NAME. Headers are included as
# "NAME/file.hpp" relative to src/. Picking files up by glob keeps adding a file to one line
# of work: put it in the folder that matches its job.
function(emotionize_module name)
  file(GLOB sources CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/src/${name}/*.cpp")
  add_library(emotionize_${name} STATIC ${sources})
  target_include_directories(emotionize_${name} PUBLIC "${PROJECT_SOURCE_DIR}/src")
  foreach(dependency IN LISTS ARGN)
    target_link_libraries(emotionize_${name} PUBLIC emotionize_${dependency})
  endforeach()
endfunction()
