# reco: the Hough-transform reconstruction, the layer-efficiency estimator, per-event features.
file(GLOB RECO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(reco STATIC ${RECO_SOURCES})
target_link_libraries(reco PUBLIC core io Eigen3::Eigen)
