# data: the embedded scenarios, cases and reference data, and everything that reads or writes
# files: CSV tables, TOML cases, atomic writes. Validates input once, where it is read.
find_package(tomlplusplus REQUIRED)
find_package(CGAL REQUIRED)
find_package(Threads REQUIRED)
find_package(nlohmann_json REQUIRED)

file(GLOB_RECURSE rampart_embedded_inputs CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/cases/*.toml
  ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/*.toml
  ${CMAKE_CURRENT_SOURCE_DIR}/design/*.toml
  ${CMAKE_CURRENT_SOURCE_DIR}/peer/flume-a-settled.dump
  ${CMAKE_CURRENT_SOURCE_DIR}/peer/noise-floor.json
  ${CMAKE_CURRENT_SOURCE_DIR}/validation.toml
  ${CMAKE_CURRENT_SOURCE_DIR}/reference/*.csv
)
set(rampart_embedded_cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_files.cpp)
add_custom_command(
  OUTPUT ${rampart_embedded_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUT=${rampart_embedded_cpp} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}
          "-DFILES=${rampart_embedded_inputs}" -P ${PROJECT_SOURCE_DIR}/cmake/Embed.cmake
  DEPENDS ${rampart_embedded_inputs} ${PROJECT_SOURCE_DIR}/cmake/Embed.cmake
  COMMENT "Embedding data files"
  VERBATIM
)

add_library(rampart_data
  src/embedded.cpp
  src/csv_table.cpp
  src/atomic_file.cpp
  src/checks.cpp
  src/hand_check_case.cpp
  src/liggghts_dump.cpp
  src/triangle_mesh.cpp
  src/scenario.cpp
  src/scenario_build.cpp
  src/scenario_run.cpp
  src/design_case.cpp
  src/design_run.cpp
  src/job_runner.cpp
  src/recording.cpp
  src/diagnosis_mechanisms.cpp
  src/diagnosis_run.cpp
  src/run_cache.cpp
  src/vtk_snapshot.cpp
  src/validation_plan.cpp
  ${rampart_embedded_cpp}
)
add_library(rampart::data ALIAS rampart_data)
target_include_directories(rampart_data PUBLIC include)
target_link_libraries(rampart_data PUBLIC rampart::design rampart::engine PRIVATE Threads::Threads nlohmann_json::nlohmann_json fmt::fmt tomlplusplus::tomlplusplus CGAL::CGAL)
rampart_configure_target(rampart_data)
