find_package(doctest REQUIRED)
include(doctest)

add_executable(rampart_tests
  main.cpp
  design/test_alpha_laws.cpp
  design/test_static_pressure.cpp
  design/test_pressure_distribution.cpp
  design/test_hand_check.cpp
  design/test_segmented_wall.cpp
  design/test_blockage.cpp
  design/test_similitude.cpp
  design/test_calibration.cpp
  design/test_signal.cpp
  design/test_run_record.cpp
  design/test_diagnosis.cpp
  data/test_csv_table.cpp
  data/test_hand_check_case.cpp
  data/test_atomic_file.cpp
  data/test_run_cache.cpp
  data/test_recording.cpp
  data/test_job_runner.cpp
  data/test_liggghts_dump.cpp
  data/test_triangle_mesh.cpp
  data/test_scenario.cpp
  data/test_design_case.cpp
  reports/test_report.cpp
  reports/test_validation.cpp
  engine/test_single_contact.cpp
  engine/test_mechanics.cpp
  engine/test_clump.cpp
  engine/test_geometry.cpp
  engine/test_more_laws.cpp
)
find_package(OpenMP REQUIRED)  # the engine's determinism test runs it inside a parallel region
target_link_libraries(rampart_tests PRIVATE rampart::reports rampart::data rampart::design doctest::doctest fmt::fmt
                                            OpenMP::OpenMP_CXX)
rampart_configure_target(rampart_tests)
target_compile_definitions(rampart_tests PRIVATE RAMPART_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Several test processes share the 2 cores: OpenMP threads must not spin while they wait.
doctest_discover_tests(rampart_tests PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=passive")

add_subdirectory(cli)
if(RAMPART_LONG_TESTS)
  add_subdirectory(long)
endif()
