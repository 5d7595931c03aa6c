# reco: the Hough-transform reconstruction, the layer-efficiency estimator, per-event features;
# kernels/ holds its hot loops (one table per SIMD level), reference/ the plain reference form.
file(GLOB RECO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/kernels/*.cc ${CMAKE_CURRENT_SOURCE_DIR}/reference/*.cc)
add_library(reco STATIC ${RECO_SOURCES})
target_link_libraries(reco PUBLIC core io Eigen3::Eigen)
