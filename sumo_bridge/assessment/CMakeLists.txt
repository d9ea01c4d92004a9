# fraccol::assessment — judging results: CI budgets and JUnit, release comparison with a
# bootstrap interval, the paper's verification checks and table (`fraccol verify`).
fraccol_add_room(assessment
  SOURCES
    src/bootstrap.cc
    src/budget.cc
    src/compare_command.cc
    src/junit.cc
    src/prior_comparison.cc
    src/prior_summary.cc
    src/sensitivity_command.cc
    src/verify_checks.cc
    src/verify_command.cc
    src/verify_table.cc
  PUBLIC fraccol::risk fraccol::corpus fraccol::offline nlohmann_json::nlohmann_json
  PRIVATE fraccol::common spdlog::spdlog)
