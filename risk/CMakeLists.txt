# fraccol::risk — the fractional-collision engine. No libsumo here.

# The default behaviour model is embedded so the binary runs without its source tree.
fraccol_embed_text(${PROJECT_SOURCE_DIR}/scenarios/models/default.yaml FRACCOL_DEFAULT_MODEL_TEXT
  src/default_model.cc.in ${CMAKE_CURRENT_BINARY_DIR}/default_model.cc)

add_library(fraccol_risk
  src/error.cc
  src/plausible.cc
  src/message_text.cc
  src/nearest_names.cc
  src/input_file.cc
  src/yaml_reader.cc
  src/agent.cc
  src/trajectory.cc
  src/geometry.cc
  src/engagement.cc
  src/path.cc
  src/impact.cc
  src/severity.cc
  src/conflict.cc
  src/distribution.cc
  src/behaviour_model.cc
  src/csv.cc
  src/scene_reader.cc
  src/right_of_way.cc
  src/conflict_analysis.cc
  src/measurement_noise.cc
  src/responder_motion.cc
  src/rollout.cc
  src/resolution.cc
  src/reference_kernel.cc
  src/fast_kernel.cc
  src/road_path.cc
  src/broad_phase.cc
  src/conflict_detector.cc
  src/trajectory_store.cc
  src/scorer.cc
  src/aggregate.cc
  src/minimise.cc
  src/reaction_measurement.cc
  src/calibration.cc
  src/model_variation.cc
  src/sensitivity.cc
  src/model_prior.cc
  ${CMAKE_CURRENT_BINARY_DIR}/default_model.cc
)
add_library(fraccol::risk ALIAS fraccol_risk)
target_include_directories(fraccol_risk
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(fraccol_risk PUBLIC Eigen3::Eigen spdlog::spdlog yaml-cpp)
