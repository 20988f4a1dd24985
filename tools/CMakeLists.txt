# tools/: programs beside the product (benchmarks, the motion-model harness, eval, replay).
file(GLOB tool_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS tool_dirs)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# The scripts run the Release build's server by its path in the build tree: that path must
# be where the build puts it.
if(BUILD_TESTING AND TARGET nxtmap-server)
  set(server_in_tree "$<PATH:RELATIVE_PATH,$<TARGET_FILE:nxtmap-server>,${CMAKE_BINARY_DIR}>")
  foreach(script demo experiments/run)
    string(REPLACE "/" "_" name "${script}")
    add_test(NAME tools_${name}_runs_the_built_server
      COMMAND grep -qF "build/release/${server_in_tree} " ${CMAKE_CURRENT_SOURCE_DIR}/${script})
  endforeach()
endif()
