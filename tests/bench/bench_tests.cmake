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

# Adds test bench.NAME: run_cli.cmake with hart ARGS ('|'-separated) and its other options, run in
# DIR (default: the build folder).
function(hart_add_bench_test name)
  set(options ARGS STATUS STDERR STDERR_MATCHES PREFIX ONE_LINE ABSENT STDOUT NOT_STDOUT CLEAN_DIR EDIT_FIELD EDIT_ADD EDIT_VALUE EDIT_REMOVE)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "${options};EDIT;FIXTURE;TIMEOUT;DIR" "")
  set(defines "")
  foreach(option ${options})
    list(APPEND defines "-D${option}=${arg_${option}}")
  endforeach()
  if(arg_EDIT) # a copy of the quick run's results.json, edited as EDIT_* say
    list(APPEND defines -DEDIT_FROM=${quick_results} -DEDIT_TO=${edited_dir}/${arg_EDIT})
  endif()
  if(NOT arg_DIR)
    set(arg_DIR ${CMAKE_CURRENT_BINARY_DIR})
  endif()
  add_test(NAME bench.${name}
           COMMAND ${CMAKE_COMMAND} -DHART=$<TARGET_FILE:hart> ${defines} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_cli.cmake
           WORKING_DIRECTORY ${arg_DIR})
  if(NOT arg_TIMEOUT)
    set(arg_TIMEOUT 60)
  endif()
  set_tests_properties(bench.${name} PROPERTIES ENVIRONMENT "${HART_TEST_ENV}" TIMEOUT ${arg_TIMEOUT})
  if(arg_FIXTURE)
    set_tests_properties(bench.${name} PROPERTIES FIXTURES_REQUIRED ${arg_FIXTURE})
  endif()
endfunction()

# The fixture of the --compare tests below, with hart bench's defaults at the end of a run: the
# summary, report.md and (python3 with matplotlib permitting) the plots. Runs below that check
# other things skip the plots (--no-plots): seconds of matplotlib each, on two shared cores.
hart_add_bench_test(quick.run CLEAN_DIR ${bench_out}/bench-quick
  ARGS "bench|--suite|quick|--frames|5|--warmup|1|--out|${bench_out}/bench-quick" TIMEOUT 120
  STDOUT "Fastest configuration per view.*wrote ${bench_out}/bench-quick/results.json, ${bench_out}/bench-quick/results.csv, ${bench_out}/bench-quick/report.md")
set_tests_properties(bench.quick.run PROPERTIES FIXTURES_SETUP bench_quick)
add_test(NAME bench.quick.results
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bench/check_bench_results.py ${bench_out}/bench-quick
                 --frames 5 --suite quick)
set_tests_properties(bench.quick.results PROPERTIES FIXTURES_REQUIRED bench_quick)
# Both trace paths side by side: every case once per path, the compute one named so.
hart_add_bench_test(quick.both_paths CLEAN_DIR ${bench_out}/bench-quick-paths
  ARGS "bench|--suite|quick|--configs|path=fragment,compute|--frames|1|--warmup|0|--no-plots|--out|${bench_out}/bench-quick-paths"
  TIMEOUT 120)
set_tests_properties(bench.quick.both_paths PROPERTIES FIXTURES_SETUP bench_quick_paths)
add_test(NAME bench.quick.both_paths.results
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bench/check_bench_results.py ${bench_out}/bench-quick-paths
                 --frames 1 --suite quick --paths fragment,compute)
set_tests_properties(bench.quick.both_paths.results PROPERTIES FIXTURES_REQUIRED bench_quick_paths)
# A scene that changes every frame (--motion): each case moves its CSG leaves before every frame
# and records how long that took on the host, beside the frame's GPU time.
hart_add_bench_test(csg.motion CLEAN_DIR ${bench_out}/bench-motion
  ARGS "bench|--scenes|${CMAKE_CURRENT_SOURCE_DIR}/scenes/lp/trees.json|--configs|bvh=none,box traversal=ray|--motion|0.05|--width|96|--height|54|--frames|3|--warmup|1|--no-plots|--out|${bench_out}/bench-motion"
  TIMEOUT 180)
set_tests_properties(bench.csg.motion PROPERTIES FIXTURES_SETUP bench_motion)
add_test(NAME bench.csg.motion.results
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bench/check_bench_results.py ${bench_out}/bench-motion
                 --frames 3 --motion 0.05)
