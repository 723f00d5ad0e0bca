# The CLI contract: each check runs `rampart` and asserts its exit code and output.
set(run ${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake)
set(work ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${work})

# rampart_cli_test(NAME RC REGEX [ABSENT file] [PRESENT file [PRESENT_REGEX regex]] [FRESH folder] ARGS ...)
# FRESH: a folder (a run cache) removed before the run, for a test that asserts what a cold run
# does — a second ctest in the same build would otherwise find the first one's runs.
function(rampart_cli_test name rc regex)
  cmake_parse_arguments(T "" "ABSENT;PRESENT;PRESENT_REGEX;FRESH" "ARGS" ${ARGN})
  add_test(NAME cli:${name}
    COMMAND ${CMAKE_COMMAND} "-DEXE=$<TARGET_FILE:rampart>" "-DARGS=${T_ARGS}" "-DRC=${rc}" "-DREGEX=${regex}"
            "-DABSENT=${T_ABSENT}" "-DPRESENT=${T_PRESENT}" "-DPRESENT_REGEX=${T_PRESENT_REGEX}" "-DFRESH=${T_FRESH}"
            "-DWORK=${work}" -P ${run})
  # ctest runs two tests on two cores and the diagnoses use two threads: OpenMP workers that
  # spin while they wait would take the core of the test beside them.
  # No default run cache: a diagnosis test that names none runs everything, and nothing lands in
  # the user's cache folder (diagnose-default-run-cache tests the default).
  set_tests_properties(cli:${name} PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=passive;RAMPART_RUN_CACHE=off")
endfunction()

# rampart_file_test(NAME FILE REGEX [DEPENDS test...]): FILE, written by an earlier test (named
# in DEPENDS, without the cli: prefix), matches REGEX — for what a result's JSON must hold.
function(rampart_file_test name file regex)
  cmake_parse_arguments(T "" "" "DEPENDS" ${ARGN})
  add_test(NAME cli:${name}
    COMMAND ${CMAKE_COMMAND} -DEXE=${CMAKE_COMMAND} "-DARGS=-E;cat;${file}" -DRC=0 "-DREGEX=${regex}" "-DWORK=${work}" -P ${run})
  if(T_DEPENDS)
    list(TRANSFORM T_DEPENDS PREPEND "cli:")
    set_tests_properties(cli:${name} PROPERTIES DEPENDS "${T_DEPENDS}")
  endif()
endfunction()

set(innsbruck --rho 4850 --v 4.5 --h-flow 0.0097 --h-deposit 0.146 --width 0.325)

# The main job of the README's first command.
rampart_cli_test(hand-check-default-case 0 "F_peak_N +249.8 +209.9.*F_stat_N +120.2 +164.8.*report written: innsbruck-steel-30-report.pdf \\([0-9] pages\\)"
  PRESENT innsbruck-steel-30-report.pdf ARGS hand-check --case innsbruck-steel-30 --report innsbruck-steel-30-report.pdf)
rampart_cli_test(report-from-json 0 "report written: from-json.pdf \\([0-9] pages\\).*from-json.csv.*from-json-pressure.csv"
  PRESENT from-json.pdf ARGS report ${PROJECT_SOURCE_DIR}/tests/cli/hand-check-result.json --out from-json.pdf --lambda 40)
rampart_cli_test(report-bad-extension 2 "--out r.txt: allowed: a path ending in .pdf" ABSENT r.txt
  ARGS report ${PROJECT_SOURCE_DIR}/tests/cli/hand-check-result.json --out r.txt)
rampart_cli_test(report-no-folder 3 "no-such-folder/r.pdf: cannot write the PDF: the folder no-such-folder does not exist"
  ARGS report ${PROJECT_SOURCE_DIR}/tests/cli/hand-check-result.json --out no-such-folder/r.pdf)
rampart_cli_test(report-missing-result 3 "RESULT nope.json: cannot read the file" ARGS report nope.json --out r.pdf)
rampart_cli_test(report-incomplete-result 2 "result-incomplete-design.json: not a complete 'design' result: key 'case' not found"
  ABSENT r-incomplete.pdf ARGS report ${PROJECT_SOURCE_DIR}/tests/cli/result-incomplete-design.json --out r-incomplete.pdf)
rampart_cli_test(report-kind-not-text 2 "result-kind-number.json: not a complete '\\?' result: type must be string, but is number"
  ABSENT r-kind.pdf ARGS report ${PROJECT_SOURCE_DIR}/tests/cli/result-kind-number.json --out r-kind.pdf)
rampart_cli_test(report-lambda-without-report 2 "--lambda: only with --report" ARGS hand-check --case innsbruck-steel-30 --lambda 40)
rampart_cli_test(hand-check-json 0 "\"Fr\": 14.58[0-9]*,.*\"fr_definition\": \"plain\".*\"alpha\": 0.677[0-9]*,.*\"alpha_model\": \"froude\".*\"K\": 0.5,.*\"K_convention\": \"onr\".*\"F_peak_N\": 209.9.*\"M_peak_Nm\".*\"F_stat_N\": 164.8.*\"M_stat_Nm\".*\"partial_factor\": 1.0.*\"governing_force\": \"dynamic\".*\"governing_moment\": \"static\".*\"F_design_N\": 209.9.*\"M_design_Nm\".*\"warnings\": \\[\\]"
  ARGS hand-check ${innsbruck} --alpha froude --K onr --json)
rampart_cli_test(hand-check-slope-froude 0 "\"Fr\": 15.6.*\"fr_definition\": \"slope\".*\"alpha\": 0.677.*fitted with"
  ARGS hand-check ${innsbruck} --alpha froude --K onr --fr-def slope --slope-deg 30.2 --json)
rampart_cli_test(hand-check-regime 0 "\"F_peak_N\": 217.[45]" ARGS hand-check ${innsbruck} --alpha froude-regime --json)
rampart_cli_test(hand-check-onr 0 "\"F_peak_N\": 309.6[0-9]*," ARGS hand-check ${innsbruck} --alpha onr --json)
rampart_cli_test(hand-check-hungr 0 "\"F_peak_N\": 154.8[0-9]*," ARGS hand-check ${innsbruck} --alpha hungr --json)
rampart_cli_test(hand-check-out-of-range-warns 0 "\"warnings\": \\[[^]]*outside the calibrated range 6-20"
  ARGS hand-check --rho 1500 --v 1 --h-flow 0.05 --width 1 --json)
rampart_cli_test(hand-check-help-lists-models 0 "froude-regime.*cui2015.*hubl2009.*kwan2012.*rankine.*jaky"
  ARGS hand-check --help)
rampart_cli_test(hand-check-writes-json 0 "JSON result written" PRESENT hc.json ARGS hand-check --case innsbruck-steel-30 --out hc.json)

# Bad input: one clear line naming the option, the value and what is allowed; non-zero exit.
rampart_cli_test(bad-negative-density 2 "--rho -4850: must be a finite number > 0" ARGS hand-check --rho -4850 --v 4.5 --h-flow 0.0097 --width 0.325)
rampart_cli_test(bad-zero-flow-depth 2 "--h-flow 0: must be a finite number > 0" ARGS hand-check --rho 4850 --v 4.5 --h-flow 0 --width 0.325)
rampart_cli_test(bad-alpha-name 2 "--alpha: unknown alpha model 'frude'; allowed: onr, hungr, froude" ARGS hand-check ${innsbruck} --alpha frude)
rampart_cli_test(bad-missing-velocity 2 "missing --v" ARGS hand-check --rho 4850 --h-flow 0.0097 --width 0.325)
rampart_cli_test(bad-fr-def 2 "--fr-def: unknown Froude definition 'normal'" ARGS hand-check ${innsbruck} --fr-def normal)
rampart_cli_test(bad-slope-without-angle 2 "needs the slope inclination" ARGS hand-check ${innsbruck} --fr-def slope)
rampart_cli_test(bad-non-number 2 "--rho" ARGS hand-check --rho abc --v 4.5 --h-flow 0.0097 --width 0.325)
rampart_cli_test(bad-unknown-case 2 "--case nope: neither an embedded case" ARGS hand-check --case nope)
rampart_cli_test(bad-output-dir 3 "does not exist" ABSENT nodir/hc.json ARGS hand-check --case innsbruck-steel-30 --out nodir/hc.json)

# Upscaling (Geosciences 2022 Table 9: lambda = 40).
rampart_cli_test(upscale-force 0 "\"lambda\": 40.0.*\"quantity\": \"force\".*\"exponent\": 3.0.*\"model_value\": 249.81.*\"prototype_value\": 1598784[0-9.]*"
  ARGS upscale --lambda 40 --quantity force --value 249.81 --json)
rampart_cli_test(upscale-velocity 0 "prototype 28.46 m/s" ARGS upscale --lambda 40 --quantity velocity --value 4.5)
rampart_cli_test(upscale-mass 0 "prototype 1.6e\\+06 kg" ARGS upscale --lambda 40 --quantity mass --value 25)
rampart_cli_test(downscale-force 0 "\"model_value\": 249.81" ARGS upscale --lambda 40 --quantity force --value 15987840 --to-model --json)
rampart_cli_test(upscale-froude 0 "Fr = 14.59.*outside the range of debris flows.*inside the range of rock avalanches"
  ARGS upscale --lambda 40 --v 4.5 --h-flow 0.0097)
rampart_cli_test(upscale-series 0 "3 rows.*F_total_N +force +6.4e\\+04" PRESENT prototype.csv
  ARGS upscale --lambda 40 --input ${CMAKE_CURRENT_SOURCE_DIR}/lab.csv --output prototype.csv)
rampart_cli_test(bad-lambda 2 "--lambda 0: the geometric scale must be a finite number > 0" ARGS upscale --lambda 0 --quantity force --value 1)
rampart_cli_test(bad-lambda-negative 2 "--lambda -40" ARGS upscale --lambda -40 --quantity force --value 1)
rampart_cli_test(bad-quantity 2 "--quantity: unknown quantity 'forse'; allowed: length" ARGS upscale --lambda 40 --quantity forse --value 1)
rampart_cli_test(bad-series-unit 2 "lab-no-unit.csv:1:5: column 'force' carries no unit suffix" ABSENT out-no-unit.csv
  ARGS upscale --lambda 40 --input ${CMAKE_CURRENT_SOURCE_DIR}/lab-no-unit.csv --output out-no-unit.csv)
rampart_cli_test(bad-series-cell 2 "lab-bad-cell.csv:3:7: column 'F_total_N' has '1,5x'|lab-bad-cell.csv:3:7: column 'F_total_N' has '1.5x'" ABSENT out-bad-cell.csv
  ARGS upscale --lambda 40 --input ${CMAKE_CURRENT_SOURCE_DIR}/lab-bad-cell.csv --output out-bad-cell.csv)

# Calibration.
rampart_cli_test(calibrate-innsbruck 0 "\"X\": \\{.*\"n_tests\": 1,.*\"value\": 11.7[0-9]*,.*\"K\": \\{.*\"value\": 0.364"
  ARGS calibrate --tests ${PROJECT_SOURCE_DIR}/data/reference/innsbruck-tests.csv --json)
rampart_cli_test(bad-calibration-cell 2 "tests-bad.csv:3:.*rho_kg_per_m3 -1: must be a finite number > 0"
  ARGS calibrate --tests ${CMAKE_CURRENT_SOURCE_DIR}/tests-bad.csv)
rampart_cli_test(bad-calibration-missing-file 3 "no-such.csv: cannot read this CSV table" ARGS calibrate --tests no-such.csv)

# Segmented wall (Wu et al. 2016): synthetic loads whose answer is computed by hand in
# tests/design/test_segmented_wall.cpp: F = 310, M = 30.5, M/F = 0.09839.
rampart_cli_test(segmented-wall 0 "F = 310 .*M = 30.5 .*height of action = 0.09839 m" ARGS segmented-wall --forces 100,80,60,40,20,10)
rampart_cli_test(segmented-wall-series 0 "\"F_peak\": 11.0,.*\"sum_of_segment_peaks\": 18.0"
  ARGS segmented-wall --heights 0.025,0.075 --input ${CMAKE_CURRENT_SOURCE_DIR}/segments.csv --json)
rampart_cli_test(bad-segmented-wall-count 2 "--forces has 2 values for 6 centroid heights" ARGS segmented-wall --forces 1,2)
rampart_cli_test(bad-segmented-wall-height 2 "--heights -0.1: every centroid height must be > 0 m" ARGS segmented-wall --forces 1,2 --heights 0.025,-0.1)
rampart_cli_test(bad-upscale-half-pair 2 "--value needs --quantity" ARGS upscale --lambda 40 --value 3)

# Scenarios and simulate.
set(tiny ${PROJECT_SOURCE_DIR}/tests/data/scenarios/tiny.toml)
rampart_cli_test(scenarios-lists-embedded 0 "flume-a .*flume-a-peer-packing" ARGS scenarios)
rampart_cli_test(simulate-tiny 0 "tiny: done \\(seed 3, 300 particles, 15000 steps.*F_peak_N.*t_arrival_s.*quick variant.*wrote sim-tiny/summary.json"
  PRESENT sim-tiny/summary.json ARGS simulate ${tiny} --out sim-tiny --duration 0.6 --threads 1 --snapshots 0.3)
rampart_cli_test(simulate-unknown-scenario 2 "SCENARIO flume-b: neither an embedded scenario \\(.*flume-a.*\\) nor a readable file"
  ARGS simulate flume-b)
rampart_cli_test(simulate-bad-duration 2 "--duration -1: must be a finite number > 0" ARGS simulate ${tiny} --duration -1)
rampart_cli_test(simulate-settling-timeout 4 "tiny-unsettled.toml: settling did not end within 0.02 s: kinetic energy .* J; allowed: a longer \\[run\\] settle_max_time_s \\(now 0.02 s\\) or a higher settle_kinetic_energy_J \\(now 1e-06 J\\)"
  ARGS simulate ${PROJECT_SOURCE_DIR}/tests/data/scenarios/tiny-unsettled.toml --out sim-unsettled --threads 1)
# Ctrl-C: what was simulated is written, complete, and marked partial (exit 130).
add_test(NAME cli:simulate-interrupted
  COMMAND ${CMAKE_COMMAND} -DEXE=timeout
          "-DARGS=-s;INT;--preserve-status;4;$<TARGET_FILE:rampart>;simulate;flume-a-peer-packing;--out;sim-interrupted;--threads;1"
          -DRC=130 "-DREGEX=flume-a-peer-packing: PARTIAL.*partial: interrupted at t = "
          -DPRESENT=sim-interrupted/summary.json "-DWORK=${work}" -P ${run})

# The flume-a validation row's small version (the full row, ten seeds, is in tests/long): three
# seeds, each inserted and settled as SCENARIO.md §5 (one test each, so ctest spreads them over
# the cores), then the comparison with the LIGGGHTS ensemble, each quantity within 2 sigma, for
# the quantities three seeds can judge (tests/cli/validation-flume-a-3-seeds.toml says which).
foreach(seed 1 2 3)
  rampart_cli_test(validation-flume-a-seed-${seed} 0 "flume-a: done \\(seed ${seed}, 8000 particles, [0-9]+ steps"
    ARGS simulate flume-a --seed ${seed} --out validation-runs/flume-a/seed-${seed} --threads 1 --quiet)
  set_tests_properties(cli:validation-flume-a-seed-${seed} PROPERTIES FIXTURES_SETUP flume_a_runs)
endforeach()
rampart_cli_test(validation-flume-a-3-seeds 0 "flume-a \\(3 seeds\\): pass.*wrote validation.md"
  ARGS validate --plan ${CMAKE_CURRENT_SOURCE_DIR}/validation-flume-a-3-seeds.toml --rows flume-a --runs validation-runs
       --results validation-results --doc validation.md)
set_tests_properties(cli:validation-flume-a-3-seeds PROPERTIES FIXTURES_REQUIRED flume_a_runs)
# The rows too long for CI stand in docs/validation/ as their last results; the table regenerated
# from them must still show each with its measured number — moriguchi-65 as the miss it is
# (an expected failure, docs/validation-notes.md), not dropped or turned into a pass, and the
# response rows against LIGGGHTS's ensembles with theirs.
rampart_cli_test(validation-table-committed-rows 0 "wrote validation-committed.md"
  PRESENT validation-committed.md
  PRESENT_REGEX "\\| flume-a-liggghts-101-107 \\| t_peak_smoothed_s \\| 0.9614 ± 0.01726 \\| 2 σ \\| 0.9904 ± 0.033 \\(10\\) \\| \\+1.68 σ \\| pass \\|.*\\| flume-a-particle-friction-0.6 \\| h_deposit_m \\| 0.1526 ± 9.531e-04 \\| 2 σ \\| 0.1514 ± 0.0018 \\(10\\) \\| -1.23 σ \\| pass \\|.*\\| innsbruck-steel-30 \\| F_peak_N \\| \\| \\| not run yet \\|.*\\| moriguchi-65 \\| F_peak_N \\| 470 – 513 \\| inside, or within 10 % \\| 1469 ± 18 \\(3\\) \\| 186.4 % above \\| \\*\\*MISS\\*\\* \\|.*\\| jiang-towhata-L34-H15-a45 \\| F_late_cell_N\\[0\\] per width \\| 190 \\| 25 % \\| 150.2 ± 6.3 \\(3\\) \\| -20.9 % \\| pass \\|"
  ARGS validate --table-only --results ${PROJECT_SOURCE_DIR}/docs/validation --doc validation-committed.md)
# A plan of one's own that gives its scenario as a path: the runs go under the scenario's name,
# as independent jobs two at a time, and a premise check (min) is read from them.
file(WRITE ${work}/validation-tiny.toml "[[row]]\ncase = \"tiny\"\nscenario = \"${PROJECT_SOURCE_DIR}/tests/data/scenarios/tiny.toml\"\nseeds = 3\nsource = \"the test suite's tiny flume\"\nchecks = [\n  { key = \"F_late_N\", range = [0.15, 0.40] },\n  { key = \"h_flow_over_d\", min = 1.5 },\n]\n")
rampart_cli_test(validate-plan-with-path 0 "tiny \\(3 seeds\\): pass.*h_flow_over_d +≥ 1.5 +at least .* met +pass"
  PRESENT validation-tiny-runs/tiny/seed-3/summary.json
  ARGS validate --plan validation-tiny.toml --runs validation-tiny-runs --results validation-tiny-results --doc validation-tiny.md --threads 2)
rampart_cli_test(validate-table-only-with-rows 2 "--rows excludes --table-only" ARGS validate --table-only --rows flume-a)
rampart_cli_test(validate-plan-unknown-key 2 "validation-plan-typo.toml:6: row.checks.sdev: unknown key; allowed in .row.checks.: key, mean"
  ARGS validate --plan ${CMAKE_CURRENT_SOURCE_DIR}/validation-plan-typo.toml --list)
rampart_cli_test(validate-plan-bad-seeds 2 "validation-plan-bad-seeds.toml:4: row.seeds: must be a number, not the string .three."
  ARGS validate --plan ${CMAKE_CURRENT_SOURCE_DIR}/validation-plan-bad-seeds.toml --list)
rampart_cli_test(validate-plan-missing 2 "no-such-plan.toml: cannot read this validation plan" ARGS validate --plan no-such-plan.toml --list)
rampart_cli_test(validate-unknown-row 2 "--rows flume-b: no row 'flume-b'; allowed: flume-a, flume-a-peer-packing" ARGS validate --rows flume-b)
rampart_cli_test(hand-check-report-bad-extension 2 "^rampart: error: --report r.txt: allowed: a path ending in .pdf" ABSENT r.txt
  ARGS hand-check --case innsbruck-steel-30 --report r.txt)
rampart_cli_test(report-upscale-series 0 "report written: up.pdf \\([0-9] pages\\)" PRESENT up.pdf
  ARGS report ${PROJECT_SOURCE_DIR}/tests/cli/upscale-result.json --out up.pdf)
rampart_cli_test(report-with-tests-and-png 0 "report written: tested.pdf.*tested-alpha-fr-tests.csv.*tested-plot-1.png" PRESENT tested-plot-4.png
  ARGS report ${PROJECT_SOURCE_DIR}/tests/cli/hand-check-result.json --out tested.pdf --tests ${PROJECT_SOURCE_DIR}/data/reference/innsbruck-tests.csv --png --project "Test" --barrier "B-1")
rampart_cli_test(report-recording-needs-simulation 2 "--recording: only for a simulation result"
  ARGS report ${PROJECT_SOURCE_DIR}/tests/cli/hand-check-result.json --out rec.pdf --recording ${PROJECT_SOURCE_DIR}/tests/cli/lab.csv)
rampart_cli_test(report-simulation 0 "report written: sim-report.pdf \\([0-9] pages\\).*sim-report-force.csv" PRESENT sim-report.pdf
  ARGS report sim-tiny/summary.json --out sim-report.pdf --recording sim-tiny/force.csv --lambda 10)
set_tests_properties(cli:report-simulation PROPERTIES DEPENDS cli:simulate-tiny)
# An explicit step past the engine's automatic one runs, and says so in the summary and the dry run.
rampart_cli_test(simulate-long-step-warns 0 "tiny-long-step: done.*warning: time step 0.0002 s is 4.8[0-9] times the engine's automatic step of 4.1[0-9]e-05 s.*wrote sim-long-step/summary.json"
  PRESENT sim-long-step/summary.json ARGS simulate ${PROJECT_SOURCE_DIR}/tests/data/scenarios/tiny-long-step.toml --out sim-long-step --duration 0.3 --threads 1)
rampart_cli_test(simulate-dry-run-long-step-warns 0 "time step 0.0002 s \\(the engine's automatic step: 4.1[0-9]e-05 s\\).*warning: time step 0.0002 s is 4.8"
  ARGS simulate ${PROJECT_SOURCE_DIR}/tests/data/scenarios/tiny-long-step.toml --dry-run)
rampart_cli_test(simulate-dry-run 0 "flume-a: 8000 spheres, time step 4e-05 s.*flow: 62500 steps = 5e\\+08 particle-steps.*estimated wall time"
  ARGS simulate flume-a --dry-run)
# The benchmarks' second scenario (flume-A tilted to 35°, docs/diagnosis.md "Another slope")
# stays loadable as the scenario format moves on.
rampart_cli_test(simulate-dry-run-bench-35 0 "flume-a-35: 8000 spheres, time step 4e-05 s.*flow: 62500 steps"
  ARGS simulate ${PROJECT_SOURCE_DIR}/bench/scenarios/flume-a-35.toml --dry-run)

# Design runs (issue 6): the tiny synthetic case end to end — model at 1:10, two seeds,
# upscaled, analytical models beside the DEM, design.json, the report.
set(tiny_design ${PROJECT_SOURCE_DIR}/tests/data/design/tiny-design.toml)
rampart_cli_test(design-example 0 "name = \"innsbruck-proto-40\".*\\[site\\].*\\[model\\].*lambda = 40" ARGS design --example)
rampart_cli_test(design-default-dry-run 0 "innsbruck-proto-40 at 1:40: 2600 spheres of 0.007957 m.*3 seeds, 1, 1, 2 threads, seed by seed"
  ARGS design --dry-run --threads 2)
rampart_cli_test(design-lambda-auto 0 "at 1:25: .*λ = 25: the largest usual scale.*Newton" ARGS design --dry-run --lambda auto)
rampart_cli_test(design-tiny 0 "tiny-design: 1:10 model, 500 particles, 2 seeds.*froude.*onr.*design load .* N \\(.*\\), design base moment.*rule mean_k_sigma, partial factor 1.2.*wrote design-tiny/design.json.*report written: design-tiny.pdf \\([0-9]+ pages\\).*design-tiny-force.csv"
  PRESENT design-tiny.pdf ARGS design ${tiny_design} --out design-tiny --report design-tiny.pdf --threads 2 --quiet)
rampart_file_test(design-json-keys design-tiny/design.json
  "\"kind\": \"design\".*\"lambda\": 10.0.*\"Fr_model\": [0-9.]+.*\"Fr_prototype\": [0-9.]+.*\"F_peak_prototype_N\": \\{ *\"mean\": [0-9.e+]+, *\"min\": [0-9.e+]+, *\"max\": .*\"F_stat_prototype_N\": \\{.*\"M_base_prototype_Nm\": \\{.*\"F_stat_over_downslope_weight\": \\{ *\"mean\": [0-9.e+]+.*\"alpha_dem\": \\{.*\"K_dem\": \\{.*\"analytical\": \\{ *\"froude\": \\{.*\"F_peak_N\": [0-9.e+]+.*\"ratio_to_dem\": [0-9.e+-]+.*\"onr\": .*\"design_load_N\": [0-9.e+]+.*\"design_moment_Nm\": [0-9.e+]+.*\"similitude\".*\"warnings\": \\[" DEPENDS design-tiny)
# The report tells one diameter from a grading by this key, not by the description's words.
rampart_file_test(design-json-size-distribution design-tiny/design.json
  "\"grain_sizes\": \"[0-9.e-]+ m\",[ \n]*\"grain_size_distribution\": \"monodisperse\"" DEPENDS design-tiny)
# The seeds a design ran are in its record: seeds and the first of them.
rampart_file_test(design-json-first-seed design-tiny/design.json
  "\"seeds\": [0-9]+,[ \n]*\"first_seed\": 1," DEPENDS design-tiny)
rampart_cli_test(report-design 0 "report written: design-again.pdf \\([0-9]+ pages\\)" PRESENT design-again.pdf
  ARGS report design-tiny/design.json --out design-again.pdf)
set_tests_properties(cli:report-design PROPERTIES DEPENDS cli:design-tiny)
rampart_cli_test(design-bad-lambda 2 "--lambda 0.5: allowed: λ >= 1" ARGS design ${tiny_design} --lambda 0.5)
rampart_cli_test(design-bad-lambda-word 2 "--lambda big: allowed: a number >= 1 or auto" ARGS design --lambda big)
rampart_cli_test(design-bad-budget 2 "--budget = 40 is too small for the geometry.*allowed: a budget of at least" ARGS design ${tiny_design} --budget 40 --dry-run)
rampart_cli_test(design-unknown-case 2 "CASE nope: neither an embedded design case" ARGS design nope)
rampart_cli_test(design-bad-report 2 "--report r.txt: allowed: a path ending in .pdf" ABSENT r.txt ARGS design ${tiny_design} --report r.txt)
rampart_cli_test(design-bad-stiffness-rule 2 "--stiffness-rule soft: allowed: cauchy, measured" ARGS design ${tiny_design} --stiffness-rule soft)

# Diagnosis (issue 7) on Rampart's own recordings of the tiny flume: one made with a rolling
# resistance of 0.3 that tiny.toml leaves out, one of tiny.toml itself with another seed. The
# diagnosis must rank rolling_resistance first and remove most of the misfit, and find nothing
# in the control. (The LIGGGHTS recordings of flume-A take ~25 min each: docs/diagnosis.md.)
set(tiny_rolling ${PROJECT_SOURCE_DIR}/tests/data/scenarios/tiny-rolling.toml)
rampart_cli_test(diagnose-make-recording 0 "tiny-rolling: done \\(seed 77" ARGS simulate ${tiny_rolling} --seed 77 --out diag-rec-rolling --threads 1 --quiet)
rampart_cli_test(diagnose-make-control 0 "tiny: done \\(seed 78" ARGS simulate ${tiny} --seed 78 --out diag-rec-control --threads 1 --quiet)
set_tests_properties(cli:diagnose-make-recording cli:diagnose-make-control PROPERTIES FIXTURES_SETUP diag_recordings)
# Rolling resistance makes the tiny flume's seeds scatter more than the ensemble at 0: the
# interval is taken again with the verification seeds' scatter.
rampart_cli_test(diagnose-concealed-rolling 0 "rank +mechanism.*1 +rolling_resistance +rolling_friction = .*verdict: explained.*wrote diag-rolling/diagnosis.json"
  PRESENT diag-rolling/diagnosis.json PRESENT_REGEX "the seeds scatter more at the fitted value than at the scenario's"
  ARGS diagnose ${tiny} diag-rec-rolling/force.csv --out diag-rolling --threads 2 --quiet --run-cache diag-cache)
# A verification run that cannot be made (its cached run turned into an unstable one) ends no
# diagnosis: the fit is verified on the seeds that ran, with a warning naming the run.
add_test(NAME cli:diagnose-verify-failure-injected
  COMMAND ${CMAKE_COMMAND} -DWORK=${work} -DFROM=diag-cache -DTO=diag-cache-verify-failure -DRESULT=diag-rolling/diagnosis.json
          -DMECHANISM=rolling_resistance -DPARAMETER=rolling_friction -DSEED=5 -P ${CMAKE_CURRENT_SOURCE_DIR}/inject-failure.cmake)
set_tests_properties(cli:diagnose-verify-failure-injected PROPERTIES DEPENDS cli:diagnose-concealed-rolling)
rampart_cli_test(diagnose-verify-failure 0
  "verdict: explained.*warning: rolling_resistance at [0-9.]+: a verification run could not be made, and the fitted model is verified on the seeds that ran: .*seed 5.: DEM run unstable .injected by the test.*wrote diag-verify-failure/diagnosis.json"
  PRESENT diag-verify-failure/diagnosis.json
  ARGS diagnose ${tiny} diag-rec-rolling/force.csv --out diag-verify-failure --threads 2 --quiet --run-cache diag-cache-verify-failure)
set_tests_properties(cli:diagnose-verify-failure PROPERTIES DEPENDS cli:diagnose-verify-failure-injected FIXTURES_REQUIRED diag_recordings)
# A signature whose screening reached its 1.5-step cap is probed again there (on the tiny flume: air drag).
rampart_file_test(diagnose-reprobe-at-cap diag-rolling/diagnosis.json
  "probed again at the cap of 1.5 probe steps, which the first probe's screening reached: [a-z_]+ at [-+0-9.e]+" DEPENDS diagnose-concealed-rolling)
# A weak signature (here a friction or the grain sizes beside the tiny flume's rolling
# resistance) is measured with a second seed before the ranking.
rampart_file_test(diagnose-weak-signature-replicated diag-rolling/diagnosis.json
  "weak beside their probe seeds' noise where they could explain the deviation, measured with 2 seeds: [a-z_]+ at [-+0-9.e]+" DEPENDS diagnose-concealed-rolling)
# The concealed mechanism left out of the candidates (the tiny rolling recording with rolling
# resistance not offered): nothing offered explains it — `unexplained`, the best of the others
# named with the rivals the recording does not tell from it. (Until 2026-12-23 the rivals were
# tested on the rolling diagnosis itself, where epsd2 stood for rolling resistance and side-wall
# friction and air drag came within the seeds' noise; with the other sub-model confirmed, cdt
# fits and none does.)
rampart_cli_test(diagnose-concealed-left-out 0 "verdict: unexplained" PRESENT diag-no-rolling/diagnosis.json
  ARGS diagnose ${tiny} diag-rec-rolling/force.csv --out diag-no-rolling
       --mechanisms sidewall_friction,air_drag,particle_friction,basal_friction,restitution,cohesion,polydispersity
       --threads 2 --quiet --run-cache diag-cache)
set_tests_properties(cli:diagnose-concealed-left-out PROPERTIES DEPENDS cli:diagnose-concealed-rolling FIXTURES_REQUIRED diag_recordings)
# The rivals the summary's caution names are in the JSON as a list of mechanism names too, each
# with the terms of its χ² where it is worse than the best (what a test would have to measure
# better to tell them apart).
rampart_file_test(diagnose-rivals-listed diag-no-rolling/diagnosis.json
  "Caution: [a-z_]+ \\(confirmed χ² [0-9.e+]+; worse than [a-z_]+ on [a-zA-Z_ ]+ [0-9.e+]+ against [0-9.e+]+.*\"rivals\": \\[[^]]*\"[a-z_]+\"" DEPENDS diagnose-concealed-left-out)
# A name's other sub-model, screened within the noise, is confirmed too and stands for the name
# where it fits better (the tiny flume's concealed rolling resistance is cdt; epsd2 screens first).
rampart_file_test(diagnose-sub-model-confirmed diag-rolling/diagnosis.json
  "rolling_resistance's other sub-model \\(constant directional torque[^)]*\\(LIGGGHTS cdt\\)\\) screens within 9 plus one s.d.[^\"]*it stands for the name" DEPENDS diagnose-concealed-rolling)
# Each sub-model the screening cannot rule out gets a second probe seed and is screened in its
# own scatter (the cdt that the tiny flume conceals among them, not only the name's better one).
rampart_file_test(diagnose-running-seeds diag-rolling/diagnosis.json
  "signatures: not ruled out by the screening [^\"]*measured with 2 seeds and weighed by their own scatter: [^\"]*rolling_resistance \\(constant directional torque"
  DEPENDS diagnose-concealed-rolling)
# Features the fit leaves beyond 3σ but inside the verification seeds' Student-t gate are named
# (summary and undecided_features_after), not called back inside the band.
add_test(NAME cli:diagnose-undecided-after-named
  COMMAND ${CMAKE_COMMAND} -DFILE=diag-rolling/diagnosis.json -P ${CMAKE_CURRENT_SOURCE_DIR}/check-undecided-after.cmake
  WORKING_DIRECTORY ${work})
set_tests_properties(cli:diagnose-undecided-after-named PROPERTIES DEPENDS cli:diagnose-concealed-rolling)
# Each confirmed candidate's χ² comes with its terms (features, scatter penalty, force history).
add_test(NAME cli:diagnose-chi2-terms
  COMMAND ${CMAKE_COMMAND} -DFILE=diag-rolling/diagnosis.json -P ${CMAKE_CURRENT_SOURCE_DIR}/check-chi2-terms.cmake
  WORKING_DIRECTORY ${work})
set_tests_properties(cli:diagnose-chi2-terms PROPERTIES DEPENDS cli:diagnose-concealed-rolling)
# The control shares the run cache: its ensemble is the concealed case's (same scenario, seeds 1–5).
rampart_cli_test(diagnose-control 0 "verdict: no-significant-mismatch" PRESENT diag-control/diagnosis.json
  ARGS diagnose ${tiny} diag-rec-control/force.csv --out diag-control --threads 2 --quiet --run-cache diag-cache)
set_tests_properties(cli:diagnose-concealed-rolling cli:diagnose-control PROPERTIES FIXTURES_REQUIRED diag_recordings)
set_tests_properties(cli:diagnose-control PROPERTIES DEPENDS cli:diagnose-concealed-rolling)
# A lone deviation that no candidate explains: the control's force with a deposit 18 mm above the
# runs' (about 9σ of five seeds, beyond the feature's 6.6σ gate, inside the 12σ that the largest of
# the ten features compared reaches by chance, design::family_wise_t_threshold). With the band kept
# at five seeds it is taken as chance, said in a warning; allowed to grow, ten seeds measure it at
# 11σ, beyond the family-wise gate of ten seeds: `unexplained`. One candidate only, to stay cheap.
rampart_cli_test(diagnose-lone-deviation 0 "verdict: no-significant-mismatch.*one feature alone, h_deposit_m, lies beyond its own gate \\(\\+[0-9.]+σ against 6.62σ.*Šidák.*warning: h_deposit_m lies at \\+[0-9.]+σ, beyond its own gate but inside the family-wise one"
  ARGS diagnose ${tiny} diag-rec-control/force.csv --observed ${PROJECT_SOURCE_DIR}/tests/cli/observed-lone-deviation.json
       --mechanisms restitution --max-seeds 5 --out diag-lone --threads 2 --quiet --run-cache diag-cache)
rampart_cli_test(diagnose-lone-deviation-measured 0 "verdict: unexplained.*h_deposit_m higher than simulated.*Features left unexplained: h_deposit_m"
  PRESENT diag-lone-measured/diagnosis.json PRESENT_REGEX "a lone deviation no candidate explains, h_deposit_m at [^\"]*the ensemble is extended from 5 to 10 seeds"
  ARGS diagnose ${tiny} diag-rec-control/force.csv --observed ${PROJECT_SOURCE_DIR}/tests/cli/observed-lone-deviation.json
       --mechanisms restitution --max-seeds 10 --out diag-lone-measured --threads 2 --quiet --run-cache diag-cache)
set_tests_properties(cli:diagnose-lone-deviation cli:diagnose-lone-deviation-measured PROPERTIES FIXTURES_REQUIRED diag_recordings
  DEPENDS cli:diagnose-control)
# Without --run-cache a diagnosis keeps its runs in the user's cache folder ($XDG_CACHE_HOME/rampart/runs
# here), and a second diagnosis of the scenario reuses them; --no-run-cache runs afresh; a default
# folder that cannot be made is a warning (the runs are made and not kept), a named one an error.
rampart_cli_test(diagnose-default-run-cache 0 "[1-9][0-9]* runs \\(0 reused\\).*verdict: no-significant-mismatch" FRESH xdg-cache
  PRESENT diag-default-cache/diagnosis.json PRESENT_REGEX "run cache: [^\"]*xdg-cache/rampart/runs"
  ARGS diagnose ${tiny} diag-rec-control/force.csv --out diag-default-cache --quick --threads 2 --quiet)
rampart_cli_test(diagnose-default-run-cache-reused 0 " 0 runs \\([1-9][0-9]* reused\\).*verdict: no-significant-mismatch"
  ARGS diagnose ${tiny} diag-rec-control/force.csv --out diag-default-cache-2 --quick --threads 2 --quiet)
rampart_cli_test(diagnose-no-run-cache 0 "[1-9][0-9]* runs \\(0 reused\\).*verdict: no-significant-mismatch"
  ARGS diagnose ${tiny} diag-rec-control/force.csv --out diag-no-cache --quick --no-run-cache --threads 2 --quiet)
rampart_cli_test(diagnose-default-run-cache-unusable 0 "verdict: no-significant-mismatch.*warning: the default run cache [^ ]*recording-ok.csv/rampart/runs: cannot create the folder.*runs are made afresh and not kept"
  ARGS diagnose ${tiny} diag-rec-control/force.csv --out diag-unusable-cache --quick --threads 2 --quiet)
rampart_cli_test(diagnose-run-cache-env-unusable 3 "RAMPART_RUN_CACHE [^ ]*recording-ok.csv/cache: cannot create the folder.*allowed: a folder that can be created and written"
  ARGS diagnose ${tiny} diag-rec-control/force.csv --quick)
set_tests_properties(cli:diagnose-run-cache-env-unusable PROPERTIES FIXTURES_REQUIRED diag_recordings
  ENVIRONMENT_MODIFICATION "RAMPART_RUN_CACHE=set:${PROJECT_SOURCE_DIR}/tests/cli/recording-ok.csv/cache")
rampart_cli_test(diagnose-run-cache-both 2 "--run-cache excludes --no-run-cache"
  ARGS diagnose ${tiny} diag-rec-control/force.csv --run-cache c --no-run-cache)
set_tests_properties(cli:diagnose-default-run-cache cli:diagnose-default-run-cache-reused cli:diagnose-no-run-cache
  PROPERTIES ENVIRONMENT_MODIFICATION "RAMPART_RUN_CACHE=unset:;XDG_CACHE_HOME=set:${work}/xdg-cache")
set_tests_properties(cli:diagnose-default-run-cache-unusable
  PROPERTIES ENVIRONMENT_MODIFICATION "RAMPART_RUN_CACHE=unset:;XDG_CACHE_HOME=set:${PROJECT_SOURCE_DIR}/tests/cli/recording-ok.csv")
set_tests_properties(cli:diagnose-default-run-cache cli:diagnose-no-run-cache cli:diagnose-default-run-cache-unusable
  PROPERTIES FIXTURES_REQUIRED diag_recordings)
set_tests_properties(cli:diagnose-default-run-cache-reused PROPERTIES FIXTURES_REQUIRED diag_recordings DEPENDS cli:diagnose-default-run-cache)
set_tests_properties(cli:diagnose-no-run-cache PROPERTIES DEPENDS cli:diagnose-default-run-cache-reused)
# The run cache is kept under its cap (--run-cache-max-mb, RAMPART_RUN_CACHE_MAX_MB, 2000 MB) when a
# diagnosis ends, the least recently used runs removed first: a cap below one run's entry leaves none.
rampart_cli_test(diagnose-run-cache-pruned 0 "verdict: no-significant-mismatch" FRESH diag-cache-pruned
  PRESENT diag-pruned/diagnosis.json PRESENT_REGEX "run cache: 0 entries, 0.0 MB against a cap of 0.0001 MB; [1-9][0-9]* least recently used removed"
  ARGS diagnose ${tiny} diag-rec-control/force.csv --out diag-pruned --quick --threads 2 --quiet --run-cache diag-cache-pruned
       --run-cache-max-mb 0.0001)
rampart_cli_test(diagnose-run-cache-cap-env-bad 2 "RAMPART_RUN_CACHE_MAX_MB = \"lots\": not a size in MB; allowed: a number above 0"
  ABSENT diag-cache-cap-bad ARGS diagnose ${tiny} diag-rec-control/force.csv --quick --run-cache diag-cache-cap-bad)
set_tests_properties(cli:diagnose-run-cache-cap-env-bad PROPERTIES ENVIRONMENT_MODIFICATION "RAMPART_RUN_CACHE_MAX_MB=set:lots")
rampart_cli_test(diagnose-run-cache-cap-zero 2 "--run-cache-max-mb 0: must be a finite number > 0 MB" ABSENT diag-cache-cap-zero
  ARGS diagnose ${tiny} diag-rec-control/force.csv --quick --run-cache diag-cache-cap-zero --run-cache-max-mb 0)
rampart_cli_test(diagnose-run-cache-cap-without-cache 2 "--run-cache-max-mb excludes --no-run-cache"
  ARGS diagnose ${tiny} diag-rec-control/force.csv --no-run-cache --run-cache-max-mb 10)
set_tests_properties(cli:diagnose-run-cache-pruned cli:diagnose-run-cache-cap-env-bad cli:diagnose-run-cache-cap-zero
  cli:diagnose-run-cache-cap-without-cache PROPERTIES FIXTURES_REQUIRED diag_recordings)
# --dry-run reads the inputs, prints the plan and what the run cache holds of it, and runs nothing
# (the control recordings above stop at the band: their ensembles are cached, no probe is).
rampart_cli_test(diagnose-dry-run 0 "tiny: a diagnosis plan \\(nothing run\\).*particle_shape .*runs whatever the recording: 5 ensemble seeds \\(up to 15 .*and [1-9][0-9]* probe runs.*no run cache.*a run: 300 spheres"
  ABSENT diag-dry/diagnosis.json ARGS diagnose ${tiny} diag-rec-control/force.csv --out diag-dry --dry-run)
rampart_cli_test(diagnose-dry-run-cached 0 "in the run cache: 5 ensemble seeds and 0 probe runs .*xdg-cache/rampart/runs.*with the cached runs"
  ARGS diagnose ${tiny} diag-rec-control/force.csv --quick --dry-run)
rampart_cli_test(diagnose-dry-run-bad-recording 2 "recording-backwards.csv:4:1: t_s 0.002 after 0.003: time must increase strictly"
  ARGS diagnose ${tiny} ${PROJECT_SOURCE_DIR}/tests/cli/recording-backwards.csv --dry-run)
set_tests_properties(cli:diagnose-dry-run PROPERTIES FIXTURES_REQUIRED diag_recordings)
set_tests_properties(cli:diagnose-dry-run-cached PROPERTIES FIXTURES_REQUIRED diag_recordings DEPENDS cli:diagnose-no-run-cache
  ENVIRONMENT_MODIFICATION "RAMPART_RUN_CACHE=unset:;XDG_CACHE_HOME=set:${work}/xdg-cache")

# The control recording as a logger armed 0.15 s before the gate opened would have written it: a
# mismatch of timing alone, said as such with the --gate-time to give, and no mechanism tried;
# with that --gate-time, no mismatch.
foreach(record force probe-upstream)
  add_test(NAME cli:diagnose-make-delayed-${record}
    COMMAND ${CMAKE_COMMAND} -DWORK=${work} -DIN=diag-rec-control/${record}.csv -DOUT=diag-rec-delayed-${record}.csv -DDELAY_MS=150
            -P ${CMAKE_CURRENT_SOURCE_DIR}/delay-record.cmake)
  set_tests_properties(cli:diagnose-make-delayed-${record} PROPERTIES FIXTURES_REQUIRED diag_recordings)
endforeach()
rampart_cli_test(diagnose-delayed-control 0
  "verdict: unexplained.*The mismatch is one of timing alone: shifted by \\+0.1[456][0-9]* s.*none was tried.*give the opening's time with --gate-time 0.1[456].*warning: the recording matches the runs 0.1[456][0-9]* s later"
  PRESENT diag-delayed/diagnosis.json PRESENT_REGEX "\"candidates\": \\[\\]"
  ARGS diagnose ${tiny} diag-rec-delayed-force.csv --probe diag-rec-delayed-probe-upstream.csv --out diag-delayed --threads 2 --quiet
       --run-cache diag-cache)
rampart_cli_test(diagnose-delayed-control-gate-time 0 "verdict: no-significant-mismatch"
  ARGS diagnose ${tiny} diag-rec-delayed-force.csv --probe diag-rec-delayed-probe-upstream.csv --gate-time 0.15 --out diag-delayed-gt
       --threads 2 --quiet --run-cache diag-cache)
set_tests_properties(cli:diagnose-delayed-control cli:diagnose-delayed-control-gate-time PROPERTIES
  DEPENDS "cli:diagnose-make-delayed-force;cli:diagnose-make-delayed-probe-upstream;cli:diagnose-control")
# A noisy control recording (0.03 N of white noise on the total) against a scenario that states
# its arrival threshold (0.05 N, under 2σ of the noise): the arrival of every record is read at
# 5σ instead, and nothing is found (the threshold as stated had the noise "arrive" at 0.08 s and
# basal friction explain it).
rampart_cli_test(diagnose-noisy-recording 0
  "sensor noise 0.031[0-9]* N.*verdict: no-significant-mismatch.*warning: the recording's noise \\(0.031[0-9]* N, s.d.\\) is too large for the arrival threshold of 0.05 N \\(the scenario's\\).* read at 0.15[0-9]* N"
  ARGS diagnose ${PROJECT_SOURCE_DIR}/tests/data/scenarios/tiny-threshold.toml ${PROJECT_SOURCE_DIR}/tests/cli/recording-tiny-noisy.csv
       --out diag-noisy --threads 2 --quiet --run-cache diag-cache)
# A control recording whose load cells read 0.02 N high throughout (not tared): the offset read
# before the flow arrives is taken off, and nothing is found (before, polydispersity "explained"
# the late load 23 % high).
rampart_cli_test(diagnose-offset-recording 0
  "verdict: no-significant-mismatch.*warning: the recording's total reads 0.04 N before the flow arrives, where every run reads 0: taken as the load cells' zero offset"
  ARGS diagnose ${tiny} ${PROJECT_SOURCE_DIR}/tests/cli/recording-tiny-offset.csv --out diag-offset --threads 2 --quiet --run-cache diag-cache)
# A logger's jittered clock (±0.2 ms on 1 ms stamps): every window of the grid is kept, so the
# record stays aligned with the runs (windows left empty were dropped, and it slid 0.1 s).
rampart_cli_test(diagnose-jittered-recording 0 "time shift \\+0.00[0-9] s.*verdict: no-significant-mismatch"
  ARGS diagnose ${tiny} ${PROJECT_SOURCE_DIR}/tests/cli/recording-tiny-jitter.csv --out diag-jitter --threads 2 --quiet --run-cache diag-cache)
set_tests_properties(cli:diagnose-jittered-recording PROPERTIES DEPENDS cli:diagnose-control)
# A load cell that reads 0 throughout where the runs load it is named as a possible dead channel.
add_test(NAME cli:diagnose-make-dead-channel
  COMMAND ${CMAKE_COMMAND} -DWORK=${work} -DIN=diag-rec-control/force.csv -DOUT=diag-rec-dead-channel.csv
          -P ${CMAKE_CURRENT_SOURCE_DIR}/dead-channel.cmake)
set_tests_properties(cli:diagnose-make-dead-channel PROPERTIES FIXTURES_REQUIRED diag_recordings)
rampart_cli_test(diagnose-dead-channel 0
  "warning: load cell 2 reads 0–0 N throughout, where the runs load it up to 0.1[0-9]* N on average: a dead channel"
  ARGS diagnose ${tiny} diag-rec-dead-channel.csv --out diag-dead-channel --quick --mechanisms rolling_resistance --threads 2 --quiet
       --run-cache diag-cache)
set_tests_properties(cli:diagnose-dead-channel PROPERTIES DEPENDS "cli:diagnose-make-dead-channel;cli:diagnose-control")
# A probe the engine cannot run leaves its value out with a warning, and the diagnosis goes on:
# on the soft tiny flume (E = 0.4 MPa) a size spread of 0.5 takes a small grain past the overlap
# limit even at half the time step; the concealed rolling resistance still ranks first.
rampart_cli_test(diagnose-soft-make-recording 0 "tiny-soft-rolling: done \\(seed 77"
  ARGS simulate ${PROJECT_SOURCE_DIR}/tests/data/scenarios/tiny-soft-rolling.toml --seed 77 --out diag-rec-soft --threads 1 --quiet)
set_tests_properties(cli:diagnose-soft-make-recording PROPERTIES FIXTURES_SETUP diag_soft_recording)
rampart_cli_test(diagnose-soft-probe-left-out 0
  "rank +mechanism.*1 +rolling_resistance .*warning: polydispersity at 0.5 left out .*a run there could not be made: diagnosis run polydispersity .*DEM run unstable.*wrote diag-soft/diagnosis.json"
  PRESENT diag-soft/diagnosis.json PRESENT_REGEX "went unstable at a time step of [0-9.e-]+ s and was run again at" FRESH diag-soft-cache
  ARGS diagnose ${PROJECT_SOURCE_DIR}/tests/data/scenarios/tiny-soft.toml diag-rec-soft/force.csv --out diag-soft --threads 2 --quiet
       --run-cache diag-soft-cache)
# Again with the same cache: every run is reused, the failed probe too (not run again), and the
# verdict and warning are the same.
rampart_cli_test(diagnose-soft-failure-cached 0
  "rank +mechanism.*1 +rolling_resistance .*warning: polydispersity at 0.5 left out .*a run there could not be made: diagnosis run polydispersity .*DEM run unstable.*wrote diag-soft-again/diagnosis.json"
  PRESENT diag-soft-again/diagnosis.json PRESENT_REGEX "\"runs\": 0,"
  ARGS diagnose ${PROJECT_SOURCE_DIR}/tests/data/scenarios/tiny-soft.toml diag-rec-soft/force.csv --out diag-soft-again --threads 2 --quiet
       --run-cache diag-soft-cache)
set_tests_properties(cli:diagnose-soft-probe-left-out cli:diagnose-soft-failure-cached PROPERTIES FIXTURES_REQUIRED diag_soft_recording)
set_tests_properties(cli:diagnose-soft-failure-cached PROPERTIES DEPENDS cli:diagnose-soft-probe-left-out)
# The sequential band: a side-wall friction of 1.0 (tiny.toml's side walls are frictionless)
# leaves t_peak_s at +4.5σ with five seeds, inside their 6.6σ gate; the ensemble grows to 10
# seeds (gate 4.1σ) and the deviation is called. Without the extension (--max-seeds 5) the same
# recording is passed as no mismatch. Quick, one candidate: the ensemble's first five seeds and
# the signature come from the cache.
set(tiny_sidewall ${PROJECT_SOURCE_DIR}/tests/data/scenarios/tiny-sidewall.toml)
rampart_cli_test(diagnose-make-sidewall-recording 0 "tiny-sidewall: done \\(seed 53" ARGS simulate ${tiny_sidewall} --seed 53 --out diag-rec-sidewall --threads 1 --quiet)
rampart_cli_test(diagnose-sequential-band 0 "1 +sidewall_friction .*verdict: explained" PRESENT diag-sidewall/diagnosis.json
  ARGS diagnose ${tiny} diag-rec-sidewall/force.csv --out diag-sidewall --quick --mechanisms sidewall_friction --threads 2 --quiet --run-cache diag-cache)
rampart_file_test(diagnose-sequential-band-note diag-sidewall/diagnosis.json
  "\"ensemble_seeds\": 10.*undecided with 5 seeds: [a-z_]+ at [-+][0-9.]+σ lies beyond 3σ but inside the Student-t gate of 6.62σ; the ensemble is extended to 10 seeds")
rampart_cli_test(diagnose-sequential-band-off 0 "verdict: no-significant-mismatch" PRESENT diag-sidewall-5/diagnosis.json
  ARGS diagnose ${tiny} diag-rec-sidewall/force.csv --out diag-sidewall-5 --quick --mechanisms sidewall_friction --max-seeds 5 --threads 2 --quiet --run-cache diag-cache)
set_tests_properties(cli:diagnose-sequential-band cli:diagnose-sequential-band-off PROPERTIES
  DEPENDS "cli:diagnose-make-sidewall-recording;cli:diagnose-concealed-rolling")
set_tests_properties(cli:diagnose-sequential-band-note PROPERTIES DEPENDS cli:diagnose-sequential-band)
rampart_cli_test(diagnose-bad-max-seeds 2 "--max-seeds 3: allowed: a whole number 5..100 \\(at least --seeds\\)"
  ARGS diagnose ${tiny} ${PROJECT_SOURCE_DIR}/tests/cli/recording-ok.csv --max-seeds 3)
# A pair: rolling resistance and a basal friction of 1.2 (for 0.4) concealed together. Rolling
# resistance alone leaves features outside the band, so a second mechanism is tried with it and
# kept. (With 0.8, the rolling fit alone brought every feature into the band once the fit used
# the surrogate and the engine's rounding changed: no pair was needed.) In this 4 cm flume of 300 grains the second was named sidewall_friction, whose signature
# is alike (docs/validation-notes.md), and kept; since the probe's late flow height and stop time
# are features (the recording's deposit reaches the probe, the scenario's never does: +10σ and
# +61σ), the residual's best second is cohesion, and it is tried and not kept (χ² 3217 against
# 2095 alone). The test holds the pair step's working — tried because one mechanism left a
# significant residual, and decided by a run — not its naming or its outcome: since a pair is
# kept only beyond its seeds' noise too (2026-12-24), side-wall friction 1.125 beside rolling
# 0.304 (χ² 466 ± 46 against 689 ± 197 alone) is not kept, and rolling resistance alone
# `explained` (93 % removed, the peak time, probe speed and stop time still outside).
set(tiny_rolling_basal ${PROJECT_SOURCE_DIR}/tests/data/scenarios/tiny-rolling-basal.toml)
rampart_cli_test(diagnose-make-pair-recording 0 "tiny-rolling-basal: done \\(seed 77" ARGS simulate ${tiny_rolling_basal} --seed 77 --out diag-rec-pair --threads 1 --quiet)
# Three confirmed candidates each remove at least half the best's misfit here, so each takes a
# step of the fit's search before the ranking (the refinement).
rampart_cli_test(diagnose-pair 0 "1 +rolling_resistance .*pair: [a-z_]+ [a-z_]+ = [-+0-9.e]+ with rolling_resistance (kept|not kept \\(chi2 [0-9.e+]+ against [0-9.e+]+ alone\\)).*verdict: (explained|unexplained)"
  PRESENT diag-pair/diagnosis.json PRESENT_REGEX "refinement: [2-9] confirmed candidates each remove at least half" ARGS diagnose ${tiny} diag-rec-pair/force.csv --probe diag-rec-pair/probe-upstream.csv --out diag-pair
  --threads 2 --quiet --run-cache diag-cache)
set_tests_properties(cli:diagnose-pair PROPERTIES DEPENDS "cli:diagnose-make-pair-recording;cli:diagnose-concealed-rolling")
rampart_cli_test(diagnose-bad-run-cache 3 "--run-cache .*recording-ok.csv/cache: cannot create the folder.*allowed: a folder that can be created"
  ARGS diagnose ${tiny} ${PROJECT_SOURCE_DIR}/tests/cli/recording-ok.csv --run-cache ${PROJECT_SOURCE_DIR}/tests/cli/recording-ok.csv/cache)
rampart_cli_test(diagnose-bad-signature-seeds 2 "--signature-seeds 0: allowed: a whole number 1..5 \\(at most --seeds"
  ARGS diagnose ${tiny} ${PROJECT_SOURCE_DIR}/tests/cli/recording-ok.csv --signature-seeds 0)
rampart_cli_test(diagnose-bad-mechanism 2 "--mechanisms rolling: unknown mechanism; allowed: rolling_resistance" 
  ARGS diagnose ${tiny} ${PROJECT_SOURCE_DIR}/tests/cli/recording-ok.csv --mechanisms rolling)
rampart_cli_test(diagnose-nonmonotonic 2 "recording-backwards.csv:4:1: t_s 0.002 after 0.003: time must increase strictly"
  ARGS diagnose ${tiny} ${PROJECT_SOURCE_DIR}/tests/cli/recording-backwards.csv)
rampart_cli_test(diagnose-starts-late 2 "recording-late.csv:2:1: t_s 0.501: the record starts 0.501 s after the gate's opening .*give that time with --gate-time"
  ARGS diagnose ${tiny} ${PROJECT_SOURCE_DIR}/tests/cli/recording-late.csv)
rampart_cli_test(diagnose-gate-time-past-end 2 "recording-ok.csv: fewer than 2 rows after the gate's opening at t_s = 1 s \\(--gate-time; the record ends at 0.004 s\\)"
  ARGS diagnose ${tiny} ${PROJECT_SOURCE_DIR}/tests/cli/recording-ok.csv --gate-time 1)
rampart_cli_test(diagnose-gate-time-negative 2 "--gate-time -0.1: must be a finite number >= 0 s"
  ARGS diagnose ${tiny} ${PROJECT_SOURCE_DIR}/tests/cli/recording-ok.csv --gate-time -0.1)
rampart_cli_test(diagnose-gap 2 "recording-gap.csv:6:1: a gap of 0.003 s before t_s 0.007" ARGS diagnose ${tiny} ${PROJECT_SOURCE_DIR}/tests/cli/recording-gap.csv)
rampart_cli_test(diagnose-no-unit 2 "recording-no-unit.csv:1:5: column 'F_total' carries no unit suffix"
  ARGS diagnose ${tiny} ${PROJECT_SOURCE_DIR}/tests/cli/recording-no-unit.csv)
rampart_cli_test(diagnose-kN 2 "recording-kN.csv:1:5: column 'F_total_kN': forces must be in N; allowed: F_total_N \\(the values times 1000\\)"
  ARGS diagnose ${tiny} ${PROJECT_SOURCE_DIR}/tests/cli/recording-kN.csv)
rampart_cli_test(diagnose-ms 2 "recording-ms.csv:1:1: column 't_ms': time must be in seconds; allowed: t_s \\(convert the record first\\)"
  ARGS diagnose ${tiny} ${PROJECT_SOURCE_DIR}/tests/cli/recording-ms.csv)
rampart_cli_test(diagnose-cell-count 2 "recording-3-cells.csv: 3 load-cell columns, but the scenario's barrier has 2 load cells"
  ARGS diagnose ${tiny} ${PROJECT_SOURCE_DIR}/tests/cli/recording-3-cells.csv)
rampart_cli_test(report-diagnosis 0 "report written: diag-report.pdf \\([0-9]+ pages\\).*diag-report-force.csv" PRESENT diag-report.pdf
  ARGS report diag-rolling/diagnosis.json --out diag-report.pdf)
set_tests_properties(cli:report-diagnosis PROPERTIES DEPENDS cli:diagnose-concealed-rolling)
# The fitted value's interval counts the recording's own draw: the verification runs, each fitted as the recording.
rampart_file_test(diagnose-interval-recording-draw diag-rolling/diagnosis.json
  "the recording's own draw: each of the 5 verification runs fitted as if it were the recording gives values from [0-9.]+ to [0-9.]+ \\(s.d. [0-9.e-]+\\), added" DEPENDS diagnose-concealed-rolling)
# The quick diagnosis of the same recording finds the ensemble and signature runs of the full
# one in the shared run cache: it makes no run of its own.
rampart_cli_test(diagnose-quick 0 "0 runs \\([0-9]+ reused\\).*1 +rolling_resistance .*verdict: explained" PRESENT diag-quick/diagnosis.json
  ARGS diagnose ${tiny} diag-rec-rolling/force.csv --out diag-quick --quick --threads 2 --quiet --run-cache diag-cache)
set_tests_properties(cli:diagnose-quick PROPERTIES FIXTURES_REQUIRED diag_recordings DEPENDS cli:diagnose-concealed-rolling)
# A recording shorter or longer than the scenario's duration is compared over the span both
# cover (the runs read to the recording's end; a longer recording cut at duration_s), and said so.
rampart_cli_test(diagnose-make-short-recording 0 "wrote diag-rec-short/summary.json" ARGS simulate ${tiny} --seed 78 --duration 0.7 --out diag-rec-short --threads 1 --quiet)
rampart_cli_test(diagnose-make-long-recording 0 "wrote diag-rec-long/summary.json" ARGS simulate ${tiny} --seed 78 --duration 1.2 --out diag-rec-long --threads 1 --quiet)
rampart_cli_test(diagnose-short-recording 0 "verdict: no-significant-mismatch.*warning: the recording's force record ends 0.7 s after the gate's opening, before the scenario's duration_s of 1 s: every run's is read up to 0.7 s.*warning: the recording's probe record ends 0.7 s"
  ARGS diagnose ${tiny} diag-rec-short/force.csv --probe diag-rec-short/probe-upstream.csv --out diag-short --quick --threads 2 --quiet --run-cache diag-cache)
rampart_cli_test(diagnose-long-recording 0 "verdict: no-significant-mismatch.*warning: the recording's force record runs to 1.2 s after the gate's opening, past the scenario's duration_s of 1 s: it is compared over the first 1 s only.*probe record runs to 1.2 s"
  ARGS diagnose ${tiny} diag-rec-long/force.csv --probe diag-rec-long/probe-upstream.csv --out diag-long --quick --threads 2 --quiet --run-cache diag-cache)
set_tests_properties(cli:diagnose-short-recording PROPERTIES DEPENDS "cli:diagnose-make-short-recording;cli:diagnose-control")
set_tests_properties(cli:diagnose-long-recording PROPERTIES DEPENDS "cli:diagnose-make-long-recording;cli:diagnose-control")
rampart_cli_test(diagnose-observed-missing 3 "no-such-observed.json: cannot read the observed deposit"
  ARGS diagnose ${tiny} ${PROJECT_SOURCE_DIR}/tests/cli/recording-ok.csv --observed no-such-observed.json)
rampart_cli_test(diagnose-observed-bad-key 2 "observed-bad-key.json: retained_kg: unknown key; allowed: deposit_height_m, retained_mass_kg, deposit_height_sd_m, retained_mass_sd_kg"
  ARGS diagnose ${tiny} ${PROJECT_SOURCE_DIR}/tests/cli/recording-ok.csv --observed ${PROJECT_SOURCE_DIR}/tests/cli/observed-bad-key.json)
# A stated measurement s.d. joins the feature's noise: a deposit of 0.02 m against the runs'
# 0.043 m is -0.0σ with an s.d. of 1 m (quick, one candidate, the runs from the cache).
rampart_cli_test(diagnose-observed-sd 0 "h_deposit_m +0.02 +0.04[0-9]+ +-0.0"
  ARGS diagnose ${tiny} diag-rec-rolling/force.csv --observed ${PROJECT_SOURCE_DIR}/tests/cli/observed-deposit-sd.json --out diag-sd
       --quick --mechanisms rolling_resistance --threads 2 --quiet --run-cache diag-cache)
set_tests_properties(cli:diagnose-observed-sd PROPERTIES FIXTURES_REQUIRED diag_recordings DEPENDS cli:diagnose-concealed-rolling)
rampart_cli_test(diagnose-observed-negative-sd 2 "observed-negative-sd.json: retained_mass_sd_kg -0.01: must be >= 0 \\(a measurement s.d.\\)"
  ARGS diagnose ${tiny} ${PROJECT_SOURCE_DIR}/tests/cli/recording-ok.csv --observed ${PROJECT_SOURCE_DIR}/tests/cli/observed-negative-sd.json)
rampart_cli_test(diagnose-observed-negative-height 2 "observed-negative-height.json: deposit_height_m -0.1: must be >= 0 \\(a height or a mass\\)"
  ARGS diagnose ${tiny} ${PROJECT_SOURCE_DIR}/tests/cli/recording-ok.csv --observed ${PROJECT_SOURCE_DIR}/tests/cli/observed-negative-height.json)
# An unknown key is named as such whatever its value (it was judged by its value first).
rampart_cli_test(diagnose-observed-bad-key-text 2 "observed-bad-key-text.json: h_deposit_m: unknown key; allowed: deposit_height_m"
  ARGS diagnose ${tiny} ${PROJECT_SOURCE_DIR}/tests/cli/recording-ok.csv --observed ${PROJECT_SOURCE_DIR}/tests/cli/observed-bad-key-text.json)
# A spreadsheet's exports: semicolons are named as the separator (not taken for a time column in
# another unit); a byte-order mark and CRLF line ends are read through, so the error found is the
# file's real one, the NaN on line 3.
# A load logged with the other sign convention (compression negative) is refused, not read as no load.
rampart_cli_test(diagnose-negative-recording 2 "recording-negative.csv: the load is negative \\(down to -0.4 N, up to only 0 N\\); allowed: the force on the barrier positive"
  ARGS diagnose ${tiny} ${PROJECT_SOURCE_DIR}/tests/cli/recording-negative.csv)
rampart_cli_test(diagnose-semicolon-recording 2 "recording-semicolon.csv:1: header 't_s;F_total_N;F_cell1_N;F_cell2_N' is one column; allowed: fields separated by commas"
  ARGS diagnose ${tiny} ${PROJECT_SOURCE_DIR}/tests/cli/recording-semicolon.csv)
rampart_cli_test(diagnose-bom-crlf-recording 2 "recording-bom-crlf.csv:3:7: column 'F_total_N' has 'nan'"
  ARGS diagnose ${tiny} ${PROJECT_SOURCE_DIR}/tests/cli/recording-bom-crlf.csv)
rampart_cli_test(diagnose-probe-missing-column 2 "probe-no-h.csv.*v_mean_mps"
  ARGS diagnose ${tiny} ${PROJECT_SOURCE_DIR}/tests/cli/recording-ok.csv --probe ${PROJECT_SOURCE_DIR}/tests/cli/probe-no-h.csv)
