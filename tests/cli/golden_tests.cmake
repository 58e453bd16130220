# Golden images: every paper scene and camera rendered by the `hart` CLI at 200x200 and compared
# with tests/golden/ by hart-imgdiff at its default metric and tolerance. Goldens change only
# through `cmake --build build --target update-golden` (tools/update-golden.sh).
# Two goldens per case, both brute force (no bounds): tests/golden/ in the paper's look, and
# tests/golden/lit/ in lit shading. The paper's look brightens with the step count, which every
# acceleration changes on purpose, so accelerated configurations are compared in lit shading,
# which shows only geometry, and their hit count must be within a handful of pixels of brute force.
set(HART_PAPER_SCENES link octahedron box_frame hex_prism pyramid mandelbulb low medium high)
set(HART_PAPER_CAMERAS close normal)
set(HART_GOLDEN_SIZE 200)
set(paper_scene_dir ${CMAKE_BINARY_DIR}/test-scenes/paper)

add_test(NAME scenes.generate_paper
         COMMAND $<TARGET_FILE:hart-scenegen> paper --out ${paper_scene_dir})
set_tests_properties(scenes.generate_paper PROPERTIES FIXTURES_SETUP paper_scenes)

# Configurations: name, then hart render flags ('|'-separated). Every one but "default" runs under
# --accel paper, so that a flag it leaves out means what it meant in the paper (no BVH, the
# per-step query); "default" is what a user gets with no flags at all (--accel auto; "-" stands
# for no flags, since a CMake list drops empty elements).
set(HART_GOLDEN_CONFIGS
  "default" "-"
  "paper" "--bounds|none|--shading|paper"
  "none" "--bounds|none"
  "sphere" "--bounds|sphere"
  "box" "--bounds|box"
  "sphere_numerical" "--bounds|sphere|--bound-estimator|numerical"
  "box_numerical" "--bounds|box|--bound-estimator|numerical"
  "ray" "--bvh-traversal|ray|--path|fragment" # explicit: --path auto would take tiled on Low/Medium/High
  "compute" "--path|compute"
  "ray_compute" "--bvh-traversal|ray|--path|compute"
  "ray_tiled" "--bvh-traversal|ray|--path|tiled"
  "relaxed" "--relaxation|0.5"
  "auto" "--bounds|auto")
# The scene-wide BVH, for the paper's BVH scenes: binned SAH with the pruned traversal (hart's
# default), and the paper's own builder and traversal.
set(HART_BVH_SCENES low medium high)
set(HART_BVH_CONFIGS
  "bvh_box" "--bvh|box"
  "bvh_sphere" "--bvh|sphere"
  "bvh_box_over_sphere_bounds" "--bvh|box|--bounds|sphere"
  "bvh_box_nearest" "--bvh|box|--bvh-traversal|nearest"
  "bvh_sphere_paper" "--bvh|sphere|--bvh-build|paper|--bvh-traversal|paper"
  "bvh_box_paper" "--bvh|box|--bvh-build|paper|--bvh-traversal|paper"
  "bvh_box_ray" "--bvh|box|--bvh-traversal|ray"
  "bvh_sphere_ray" "--bvh|sphere|--bvh-traversal|ray"
  "bvh_box_ray_tiled" "--bvh|box|--bvh-traversal|ray|--path|tiled"
  "bvh_box_relaxed" "--bvh|box|--relaxation|0.5"
  "bvh_box_auto" "--bvh|box|--bounds|auto")
set(HART_MAX_HIT_DELTA 8)
# The Mandelbulb's distance is an estimate, not a 1-Lipschitz SDF: when an acceleration changes
# a grazing ray's step sequence, it can settle in a neighbouring crevice and shade differently,
# as isolated pixels over the surface (hit counts still agree). Those scenes allow 1% such
# pixels instead of hart-imgdiff's default 0.1%; a clipped or missing object changes far more.
set(HART_FRACTAL_SCENES mandelbulb high)
set(HART_FRACTAL_BAD_PIXEL_TOLERANCE 0.01)

foreach(scene ${HART_PAPER_SCENES})
  foreach(camera ${HART_PAPER_CAMERAS})
    set(reference_stats ${CMAKE_BINARY_DIR}/test-output/golden/paper/${scene}_${camera}.json)
    set(configs ${HART_GOLDEN_CONFIGS})
    if(scene IN_LIST HART_BVH_SCENES)
      list(APPEND configs ${HART_BVH_CONFIGS})
    endif()
    while(configs)
      list(POP_FRONT configs config flags)
      if(flags STREQUAL "-")
        set(flags "")
      endif()
      set(name golden.${scene}.${camera}.${config})
      set(reference "")
      set(golden ${CMAKE_CURRENT_SOURCE_DIR}/golden/${scene}_${camera}.png)
      if(NOT config STREQUAL "paper")
        set(reference ${reference_stats})
        set(golden ${CMAKE_CURRENT_SOURCE_DIR}/golden/lit/${scene}_${camera}.png)
        if(flags)
          set(flags "${flags}|--shading|lit")
        else()
          set(flags "--shading|lit")
        endif()
      endif()
      if(NOT config STREQUAL "default")
        set(flags "--accel|paper|${flags}")
      endif()
      set(tolerance "")
      if(NOT config MATCHES "^(paper|none)$" AND scene IN_LIST HART_FRACTAL_SCENES)
        set(tolerance ${HART_FRACTAL_BAD_PIXEL_TOLERANCE})
      endif()
      add_test(NAME ${name}
               COMMAND ${CMAKE_COMMAND}
                 -DHART=$<TARGET_FILE:hart> -DIMGDIFF=$<TARGET_FILE:hart-imgdiff>
                 -DSCENE=${paper_scene_dir}/${scene}.json -DCAMERA=${camera} -DSIZE=${HART_GOLDEN_SIZE}
                 -DEXTRA_ARGS=${flags} -DREFERENCE_STATS=${reference} -DMAX_HIT_DELTA=${HART_MAX_HIT_DELTA}
                 -DGOLDEN=${golden} -DTOLERANCE=${tolerance}
                 -DOUT_DIR=${CMAKE_BINARY_DIR}/test-output/golden/${config}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/render_and_compare.cmake)
      set_tests_properties(${name} PROPERTIES ENVIRONMENT "${HART_TEST_ENV}")
      if(config STREQUAL "paper")
        set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED paper_scenes FIXTURES_SETUP brute_${scene}_${camera})
      else()
        set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED "paper_scenes;brute_${scene}_${camera}")
      endif()
    endwhile()
  endforeach()
endforeach()

add_custom_target(update-golden
  COMMAND ${CMAKE_SOURCE_DIR}/tools/update-golden.sh $<TARGET_FILE:hart> $<TARGET_FILE:hart-scenegen>
          ${CMAKE_CURRENT_SOURCE_DIR}/golden ${HART_GOLDEN_SIZE}
  DEPENDS hart hart-scenegen
  COMMENT "Re-rendering every golden image into tests/golden (commit them with a message saying why)"
  VERBATIM USES_TERMINAL)
