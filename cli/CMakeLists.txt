# cli: the `rampart` command. Parses and checks options at the boundary, maps errors to exit codes.
find_package(CLI11 REQUIRED)

add_executable(rampart
  main.cpp
  cmd_hand_check.cpp
  cmd_upscale.cpp
  cmd_calibrate.cpp
  cmd_segmented_wall.cpp
  cmd_simulate.cpp
  cmd_validate.cpp
  cmd_report.cpp
  cmd_design.cpp
  cmd_diagnose.cpp
  cli_support.cpp
)
target_link_libraries(rampart PRIVATE rampart::reports rampart::data rampart::design CLI11::CLI11 fmt::fmt)
rampart_configure_target(rampart)
