# `hart bench` end to end, validation on: the quick suite's outputs checked field by field,
# `--compare` on real results, and the paper suite's counters against tests/pinned/, which change
# only through `cmake --build build --target update-pinned-counters` (tools/update-pinned-counters.sh).
find_package(Python3 COMPONENTS Interpreter) # check_bench_results.py needs only its standard library
if(NOT Python3_Interpreter_FOUND)
  message(WARNING "No python3: bench.quick.results will fail. Run tools/install-deps.sh.")
  set(Python3_EXECUTABLE python3)
endif()
set(bench_out ${CMAKE_BINARY_DIR}/test-output)
set(quick_results ${bench_out}/bench-quick/results.json)
set(edited_dir ${bench_out}/bench-compare)
set(HART_PINNED_COUNTERS ${CMAKE_CURRENT_SOURCE_DIR}/pinned/paper_counters.json)

# Adds test bench.NAME: run_cli.cmake with hart ARGS ('|'-separated) and its other options.
function(hart_add_bench_test name)
  set(options ARGS STATUS STDERR ONE_LINE STDOUT CLEAN_DIR EDIT_FIELD EDIT_ADD EDIT_VALUE EDIT_REMOVE)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "${options};EDIT;FIXTURE;TIMEOUT" "")
  set(defines "")
  foreach(option ${options})
    list(APPEND defines "-D${option}=${arg_${option}}")
  endforeach()
  if(arg_EDIT) # a copy of the quick run's results.json, edited as EDIT_* say
    list(APPEND defines -DEDIT_FROM=${quick_results} -DEDIT_TO=${edited_dir}/${arg_EDIT})
  endif()
  add_test(NAME bench.${name}
           COMMAND ${CMAKE_COMMAND} -DHART=$<TARGET_FILE:hart> ${defines} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake)
  if(NOT arg_TIMEOUT)
    set(arg_TIMEOUT 60)
  endif()
  set_tests_properties(bench.${name} PROPERTIES ENVIRONMENT "${HART_TEST_ENV}" TIMEOUT ${arg_TIMEOUT})
  if(arg_FIXTURE)
    set_tests_properties(bench.${name} PROPERTIES FIXTURES_REQUIRED ${arg_FIXTURE})
  endif()
endfunction()

hart_add_bench_test(quick.run CLEAN_DIR ${bench_out}/bench-quick
  ARGS "bench|--suite|quick|--frames|5|--warmup|1|--out|${bench_out}/bench-quick" TIMEOUT 120)
set_tests_properties(bench.quick.run PROPERTIES FIXTURES_SETUP bench_quick)
add_test(NAME bench.quick.results
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_bench_results.py ${bench_out}/bench-quick
                 --frames 5 --suite quick)
set_tests_properties(bench.quick.results PROPERTIES FIXTURES_REQUIRED bench_quick)
# Both trace paths side by side: every case once per path, the compute one named so.
hart_add_bench_test(quick.both_paths CLEAN_DIR ${bench_out}/bench-quick-paths
  ARGS "bench|--suite|quick|--configs|path=fragment,compute|--frames|1|--warmup|0|--out|${bench_out}/bench-quick-paths"
  TIMEOUT 120)
set_tests_properties(bench.quick.both_paths PROPERTIES FIXTURES_SETUP bench_quick_paths)
add_test(NAME bench.quick.both_paths.results
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_bench_results.py ${bench_out}/bench-quick-paths
                 --frames 1 --suite quick --paths fragment,compute)
set_tests_properties(bench.quick.both_paths.results PROPERTIES FIXTURES_REQUIRED bench_quick_paths)

# --compare: counters that match pass, a changed counter fails with status 3, time never fails.
set(compared "[1-9][0-9]* case.s. compared")
hart_add_bench_test(compare.itself FIXTURE bench_quick
  ARGS "bench|--compare|${quick_results}|--against|${quick_results}" STDOUT "${compared}, 0 counter regression")
