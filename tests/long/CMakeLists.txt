# Long tests, not in the default suite; configure with -DRAMPART_LONG_TESTS=ON and run
#   ctest --test-dir build -L long
# First, the issue-7 acceptance on the LIGGGHTS recordings of flume-A (data/peer): each concealed
# effect ranks first and the fit removes at least three quarters of the misfit above the floor,
# (rmse_after² − floor²) ≤ ¼·(rmse_before² − floor²); the control gives no-significant-mismatch.
# About 20–40 minutes a recording on 2 cores.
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

# The whole flume-a validation row (data/validation.toml): ten seeds, then `rampart validate
# --rows flume-a`, every quantity within 2 sigma of the LIGGGHTS ensemble. About 7 minutes on
# 2 cores (427 s), so here; the default suite runs its three-seed version (tests/cli/CMakeLists.txt).
set(expect ${PROJECT_SOURCE_DIR}/tests/cli/expect.cmake)
foreach(seed 1 2 3 4 5 6 7 8 9 10)
  add_test(NAME long:validation-flume-a-seed-${seed}
    COMMAND ${CMAKE_COMMAND} "-DEXE=$<TARGET_FILE:rampart>"
            "-DARGS=simulate;flume-a;--seed;${seed};--out;validation-runs/flume-a/seed-${seed};--threads;1;--quiet"
            -DRC=0 "-DREGEX=flume-a: done \\(seed ${seed}, 8000 particles" "-DWORK=${work}" -P ${expect})
  set_tests_properties(long:validation-flume-a-seed-${seed} PROPERTIES LABELS long FIXTURES_SETUP long_flume_a_runs)
endforeach()
add_test(NAME long:validation-flume-a
  COMMAND ${CMAKE_COMMAND} "-DEXE=$<TARGET_FILE:rampart>"
          "-DARGS=validate;--rows;flume-a;--runs;validation-runs;--results;validation-results;--doc;validation.md"
          -DRC=0 "-DREGEX=flume-a \\(10 seeds\\): pass.*wrote validation.md" "-DWORK=${work}" -P ${expect})
set_tests_properties(long:validation-flume-a PROPERTIES LABELS long FIXTURES_REQUIRED long_flume_a_runs)
