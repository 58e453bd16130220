# hart render's two outputs (--out, --stats): all or nothing, never onto the scene or each other,
# and an image name that is a PNG's. Each case runs hart render and checks its status, its one
# line on stderr and what is left in the folder.
#   cmake -DHART=<exe> -DSCENE=<good scene.json> -DOUT_DIR=<dir> -P render_outputs.cmake
include(${CMAKE_CURRENT_LIST_DIR}/require_defines.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/strip_progress_lines.cmake)
hart_require_defines(NON_EMPTY HART SCENE OUT_DIR)
set(failures "")

# OUT_DIR afresh, holding keep.png ("precious") and scene.json (a copy of SCENE).
function(fresh_out_dir)
  file(REMOVE_RECURSE "${OUT_DIR}")
  file(MAKE_DIRECTORY "${OUT_DIR}")
  file(WRITE "${OUT_DIR}/keep.png" "precious")
  file(COPY_FILE "${SCENE}" "${OUT_DIR}/scene.json")
endfunction()

# Runs hart render ARGS... in a fresh OUT_DIR; expects exit status and a one-line stderr holding
# expected (unless empty); keep.png and scene.json must be as they were, and no temporary left.
function(render_case name status expected)
  fresh_out_dir()
  execute_process(COMMAND "${HART}" render ${ARGN} --width 8 --height 8
    WORKING_DIRECTORY "${OUT_DIR}" RESULT_VARIABLE actual ERROR_VARIABLE stderr OUTPUT_QUIET)
  hart_strip_progress_lines(stderr "${stderr}") # a slow first frame's progress lines come first
  set(problems "")
  if(NOT actual STREQUAL "${status}")
    string(APPEND problems " exit ${actual}, expected ${status};")
  endif()
  if(expected)
    string(FIND "${stderr}" "${expected}" at)
    string(REGEX MATCHALL "\n" newlines "${stderr}")
    list(LENGTH newlines lines)
    if(at EQUAL -1 OR NOT lines EQUAL 1)
      string(APPEND problems " stderr is not one line holding '${expected}';")
    endif()
  endif()
  set(keep "")
  if(EXISTS "${OUT_DIR}/keep.png")
    file(READ "${OUT_DIR}/keep.png" keep)
  endif()
  if(NOT keep STREQUAL "precious")
    string(APPEND problems " keep.png was replaced;")
  endif()
  file(READ "${OUT_DIR}/scene.json" scene)
  file(READ "${SCENE}" original)
  if(NOT scene STREQUAL original)
    string(APPEND problems " the scene file was replaced;")
  endif()
  file(GLOB temporaries "${OUT_DIR}/.hart-*")
  if(temporaries)
    string(APPEND problems " temporaries left: ${temporaries};")
  endif()
  if(problems)
    set(failures "${failures}\n  ${name}:${problems}\n    stderr: ${stderr}" PARENT_SCOPE)
  endif()
endfunction()

# A statistics path that cannot be written must not cost the image already at --out; a folder
# that is not there is refused before anything renders.
render_case(stats_unwritable_keeps_old_image 1 "hart: .: is a directory, expected a file name" scene.json --out keep.png --stats .)
render_case(stats_folder_is_a_file 2 "--stats keep.png/s.json: no folder keep.png (create it first)" scene.json --out new.png --stats keep.png/s.json)
render_case(stats_onto_scene 2 "--stats scene.json: is the scene file" scene.json --out new.png --stats scene.json)
fresh_out_dir() # a scene file may be called anything, even x.png
file(COPY_FILE "${SCENE}" "${OUT_DIR}/odd.png")
execute_process(COMMAND "${HART}" render odd.png --width 8 --height 8 --out ./odd.png
  WORKING_DIRECTORY "${OUT_DIR}" RESULT_VARIABLE status ERROR_VARIABLE stderr)
file(READ "${OUT_DIR}/odd.png" odd)
file(READ "${SCENE}" original)
if(NOT status EQUAL 2 OR NOT stderr MATCHES "--out ./odd.png: is the scene file" OR NOT odd STREQUAL original)
  string(APPEND failures "\n  out_onto_scene: exit ${status}, scene kept: odd.png\n    ${stderr}")
endif()
render_case(stats_onto_image 2 "--stats keep.png: is also the image (--out)" scene.json --out keep.png --stats keep.png)
render_case(out_not_png 2 "--out image.txt: expected a file name ending in .png" scene.json --out image.txt)
if(EXISTS "${OUT_DIR}/image.txt")
  string(APPEND failures "\n  out_not_png: image.txt was written")
endif()
render_case(camera_name_with_newline 2 "--camera a\\x0Ab:" scene.json --camera "a\nb")
render_case(relaxation_nan 2 "--relaxation: expected a number in [0, 1), got nan" scene.json --relaxation nan)
render_case(bound_threshold_beyond_float 2 "--bound-threshold: expected a number > 0 that a float holds, got 1e40" scene.json --bound-threshold 1e40)

# An empty value used to mean the default (--out "": <scene>_<camera>.png in the working folder).
foreach(flag IN ITEMS --out --stats --camera --device)
  fresh_out_dir()
  execute_process(COMMAND "${HART}" render scene.json --width 8 --height 8 ${flag} ""
    WORKING_DIRECTORY "${OUT_DIR}" RESULT_VARIABLE status ERROR_VARIABLE stderr)
  file(GLOB written "${OUT_DIR}/*.png")
  list(REMOVE_ITEM written "${OUT_DIR}/keep.png")
  if(NOT status EQUAL 2 OR NOT stderr MATCHES "^hart: ${flag}: expected [a-z ]+, got an empty value\n$" OR written)
    string(APPEND failures "\n  empty ${flag}: exit ${status}, written: ${written}\n    ${stderr}")
  endif()
endforeach()

# A symlinked statistics file: the link stays, its target gets the statistics.
fresh_out_dir()
file(WRITE "${OUT_DIR}/target.json" "old")
file(CREATE_LINK target.json "${OUT_DIR}/link.json" SYMBOLIC)
execute_process(COMMAND "${HART}" render scene.json --width 8 --height 8 --out new.png --stats link.json
  WORKING_DIRECTORY "${OUT_DIR}" RESULT_VARIABLE status ERROR_VARIABLE stderr)
file(READ "${OUT_DIR}/target.json" target)
if(NOT status EQUAL 0 OR NOT IS_SYMLINK "${OUT_DIR}/link.json" OR NOT target MATCHES "\"sdf_evals_per_pixel\"")
  string(APPEND failures "\n  stats_through_symlink: exit ${status}, link kept: IS_SYMLINK, target: ${target}\n    ${stderr}")
endif()

# A device is written through: /dev/null stays a character device (a rename once made it a file).
execute_process(COMMAND "${HART}" render "${SCENE}" --width 8 --height 8 --out "${OUT_DIR}/new.png" --stats /dev/null
  RESULT_VARIABLE status ERROR_VARIABLE stderr)
execute_process(COMMAND test -c /dev/null RESULT_VARIABLE isDevice)
if(NOT status EQUAL 0 OR NOT isDevice EQUAL 0)
  string(APPEND failures "\n  stats_to_dev_null: exit ${status}, /dev/null a character device: ${isDevice}\n    ${stderr}")
endif()

if(failures)
  message(FATAL_ERROR "hart render outputs:${failures}")
endif()
