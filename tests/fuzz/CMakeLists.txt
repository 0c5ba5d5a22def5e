# The bounded mutation fuzzer (fuzz_inputs.cpp) over each reader of user files, a few seconds a
# target; the seeds are the bundled configs and tests/fuzz/corpus. tools/check-sanitizers.sh runs
# the same under AddressSanitizer and UBSan.
add_executable(fuzz_inputs fuzz_inputs.cpp)
target_link_libraries(fuzz_inputs PRIVATE fp_config fp_scenarios fp_gravity fp_tracking)
set(FUZZ_EXECUTIONS 2000 CACHE STRING "mutated inputs per fuzz target in the test suite")
set(C ${CMAKE_SOURCE_DIR}/configs)
set(K ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
foreach(spec
    "launch|${C}/ballistic-sounding.yaml|${C}/delta2-guided.yaml|${C}/delta2-thesis.yaml"
    "campaign|${C}/campaign-delta2-failures.yaml|${C}/campaign-delta2-dispersions.yaml"
    "analysis|${C}/analysis-delta2.yaml"
    "gravity|${K}/gravity/jgm3-degree4.cof|${K}/gravity/tiny-degree3.gfc"
    "country_table|${K}/population/world-countries-30.csv"
    "link|${C}/link-delta2.yaml"
    "antenna_pattern|${K}/link/cardioid-30deg.csv"
    "journal|${K}/journal/delta2-failures-5runs.journal"
    "webcast|${K}/tracking/ses9-40-80s.json"
    "tracking_csv|${K}/tracking/delta2-ecef-0-120s.csv|${K}/tracking/delta2-positions-0-120s.csv")
  string(REPLACE "|" ";" parts "${spec}")
  list(POP_FRONT parts target)
  add_test(NAME fuzz_${target} COMMAND fuzz_inputs ${target} ${CMAKE_CURRENT_BINARY_DIR}/work_${target} ${C}
           ${FUZZ_EXECUTIONS} ${parts})
endforeach()
# The driver finds a planted bug (a non-standard exception on some mutated inputs).
add_test(NAME fuzz_selftest COMMAND fuzz_inputs selftest ${CMAKE_CURRENT_BINARY_DIR}/work_selftest ${C} 2000
         ${K}/gravity/tiny-degree3.gfc)
set_tests_properties(fuzz_selftest PROPERTIES WILL_FAIL TRUE)