hart_add_bench_test(compare.edited_evals FIXTURE bench_quick
  EDIT evals.json EDIT_FIELD "cases|0|counters|sdf_evals_per_pixel" EDIT_VALUE 1000
  ARGS "bench|--compare|${edited_dir}/evals.json|--against|${quick_results}" STATUS 3 ONE_LINE ON
  STDERR "hart: 1 counter regression(s) beyond tolerance" STDOUT "BEYOND TOLERANCE")
hart_add_bench_test(compare.counter_tolerance_option FIXTURE bench_quick
  EDIT evals_zero.json EDIT_FIELD "cases|0|counters|sdf_evals_per_pixel" EDIT_VALUE 0
  ARGS "bench|--compare|${quick_results}|--against|${edited_dir}/evals_zero.json|--counter-tolerance|100"
  STDOUT "${compared}, 0 counter regression")
hart_add_bench_test(compare.hits_within_tolerance FIXTURE bench_quick
  EDIT hits_plus_8.json EDIT_FIELD "cases|0|counters|hit_pixels" EDIT_ADD 8
  ARGS "bench|--compare|${edited_dir}/hits_plus_8.json|--against|${quick_results}" STDOUT "${compared}, 0 counter regression")
hart_add_bench_test(compare.hits_beyond_tolerance FIXTURE bench_quick
  EDIT hits_plus_9.json EDIT_FIELD "cases|0|counters|hit_pixels" EDIT_ADD 9
  ARGS "bench|--compare|${edited_dir}/hits_plus_9.json|--against|${quick_results}" STATUS 3 ONE_LINE ON
  STDERR "hart: 1 counter regression(s) beyond tolerance")
hart_add_bench_test(compare.hit_tolerance_option FIXTURE bench_quick
  EDIT hits_plus_9_allowed.json EDIT_FIELD "cases|0|counters|hit_pixels" EDIT_ADD 9
  ARGS "bench|--compare|${edited_dir}/hits_plus_9_allowed.json|--against|${quick_results}|--hit-tolerance|9"
  STDOUT "${compared}, 0 counter regression")
hart_add_bench_test(compare.after_a_run FIXTURE bench_quick CLEAN_DIR ${bench_out}/bench-quick-again
  EDIT evals_after_run.json EDIT_FIELD "cases|0|counters|sdf_evals_per_pixel" EDIT_VALUE 1000
  ARGS "bench|--suite|quick|--frames|1|--warmup|0|--out|${bench_out}/bench-quick-again|--compare|${edited_dir}/evals_after_run.json"
  STATUS 3 STDERR "hart: 1 counter regression(s) beyond tolerance" STDOUT "${compared}" TIMEOUT 120)

# A bad old file: one line naming the file and the field, exit 1, before anything runs.
hart_add_bench_test(compare.missing_old
  ARGS "bench|--compare|${edited_dir}/no_such_results.json|--suite|quick|--out|${edited_dir}/never-written" STATUS 1 ONE_LINE ON
  STDERR "no_such_results.json: cannot read file: No such file or directory")
hart_add_bench_test(compare.malformed_old FIXTURE bench_quick
  EDIT no_id.json EDIT_FIELD "cases|1|id" EDIT_REMOVE ON
  ARGS "bench|--compare|${edited_dir}/no_id.json|--against|${quick_results}" STATUS 1 ONE_LINE ON
  STDERR "no_id.json: cases[1].id: missing")
hart_add_bench_test(compare.against_runs_nothing
  ARGS "bench|--compare|a.json|--against|b.json|--suite|quick" STATUS 2 ONE_LINE ON STDERR "--suite excludes --against")

