# hart_scene: the scene model and its file format.
add_library(hart_scene STATIC
  csg.cpp json_document.cpp leaf_motion.cpp object_transform.cpp primitive_extent.cpp primitive_table.cpp scene.cpp scene_json_read.cpp scene_json_write.cpp)
target_link_libraries(hart_scene PUBLIC hart_options glm::glm PRIVATE hart_warnings)
