find_package(GTest REQUIRED)

# One GoogleTest executable per unit, registered with CTest test by test.
function(fraccol_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE fraccol::risk GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    FRACCOL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FRACCOL_BINARY="$<TARGET_FILE:fraccol>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "SUMO_HOME=/usr/share/sumo")
endfunction()

# Tests of sumo_bridge's rooms (files, commands, SUMO integration) link the rooms they use.
function(fraccol_add_room_test name)
  cmake_parse_arguments(arg "" "" "ROOMS" ${ARGN})
  fraccol_add_test(${name} ${arg_UNPARSED_ARGUMENTS})
  foreach(room IN LISTS arg_ROOMS)
    target_link_libraries(${name} PRIVATE fraccol::${room})
  endforeach()
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endfunction()

if(FRACCOL_BUILD_TESTS)
  fraccol_add_test(geometry_test risk/geometry_test.cc)
  fraccol_add_test(path_test risk/path_test.cc)
  fraccol_add_test(nearest_names_test risk/nearest_names_test.cc)
  fraccol_add_test(trajectory_test risk/trajectory_test.cc)
  fraccol_add_test(impact_test risk/impact_test.cc)
  fraccol_add_test(engagement_test risk/engagement_test.cc)
  fraccol_add_test(severity_test risk/severity_test.cc)
  fraccol_add_test(distribution_test risk/distribution_test.cc)
  fraccol_add_test(behaviour_model_test risk/behaviour_model_test.cc)
  fraccol_add_test(scene_reader_test risk/scene_reader_test.cc)
  fraccol_add_test(conflict_analysis_test risk/conflict_analysis_test.cc)
  fraccol_add_test(responder_motion_test risk/responder_motion_test.cc)
  fraccol_add_test(kernel_test risk/kernel_test.cc risk/scene_builders.cc)
  fraccol_add_test(scorer_test risk/scorer_test.cc risk/scene_builders.cc)
  fraccol_add_test(sensitivity_test risk/sensitivity_test.cc risk/scene_builders.cc)
  fraccol_add_test(model_prior_test risk/model_prior_test.cc risk/scene_builders.cc)
  fraccol_add_test(conflict_detector_test risk/conflict_detector_test.cc)
  fraccol_add_test(road_path_test risk/road_path_test.cc)
  fraccol_add_test(trajectory_store_test risk/trajectory_store_test.cc)
  fraccol_add_room_test(sumo_boundary_test sumo/sumo_boundary_test.cc ROOMS sumo)
  fraccol_add_room_test(road_context_test sumo/road_context_test.cc ROOMS sumo)
  fraccol_add_room_test(ads_policy_test sumo/ads_policy_test.cc ROOMS ads)
  fraccol_add_room_test(scenario_test sumo/scenario_test.cc ROOMS scenario sumo)
  fraccol_add_room_test(sumo_outputs_test sumo/sumo_outputs_test.cc ROOMS scenario)
  fraccol_add_room_test(sweep_plan_test sumo/sweep_plan_test.cc ROOMS campaign scenario)
  fraccol_add_room_test(run_outputs_test sumo/run_outputs_test.cc ROOMS corpus)
  fraccol_add_room_test(corpus_test sumo/corpus_test.cc ROOMS corpus)
  target_link_libraries(corpus_test PRIVATE SQLite::SQLite3)
  fraccol_add_room_test(export_test sumo/export_test.cc ROOMS corpus)
  fraccol_add_room_test(verify_test sumo/verify_test.cc ROOMS assessment)
  add_dependencies(verify_test fraccol)
  fraccol_add_room_test(benchmark_test sumo/benchmark_test.cc ROOMS benchmark)
  add_dependencies(benchmark_test fraccol)
  fraccol_add_room_test(report_test sumo/report_test.cc sumo/report_page_checks.cc ROOMS offline)
  target_link_libraries(report_test PRIVATE nlohmann_json::nlohmann_json)
  add_dependencies(report_test fraccol)
  fraccol_add_room_test(scenarios_test sumo/scenarios_test.cc)
  fraccol_add_room_test(junit_test sumo/junit_test.cc ROOMS assessment)
  fraccol_add_room_test(budget_test sumo/budget_test.cc ROOMS assessment corpus)
  add_dependencies(budget_test fraccol)
  fraccol_add_room_test(first_run_test sumo/first_run_test.cc)
  target_link_libraries(first_run_test PRIVATE nlohmann_json::nlohmann_json)
  add_dependencies(first_run_test fraccol)
  fraccol_add_room_test(compare_test sumo/compare_test.cc ROOMS assessment corpus)
  add_dependencies(compare_test fraccol)
  fraccol_add_room_test(progress_test sumo/progress_test.cc ROOMS campaign)
  fraccol_add_room_test(sweep_test sumo/sweep_test.cc ROOMS campaign common)
  target_link_libraries(sweep_test PRIVATE SQLite::SQLite3)
  add_dependencies(sweep_test fraccol)
  fraccol_add_room_test(merge_test sumo/merge_test.cc ROOMS common corpus)
  target_link_libraries(merge_test PRIVATE SQLite::SQLite3)
  add_dependencies(merge_test fraccol)
  add_dependencies(scenarios_test fraccol)
  fraccol_add_room_test(ads_protocol_test sumo/ads_protocol_test.cc ROOMS ads)
  fraccol_add_room_test(external_ads_config_test sumo/external_ads_config_test.cc ROOMS ads scenario)
  fraccol_add_room_test(external_ads_test sumo/external_ads_test.cc ROOMS campaign common)
  target_link_libraries(external_ads_test PRIVATE SQLite::SQLite3 nlohmann_json::nlohmann_json)
  target_compile_definitions(external_ads_test PRIVATE
    FRACCOL_IDM_ADS="$<TARGET_FILE:fraccol-idm-ads>")
  add_dependencies(external_ads_test fraccol fraccol-idm-ads)
  fraccol_add_room_test(help_test cli/help_test.cc)
  add_dependencies(help_test fraccol)
  fraccol_add_test(cli_test cli/cli_test.cc)
  target_link_libraries(cli_test PRIVATE nlohmann_json::nlohmann_json)
  add_dependencies(cli_test fraccol)
  fraccol_add_test(rigid_motion_test cli/rigid_motion_test.cc)
  fraccol_add_room_test(sensitivity_cli_test cli/sensitivity_cli_test.cc ROOMS corpus offline)
  target_link_libraries(sensitivity_cli_test PRIVATE nlohmann_json::nlohmann_json)
  add_dependencies(sensitivity_cli_test fraccol)
  add_dependencies(rigid_motion_test fraccol)
  # Every #include and link line of risk/ and sumo_bridge/ against the README's architecture
  # table (what each room may use); the self-test shows a forbidden edge is reported.
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME include_rules
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/include_rules.py ${PROJECT_SOURCE_DIR})
  add_test(NAME include_rules_self_test
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/include_rules.py --self-test)
  # scripts/ssm_recall.py (README "Against SUMO's SSM device") on a hand-made SSM output.
  add_test(NAME ssm_recall_test
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/ssm_recall_test.py ${PROJECT_SOURCE_DIR})
  # The offline commands run without libsumo loaded (LD_DEBUG=libs); `fraccol run` is the
  # control that must load it.
  get_filename_component(libsumo_name ${LIBSUMO_LIBRARY} NAME_WE)
  add_test(NAME offline_without_libsumo
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/offline_without_libsumo.sh
            $<TARGET_FILE:fraccol> ${PROJECT_SOURCE_DIR} ${libsumo_name})
  set_tests_properties(offline_without_libsumo PROPERTIES ENVIRONMENT "SUMO_HOME=/usr/share/sumo")
  # scripts/report/sensitivity.py on a real `fraccol sensitivity` result.
  add_test(NAME sensitivity_figures
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/sensitivity_figures_test.sh
            $<TARGET_FILE:fraccol> ${PROJECT_SOURCE_DIR})
  # A 4-task Slurm job array on a private single-node cluster against a local --jobs 2 sweep;
  # skipped (77) without root, slurm-wlm or munge.
  add_test(NAME slurm_array
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_array_test.sh $<TARGET_FILE:fraccol>)
  set_tests_properties(slurm_array PROPERTIES
    SKIP_RETURN_CODE 77 TIMEOUT 900 ENVIRONMENT "SUMO_HOME=/usr/share/sumo")
endif()

if(FRACCOL_BUILD_SPEED)
  find_package(benchmark REQUIRED)
  add_executable(kernel_speed speed/kernel_speed.cc risk/scene_builders.cc)
  target_link_libraries(kernel_speed PRIVATE fraccol::risk benchmark::benchmark)
  target_include_directories(kernel_speed PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_executable(score_speed speed/score_speed.cc)
  target_link_libraries(score_speed PRIVATE fraccol::risk benchmark::benchmark)
  add_executable(detector_speed speed/detector_speed.cc)
  target_link_libraries(detector_speed PRIVATE fraccol::risk benchmark::benchmark)
endif()
