# Golden images: every paper scene and camera rendered by the `hart` CLI at 200x200 and compared
# with tests/golden/ by hart-imgdiff at its default metric and tolerance. Goldens change only
# through `cmake --build build --target update-golden` (tools/update-golden.sh).
set(HART_PAPER_SCENES link octahedron box_frame hex_prism pyramid mandelbulb low medium high)
set(HART_PAPER_CAMERAS close normal)
set(HART_GOLDEN_SIZE 200)
set(paper_scene_dir ${CMAKE_BINARY_DIR}/test-scenes/paper)

add_test(NAME golden.generate_paper_scenes
         COMMAND $<TARGET_FILE:hart-scenegen> paper --out ${paper_scene_dir})
set_tests_properties(golden.generate_paper_scenes PROPERTIES FIXTURES_SETUP paper_scenes)

foreach(scene ${HART_PAPER_SCENES})
  foreach(camera ${HART_PAPER_CAMERAS})
    set(name golden.${scene}.${camera})
    add_test(NAME ${name}
             COMMAND ${CMAKE_COMMAND}
               -DHART=$<TARGET_FILE:hart> -DIMGDIFF=$<TARGET_FILE:hart-imgdiff>
               -DSCENE=${paper_scene_dir}/${scene}.json -DCAMERA=${camera} -DSIZE=${HART_GOLDEN_SIZE}
               -DGOLDEN=${CMAKE_CURRENT_SOURCE_DIR}/golden/${scene}_${camera}.png
               -DOUT_DIR=${CMAKE_BINARY_DIR}/test-output/golden
               -P ${CMAKE_CURRENT_SOURCE_DIR}/render_and_compare.cmake)
    set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED paper_scenes ENVIRONMENT "${HART_TEST_ENV}")
  endforeach()
endforeach()

add_custom_target(update-golden
  COMMAND ${CMAKE_SOURCE_DIR}/tools/update-golden.sh $<TARGET_FILE:hart> $<TARGET_FILE:hart-scenegen>
          ${CMAKE_CURRENT_SOURCE_DIR}/golden ${HART_GOLDEN_SIZE}
  DEPENDS hart hart-scenegen
  COMMENT "Re-rendering every golden image into tests/golden (commit them with a message saying why)"
  VERBATIM USES_TERMINAL)
