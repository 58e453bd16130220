# hart-demo. Flag and file errors need no display. Under Xvfb: its --screenshot must match hart
# render of the same scene, camera and size (hart-imgdiff's default tolerance), a bad edit of its
# scene file must be reported while it keeps running on the last good scene, and V must print the
# camera as a scene-file line. Window tests are skipped, with a message, where xvfb-run is
# missing; CI has it (tools/install-deps.sh).

# Adds test demo.error.NAME: hart-demo ARGS (a|b|c) must fail with one line holding EXPECTED.
function(hart_add_demo_error_test name args expected status)
  add_test(NAME demo.error.${name}
    COMMAND ${CMAKE_COMMAND} -DDEMO=$<TARGET_FILE:hart-demo> "-DARGS=${args}" "-DEXPECTED=${expected}"
            -DEXPECTED_STATUS=${status} -P ${CMAKE_CURRENT_SOURCE_DIR}/demo/expect_demo_error.cmake)
  set_tests_properties(demo.error.${name} PROPERTIES ENVIRONMENT "${HART_TEST_ENV}" TIMEOUT 60)
endfunction()

set(demo_scene ${CMAKE_CURRENT_SOURCE_DIR}/scenes/good/link.json)
hart_add_demo_error_test(missing_scene_file "${CMAKE_CURRENT_BINARY_DIR}/no_such_scene.json"
  "no_such_scene.json: cannot read file: No such file or directory" 1)
hart_add_demo_error_test(bad_scene "${CMAKE_CURRENT_SOURCE_DIR}/scenes/bad/not_json.json" "not_json.json: " 1)
hart_add_demo_error_test(bad_size "${demo_scene}|--size|160by120" "--size 160by120: expected WxH" 2)
hart_add_demo_error_test(zero_size "${demo_scene}|--size|0x120" "--size 0x120: expected WxH" 2)
hart_add_demo_error_test(unknown_camera "${demo_scene}|--camera|clse" "--camera clse: ${demo_scene} has no such camera (did you mean close? it has: close, top)" 2)
hart_add_demo_error_test(unknown_shading "${demo_scene}|--shading|blob" "--shading: expected paper, lit, steps or evaluations, got blob" 2)
hart_add_demo_error_test(mistyped_shading "${demo_scene}|--shading|stpes" "--shading: expected paper, lit, steps or evaluations, got stpes (did you mean steps?)" 2)
hart_add_demo_error_test(mistyped_flag "${demo_scene}|--shadng|lit" "unknown flag --shadng (did you mean --shading?)" 2)
hart_add_demo_error_test(relaxation_is_no_demo_flag "${demo_scene}|--relaxation|0.5" "unknown flag --relaxation" 2)
hart_add_demo_error_test(scale_out_of_range "${demo_scene}|--scale|3" "--scale: expected a number in [0.05, 2], got 3" 2)
hart_add_demo_error_test(screenshot_needs_a_limit "${demo_scene}|--screenshot|out.png" "--screenshot out.png: needs --frames, --seconds or --orbit" 2)
hart_add_demo_error_test(screenshot_not_png "${demo_scene}|--frames|1|--screenshot|out.jpg" "--screenshot out.jpg: expected a .png" 2)
hart_add_demo_error_test(record_not_png "${demo_scene}|--record|take.mp4" "--record take.mp4: expected a .png file name" 2)
hart_add_demo_error_test(orbit_with_frames "${demo_scene}|--orbit|4|--frames|2" "--frames excludes --orbit" 2)
hart_add_demo_error_test(motion_without_groups "${demo_scene}|--motion|0.1"
  "--motion: moves the primitives inside CSG groups, and ${demo_scene} has none (its objects stay where they are)" 2)
