# The simulation core (core, motion, world, planner) builds and tests with no network.
add_subdirectory(core)
add_subdirectory(motion)
add_subdirectory(world)
add_subdirectory(planner)
add_subdirectory(sim)
add_subdirectory(net)
add_subdirectory(lab)
add_subdirectory(app)
