# Google Benchmark programs: one per *_bench.cc. Throughput is reported as
# items/s (hits or events) per core; run them single-threaded.
file(GLOB benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc)
# hough_opencv_bench compares the Hough core with OpenCV (issue 18): built only when CMake
# finds OpenCV (Debian's libopencv-dev); nothing else depends on it.
list(REMOVE_ITEM benches ${CMAKE_CURRENT_SOURCE_DIR}/hough_opencv_bench.cc)
find_package(OpenCV QUIET COMPONENTS core imgproc)
foreach(src ${benches})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE benchmark::benchmark)
  foreach(lib core io reco sim fit calib analysis plot report)
    if(TARGET ${lib})
      target_link_libraries(${name} PRIVATE ${lib})
    endif()
  endforeach()
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endforeach()
if(OpenCV_FOUND)
  add_executable(hough_opencv_bench hough_opencv_bench.cc)
  target_include_directories(hough_opencv_bench SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(hough_opencv_bench PRIVATE benchmark::benchmark reco ${OpenCV_LIBS})
  set_target_properties(hough_opencv_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                      ${CMAKE_BINARY_DIR}/bench)
else()
  message(STATUS "bench/hough_opencv_bench: skipped, OpenCV not found "
                 "(apt-get install libopencv-dev to compare the Hough core with OpenCV)")
endif()
