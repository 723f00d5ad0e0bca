# reports: everything a person or another program reads of a result: text tables, JSON and CSV
# results, and (with Qt, only here) PDF reports and plots.
find_package(nlohmann_json REQUIRED)
find_package(Qt6 REQUIRED COMPONENTS Gui)

add_library(rampart_reports
  src/text_table.cpp
  src/hand_check_output.cpp
  src/calibration_output.cpp
  src/simulation_output.cpp
  src/design_output.cpp
  src/diagnosis_output.cpp
  src/validation.cpp
  src/document_qt.cpp
  src/design_report.cpp
)
add_library(rampart::reports ALIAS rampart_reports)
target_include_directories(rampart_reports PUBLIC include)
target_link_libraries(rampart_reports PUBLIC rampart::data rampart::design nlohmann_json::nlohmann_json
                      PRIVATE fmt::fmt Qt6::Gui)
target_compile_definitions(rampart_reports PUBLIC RAMPART_VERSION="${PROJECT_VERSION}")
rampart_configure_target(rampart_reports)
