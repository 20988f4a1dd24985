# robot-client/sim: the simulated robot in a world (common/world): its body, noisy drive,
# sonar and truth log, and the sim section of the config. See robot-client/sim/README.md.
add_library(nxtmap_sim
  motion_noise.cpp
  nxt_sonar_model.cpp
  seed_sonar_model.cpp
  sim_drive.cpp
  sim_options_yaml.cpp
  sim_robot.cpp
  sim_sonar.cpp
  sonar_cone.cpp
  truth_log.cpp
)
target_link_libraries(nxtmap_sim PUBLIC nxtmap_world nxtmap_common nxtmap_robot_hardware)

if(BUILD_TESTING)
  nxtmap_add_test(NAME sim_test
    SOURCES motion_noise_test.cpp sim_robot_test.cpp sim_drive_test.cpp sim_sonar_test.cpp
            seed_sonar_model_test.cpp nxt_sonar_model_test.cpp sonar_cone_test.cpp
            truth_log_test.cpp sim_options_yaml_test.cpp
    LIBS nxtmap_sim)
endif()