hart_add_demo_error_test(motion_negative "${demo_scene}|--motion|-0.1" "--motion: expected a distance >= 0 in world units, got -0.1" 2)
hart_add_demo_error_test(hidden_needs_a_limit "${demo_scene}|--hidden" "--hidden: needs --frames, --seconds or --orbit" 2)
# No display: one line saying what to do, not a crash.
hart_add_demo_error_test(no_display "${demo_scene}|--frames|1" "cannot open a window" 1)
set_property(TEST demo.error.no_display APPEND PROPERTY ENVIRONMENT "DISPLAY=" "WAYLAND_DISPLAY=")

add_test(NAME demo.help_lists_keys COMMAND hart-demo --help)
add_test(NAME demo.help_shows_defaults COMMAND hart-demo --help)
set_tests_properties(demo.help_shows_defaults PROPERTIES
  PASS_REGULAR_EXPRESSION "--scale FLOAT:a number in \\[0.05, 2\\]=1.*--shading TEXT:{paper,lit,steps,evaluations}=paper.*--accel TEXT:{auto,paper}=auto")
set_tests_properties(demo.help_lists_keys PROPERTIES
  PASS_REGULAR_EXPRESSION "Keys and mouse:.*left drag +orbit.*wheel +zoom.*W A S D.*C, shift \\+ C.*V +print the camera as a scene-file camera line.*P +screenshot.*O +start or stop recording")

find_program(HART_XVFB_RUN xvfb-run)
if(NOT HART_XVFB_RUN)
  message(STATUS "xvfb-run not found: hart-demo's window tests are skipped (apt-get install xvfb xauth)")
  return()
endif()
set(HART_XVFB ${HART_XVFB_RUN} -a -s "-screen 0 1024x768x24")

# Screenshot cases: name, scene, camera, hart-demo flags, hart render flags ('|'-separated). The
# trace size is the window's x --scale, so the last case traces 160x120 in a 320x240 window.
set(HART_DEMO_SCREENSHOT_CASES
  "link_close_paper" link close "--size|160x120" "--width|160|--height|120"
  "low_normal_bvh_lit" low normal "--size|160x120|--bvh|box|--shading|lit" "--width|160|--height|120|--bvh|box|--shading|lit"
  "mandelbulb_normal_half_scale" mandelbulb normal "--size|320x240|--scale|0.5|--bounds|sphere"
      "--width|160|--height|120|--bounds|sphere")
while(HART_DEMO_SCREENSHOT_CASES)
  list(POP_FRONT HART_DEMO_SCREENSHOT_CASES name scene camera demo_flags render_flags)
  add_test(NAME demo.screenshot_matches_render.${name}
    COMMAND ${HART_XVFB} ${CMAKE_COMMAND}
      -DDEMO=$<TARGET_FILE:hart-demo> -DHART=$<TARGET_FILE:hart> -DIMGDIFF=$<TARGET_FILE:hart-imgdiff>
      -DSCENE=${paper_scene_dir}/${scene}.json -DCAMERA=${camera}
      "-DDEMO_ARGS=${demo_flags}" "-DRENDER_ARGS=${render_flags}"
      -DOUT_DIR=${CMAKE_BINARY_DIR}/test-output/demo/${name}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/demo/demo_screenshot.cmake)
  # RESOURCE_LOCK: two xvfb-run -a starting at once can pick the same display number.
  set_tests_properties(demo.screenshot_matches_render.${name} PROPERTIES ENVIRONMENT "${HART_TEST_ENV}"
    FIXTURES_REQUIRED paper_scenes RESOURCE_LOCK xvfb TIMEOUT 300)
endwhile()

# --orbit with --record: the same views as hart render --orbit, recorded as numbered PNGs.
add_test(NAME demo.orbit_recording_matches_render
  COMMAND ${HART_XVFB} ${CMAKE_COMMAND}
    -DDEMO=$<TARGET_FILE:hart-demo> -DHART=$<TARGET_FILE:hart> -DIMGDIFF=$<TARGET_FILE:hart-imgdiff>
    -DSCENE=${paper_scene_dir}/low.json -DCAMERA=normal -DOUT_DIR=${CMAKE_BINARY_DIR}/test-output/demo/orbit
    -P ${CMAKE_CURRENT_SOURCE_DIR}/demo/demo_orbit.cmake)
