# The DEM engine as layers, each a target linking only the layers below it (cmake/layers.cmake:
# a layer sees the headers of what it links, no others). No VTK in here (render/ reads run.h5
# through engine_reader). From the ground up:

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

# The particle, bond and pair arrays (structure of arrays, SI units).
chipdem_add_layer(engine_model FOLDER engine/model LINKS Eigen3::Eigen)
# Bond and contact laws, evaluated on one bond or pair; the registry of their names.
chipdem_add_layer(engine_laws FOLDER engine/laws LINKS engine_model)
# The block kernels only: selects of products stay selects (with trapping maths GCC moves a
# product into a select's branch, where it might trap, and the loop is not vectorised). Values
# and their bits are the same: the tests compare the kernels with the scalar laws bit for bit.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/laws/beam_block.cpp PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
# The tool's shape and the linked-cell search.
chipdem_add_layer(engine_geometry FOLDER engine/geometry LINKS engine_model)
# Scene files: schema, loader, presets, validation (the default scene and materials compiled in).
chipdem_add_layer(engine_scene FOLDER engine/scene LINKS engine_laws tomlplusplus::tomlplusplus)
target_sources(engine_scene PRIVATE ${EMBEDDED_HEADER} ${EMBEDDED_MATERIALS_HEADER})
target_include_directories(engine_scene PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
# World: the model's arrays with the tool and the laws' parameters; what a bond's state gives.
chipdem_add_layer(engine_world FOLDER engine/world LINKS engine_model engine_laws engine_geometry)
# The lattice specimen and its absorbing sides, built into a World.
chipdem_add_layer(engine_specimen FOLDER engine/specimen LINKS engine_world)
# The OpenMP team's parts: barrier, bond balancer, thread tuner, phase clock.
chipdem_add_layer(engine_team FOLDER engine/team LINKS OpenMP::OpenMP_CXX)
# Simulation: the time step as phases on the team, the critical step, sleep, outflow.
chipdem_add_layer(engine_integrator FOLDER engine/integrator LINKS engine_world engine_team)
# The cutting scenario: a scene made into a ready World and numerics, and the run's size.
chipdem_add_layer(engine_cutting FOLDER engine/cutting LINKS engine_integrator engine_specimen engine_scene)
# Steady-state statistics of a force series.
chipdem_add_layer(engine_probes FOLDER engine/probes)
# run.h5's reader (render/ and studies/ read runs through it alone) and the HDF5 handles.
set(ENGINE_READER_FILES run_reader run_folder_lock hdf5_handles)
chipdem_add_layer(engine_reader FOLDER engine/io ONLY ${ENGINE_READER_FILES} LINKS ${HDF5_C_LIBRARIES})
target_include_directories(engine_reader SYSTEM PUBLIC ${HDF5_C_INCLUDE_DIRS})
# run.h5's writer and the checkpoint.
chipdem_add_layer(engine_io FOLDER engine/io EXCEPT ${ENGINE_READER_FILES} LINKS engine_reader engine_cutting)
# runCut: the loop over the steps and its observers (samples, frames, checkpoints, tuner).
chipdem_add_layer(engine_run FOLDER engine/run LINKS engine_io engine_probes)
# Virtual material tests and the fit of the bond parameters.
chipdem_add_layer(engine_calibration FOLDER engine/calibration LINKS engine_cutting)

# The whole engine, for the tests, the benchmarks and the app.
add_library(engine INTERFACE)
target_link_libraries(engine INTERFACE engine_run engine_calibration)
