# sim: fast SDHCAL simulation with truth (SPEC §6): hadronic cascade, EM showers, GRPC digitiser.
file(GLOB SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(sim STATIC ${SIM_SOURCES})
target_link_libraries(sim PUBLIC core)
