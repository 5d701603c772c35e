# the application layer: scenario files, one episode and its score, Monte Carlo, the demo flight
# and the `lander` command. above every other layer; nothing includes or links it
add_subdirectory(scenario)
add_subdirectory(scoring)
add_subdirectory(page)
add_subdirectory(run)
add_subdirectory(montecarlo)
add_subdirectory(fly)
add_subdirectory(cli)
