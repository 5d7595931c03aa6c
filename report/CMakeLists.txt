# report: the writers of tables, figures and pages from analysis results (energy report,
# efficiency maps, separation, compare, compare-hits, event display).
file(GLOB REPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(report STATIC ${REPORT_SOURCES})
target_link_libraries(report PUBLIC core io reco sim fit calib analysis plot
                      nlohmann_json::nlohmann_json)
