# Clients of the server: the command-line bot (load tests, experiments, checks of the stream).
add_subdirectory(bot)
