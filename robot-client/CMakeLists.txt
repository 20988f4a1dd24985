# robot-client/: hardware interfaces (hardware/), the simulated robot (sim/), the NXT
# direct-command driver (nxt/), the virtual brick (virtual_nxt/), and the command loop
# with its programs (app/). Layering: docs/layering.md.
add_subdirectory(hardware)
add_subdirectory(sim)
add_subdirectory(nxt)
add_subdirectory(virtual_nxt)
add_subdirectory(app)
