# app: the application layer between {plot, report} and tools. Each command's run (the batch
# loops, writers, counts and summaries) behind a plain options struct (app/steps.h), the demo
# chain, the progress display and the command lines that reproduce a run. No gflags here.
file(GLOB APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(app STATIC ${APP_SOURCES})
target_link_libraries(app PUBLIC core io reco sim fit calib analysis plot report glog::glog
                      nlohmann_json::nlohmann_json)
