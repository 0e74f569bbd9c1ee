# emotionize_module(NAME [DEPENDENCIES...])
# Builds src/NAME/*.cpp into the static library emotionize_NAME, linked to the modules it builds
# on. Headers are included as "NAME/file.hpp". Each module's include surface is a folder holding
# only a link to src/NAME, so a file sees its own module's headers and, through the modules it
# links, theirs: an include of a module above it does not compile (scripts/check-layering says
# which, before compiling). Picking files up by glob keeps adding a file to one line of work:
# put it in the folder that matches its job.
function(emotionize_module name)
  file(GLOB sources CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/src/${name}/*.cpp")
  add_library(emotionize_${name} STATIC ${sources})
  set_property(GLOBAL APPEND PROPERTY EMOTIONIZE_MODULES ${name}) # cmake/library.cmake
  set(surface "${PROJECT_BINARY_DIR}/include-surface/${name}")
  file(MAKE_DIRECTORY "${surface}")
  file(CREATE_LINK "${PROJECT_SOURCE_DIR}/src/${name}" "${surface}/${name}" SYMBOLIC)
  target_include_directories(emotionize_${name} PUBLIC "${surface}")
  foreach(dependency IN LISTS ARGN)
    target_link_libraries(emotionize_${name} PUBLIC emotionize_${dependency})
  endforeach()
endfunction()
