# Parametric studies: study files, cases, case processes, summary, plots, contact sheet, validation.
# Uses the engine (scene schema and loader, run.h5 reader, checkpoint header) and render (charts, frames).
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel RenderingCore RenderingFreeType)
file(GLOB STUDIES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

# The validation set of `chipdem validate` is compiled in, so it runs without share/ installed.
set(VALIDATION_SET_FILE ${PROJECT_SOURCE_DIR}/share/studies/validation.toml)
set(EMBEDDED_VALIDATION_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_validation_set.h)
add_custom_command(
  OUTPUT ${EMBEDDED_VALIDATION_HEADER}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${VALIDATION_SET_FILE} -DOUTPUT=${EMBEDDED_VALIDATION_HEADER}
          -DNAME=kEmbeddedValidationSet -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${VALIDATION_SET_FILE} ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake)

add_library(studies STATIC ${STUDIES_SOURCES} ${EMBEDDED_VALIDATION_HEADER})
chipdem_include_folders(studies PUBLIC studies)
target_include_directories(studies PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(studies PUBLIC engine_scene engine_io engine_probes render ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS studies MODULES ${VTK_LIBRARIES})
