# The render module: off-screen VTK frames, movies and charts through OSMesa (no display server).
# Reads run.h5 only through engine/io/run_reader (the `engine_reader` target); no other engine internals.
find_package(VTK 9 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonColor RenderingCore RenderingOpenGL2 RenderingFreeType
  RenderingAnnotation RenderingContext2D RenderingContextOpenGL2 ChartsCore ViewsContext2D
  IOImage IOOggTheora ImagingCore ImagingMath FiltersCore FiltersGeneral InteractionStyle)

find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
find_library(OSMESA_LIBRARY OSMesa REQUIRED)

file(GLOB RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(render STATIC ${RENDER_SOURCES})
chipdem_include_folders(render PUBLIC render)
target_include_directories(render SYSTEM PRIVATE ${OSMESA_INCLUDE_DIR})
# OSMesa is linked directly and first: GL calls VTK makes outside GLEW's loader must reach it
# (see render/headless_context.cpp).
target_link_libraries(render PUBLIC ${OSMESA_LIBRARY} engine_reader cli ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS render MODULES ${VTK_LIBRARIES})

# Every executable that renders must export the GLX shim defined in headless_context.cpp.
function(chipdem_enable_render_shim target)
  set_target_properties(${target} PROPERTIES ENABLE_EXPORTS ON)
endfunction()
