# server/app: the mapping core wired to the world outside it, cut by concept (the rules:
# docs/layering.md):
#   formats/  the files a session reads and writes (ROS maps, trajectory CSV, session log,
#             PNG pictures)
#   eval/     scoring maps and paths against a world's truth
#   robot/    the session's Robot implementations and decorators (docs/architecture.md,
#             "Robot decorators")
#   run/      one whole run: config, opening the robot, the session core, outputs, replay
#   host/     the Qt-free session host an interactive front end drives (live and replay)
# The formats, exit codes and scores are specified in server/app/README.md.
foreach(part formats eval robot run host)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
