include(GoogleTest)
# One test executable per *_test.cc, in tests/<library>/ mirroring the source tree.
set(SDHCAL_SHARED_DATA ${CMAKE_SOURCE_DIR}/../shared/data)

# Compile time is most of CI's (two full builds, Release and sanitizers), and the test files are
# over half of each. So the tests share one precompiled header of the heavy headers they include
# (GoogleTest, nlohmann-json, the standard library), and the test files themselves are compiled
# at -O1 in Release and -O0 under the sanitizers (which halves their instrumented compile time;
# -O0 keeps every check): the code they test is the libraries', built as the build type says.
if(SDHCAL_SANITIZE)
  set(SDHCAL_TEST_OPTIMIZATION -O0)
else()
  set(SDHCAL_TEST_OPTIMIZATION -O1)
endif()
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
  # After the build type's -O3 (and the sanitizers' -O1), so it wins; -Winvalid-pch makes a
  # header that cannot be used (other flags than it was built with) an error under -Werror
  # instead of a slow build.
  target_compile_options(${target} PRIVATE ${SDHCAL_TEST_OPTIMIZATION} -Winvalid-pch)
  # GCC 12 at -O1 gives false -Warray-bounds / -Wstringop-overflow / -Wrestrict for plain
  # std::string concatenation (inlined libstdc++ memcpy), and whether it fires depends on the
  # length of a path compiled in (SDHCAL_SOURCE_DIR): CI failed at /check/work/main on a line
  # that builds cleanly at /work/main. The libraries keep these warnings at their own -O3.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-array-bounds -Wno-stringop-overflow
                                             -Wno-restrict)
  endif()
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
