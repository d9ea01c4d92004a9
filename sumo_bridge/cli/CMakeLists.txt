# The command line (CLI11): one file per subcommand, each registering its own options, in
# fraccol_cli; two thin executables over it, both in build/sumo_bridge/. `fraccol` links no
# room that needs libsumo and hands `run` and `benchmark` over to `fraccol-sumo` (README,
# "Architecture": why two).
fraccol_embed_text(${PROJECT_SOURCE_DIR}/scenarios/sweeps/smoke.yaml FRACCOL_SWEEP_EXAMPLE_TEXT
  src/sweep_example.cc.in ${CMAKE_CURRENT_BINARY_DIR}/sweep_example.cc)
add_library(fraccol_cli
  src/drive.cc
  src/help_text.cc
  ${CMAKE_CURRENT_BINARY_DIR}/sweep_example.cc
  src/sumo_hand_over.cc
  src/score.cc
  src/impact.cc
  src/run.cc
  src/compare.cc
  src/sweep.cc
  src/merge.cc
  src/export.cc
  src/verify.cc
  src/report.cc
  src/calibrate.cc
  src/sensitivity.cc
  src/benchmark.cc
)
add_library(fraccol::cli ALIAS fraccol_cli)
# run.cc and benchmark.cc fill RunArgs and BenchmarkArgs (plain structs) without calling
# into their rooms: their headers, not their libraries.
target_include_directories(fraccol_cli PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<TARGET_PROPERTY:fraccol_sumo,INTERFACE_INCLUDE_DIRECTORIES>
  $<TARGET_PROPERTY:fraccol_benchmark,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(fraccol_cli PRIVATE FRACCOL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               FRACCOL_VERSION="${PROJECT_VERSION}")
target_link_libraries(fraccol_cli
  PUBLIC fraccol::risk fraccol::corpus CLI11::CLI11
  PRIVATE fraccol::common fraccol::scenario fraccol::offline fraccol::assessment fraccol::report
          fraccol::campaign spdlog::spdlog)

add_executable(fraccol src/main.cc)
target_link_libraries(fraccol PRIVATE fraccol::cli)

add_executable(fraccol-sumo src/sumo_main.cc)
target_link_libraries(fraccol-sumo PRIVATE fraccol::cli fraccol::sumo fraccol::benchmark)

set_target_properties(fraccol fraccol-sumo PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/sumo_bridge)
add_dependencies(fraccol fraccol-sumo)  # whoever builds fraccol can run every subcommand
