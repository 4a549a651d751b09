# The CI's small study: NIST and HS with bench's default solvers, compared on quality with the
# baseline in benchmarks/baseline/nist-hs (never on time). Fails on a loss of solved problems or
# of quality. Run: cmake -DCLI=... -DBASELINE=... -DWORK=... -P bench_baseline.cmake
file(REMOVE_RECURSE "${WORK}")
execute_process(COMMAND "${CLI}" bench --suite nist,hs --quiet --out "${WORK}"
                RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the study failed (exit ${status})")
endif()
execute_process(COMMAND "${CLI}" bench compare "${BASELINE}" "${WORK}" --quality-only
                RESULT_VARIABLE status OUTPUT_VARIABLE report)
message("${report}")
if(NOT status EQUAL 0)
  message(FATAL_ERROR "bench compare against the baseline: exit ${status}")
endif()
