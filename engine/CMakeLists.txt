# The DEM engine: no VTK in here (render/ reads run.h5 through engine/io).
file(GLOB_RECURSE ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

# The default scene is compiled in, so `chipdem run` works without share/ installed.
set(DEFAULT_SCENE_FILE ${PROJECT_SOURCE_DIR}/share/scenes/default.toml)
set(EMBEDDED_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_default_scene.h)
add_custom_command(
  OUTPUT ${EMBEDDED_HEADER}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${DEFAULT_SCENE_FILE} -DOUTPUT=${EMBEDDED_HEADER}
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${DEFAULT_SCENE_FILE} ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake)

# The material presets (share/materials/*.toml, written by `chipdem calibrate`) are compiled in too.
file(GLOB MATERIAL_PRESET_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/share/materials/*.toml)
set(EMBEDDED_MATERIALS_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_material_presets.h)
add_custom_command(
  OUTPUT ${EMBEDDED_MATERIALS_HEADER}
  COMMAND ${CMAKE_COMMAND} -DINPUT_DIR=${PROJECT_SOURCE_DIR}/share/materials -DOUTPUT=${EMBEDDED_MATERIALS_HEADER}
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_materials.cmake
  DEPENDS ${MATERIAL_PRESET_FILES} ${PROJECT_SOURCE_DIR}/cmake/embed_materials.cmake)

add_library(engine STATIC ${ENGINE_SOURCES} ${EMBEDDED_HEADER} ${EMBEDDED_MATERIALS_HEADER})
# The block kernels only: selects of products stay selects (with trapping maths GCC moves a
# product into a select's branch, where it might trap, and the loop is not vectorised). Values
# and their bits are the same: the tests compare the kernels with the scalar laws bit for bit.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/laws/beam_block.cpp PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
target_include_directories(engine PUBLIC ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(engine PUBLIC CHIPDEM_VERSION="${PROJECT_VERSION}")
target_link_libraries(engine PUBLIC Eigen3::Eigen tomlplusplus::tomlplusplus OpenMP::OpenMP_CXX
                      ${HDF5_C_LIBRARIES})
target_include_directories(engine SYSTEM PUBLIC ${HDF5_C_INCLUDE_DIRS})
