# The simulation core (core, motion, world, planner) builds and tests with no network.
add_subdirectory(core)
add_subdirectory(motion)
add_subdirectory(app)
