# The issue-7 acceptance on the LIGGGHTS recordings of flume-A (data/peer): each concealed
# effect ranks first and the fit removes at least three quarters of the misfit above the floor,
# (rmse_after² − floor²) ≤ ¼·(rmse_before² − floor²); the control gives no-significant-mismatch.
# About 20–40 minutes a recording on 2 cores, so not in the default suite:
#   cmake -S . -B build -DRAMPART_LONG_TESTS=ON && cmake --build build -j2 && ctest --test-dir build -L long
# peer-labels.json (which effect each recording conceals, from ../shared/data/peer/labels.json)
# is read only here, to score the result; the diagnosis never sees it.
set(work ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${work})
set(peer ${PROJECT_SOURCE_DIR}/data/peer)
foreach(c peer-control peer-01 peer-02)
  add_test(NAME long:diagnose-${c}
    COMMAND ${CMAKE_COMMAND} "-DEXE=$<TARGET_FILE:rampart>" "-DCASE=${c}" "-DPEER=${peer}" "-DWORK=${work}"
            "-DLABELS=${CMAKE_CURRENT_SOURCE_DIR}/peer-labels.json" -P ${CMAKE_CURRENT_SOURCE_DIR}/check-diagnosis.cmake)
  # The three share one run cache, so they run one after another.
  set_tests_properties(long:diagnose-${c} PROPERTIES LABELS long RUN_SERIAL ON TIMEOUT 5400 ENVIRONMENT "OMP_WAIT_POLICY=passive")
endforeach()
