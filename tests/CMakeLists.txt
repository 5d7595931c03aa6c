include(GoogleTest)
# One test executable per *_test.cc, in tests/<library>/ mirroring the source tree.
set(SDHCAL_SHARED_DATA ${CMAKE_SOURCE_DIR}/../shared/data)

# Compile time is most of CI's (two full builds, Release and sanitizers), and the test files are
# over half of each. So the tests share one precompiled header of the heavy headers they include
# (GoogleTest, nlohmann-json, the standard library), and the Release build compiles the test
# files themselves at -O1: the code they test is the libraries', built at -O3 as users get it.
function(sdhcal_test_settings target)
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
  # After the build type's -O3, so it wins; -Winvalid-pch makes a header that cannot be used
  # (other flags than the one it was built with) an error under -Werror instead of a slow build.
  target_compile_options(${target} PRIVATE -O1 -Winvalid-pch)
endfunction()

add_library(sdhcal_test_pch OBJECT pch.cc)
sdhcal_test_settings(sdhcal_test_pch)
target_precompile_headers(sdhcal_test_pch PRIVATE
  <gtest/gtest.h> <nlohmann/json.hpp>
  <algorithm> <cmath> <cstdint> <cstdio> <cstring> <filesystem> <fstream> <functional>
  <map> <random> <set> <sstream> <stdexcept> <string> <vector>)

foreach(dir core io reco sim fit calib analysis plot report tools robustness)
  file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cc)
  foreach(src ${tests})
    get_filename_component(name ${src} NAME_WE)
    set(target ${dir}_${name})
    add_executable(${target} ${src})
    sdhcal_test_settings(${target})
    target_precompile_headers(${target} REUSE_FROM sdhcal_test_pch)
    add_dependencies(${target} sdhcal)
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60
                         WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  endforeach()
endforeach()
