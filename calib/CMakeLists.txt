# calib: energy models (standard, HT-weighted), event selection, the Ceres calibrator and the
# constants JSON.
file(GLOB CALIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(calib STATIC ${CALIB_SOURCES})
target_link_libraries(calib PUBLIC core io fit Ceres::ceres Eigen3::Eigen
                      nlohmann_json::nlohmann_json)