set_tests_properties(demo.orbit_recording_matches_render PROPERTIES ENVIRONMENT "${HART_TEST_ENV}"
  FIXTURES_REQUIRED paper_scenes RESOURCE_LOCK xvfb TIMEOUT 300)

# Overwrites the running demo's scene with a bad file, then with a good one (the paper's Low scene).
add_test(NAME demo.reload_keeps_last_good_scene
  COMMAND ${HART_XVFB} bash ${CMAKE_CURRENT_SOURCE_DIR}/demo/demo_reload_test.sh $<TARGET_FILE:hart-demo>
          ${paper_scene_dir}/link.json ${paper_scene_dir}/low.json ${CMAKE_BINARY_DIR}/test-output/demo/reload)
set_tests_properties(demo.reload_keeps_last_good_scene PROPERTIES ENVIRONMENT "${HART_TEST_ENV}"
  FIXTURES_REQUIRED paper_scenes RESOURCE_LOCK xvfb TIMEOUT 400)

# V prints the camera as the scene file's camera line (sent through XTEST; skipped without libXtst).
add_test(NAME demo.camera_line_key
  COMMAND ${HART_XVFB} ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/demo/demo_camera_line_test.py $<TARGET_FILE:hart-demo>
          ${paper_scene_dir}/link.json close ${CMAKE_BINARY_DIR}/test-output/demo/camera_line)
set_tests_properties(demo.camera_line_key PROPERTIES ENVIRONMENT "${HART_TEST_ENV}"
  FIXTURES_REQUIRED paper_scenes RESOURCE_LOCK xvfb TIMEOUT 300 SKIP_RETURN_CODE 77)

# --motion in the window: the leaves move on the wall clock, so a few frames in, the trace no
# longer matches the still scene's brute-force golden (which a still demo's would).
set(demo_motion_shot ${CMAKE_BINARY_DIR}/test-output/demo/motion/trees.png)
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/test-output/demo/motion)
add_test(NAME demo.motion.runs
  COMMAND ${HART_XVFB} $<TARGET_FILE:hart-demo> ${CMAKE_CURRENT_SOURCE_DIR}/scenes/lp/trees.json --motion 0.1 --size 200x200
          --shading lit --frames 4 --hidden --screenshot ${demo_motion_shot})
set_tests_properties(demo.motion.runs PROPERTIES ENVIRONMENT "${HART_TEST_ENV}" RESOURCE_LOCK xvfb TIMEOUT 300 FIXTURES_SETUP demo_motion)
add_test(NAME demo.motion.moves COMMAND hart-imgdiff ${demo_motion_shot} ${CMAKE_CURRENT_SOURCE_DIR}/golden/csg/lp_trees_default.png)
set_tests_properties(demo.motion.moves PROPERTIES FIXTURES_REQUIRED demo_motion PASS_REGULAR_EXPRESSION "-> FAIL \\(bad_pixels")

# A scene whose pruning grids one binding cannot hold at the default cells gets coarser ones, and
# the demo says so on stderr, as hart render does (a 16 MiB binding, simulated).
add_test(NAME demo.csg_grids_coarsened_says_so
  COMMAND ${HART_XVFB} ${CMAKE_COMMAND} -DHART=$<TARGET_FILE:hart-demo> -DPREFIX=hart-demo:
          "-DARGS=${CMAKE_CURRENT_SOURCE_DIR}/scenes/lp/molecule.json|--size|64x64|--frames|1|--hidden"
          "-DSTDERR_MATCHES=hart-demo: the CSG pruning grids have 4096 cells each, not 32768: one binding of this device holds no more"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_cli.cmake)
set_tests_properties(demo.csg_grids_coarsened_says_so PROPERTIES ENVIRONMENT "${HART_TEST_ENV};HART_MAX_STORAGE_BUFFER_RANGE=16777216"
                     RESOURCE_LOCK xvfb TIMEOUT 300)
