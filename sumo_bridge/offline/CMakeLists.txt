# fraccol::offline — scoring trajectories that did not come from SUMO: `fraccol score`
# (scene CSV → RESULTS.csv) and `fraccol impact` (one crash).
fraccol_add_room(offline
  SOURCES
    src/impact_command.cc
    src/score_command.cc
    src/calibrated_model.cc
    src/calibrate_command.cc
  PUBLIC fraccol::risk Boost::boost Threads::Threads
  PRIVATE fraccol::common fraccol::corpus nlohmann_json::nlohmann_json spdlog::spdlog)