# Pinned counters (tests/pinned/, tools/update-pinned-counters.sh): hit counts within a few pixels
# and evaluations per pixel within 0.1% of the file's, the same cases on both sides, run with the
# arguments the file was recorded with. bench.pinned_paper_counters: the paper's scenes;
# bench.pinned_tiled_counters: the scaling walls on the tiled path (its list pass and rays).
function(hart_add_pinned_counters_test name file)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
  if(NOT EXISTS ${file})
    message(WARNING "${file} is missing: create it with the update-pinned-counters target")
    return()
  endif()
  file(READ ${file} pinned_json)
  string(JSON last LENGTH "${pinned_json}" run bench_args)
  math(EXPR last "${last} - 1")
  set(pinned_args "")
  foreach(i RANGE ${last})
    string(JSON arg GET "${pinned_json}" run bench_args ${i})
    string(APPEND pinned_args "|${arg}")
  endforeach()
  hart_add_bench_test(pinned_${name}_counters CLEAN_DIR ${bench_out}/bench-pinned-${name}
    ARGS "bench${pinned_args}|--out|${bench_out}/bench-pinned-${name}|--compare|${file}"
    STDOUT "${compared}, 0 counter regression.*, 0 case.s. only in old, 0 only in new" TIMEOUT 300)
endfunction()
hart_add_pinned_counters_test(paper ${HART_PINNED_COUNTERS})
hart_add_pinned_counters_test(tiled ${CMAKE_CURRENT_SOURCE_DIR}/pinned/tiled_counters.json)

add_custom_target(update-pinned-counters
  COMMAND ${CMAKE_SOURCE_DIR}/tools/update-pinned-counters.sh ${CMAKE_BINARY_DIR}
  DEPENDS hart
  COMMENT "Re-recording tests/pinned/paper_counters.json (commit it with a message saying why the work changed)"
  VERBATIM USES_TERMINAL)

# Faults lose nothing: SIGINT stops a run after the frame in progress, keeping its finished cases,
# and --resume completes it to the same cases and counters as an uninterrupted run.
add_test(NAME bench.interrupted_run_resumes
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bench_resume_test.py --hart $<TARGET_FILE:hart>
                 --work ${bench_out}/bench-resume)
set_tests_properties(bench.interrupted_run_resumes PROPERTIES ENVIRONMENT "${HART_TEST_ENV}" TIMEOUT 300)
# The same when the device is lost mid-run: the error, how to resume, and the finished cases kept.
add_test(NAME bench.device_lost_run_resumes
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bench_resume_test.py --hart $<TARGET_FILE:hart>
                 --work ${bench_out}/bench-device-lost --fault device-lost)
set_tests_properties(bench.device_lost_run_resumes PROPERTIES ENVIRONMENT "${HART_TEST_ENV}" TIMEOUT 300)

# tools/interleaved_bench.py: one build against itself, alternately, agrees on every counter
# (exit 0; it exits 3 where counters differ); a missing binary is one line and exit 2.
set(interleaved ${CMAKE_CURRENT_SOURCE_DIR}/../tools/interleaved_bench.py)
add_test(NAME bench.interleaved_same_build
         COMMAND ${CMAKE_COMMAND} -DHART=${Python3_EXECUTABLE}
                 "-DARGS=${interleaved}|--a|$<TARGET_FILE:hart>|--b|$<TARGET_FILE:hart>|--rounds|2|--out|${bench_out}/interleaved|--|--suite|quick|--frames|1|--warmup|0"
                 -DCLEAN_DIR=${bench_out}/interleaved "-DSTDOUT=[1-9][0-9]* case.s.; B/A median [0-9.]+, range [0-9.]+-[0-9.]+; counters: [1-9][0-9]* case.s. compared, 0 counter regression.s. beyond tolerance .0% relative"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake)
add_test(NAME bench.interleaved_missing_binary
         COMMAND ${CMAKE_COMMAND} -DHART=${Python3_EXECUTABLE}
                 "-DARGS=${interleaved}|--a|${bench_out}/no-such-hart|--b|$<TARGET_FILE:hart>|--out|${bench_out}/interleaved-refused|--|--suite|quick"
                 -DSTATUS=2 "-DPREFIX=interleaved_bench.py: " "-DSTDERR=not an executable file" -DONE_LINE=ON
                 -DABSENT=${bench_out}/interleaved-refused -P ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake)
set_tests_properties(bench.interleaved_same_build bench.interleaved_missing_binary PROPERTIES ENVIRONMENT "${HART_TEST_ENV}" TIMEOUT 120)
