# report: the toolkit's SVG plotting module (every figure) and the energy report (tables,
# figures, index.html).
file(GLOB REPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(report STATIC ${REPORT_SOURCES})
target_link_libraries(report PUBLIC reco fit calib nlohmann_json::nlohmann_json)
