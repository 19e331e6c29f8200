# Parametric studies (issue 4): study files, cases, case processes, summary, plots, contact sheet.
# Uses the engine (scene schema and loader, run.h5 reader) and render (charts, frames).
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel RenderingCore RenderingFreeType)
file(GLOB STUDIES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(studies STATIC ${STUDIES_SOURCES})
target_include_directories(studies PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(studies PUBLIC engine render ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS studies MODULES ${VTK_LIBRARIES})
