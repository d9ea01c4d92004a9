# fraccol::scenario — what a run is asked to do: scenario YAML (read, written), .sumocfg,
# network and route scans, the outputs a user's SUMO files declare moved under the run
# directory. No libsumo here: sweeps check their cells without loading SUMO.
fraccol_embed_text(${PROJECT_SOURCE_DIR}/scenarios/default.yaml FRACCOL_DEFAULT_SCENARIO_TEXT
  src/default_scenario.cc.in ${CMAKE_CURRENT_BINARY_DIR}/default_scenario.cc)
fraccol_add_room(scenario
  SOURCES
    src/external_ads_reader.cc
    src/scenario.cc
    src/scenario_writer.cc
    src/sumo_config.cc
    src/sumo_outputs.cc
    src/xml_scan.cc
    src/scenario_fields.cc
    ${CMAKE_CURRENT_BINARY_DIR}/default_scenario.cc
  PUBLIC fraccol::risk fraccol::ads
  PRIVATE fraccol::common yaml-cpp)
