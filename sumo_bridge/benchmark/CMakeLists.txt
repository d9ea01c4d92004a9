# fraccol::benchmark — the synthetic benchmark: labelled conflict scenes generated in SUMO
# with synthetic human responders (`fraccol benchmark`), and its fit/test split (calibrate on
# one seed's scenes with offline's engine, verify on another's with assessment's).
fraccol_add_room(benchmark
  SOURCES
    src/benchmark_command.cc
    src/benchmark_episode.cc
    src/benchmark_generator.cc
    src/benchmark_human.cc
    src/benchmark_population.cc
    src/benchmark_scene.cc
    src/benchmark_split.cc
  PUBLIC fraccol::risk fraccol::sumo
  PRIVATE fraccol::common fraccol::scenario fraccol::corpus fraccol::offline
    fraccol::assessment nlohmann_json::nlohmann_json spdlog::spdlog)
