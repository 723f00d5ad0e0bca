# cmake -DWORK=dir -DFROM=cache -DTO=cache -DRESULT=diagnosis.json -DMECHANISM=name -DPARAMETER=name -DSEED=k -P inject-failure.cmake
# Copies the run cache FROM to TO and turns every run of MECHANISM at the value RESULT selected
# for it, with seed SEED (a pair's runs excepted), into a run that could not be made — as if the
# engine had stopped it unstable — so that a test can show what a diagnosis does with a failed
# run at a step it reaches only after hours on a real recording.
file(REMOVE_RECURSE "${WORK}/${TO}")
file(COPY "${WORK}/${FROM}/" DESTINATION "${WORK}/${TO}")
file(READ "${WORK}/${RESULT}" result)
string(JSON value GET "${result}" selected parameters ${PARAMETER} value)
# The key carries the value as %.17g, the JSON its shortest form: the first 12 characters agree.
string(SUBSTRING "${value}" 0 12 prefix)
string(REPLACE "." "[.]" prefix "${prefix}")
file(GLOB entries "${WORK}/${TO}/*.json")
set(injected 0)
foreach(entry ${entries})
  file(READ "${entry}" text)
  string(JSON key ERROR_VARIABLE no_key GET "${text}" key)
  if(no_key OR key MATCHES " [+] ")
    continue()
  endif()
  if(key MATCHES "\\| ${MECHANISM} \\[.* ${PARAMETER} = ${prefix}[0-9]* \\| seed ${SEED}$")
    string(REPLACE "\\" "\\\\" quoted "${key}")
    string(REPLACE "\"" "\\\"" quoted "${quoted}")
    file(WRITE "${entry}" "{\"key\": \"${quoted}\", \"failed\": \"DEM run unstable (injected by the test)\", \"reruns\": 1}")
    math(EXPR injected "${injected} + 1")
  endif()
endforeach()
if(injected EQUAL 0)
  message(FATAL_ERROR "no run of ${MECHANISM} at ${PARAMETER} = ${value} with seed ${SEED} in ${FROM}")
endif()
message(STATUS "injected ${injected} failed run(s)")
