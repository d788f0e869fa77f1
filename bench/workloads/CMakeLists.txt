# What `swath bench` and `swath check` run on a user's machine: the benchmark workloads, their
# timing, and the self-checks of the seed mathematics. Built always (the swath program needs it),
# installed never: it is a harness over the engine, not part of its API.
swath_add_layer(workloads)
target_link_libraries(swath_workloads PUBLIC swath::engine nlohmann_json::nlohmann_json)
