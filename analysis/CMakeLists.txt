# analysis: the computations behind the reports: the energy report (and the demo's
# calibration chain), e/pi separation, sample comparisons and their statistics, hit-level
# observables, and the truth matching of `sdhcal evaluate`.
file(GLOB ANALYSIS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(analysis STATIC ${ANALYSIS_SOURCES})
target_link_libraries(analysis PUBLIC core io reco fit calib nlohmann_json::nlohmann_json)
