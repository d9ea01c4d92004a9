# fraccol::sumo — the SUMO coupling, the only target that links libsumo: session,
# boundary (SUMO's conventions converted in one place), agents, actors, the run loop and
# `fraccol run`.
fraccol_add_room(sumo
  SOURCES
    src/external_ads.cc
    src/footprint_contact.cc
    src/lane_topology.cc
    src/road_context.cc
    src/run_command.cc
    src/runner.cc
    src/sumo_actors.cc
    src/sumo_agents.cc
    src/sumo_boundary.cc
    src/sumo_commands.cc
    src/sumo_session.cc
  PUBLIC fraccol::risk fraccol::ads fraccol::scenario fraccol::corpus
  PRIVATE fraccol::common fraccol::assessment ${LIBSUMO_LIBRARY} Boost::boost spdlog::spdlog Threads::Threads)
target_include_directories(fraccol_sumo PRIVATE ${LIBSUMO_INCLUDE_DIR})
