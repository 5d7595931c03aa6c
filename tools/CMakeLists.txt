# The `sdhcal` command: one file per sub-command. Each registers itself with
# the dispatcher (command.h), so adding a sub-command is adding a file.
file(GLOB TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(sdhcal_tools OBJECT ${TOOL_SOURCES})
target_link_libraries(sdhcal_tools PUBLIC core io reco gflags glog::glog)
# log_lines.cc tells the toolkit's own log lines from a library's by this prefix of __FILE__.
target_compile_definitions(sdhcal_tools PRIVATE SDHCAL_SOURCE_ROOT="${CMAKE_SOURCE_DIR}/")
foreach(lib sim fit calib analysis plot report app)
  if(TARGET ${lib})
    target_link_libraries(sdhcal_tools PUBLIC ${lib})
  endif()
endforeach()
add_executable(sdhcal $<TARGET_OBJECTS:sdhcal_tools>)
target_link_libraries(sdhcal PRIVATE sdhcal_tools)
set_target_properties(sdhcal PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
