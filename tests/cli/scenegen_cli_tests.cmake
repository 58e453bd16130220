# hart-scenegen's flags: a seed is an integer 0 .. 2^64-1. CLI11's own conversion wrapped -1 to
# 2^64-1 and saturated 2^64 and beyond to it, so four different flags gave the same file; each
# refusal is one line naming --seed, exit 2 (as for every bad flag), and no file written.
set(hart_scenegen_out ${CMAKE_CURRENT_BINARY_DIR}/cli_out/scenegen)
foreach(seed IN ITEMS -1 -5 18446744073709551616 99999999999999999999 1.5 0x10)
  string(MAKE_C_IDENTIFIER "${seed}" seed_name)
  set(out ${hart_scenegen_out}/seed_${seed_name}.json)
  add_test(NAME cli.scenegen_seed_refused.${seed_name}
    COMMAND ${CMAKE_COMMAND} -DHART=$<TARGET_FILE:hart-scenegen>
      "-DARGS=random|--count|2|--seed|${seed}|--out|${out}"
      -DSTATUS=2 -DPREFIX=hart-scenegen: -DONE_LINE=ON
      "-DSTDERR=--seed: expected an integer in 0 .. 18446744073709551615, got ${seed}"
      -DABSENT=${out}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_cli.cmake)
  set_tests_properties(cli.scenegen_seed_refused.${seed_name} PROPERTIES TIMEOUT 60)
endforeach()
# Both ends of the range are seeds.
foreach(seed IN ITEMS 0 18446744073709551615)
  set(out ${hart_scenegen_out}/seed_${seed}.json)
  add_test(NAME cli.scenegen_seed_accepted.${seed}
    COMMAND ${CMAKE_COMMAND} -DHART=$<TARGET_FILE:hart-scenegen>
      "-DARGS=random|--count|2|--seed|${seed}|--out|${out}" -DCLEAN_DIR=${out} "-DSTDOUT=seed_${seed}\\.json"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_cli.cmake)
  set_tests_properties(cli.scenegen_seed_accepted.${seed} PROPERTIES TIMEOUT 60)
endforeach()

# A scene object of a million keys was parsed in quadratic time (a quarter of an hour); the unit
# test reads it in about a second, and this limit turns a return of the slow parse into a failure
# rather than a hang.
add_test(NAME scene_json.million_keys_read_within_timeout
  COMMAND $<TARGET_FILE:hart_tests> --gtest_filter=SceneText.MillionKeysAreReadInLinearTime)
set_tests_properties(scene_json.million_keys_read_within_timeout PROPERTIES TIMEOUT 60)
