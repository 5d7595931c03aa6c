# fit: histograms, the Gaussian and two-step Gaussian fits, the resolution-curve fit (Ceres).
file(GLOB FIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(fit STATIC ${FIT_SOURCES})
target_link_libraries(fit PUBLIC Ceres::ceres Eigen3::Eigen)
