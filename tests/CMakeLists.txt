include(GoogleTest)
# One test executable per *_test.cc, in tests/<library>/ mirroring the source tree.
set(SDHCAL_SHARED_DATA ${CMAKE_SOURCE_DIR}/../shared/data)
foreach(dir core io reco sim fit calib analysis plot report tools robustness)
  file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cc)
  foreach(src ${tests})
    get_filename_component(name ${src} NAME_WE)
    set(target ${dir}_${name})
    add_executable(${target} ${src})
    target_link_libraries(${target} PRIVATE GTest::gtest GTest::gtest_main)
    foreach(lib core io reco sim fit calib analysis plot report)
      if(TARGET ${lib})
        target_link_libraries(${target} PRIVATE ${lib})
      endif()
    endforeach()
    target_compile_definitions(${target} PRIVATE
      SDHCAL_BINARY="$<TARGET_FILE:sdhcal>"
      SDHCAL_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
      SDHCAL_SHARED_DATA="${SDHCAL_SHARED_DATA}")
    add_dependencies(${target} sdhcal)
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60
                         WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  endforeach()
endforeach()