set_tests_properties(bench.csg.motion.results PROPERTIES FIXTURES_REQUIRED bench_motion)
# The counters of a moving case do not depend on how many frames were timed (which --seconds
# leaves to the machine): counted with the leaves at the motion's start, 7 frames give the 3
# frames' counters exactly.
hart_add_bench_test(csg.motion_more_frames CLEAN_DIR ${bench_out}/bench-motion-more
  ARGS "bench|--scenes|${CMAKE_CURRENT_SOURCE_DIR}/scenes/lp/trees.json|--configs|bvh=none,box traversal=ray|--motion|0.05|--width|96|--height|54|--frames|7|--warmup|1|--no-plots|--out|${bench_out}/bench-motion-more"
  TIMEOUT 180)
set_tests_properties(bench.csg.motion_more_frames PROPERTIES FIXTURES_SETUP bench_motion_more)
hart_add_bench_test(csg.motion_counters_whatever_the_frames
  ARGS "bench|--compare|${bench_out}/bench-motion-more/results.json|--against|${bench_out}/bench-motion/results.json|--counter-tolerance|0|--hit-tolerance|0"
  STDOUT "[1-9][0-9]* case.s. compared, 0 counter regression")
set_tests_properties(bench.csg.motion_counters_whatever_the_frames PROPERTIES FIXTURES_REQUIRED "bench_motion;bench_motion_more")

# --seconds far too short for many frames: every case is timed on until it has --min-frames (by
# default 10, here more than 0.01 s of 64x64 frames holds), and the run records it for --resume.
foreach(min_frames IN ITEMS default 40)
  set(min_frames_flag "")
  set(expected_min_frames 10)
  if(NOT min_frames STREQUAL "default")
    set(min_frames_flag "|--min-frames|${min_frames}")
    set(expected_min_frames ${min_frames})
  endif()
  hart_add_bench_test(quick.min_frames_${min_frames} CLEAN_DIR ${bench_out}/bench-min-frames-${min_frames}
    ARGS "bench|--suite|quick|--seconds|0.01${min_frames_flag}|--warmup|0|--no-plots|--out|${bench_out}/bench-min-frames-${min_frames}"
    TIMEOUT 120)
  set_tests_properties(bench.quick.min_frames_${min_frames} PROPERTIES FIXTURES_SETUP bench_min_frames_${min_frames})
  add_test(NAME bench.quick.min_frames_${min_frames}.results
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bench/check_bench_results.py
                   ${bench_out}/bench-min-frames-${min_frames} --min-frames ${expected_min_frames} --suite quick)
  set_tests_properties(bench.quick.min_frames_${min_frames}.results PROPERTIES FIXTURES_REQUIRED bench_min_frames_${min_frames})
endforeach()

# What a run prints and writes (bench_output_test.py): a line per finished case that stays (plain
# lines when stderr is not a terminal, a status line rewritten in place when it is), every case
# timed for at least 10 frames, the fastest configuration per view with its speedup over brute
# force ("—" without one), report.md, and the plots through tools/bench_report.py, or one line
# saying why not.
foreach(test IN ITEMS plain terminal no_brute_force plots plots_skipped)
  add_test(NAME bench.output.${test}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_output_test.py ${test} --hart $<TARGET_FILE:hart>
                   --work ${bench_out}/bench-output-${test} --python ${hart_report_python})
  set_tests_properties(bench.output.${test} PROPERTIES ENVIRONMENT "${HART_TEST_ENV}" TIMEOUT 180)
endforeach()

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
# Without --verbose only what changed: the moved counter, not the ones that stayed; with it, every
# counter of every case, "+0 (+0.000%)" included. The summary line is the same.
hart_add_bench_test(compare.quiet FIXTURE bench_quick
  EDIT hits_plus_3.json EDIT_FIELD "cases|0|counters|hit_pixels" EDIT_ADD 3
  ARGS "bench|--compare|${edited_dir}/hits_plus_3.json|--against|${quick_results}"
  STDOUT "time new/old [0-9.]+.    hit_pixels +[0-9]+ -> +[0-9]+  -3 .*${compared}, 0 counter regression"
  NOT_STDOUT "sdf_evals_per_pixel|[+]0 [(][+]0.000%[)]")
