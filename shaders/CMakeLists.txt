# Compiles every shader to SPIR-V at build time and wraps it as a C header (glslangValidator --vn),
# so executables carry their shaders and nothing is looked up at run time. Each shader is rebuilt
# when any shared include changes.
set(HART_SHADER_INCLUDES
  ${CMAKE_CURRENT_SOURCE_DIR}/gpu_types.h
  ${CMAKE_CURRENT_SOURCE_DIR}/sdf_primitives.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/affine.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/csg_eval.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/scene_storage.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/scene_distance.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/bvh_traversal.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/scene_query.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/frame_push.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/tile_lists.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/camera_ray.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/march.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/ray_interval.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/ray_cull.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/list_march.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shading.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/trace_pixel.glsl
)
set(HART_SHADERS fullscreen.vert trace.frag trace.comp tile_lists.comp probe.comp scene_probe.comp)
# The shaders that read the scene's objects and BVH nodes, built a second time with
# HART_SPLIT_STORAGE for scenes beyond one storage binding (scene_storage.glsl says why two builds).
set(HART_SPLIT_STORAGE_SHADERS trace.frag trace.comp tile_lists.comp scene_probe.comp)

set(generated_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${generated_dir}/shaders)
set(generated_headers)
# shader: the source; symbol: its C array and header name; further arguments: glslang's defines.
function(hart_compile_shader shader symbol)
  set(out ${generated_dir}/shaders/${symbol}.spv.h)
  add_custom_command(
    OUTPUT ${out}
    COMMAND Vulkan::glslangValidator --target-env vulkan1.3 -I${CMAKE_CURRENT_SOURCE_DIR} ${ARGN}
            --vn ${symbol}_spv -o ${out} ${CMAKE_CURRENT_SOURCE_DIR}/${shader}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${shader} ${HART_SHADER_INCLUDES}
    COMMENT "Compiling shader ${symbol}"
    VERBATIM)
  set(generated_headers ${generated_headers} ${out} PARENT_SCOPE)
endfunction()
foreach(shader ${HART_SHADERS})
  string(REPLACE "." "_" symbol ${shader})
  hart_compile_shader(${shader} ${symbol})
endforeach()
foreach(shader ${HART_SPLIT_STORAGE_SHADERS})
  string(REPLACE "." "_" symbol ${shader})
  hart_compile_shader(${shader} ${symbol}_split -DHART_SPLIT_STORAGE)
endforeach()

add_custom_target(hart_shader_spirv DEPENDS ${generated_headers})
add_library(hart_shaders INTERFACE)
add_dependencies(hart_shaders hart_shader_spirv)
target_include_directories(hart_shaders INTERFACE ${generated_dir})
