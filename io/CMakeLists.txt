# io: every reader and writer (hits CSV / HDF5 / LCIO, features, tracks, truth), the bounded
# line reader and the atomic file.
file(GLOB IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(io STATIC ${IO_SOURCES})
target_include_directories(io PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(io PUBLIC core ${HDF5_C_LIBRARIES} ZLIB::ZLIB nlohmann_json::nlohmann_json)
