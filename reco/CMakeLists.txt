# reco: event model, geometry, hit I/O, and the Hough-transform reconstruction.
file(GLOB RECO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cc)
add_library(reco STATIC ${RECO_SOURCES})
target_include_directories(reco PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(reco PUBLIC ${HDF5_C_LIBRARIES} ZLIB::ZLIB Eigen3::Eigen
                      nlohmann_json::nlohmann_json Threads::Threads)