hart_add_bench_test(compare.verbose FIXTURE bench_quick
  EDIT hits_plus_3_verbose.json EDIT_FIELD "cases|0|counters|hit_pixels" EDIT_ADD 3
  ARGS "bench|--compare|${edited_dir}/hits_plus_3_verbose.json|--against|${quick_results}|--verbose"
  STDOUT "    hit_pixels +[0-9]+ -> +[0-9]+  -3 .*    sdf_evals_per_pixel +[0-9.e+-]+ -> +[0-9.e+-]+  [+]0 [(][+]0.000%[)].*${compared}, 0 counter regression")
hart_add_bench_test(compare.verbose_needs_compare
  ARGS "bench|--suite|quick|--verbose" STATUS 2 ONE_LINE ON STDERR "--verbose requires --compare")
hart_add_bench_test(compare.hit_tolerance_option FIXTURE bench_quick
  EDIT hits_plus_9_allowed.json EDIT_FIELD "cases|0|counters|hit_pixels" EDIT_ADD 9
  ARGS "bench|--compare|${edited_dir}/hits_plus_9_allowed.json|--against|${quick_results}|--hit-tolerance|9"
  STDOUT "${compared}, 0 counter regression")
hart_add_bench_test(compare.after_a_run FIXTURE bench_quick CLEAN_DIR ${bench_out}/bench-quick-again
  EDIT evals_after_run.json EDIT_FIELD "cases|0|counters|sdf_evals_per_pixel" EDIT_VALUE 1000
  ARGS "bench|--suite|quick|--frames|1|--warmup|0|--no-plots|--out|${bench_out}/bench-quick-again|--compare|${edited_dir}/evals_after_run.json"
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
hart_add_bench_test(compare.against_makes_no_plots
  ARGS "bench|--compare|a.json|--against|b.json|--no-plots" STATUS 2 ONE_LINE ON STDERR "--against excludes --no-plots")

# Nothing to compare is not a match: no case in common fails (a pinned check must check something).
hart_add_bench_test(compare.no_case_in_common FIXTURE bench_quick
  EDIT no_cases.json EDIT_FIELD "cases" EDIT_VALUE "[]"
  ARGS "bench|--compare|${edited_dir}/no_cases.json|--against|${quick_results}" STATUS 1 ONE_LINE ON
  STDERR "no case in common between ${quick_results}")
hart_add_bench_test(compare.counter_tolerance_nan FIXTURE bench_quick
  ARGS "bench|--compare|${quick_results}|--against|${quick_results}|--counter-tolerance|nan" STATUS 2 ONE_LINE ON
  STDERR "--counter-tolerance: expected a percentage in [0, 100], got nan")

# Requests that would run a case twice under one id (its images overwritten, its results.json
# refused by --compare), or that are not numbers: refused up front, exit 2, nothing written.
set(refused ${bench_out}/bench-refused)
set(tiny "--frames|1|--warmup|0|--width|16|--height|16|--no-plots")
set(minimal_scene ${CMAKE_CURRENT_SOURCE_DIR}/scenes/good/minimal.json)
foreach(refusal
    "value_twice|bounds=none,none|--configs bounds: none listed twice"
    "bvh_twice|bvh=box,box|--configs bvh: box listed twice"
    "key_twice|bounds=none bounds=box|--configs bounds: given twice"
    "empty_value|bounds=none,,box|--configs bounds=none,,box: an empty value"
    "leading_empty_value|bounds=,none|--configs bounds=,none: an empty value"
    "trailing_empty_value|bounds=none,|--configs bounds=none,: an empty value"
    "relaxation_nan|relaxation=0,nan|relaxation nan is not a number in"
    "mistyped_key|bonds=none|--configs bonds=none: unknown key bonds (did you mean bounds?)"
    "mistyped_value|bvh=none,bx|--configs bvh=none,bx: bvh bx is not one of none, sphere, box (did you mean box?)"
    "no_case|path=tiled traversal=pruned|--configs: no case to run (the tiled path serves ray culling only)")
  string(REPLACE "|" ";" refusal "${refusal}")
  list(GET refusal 0 test)
  list(GET refusal 1 configs)
  list(GET refusal 2 message)
  hart_add_bench_test(refused.configs_${test} CLEAN_DIR ${refused}/${test}
    ARGS "bench|--suite|quick|--configs|${configs}|${tiny}|--out|${refused}/${test}" STATUS 2 ONE_LINE ON
    STDERR "${message}" ABSENT ${refused}/${test})
endforeach()
hart_add_bench_test(refused.scene_twice CLEAN_DIR ${refused}/scene_twice
  ARGS "bench|--scenes|${minimal_scene}|${minimal_scene}|${tiny}|--out|${refused}/scene_twice" STATUS 2 ONE_LINE ON
  STDERR "--scenes: ${minimal_scene} listed twice" ABSENT ${refused}/scene_twice)
hart_add_bench_test(refused.scenes_of_one_name CLEAN_DIR ${refused}/scenes_of_one_name
  ARGS "bench|--scenes|${minimal_scene}|${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_same_name.json|${tiny}|--out|${refused}/scenes_of_one_name"
  STATUS 2 ONE_LINE ON STDERR "bench_same_name.json are both named" ABSENT ${refused}/scenes_of_one_name)
hart_add_bench_test(refused.seconds_nan CLEAN_DIR ${refused}/seconds_nan
  ARGS "bench|--suite|quick|--seconds|nan|--out|${refused}/seconds_nan" STATUS 2 ONE_LINE ON
  STDERR "--seconds: expected a number of seconds in [0.01, 3600], got nan" ABSENT ${refused}/seconds_nan)
hart_add_bench_test(refused.seconds_inf CLEAN_DIR ${refused}/seconds_inf
  ARGS "bench|--suite|quick|--seconds|inf|--out|${refused}/seconds_inf" STATUS 2 ONE_LINE ON
  STDERR "--seconds: expected a number of seconds in [0.01, 3600], got inf" ABSENT ${refused}/seconds_inf)
# --frames used to win silently over --seconds.
hart_add_bench_test(refused.frames_and_seconds CLEAN_DIR ${refused}/frames_and_seconds
  ARGS "bench|--suite|quick|--frames|2|--seconds|1|--out|${refused}/frames_and_seconds" STATUS 2 ONE_LINE ON
  STDERR "--seconds excludes --frames" ABSENT ${refused}/frames_and_seconds)
# --frames is exact, so a minimum beside it would be ignored or contradict it.
hart_add_bench_test(refused.frames_and_min_frames CLEAN_DIR ${refused}/frames_and_min_frames
  ARGS "bench|--suite|quick|--frames|2|--min-frames|5|--out|${refused}/frames_and_min_frames" STATUS 2 ONE_LINE ON
  STDERR "--frames excludes --min-frames" ABSENT ${refused}/frames_and_min_frames)
hart_add_bench_test(refused.min_frames_zero CLEAN_DIR ${refused}/min_frames_zero
  ARGS "bench|--suite|quick|--min-frames|0|--out|${refused}/min_frames_zero" STATUS 2 ONE_LINE ON
  STDERR "--min-frames" ABSENT ${refused}/min_frames_zero)

# A matrix never shrinks silently: each combination of the axes that runs no case of its own is
# announced with its reason (here 2 of 8: ray culling once per BVH, unrelaxed).
hart_add_bench_test(configs.skipped_combinations_announced CLEAN_DIR ${bench_out}/bench-skipped
  ARGS "bench|--suite|quick|--configs|relaxation=0,0.5 traversal=ray,pruned|${tiny}|--out|${bench_out}/bench-skipped"
  STDERR_MATCHES "hart bench: --configs: 3 combination.s. run no case of their own: ray culling ignores relaxation and runs once, unrelaxed.*hart bench: --configs: 1 combination.s. run no case of their own: ray culling runs once per BVH, with the first bounds listed"
  TIMEOUT 120)

# A second run into a folder that holds one is refused, naming --force and --resume; --force
# replaces it.
hart_add_bench_test(refused.out_holds_a_run FIXTURE bench_quick
  ARGS "bench|--suite|quick|${tiny}|--out|${bench_out}/bench-quick" STATUS 2 ONE_LINE ON
  STDERR "--out ${bench_out}/bench-quick: holds an earlier run (results.json); add --force to replace it, choose another folder, or continue an interrupted run with --resume ${bench_out}/bench-quick")
hart_add_bench_test(force.first_run CLEAN_DIR ${bench_out}/bench-force
  ARGS "bench|--scenes|${minimal_scene}|${tiny}|--out|${bench_out}/bench-force")
set_tests_properties(bench.force.first_run PROPERTIES FIXTURES_SETUP bench_force)
hart_add_bench_test(force.replaces FIXTURE bench_force
  ARGS "bench|--scenes|${minimal_scene}|${tiny}|--force|--out|${bench_out}/bench-force"
  STDOUT "wrote ${bench_out}/bench-force/results.json")

# --resume: a malformed results.json is one line naming the file and the field, as --compare's;
# settings it holds that the command line would refuse are refused naming it, not a flag.
hart_add_bench_test(resume.null_frames FIXTURE bench_quick
  EDIT resume-null-frames/results.json EDIT_FIELD "run|settings|frames" EDIT_VALUE null
  ARGS "bench|--resume|${edited_dir}/resume-null-frames" STATUS 1 ONE_LINE ON
  STDERR "--resume: ${edited_dir}/resume-null-frames/results.json: run.settings.frames: expected a number, got null")
hart_add_bench_test(resume.case_not_an_object FIXTURE bench_quick
  EDIT resume-case-number/results.json EDIT_FIELD "cases|0" EDIT_VALUE 7
  ARGS "bench|--resume|${edited_dir}/resume-case-number" STATUS 1 ONE_LINE ON
  STDERR "--resume: ${edited_dir}/resume-case-number/results.json: cases[0]: expected an object, got number")
hart_add_bench_test(resume.settings_not_an_object FIXTURE bench_quick
  EDIT resume-settings-number/results.json EDIT_FIELD "run|settings" EDIT_VALUE 7
  ARGS "bench|--resume|${edited_dir}/resume-settings-number" STATUS 1 ONE_LINE ON
  STDERR "resume-settings-number/results.json: run.settings: expected an object, got number")
hart_add_bench_test(resume.size_out_of_range FIXTURE bench_quick
  EDIT resume-width/results.json EDIT_FIELD "run|settings|width" EDIT_VALUE 99999
  ARGS "bench|--resume|${edited_dir}/resume-width" STATUS 1 ONE_LINE ON
  STDERR "resume-width/results.json: run.settings.width: expected a whole number from 0 to 16384, got 99999")
hart_add_bench_test(resume.configs_repeat FIXTURE bench_quick
  EDIT resume-configs/results.json EDIT_FIELD "run|settings|configs" EDIT_VALUE [["bounds=none,none"]]
  ARGS "bench|--resume|${edited_dir}/resume-configs" STATUS 1 ONE_LINE ON
  STDERR "resume-configs/results.json: run.settings: --configs bounds: none listed twice")
hart_add_bench_test(resume.unknown_suite FIXTURE bench_quick
  EDIT resume-suite/results.json EDIT_FIELD "run|settings|suite" EDIT_VALUE [["fast"]]
  ARGS "bench|--resume|${edited_dir}/resume-suite" STATUS 1 ONE_LINE ON
  STDERR "resume-suite/results.json: run.settings: --suite fast: expected paper, quick, scaling or csg")

# Scene paths are recorded absolute: a run given a relative one resumes from another folder. Its
# cases all done, the resume says so in one line and runs nothing.
hart_add_bench_test(resume.relative_scene.run DIR ${CMAKE_CURRENT_SOURCE_DIR} CLEAN_DIR ${bench_out}/bench-relative-scene
  ARGS "bench|--scenes|scenes/good/minimal.json|${tiny}|--out|${bench_out}/bench-relative-scene")
set_tests_properties(bench.resume.relative_scene.run PROPERTIES FIXTURES_SETUP bench_relative_scene)
hart_add_bench_test(resume.relative_scene.from_elsewhere FIXTURE bench_relative_scene DIR ${bench_out}
  ARGS "bench|--resume|${bench_out}/bench-relative-scene" PREFIX "hart bench: " ONE_LINE ON
  STDERR "all 2 case(s) in ${bench_out}/bench-relative-scene were already done; nothing to run")

# Pinned counters (tests/pinned/, tools/update-pinned-counters.sh): hit counts within a few pixels
# and evaluations per pixel within 0.1% of the file's, the same cases on both sides, run with the
# arguments the file was recorded with. bench.pinned_paper_counters: the paper's scenes;
# bench.pinned_tiled_counters: the scaling walls on the tiled path (its list pass and rays);
# bench.pinned_csg_counters: LipschitzPruning's scenes with the default pruning grid.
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
  # Bound by compiling pipelines on a cold shader cache (a minute or more per tiled variant on
  # lavapipe), which the first test to use a variant pays: 213 s has been seen, so a margin.
  hart_add_bench_test(pinned_${name}_counters CLEAN_DIR ${bench_out}/bench-pinned-${name}
    ARGS "bench${pinned_args}|--no-plots|--out|${bench_out}/bench-pinned-${name}|--compare|${file}"
    STDOUT "${compared}, 0 counter regression.*, 0 case.s. only in old, 0 only in new" TIMEOUT 600)
endfunction()
hart_add_pinned_counters_test(paper ${HART_PINNED_COUNTERS})
hart_add_pinned_counters_test(tiled ${CMAKE_CURRENT_SOURCE_DIR}/pinned/tiled_counters.json)
hart_add_pinned_counters_test(csg ${CMAKE_CURRENT_SOURCE_DIR}/pinned/csg_counters.json)
# The two longest tests of the suite (300 s and 180 s on a cold cache): a COST makes a fresh
# clone's ctest, which has no timings of its own yet, start them first instead of last.
if(TEST bench.pinned_paper_counters)
  set_tests_properties(bench.pinned_paper_counters PROPERTIES COST 300)
endif()
if(TEST bench.pinned_tiled_counters)
  set_tests_properties(bench.pinned_tiled_counters PROPERTIES COST 180)
endif()

add_custom_target(update-pinned-counters
  COMMAND ${CMAKE_SOURCE_DIR}/tools/update-pinned-counters.sh ${CMAKE_BINARY_DIR}
  DEPENDS hart
  COMMENT "Re-recording tests/pinned/*_counters.json (commit them with a message saying why the work changed)"
  VERBATIM USES_TERMINAL)

# Faults lose nothing: SIGINT stops a run after the frame in progress, keeping its finished cases,
# and --resume completes it to the same cases and counters as an uninterrupted run.
add_test(NAME bench.interrupted_run_resumes
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_resume_test.py --hart $<TARGET_FILE:hart>
                 --work ${bench_out}/bench-resume)
set_tests_properties(bench.interrupted_run_resumes PROPERTIES ENVIRONMENT "${HART_TEST_ENV}" TIMEOUT 300)
# SIGINT before the first case finishes: exit 130 and no resume hint, since nothing was written.
add_test(NAME bench.interrupted_before_a_case
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_resume_test.py --hart $<TARGET_FILE:hart>
                 --work ${bench_out}/bench-early-interrupt --fault early-interrupt)
set_tests_properties(bench.interrupted_before_a_case PROPERTIES ENVIRONMENT "${HART_TEST_ENV}" TIMEOUT 120)
# The same when the device is lost mid-run: the error, how to resume, and the finished cases kept.
add_test(NAME bench.device_lost_run_resumes
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_resume_test.py --hart $<TARGET_FILE:hart>
                 --work ${bench_out}/bench-device-lost --fault device-lost)
set_tests_properties(bench.device_lost_run_resumes PROPERTIES ENVIRONMENT "${HART_TEST_ENV}" TIMEOUT 300)

# tools/interleaved_bench.py: one build against itself, alternately, agrees on every counter
# (exit 0; it exits 3 where counters differ); a missing binary is one line and exit 2.
set(interleaved ${CMAKE_CURRENT_SOURCE_DIR}/../tools/interleaved_bench.py)
add_test(NAME bench.interleaved_same_build
         COMMAND ${CMAKE_COMMAND} -DHART=${Python3_EXECUTABLE}
                 "-DARGS=${interleaved}|--a|$<TARGET_FILE:hart>|--b|$<TARGET_FILE:hart>|--rounds|2|--out|${bench_out}/interleaved|--|--suite|quick|--frames|1|--warmup|0|--no-plots"
                 -DCLEAN_DIR=${bench_out}/interleaved "-DSTDOUT=[1-9][0-9]* case.s.; B/A median [0-9.]+, range [0-9.]+-[0-9.]+; counters: [1-9][0-9]* case.s. compared, 0 counter regression.s. beyond tolerance .0% relative"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_cli.cmake)
add_test(NAME bench.interleaved_missing_binary
         COMMAND ${CMAKE_COMMAND} -DHART=${Python3_EXECUTABLE}
                 "-DARGS=${interleaved}|--a|${bench_out}/no-such-hart|--b|$<TARGET_FILE:hart>|--out|${bench_out}/interleaved-refused|--|--suite|quick"
                 -DSTATUS=2 "-DPREFIX=interleaved_bench.py: " "-DSTDERR=not an executable file" -DONE_LINE=ON
                 -DABSENT=${bench_out}/interleaved-refused -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_cli.cmake)
set_tests_properties(bench.interleaved_same_build bench.interleaved_missing_binary PROPERTIES ENVIRONMENT "${HART_TEST_ENV}" TIMEOUT 120)
