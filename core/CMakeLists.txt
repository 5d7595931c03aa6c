# core: the ground floor. Event model, geometry, features, ParallelFor, the random generator.
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(core STATIC ${CORE_SOURCES})
target_link_libraries(core PUBLIC Threads::Threads)
